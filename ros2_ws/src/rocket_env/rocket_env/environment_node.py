"""environment node: atmosphere and mean wind at the vehicle, one answer per state."""
from __future__ import annotations

import sys

from rocket_core.ros import conversions as cv
from rocket_core.ros.participant import Participant, spin_node

from .model import EnvironmentModel


class EnvironmentNode(Participant):
    def __init__(self):
        super().__init__("environment")
        self.model = EnvironmentModel(self.cfg)

    def on_step(self, step, msgs):
        state = cv.state_from_msg(msgs["state"], self.dt)
        self.publish("environment", cv.env_to_msg(self.model.step(state)))


def main():
    sys.exit(spin_node(EnvironmentNode))


if __name__ == "__main__":
    main()
