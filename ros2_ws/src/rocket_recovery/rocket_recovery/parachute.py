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
from dataclasses import dataclass, replace

from rocket_core import frames
from rocket_core.loadmodel import ParachuteLoad, parachute_force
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
        if t < t_open:
            return 0.0, 0.0
        tf = self.fill_index * self.diameter / max(v0, 1e-3)
        x = (t - t_open) / tf
        if x >= 1.0:
            return self.cds0, 0.0
        if self.beta == 0.0:
            return self.cds0, 0.0
        rate = self.cds0 * self.beta * x ** (self.beta - 1.0) / tf if (x > 0.0 or self.beta == 1.0) else 0.0
        return self.cds0 * x ** self.beta, rate

    def fill_fraction(self, t_open, v0, t):
        if t < t_open:
            return 0.0
        return min((t - t_open) * max(v0, 1e-3) / (self.fill_index * self.diameter), 1.0)


@dataclass(frozen=True)
class RecoveryState:
    apogee_t: float = math.nan
    trigger_t: tuple = (math.nan, math.nan)       # drogue, main
    open_t: tuple = (math.nan, math.nan)
    v0: tuple = (0.0, 0.0)


class RecoveryModel:
    """Drogue and main parachutes of one mission config."""

    def __init__(self, cfg):
        r = cfg.recovery
        self.canopies = (Canopy.from_cfg("drogue", r.drogue) if r.drogue else None,
                         Canopy.from_cfg("main", r.main) if r.main else None)

    def initial_state(self) -> RecoveryState:
        return RecoveryState()

    def step(self, rs: RecoveryState, state, env):
        """(RecoveryState, RecoveryOutput, events) at the published state of step k."""
        events = []
        t = state.t
        descending = state.velocity_ned[2] >= 0.0
        flying = state.phase == PHASE_FLIGHT
        if flying and math.isnan(rs.apogee_t) and descending and state.thrust == 0.0:
            rs = replace(rs, apogee_t=t)
        v_air_ned = tuple(a - b for a, b in zip(state.velocity_ned, env.wind_ned))
        va = env.air_body(frames.rotate_t(frames.quat_to_dcm(state.q_body_to_ned), v_air_ned))
        airspeed = math.sqrt(sum(c * c for c in va))
        trig, opn, v0 = list(rs.trigger_t), list(rs.open_t), list(rs.v0)
        for i, c in enumerate(self.canopies):
            if c is None or not math.isnan(opn[i]):
                continue
            if math.isnan(trig[i]):
                if c.trigger == "apogee" and not math.isnan(rs.apogee_t):
                    trig[i] = rs.apogee_t
                elif (c.trigger == "altitude" and not math.isnan(rs.apogee_t) and descending
                      and state.height_agl_m <= c.altitude):
                    trig[i] = t
            if not math.isnan(trig[i]) and t >= trig[i] + c.delay - 1e-9:
                opn[i], v0[i] = t, airspeed
                events.append(FlightEvent(f"{c.name}_deploy", t, state.step, airspeed, "recovery"))
        rs = replace(rs, trigger_t=tuple(trig), open_t=tuple(opn), v0=tuple(v0))
        cds = rate = cmax = 0.0
        fills = [0.0, 0.0]
        for i, c in enumerate(self.canopies):
            if c is None or math.isnan(opn[i]):
                continue
            a, da = c.drag_area(opn[i], v0[i], t)
            cds, rate, cmax = cds + a, rate + da, cmax + c.cds0
            fills[i] = c.fill_fraction(opn[i], v0[i], t)
        chute = ParachuteLoad(t, cds, rate, cmax)
        force = parachute_force(chute, t, va, env.density)
        out = RecoveryOutput(t, state.step, force, chute, not math.isnan(opn[0]), not math.isnan(opn[1]),
                             fills[0], fills[1])
        return rs, out, events
