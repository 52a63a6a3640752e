"""Parachute inflation and drag (paper Section 2.4, eqs 29 to 31) and deployment triggers.

C_D S(t) = (C_D S)_0 (t / t_f)^beta during filling, t_f = n D0 / V0 with V0 the
airspeed at deployment; the drag acts along the air-relative velocity through the CG.
Triggers: 'apogee' (first step with the vertical velocity at or past zero after the
motor has burnt out) and 'altitude' (height above the site at or below the set value
while descending), each with a deployment delay. Deployment happens at the first
exchange step at or after trigger + delay.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from rocket_core.events import apogee_reached
from rocket_core.jit import kernel
from rocket_core.loadmodel import ParachuteLoad, air_velocity_body, parachute_force
from rocket_core.types import PHASE_FLIGHT, FlightEvent, RecoveryOutput


@dataclass(frozen=True)
class Canopy:
    name: str
    cds0: float          # m^2
    diameter: float      # m
    beta: float
    fill_index: float
    trigger: str
    altitude: float
    delay: float

    @classmethod
    def from_cfg(cls, name, c):
        return cls(name, c.cd0 * math.pi * c.diameter_m ** 2 / 4.0, c.diameter_m, c.inflation_exponent,
                   c.fill_index_n, c.trigger, c.deploy_altitude_m, c.deploy_delay_s)

    def drag_area(self, t_open, v0, t):
        """(C_D S, d(C_D S)/dt) at time t for a canopy opened at t_open with airspeed v0."""
        return canopy_drag_area(self.cds0, self.fill_index, self.diameter, self.beta, t_open, v0, t)

    def kernel_row(self) -> tuple:
        """(present, C_D S, D0, beta, n, apogee trigger, altitude, delay) as :func:`recovery_update` reads it."""
        return (1.0, self.cds0, self.diameter, self.beta, self.fill_index, 1.0 if self.trigger == "apogee" else 0.0,
                self.altitude, self.delay)


@dataclass(frozen=True)
class RecoveryState:
    apogee_t: float = math.nan
    trigger_t: tuple = (math.nan, math.nan)       # drogue, main
    open_t: tuple = (math.nan, math.nan)
    v0: tuple = (0.0, 0.0)


def build(cfg) -> tuple:
    """(RecoveryModel, its initial RecoveryState) of a mission config."""
    model = RecoveryModel(cfg.recovery)
    return model, model.initial_state()


class RecoveryModel:
    """Drogue and main parachutes of the ``recovery`` section of a mission config (frozen once built;
    the state is ``RecoveryState``).

    ``step(state, vehicle, environment) -> (state, (RecoveryOutput, events))`` once per exchange step.
    """

    def __init__(self, recovery_cfg):
        r = recovery_cfg
        self.canopies = (Canopy.from_cfg("drogue", r.drogue) if r.drogue else None,
                         Canopy.from_cfg("main", r.main) if r.main else None)

    def initial_state(self) -> RecoveryState:
        return RecoveryState()

    def kernel_rows(self) -> tuple:
        """Both canopies' rows for :func:`recovery_update` (an absent canopy is all zeros)."""
        return tuple(c.kernel_row() if c is not None else (0.0,) * 8 for c in self.canopies)

    def step(self, rs: RecoveryState, state, env):
        """(RecoveryState, (RecoveryOutput, events)) at the published state of step k."""
        t = state.t
        va = air_velocity_body(state.q_body_to_ned, state.velocity_ned, env)
        airspeed = math.sqrt(sum(c * c for c in va))
        packed = (rs.apogee_t,) + rs.trigger_t + rs.open_t + rs.v0
        new, (cds, rate, cmax, dep0, dep1, fill0, fill1) = recovery_update(
            packed, self.kernel_rows(), t, state.velocity_ned[2], state.phase == PHASE_FLIGHT,
            state.thrust, state.height_agl_m, airspeed)
        y = state.position_ecef + state.velocity_ecef + state.q_body_to_ecef + state.omega_body
        events = [FlightEvent(f"{c.name}_deploy", t, state.step, airspeed, "recovery", y)
                  for c, dep in zip(self.canopies, (dep0, dep1)) if dep]
        rs = RecoveryState(new[0], (new[1], new[2]), (new[3], new[4]), (new[5], new[6]))
        chute = ParachuteLoad(t, cds, rate, cmax)
        force = parachute_force(chute, t, va, env.density)
        out = RecoveryOutput(t, state.step, force, chute, not math.isnan(new[3]), not math.isnan(new[4]), fill0, fill1)
        return rs, (out, events)


