"""The flight-model protocol: built once, stepped with explicit state.

Every model of the schedule follows it, as scipy's steppers and JSBSim's models do::

    model, state0 = build(cfg)                     # module-level, once per mission
    state, outputs = model.step(state, *inputs)    # once per exchange step

The model object holds frozen parameters only: nothing in it changes after ``build`` (a
memo of a pure function may fill in). Everything a flight carries from one exchange step
to the next is the state value, passed in and returned, so the same model object can fly
any number of flights, a state can be stepped again from the same point, and the node,
the in-process runner and the tests call the same ``step``. The inputs are the stage's
inputs of ``rocket_core.schedule.STAGES`` in that order, as model values (a node converts
its messages to them); SI units, frames in the field names.

| model | module | state | step inputs | outputs |
| --- | --- | --- | --- | --- |
| dynamics | rocket_dynamics.model | DynState | aero loads, recovery loads, environment | events (``observe(state)`` gives the published VehicleState) |
| environment | rocket_env.model | EnvironmentState (gust, turbulence filters, noise stream) | vehicle state | EnvironmentSample |
| aero | rocket_aero.model | none: a lookup (eqs 24-28) | vehicle state, environment | AeroOutput |
| aeroelastic | rocket_aero.aeroelastic | ElasticState (modal coordinates and rates) | vehicle state, aero output | (AeroOutput with the increments, ElasticOutput) |
| recovery | rocket_recovery.parachute | RecoveryState | vehicle state, environment | (RecoveryOutput, events) |

Motor and mass are tables and pure functions of time (``rocket_dynamics.mass``), and the
aero lookup has no state: they are called, not stepped. The virtual sensors and the
navigation filter (rocket_virtual_sensor) keep their error processes and filter inside
their objects; they do not act on the flight and are outside this protocol.

The batch runner does not call these objects: it flies the kernels they are made of
(``rocket_core.jit``), with the same states as tuples, compiled, one flight per loop.
"""
from __future__ import annotations

from importlib import import_module
from typing import Any, Protocol, runtime_checkable


@runtime_checkable
class FlightModel(Protocol):
    """A stateful flight model: frozen parameters, explicit state."""

    def initial_state(self) -> Any:
        """The state at t = 0."""

    def step(self, state, *inputs) -> tuple:
        """(state at k+1, outputs of step k) from the state at k and the stage's inputs of step k."""


# model -> (module, needs the mass model): the module's ``build(cfg[, mass_model]) -> (model, state0)``
STATEFUL = {
    "dynamics": ("rocket_dynamics.model", False),
    "environment": ("rocket_env.model", False),
    "aeroelastic": ("rocket_aero.aeroelastic", True),
    "recovery": ("rocket_recovery.parachute", False),
}


def build(name: str, cfg, mass_model=None) -> tuple:
    """(model, state0) of one of the STATEFUL models of a mission config."""
    module, needs_mass = STATEFUL[name]
    fn = import_module(module).build
    return fn(cfg, mass_model) if needs_mass else fn(cfg)
