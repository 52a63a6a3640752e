"""virtual sensor node: IMU, GNSS and ground truth for each state, then a step acknowledgement."""
from __future__ import annotations

import sys

from nav_msgs.msg import Odometry
from rocket_msgs.msg import RocketState, StepAck
from sensor_msgs.msg import Imu, NavSatFix

from rocket_core.earth import earth_from_config
from rocket_core.ros import conversions as cv
from rocket_core.ros.participant import Participant, spin_node
from rocket_core.schedule import acknowledges

from . import conversions as sc
from .model import SensorModel


class SensorNode(Participant):
    def __init__(self):
        super().__init__("virtual_sensor", {"state": RocketState},
                         {"imu": Imu, "gnss": NavSatFix, "ground_truth": Odometry, "sensor_ack": StepAck})
        self.model = SensorModel(self.cfg, earth_from_config(self.cfg).omega)

    def on_step(self, step, msgs):
        state = cv.state_from_msg(msgs["state"], self.dt)
        out = self.model.step(state)
        self.publish("imu", sc.imu_to_msg(out.imu))
        if out.gnss is not None:
            self.publish("gnss", sc.gnss_to_msg(out.gnss))
        self.publish("ground_truth", sc.truth_to_msg(out.truth))
        if acknowledges(step):
            self.publish("sensor_ack", cv.ack(step, state.t, "virtual_sensor"))


def main():
    sys.exit(spin_node(SensorNode))


if __name__ == "__main__":
    main()
