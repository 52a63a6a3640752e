"""The dynamics model: owns sim time, integrates one exchange step, detects events.

``DynamicsModel.advance`` is the pure step of the lockstep schedule: given the state
at t_k and the loads stamped t_k it returns the state at t_k+1 and the events found.
How the loads are held across the step is the co-simulation scheme:

* ``coefficient_hold`` (default): aero coefficients and slopes, air density, wind and
  parachute drag area are held; forces are re-evaluated at every RK4 stage.
* ``load_hold``: aero and parachute force and moment are held (zero-order hold).
* a callable loads source (the in-process monolithic reference) evaluates the
  environment, aero and recovery models themselves at every stage.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

from rocket_core import frames
from rocket_core.earth import earth_from_config
from rocket_core.loadmodel import aero_loads, parachute_force
from rocket_core.types import (PHASE_FLIGHT, PHASE_LANDED, PHASE_PAD, PHASE_RAIL, FlightEvent,
                               VehicleState)

from .mass import MassModel
from .rigid_body import Rail, derivative, rk4_step


@dataclass(frozen=True)
class DynState:
    """Internal state of the dynamics model between exchange steps."""

    t: float
    step: int
    y: tuple
    specific_force: tuple
    rail_exited: bool = False
    burnout: bool = False
    apogee: bool = False
    landed: bool = False
    ignited: bool = False


class HeldCoefficients:
    """coefficient_hold: loads from held coefficients, evaluated at the stage kinematics."""

    def __init__(self, aero, rec, env, wind_ecef):
        self.c = aero.coefficients if aero is not None else None
        self.chute = rec.chute if rec is not None else None
        self.rho = env.density if env is not None else 0.0
        self.env = env
        self.wind = wind_ecef

    def __call__(self, t, y, c_be, mp):
        vax, vay, vaz = y[3] - self.wind[0], y[4] - self.wind[1], y[5] - self.wind[2]
        va = frames.rotate_t(c_be, (vax, vay, vaz))
        w = y[10:13]
        if self.env is not None:          # gust and turbulence held in body axes over the step
            va, w = self.env.air_body(va), self.env.air_rates(w)
        fx = fy = fz = mx = my = mz = 0.0
        if self.c is not None:
            (fx, fy, fz), (mx, my, mz) = aero_loads(self.c, va, w, self.rho)
        if self.chute is not None:
            px, py, pz = parachute_force(self.chute, t, va, self.rho)
            fx, fy, fz = fx + px, fy + py, fz + pz
        return (fx, fy, fz), (mx, my, mz)


class HeldLoads:
    """load_hold: aero and parachute force and moment held over the exchange step."""

    def __init__(self, aero, rec):
        f = [0.0, 0.0, 0.0]
        m = [0.0, 0.0, 0.0]
        if aero is not None:
            f = [a + b for a, b in zip(f, aero.force_body)]
            m = list(aero.moment_body)
        if rec is not None:
            f = [a + b for a, b in zip(f, rec.force_body)]
        self.f, self.m = tuple(f), tuple(m)

    def __call__(self, t, y, c_be, mp):
        return self.f, self.m


class DynamicsModel:
    """6-DoF vehicle dynamics for one mission config.

    Parameters
    ----------
    cfg : MissionConfig
    """

    def __init__(self, cfg):
        self.cfg = cfg
        v = cfg.vehicle
        self.mass = MassModel.from_config(cfg)
        self.motor = self.mass.motor
        self.earth = earth_from_config(cfg)
        self.dt = cfg.mission.exchange_step_s
        self.n_sub = cfg.mission.integration_substeps
        self.scheme = cfg.mission.co_simulation
        dp = math.radians(v.motor.thrust_misalignment_pitch_deg)
        dy = math.radians(v.motor.thrust_misalignment_yaw_deg)
        self.thrust_dir = (math.cos(dp) * math.cos(dy), math.cos(dp) * math.sin(dy), -math.sin(dp))
        self.nozzle_x = v.length_m
        la = cfg.launch
        self.lat0, self.lon0 = math.radians(la.latitude_deg), math.radians(la.longitude_deg)
        self.h_ground = la.altitude_m
        self.c_en0 = frames.dcm_ned_to_ecef(self.lat0, self.lon0)
        el, az = math.radians(la.elevation_deg), math.radians(la.azimuth_deg)
        # body attitude on the rail: x along the rail, wings level (3-2-1: yaw=az, pitch=el, roll=0)
        self.q_rail_ned = frames.quat_from_euler(0.0, el, az)
        axis_ned = (math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), -math.sin(el))
        axis = frames.rotate(self.c_en0, axis_ned)
        mp0 = self.mass.at(0.0)
        # the aft end stands on the ground: CG at (length - x_cg) along the rail
        lift = v.length_m - mp0.x_cg
        site = frames.geodetic_to_ecef(self.lat0, self.lon0, self.h_ground)
        r0 = tuple(s + lift * a for s, a in zip(site, axis))
        self.rail = Rail(r0, axis, la.rail_length_m)

    # ------------------------------------------------------------------ helpers
    def mass_at(self, t):
        return self.mass.at(t)

    def thrust(self, t):
        return self.motor.thrust(t)

    def _applied(self, loads):
        td, mp_nozzle = self.thrust_dir, self.nozzle_x

        def applied(t, y, c_be, mp):
            (fx, fy, fz), (mx, my, mz) = loads(t, y, c_be, mp)
            thr = self.motor.thrust(t)
            if thr > 0.0:
                tx, ty, tz = thr * td[0], thr * td[1], thr * td[2]
                lx = mp.x_cg - mp_nozzle      # nozzle position in body x (aft of CG: negative)
                # moment of the thrust about the CG: r x F with r = (lx, 0, 0)
                fx, fy, fz = fx + tx, fy + ty, fz + tz
                my -= lx * tz
                mz += lx * ty
            return (fx, fy, fz), (mx, my, mz)
        return applied

    def on_rail(self, y) -> bool:
        r0, u = self.rail.r0, self.rail.axis
        s = (y[0] - r0[0]) * u[0] + (y[1] - r0[1]) * u[1] + (y[2] - r0[2]) * u[2]
        return s < self.rail.length

    # ------------------------------------------------------------------ state
    def initial_state(self) -> DynState:
        """At rest on the rail at t = 0 (ignition)."""
        q_be = frames.quat_mul(frames.dcm_to_quat(self.c_en0), self.q_rail_ned)
        c_be = frames.quat_to_dcm(q_be)
        w = self.earth.omega
        omega_b = frames.rotate_t(c_be, (0.0, 0.0, w))
        y = tuple(self.rail.r0) + (0.0, 0.0, 0.0) + tuple(q_be) + tuple(omega_b)
        _, sf = derivative(0.0, y, self.earth, self.mass_at, self._applied(lambda *a: ((0.0,) * 3, (0.0,) * 3)),
                           True, self.rail)
        return DynState(0.0, 0, y, sf)

    def loads_source(self, aero, rec, env, y):
        """The held-loads callable of the configured co-simulation scheme at state y."""
        if self.scheme == "load_hold":
            return HeldLoads(aero, rec)
        wind = (0.0, 0.0, 0.0)
        if env is not None:
            wind = frames.rotate(self._c_en(y), env.wind_ned)
        return HeldCoefficients(aero, rec, env, wind)

    def _c_en(self, y):
        lat, lon, _ = frames.ecef_to_geodetic(y[0], y[1], y[2])
        return frames.dcm_ned_to_ecef(lat, lon)

    def advance(self, s: DynState, aero=None, rec=None, env=None, loads=None):
        """Integrate from t_k to t_k+1 with the loads stamped t_k.

        Parameters
        ----------
        s : DynState at t_k
        aero, rec, env : AeroOutput, RecoveryOutput, EnvironmentSample stamped t_k
        loads : callable, optional
            Overrides the held loads (monolithic reference).

        Returns
        -------
        (DynState at t_k+1, list of FlightEvent)
        """
        if loads is None:
            loads = self.loads_source(aero, rec, env, s.y)
        applied = self._applied(loads)
        h = self.dt / self.n_sub
        y = s.y
        sf_sum = [0.0, 0.0, 0.0]
        for i in range(self.n_sub):
            rail_active = self.on_rail(y)
            ti = s.t + i * h

            def f(tt, yy, _ra=rail_active):
                return derivative(tt, yy, self.earth, self.mass_at, applied, _ra, self.rail)
            y, sf = rk4_step(f, ti, y, h)
            sf_sum = [a + b for a, b in zip(sf_sum, sf)]
        t_next = (s.step + 1) * self.dt
        sf_mean = tuple(v / self.n_sub for v in sf_sum)
        ns = replace(s, t=t_next, step=s.step + 1, y=y, specific_force=sf_mean)
        return self._events(s, ns)

    def _events(self, old: DynState, ns: DynState):
        events = []
        if not ns.ignited and self.motor.thrust(ns.t) > 0.0:
            events.append(FlightEvent("ignition", 0.0, 0, 0.0, "dynamics"))
            ns = replace(ns, ignited=True)
        if not ns.rail_exited and not self.on_rail(ns.y):
            v = math.sqrt(sum(c * c for c in ns.y[3:6]))
            events.append(FlightEvent("rail_exit", ns.t, ns.step, v, "dynamics"))
            ns = replace(ns, rail_exited=True)
        if not ns.burnout and ns.t >= self.motor.burn_time_s:
            events.append(FlightEvent("burnout", self.motor.burn_time_s, ns.step, 0.0, "dynamics"))
            ns = replace(ns, burnout=True)
        if ns.rail_exited:
            lat, lon, h = frames.ecef_to_geodetic(*ns.y[:3])
            vd = frames.rotate_t(frames.dcm_ned_to_ecef(lat, lon), ns.y[3:6])[2]
            if not ns.apogee and ns.burnout and vd >= 0.0:
                events.append(FlightEvent("apogee", ns.t, ns.step, h - self.h_ground, "dynamics"))
                ns = replace(ns, apogee=True)
            if not ns.landed and h - self.h_ground <= 0.0:
                # touchdown between t_k and t_k+1: interpolate the crossing time
                _, _, h_old = frames.ecef_to_geodetic(*old.y[:3])
                a0, a1 = h_old - self.h_ground, h - self.h_ground
                frac = a0 / (a0 - a1) if a0 != a1 else 1.0
                t_td = old.t + frac * (ns.t - old.t)
                events.append(FlightEvent("touchdown", t_td, ns.step, frac, "dynamics"))
                ns = replace(ns, landed=True)
        return ns, events

    def phase(self, s: DynState) -> int:
        if s.landed:
            return PHASE_LANDED
        if s.rail_exited:
            return PHASE_FLIGHT
        return PHASE_RAIL if self.motor.thrust(s.t) > 0.0 or s.t > 0.0 else PHASE_PAD

    def observe(self, s: DynState) -> VehicleState:
        """The published state at t_k, with derived geodetic and NED quantities."""
        y = s.y
        r, v, q, w = y[0:3], y[3:6], y[6:10], y[10:13]
        lat, lon, h = frames.ecef_to_geodetic(*r)
        c_en = frames.dcm_ned_to_ecef(lat, lon)
        v_ned = frames.rotate_t(c_en, v)
        q_ne = frames.dcm_to_quat(frames.transpose(c_en))
        q_bn = frames.quat_mul(q_ne, q)
        if q_bn[0] < 0:
            q_bn = tuple(-c for c in q_bn)
        g = self.earth.gravitation(r)
        om = self.earth.omega
        g_eff = (g[0] + om * om * r[0], g[1] + om * om * r[1], g[2])
        g_ned = frames.rotate_t(c_en, g_eff)
        mp = self.mass.at(s.t)
        thr = self.motor.thrust(s.t)
        return VehicleState(
            t=s.t, step=s.step, position_ecef=tuple(r), velocity_ecef=tuple(v), q_body_to_ecef=tuple(q),
            omega_body=tuple(w), latitude_deg=math.degrees(lat), longitude_deg=math.degrees(lon), altitude_m=h,
            height_agl_m=h - self.h_ground, velocity_ned=v_ned, q_body_to_ned=q_bn, gravity_ned=g_ned,
            mass=mp.mass, x_cg=mp.x_cg, inertia=(mp.ixx, mp.iyy, mp.iyy), thrust=thr,
            thrust_force_body=tuple(thr * c for c in self.thrust_dir), specific_force_body=s.specific_force,
            phase=self.phase(s))

    def finished(self, s: DynState) -> bool:
        return s.landed or s.t >= self.cfg.mission.max_time_s - 1e-9
