"""virtual sensor node: IMU, GNSS, barometer, magnetometer, navigation and ground truth per step, then an ack."""
from __future__ import annotations

import sys

from rocket_core.earth import earth_from_config
from rocket_core.ros import conversions as cv
from rocket_core.ros.participant import Participant, spin_node
from rocket_core.schedule import acknowledges

from . import conversions as sc
from .model import SensorModel
from .navigation import build_navigation


class SensorNode(Participant):
    def __init__(self):
        super().__init__("virtual_sensor")
        earth = earth_from_config(self.cfg)
        self.model = SensorModel.from_config(self.cfg, earth.omega, build_navigation(self.cfg, earth))

    def on_step(self, step, inputs):
        state = inputs["state"]
        out = self.model.step(state, inputs["environment"])
        for key, data in sc.step_messages(out):
            self.publish(key, data)
        if acknowledges(step):
            self.publish("sensor_ack", cv.ack_to_cdr(step, state.t, "virtual_sensor"))


def main():
    sys.exit(spin_node(SensorNode))


if __name__ == "__main__":
    main()
