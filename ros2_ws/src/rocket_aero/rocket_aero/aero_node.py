"""aero node: aerodynamic loads, the coefficient set and the aeroelastic state for step k."""
from __future__ import annotations

import sys

from rocket_core.ros import conversions as cv
from rocket_core.ros.participant import Participant, spin_node
from rocket_dynamics.mass import MassModel

from . import aeroelastic
from .model import AeroModel


class AeroNode(Participant):
    def __init__(self):
        super().__init__("aero")
        mass = MassModel.from_config(self.cfg)
        self.model = AeroModel.from_config(self.cfg, mass)
        self.elastic, self.es = aeroelastic.build(self.cfg, mass)

    def on_step(self, step, inputs):
        state = inputs["state"]
        self.es, (aero, elastic) = self.elastic.step(self.es, state, self.model.step(state, inputs["environment"]))
        self.publish("aero_loads", cv.aero_to_cdr(aero))
        self.publish("aeroelastic", cv.elastic_to_cdr(elastic))


def main():
    sys.exit(spin_node(AeroNode))


if __name__ == "__main__":
    main()
