"""recovery node: deployment triggers, parachute inflation and drag for step k."""
from __future__ import annotations

import sys

from rocket_core.ros import conversions as cv
from rocket_core.ros.participant import Participant, spin_node

from .parachute import build


class RecoveryNode(Participant):
    def __init__(self):
        super().__init__("recovery")
        self.model, self.rs = build(self.cfg)

    def on_step(self, step, inputs):
        self.rs, (out, events) = self.model.step(self.rs, inputs["state"], inputs["environment"])
        for e in events:
            self.publish("events", cv.event_to_cdr(e))
        self.publish("recovery_loads", cv.recovery_to_cdr(out))


def main():
    sys.exit(spin_node(RecoveryNode))


if __name__ == "__main__":
    main()
