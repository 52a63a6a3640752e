"""environment node: atmosphere and mean wind at the vehicle, one answer per state."""
from __future__ import annotations

import sys

from rocket_core.ros import conversions as cv
from rocket_core.ros.participant import Participant, spin_node

from .model import build


class EnvironmentNode(Participant):
    def __init__(self):
        super().__init__("environment")
        self.model, self.es = build(self.cfg)

    def on_step(self, step, inputs):
        self.es, env = self.model.step(self.es, inputs["state"])
        self.publish("environment", cv.env_to_cdr(env))


def main():
    sys.exit(spin_node(EnvironmentNode))


if __name__ == "__main__":
    main()
