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
        for s in out.imu:
            self.publish("imu", sc.imu_to_cdr(s))
        if out.gnss is not None:
            self.publish("gnss", sc.gnss_to_cdr(out.gnss))
            self.publish("gnss_vel", sc.gnss_velocity_to_cdr(out.gnss))
        if out.baro is not None:
            self.publish("baro", sc.baro_to_cdr(out.baro))
        if out.mag is not None:
            self.publish("mag", sc.mag_to_cdr(out.mag))
        if out.nav is not None:
            self.publish("nav", sc.nav_to_cdr(out.nav))
            self.publish("dead_reckoning", sc.nav_to_cdr(out.dead_reckoning))
        self.publish("ground_truth", sc.truth_to_cdr(out.truth))
        self.publish("tf", sc.tf_to_cdr(out.tf))
        if out.tf_static is not None:
            self.publish("tf_static", sc.tf_to_cdr(out.tf_static))
        if acknowledges(step):
            self.publish("sensor_ack", cv.ack_to_cdr(step, state.t, "virtual_sensor"))


def main():
    sys.exit(spin_node(SensorNode))


if __name__ == "__main__":
    main()