@kernel
def canopy_drag_area(cds0, fill_index, diameter, beta, t_open, v0, t):
    """(C_D S, d(C_D S)/dt) at time t of a canopy opened at t_open with airspeed v0 (eqs 29-31)."""
    if t < t_open:
        return 0.0, 0.0
    tf = fill_index * diameter / max(v0, 1e-3)
    x = (t - t_open) / tf
    if x >= 1.0:
        return cds0, 0.0
    if beta == 0.0:
        return cds0, 0.0
    rate = cds0 * beta * x ** (beta - 1.0) / tf if (x > 0.0 or beta == 1.0) else 0.0
    return cds0 * x ** beta, rate


@kernel
def canopy_trigger(row, trig, opn, v0, apogee_t, t, descending, height_agl, airspeed):
    """(trigger time, open time, opening airspeed, deployed now) of one canopy at step time t."""
    if row[0] == 0.0 or not math.isnan(opn):
        return trig, opn, v0, False
    if math.isnan(trig):
        if row[5] == 1.0 and not math.isnan(apogee_t):
            trig = apogee_t
        elif row[5] == 0.0 and not math.isnan(apogee_t) and descending and height_agl <= row[6]:
            trig = t
    if not math.isnan(trig) and t >= trig + row[7] - 1e-9:
        return trig, t, airspeed, True
    return trig, opn, v0, False


@kernel
def recovery_update(rs, rows, t, v_down, flying, thrust, height_agl, airspeed):
    """One recovery step: apogee latch (first descending step in flight after burnout), both canopies'
    triggers and deployment, and the open canopies' drag area.

    rs = (apogee time, drogue and main trigger times, open times, opening airspeeds), NaN = not yet.
    Returns (new rs, (C_D S, its rate, full C_D S, drogue deployed now, main deployed now, fills)).
    """
    apogee_t = rs[0]
    descending = v_down >= 0.0
    if math.isnan(apogee_t) and apogee_reached(flying, thrust == 0.0, v_down):
        apogee_t = t
    tr0, op0, v00, dep0 = canopy_trigger(rows[0], rs[1], rs[3], rs[5], apogee_t, t, descending, height_agl, airspeed)
    tr1, op1, v01, dep1 = canopy_trigger(rows[1], rs[2], rs[4], rs[6], apogee_t, t, descending, height_agl, airspeed)
    cds = rate = cmax = 0.0
    fill0 = fill1 = 0.0
    if rows[0][0] != 0.0 and not math.isnan(op0):
        a, da = canopy_drag_area(rows[0][1], rows[0][4], rows[0][2], rows[0][3], op0, v00, t)
        cds, rate, cmax = cds + a, rate + da, cmax + rows[0][1]
        fill0 = min((t - op0) * max(v00, 1e-3) / (rows[0][4] * rows[0][2]), 1.0) if t >= op0 else 0.0
    if rows[1][0] != 0.0 and not math.isnan(op1):
        a, da = canopy_drag_area(rows[1][1], rows[1][4], rows[1][2], rows[1][3], op1, v01, t)
        cds, rate, cmax = cds + a, rate + da, cmax + rows[1][1]
        fill1 = min((t - op1) * max(v01, 1e-3) / (rows[1][4] * rows[1][2]), 1.0) if t >= op1 else 0.0
    return (apogee_t, tr0, tr1, op0, op1, v00, v01), (cds, rate, cmax, dep0, dep1, fill0, fill1)
