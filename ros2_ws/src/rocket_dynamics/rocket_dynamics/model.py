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
from rocket_core.frames import (dcm_ned_to_ecef, dcm_to_quat, ecef_to_geodetic, quat_mul, rotate_t,
                                transpose)
from rocket_core.events import apogee_reached
from rocket_core.jit import kernel
from rocket_core.loadmodel import NO_PARACHUTE, ZERO_COEFFICIENTS, aero_loads, air_velocity_dcm, parachute_force
from rocket_core.types import (PHASE_FLIGHT, PHASE_LANDED, PHASE_PAD, PHASE_RAIL, FlightEvent,
                               VehicleState)

from .mass import MassModel
from .rigid_body import Rail, derivative, rk4_step

# a vehicle still on the rail this long after the motor's burn never flies: the run ends there, non-zero
RAIL_GRACE_S = 2.0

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
        self.has_aero = aero is not None
        self.c = aero.coefficients if aero is not None else ZERO_COEFFICIENTS
        self.chute = rec.chute if rec is not None else NO_PARACHUTE
        self.rho = env.density if env is not None else 0.0
        zero = (0.0, 0.0, 0.0)
        self.gust = (env.gust_body, env.turbulence_body, env.turbulence_rates) if env is not None else (zero,) * 3
        self.wind = wind_ecef

    def __call__(self, t, y, c_be, mp):
        g, u, r = self.gust
        return held_coefficient_loads(t, y, c_be, self.c, self.has_aero, self.chute, self.rho, self.wind, g, u, r)


@kernel
def held_coefficient_loads(t, y, c_be, c, has_aero, chute, rho, wind_ecef, gust_body, turbulence_body,
                           turbulence_rates):
    """Aero and parachute force and moment (body FRD, about the CG) at a stage's state y, from the coefficient
    set, parachute drag area, density, mean wind (ECEF), gust and turbulence held over the exchange step."""
    va = air_velocity_dcm(c_be, (y[3], y[4], y[5]), wind_ecef, gust_body, turbulence_body)
    w = (y[10] - turbulence_rates[0], y[11] - turbulence_rates[1], y[12] - turbulence_rates[2])
    fx = fy = fz = mx = my = mz = 0.0
    if has_aero:
        (fx, fy, fz), (mx, my, mz) = aero_loads(c, va, w, rho)
    px, py, pz = parachute_force(chute, t, va, rho)
    fx, fy, fz = fx + px, fy + py, fz + pz
    return (fx, fy, fz), (mx, my, mz)


@kernel
def add_thrust(f, m, thrust, thrust_dir, x_cg, nozzle_x):
    """Force and moment with the thrust added: along thrust_dir (body), acting at the nozzle exit."""
    fx, fy, fz = f
    mx, my, mz = m
    if thrust > 0.0:
        tx, ty, tz = thrust * thrust_dir[0], thrust * thrust_dir[1], thrust * thrust_dir[2]
        lx = x_cg - nozzle_x      # nozzle position in body x (aft of CG: negative)
        # moment of the thrust about the CG: r x F with r = (lx, 0, 0)
        fx, fy, fz = fx + tx, fy + ty, fz + tz
        my -= lx * tz
        mz += lx * ty
    return (fx, fy, fz), (mx, my, mz)


@kernel
def on_rail(y, rail_r0, rail_axis, rail_length) -> bool:
    """True while the CG has travelled less than the rail length along the rail axis."""
    s = ((y[0] - rail_r0[0]) * rail_axis[0] + (y[1] - rail_r0[1]) * rail_axis[1]
         + (y[2] - rail_r0[2]) * rail_axis[2])
    return s < rail_length


@kernel
def observe_kinematics(y) -> tuple:
    """(lat, lon [rad], h [m], velocity NED, q body->NED with w >= 0, C_e_n) of a 13-state."""
    lat, lon, h = ecef_to_geodetic(y[0], y[1], y[2])
    c_en = dcm_ned_to_ecef(lat, lon)
    v_ned = rotate_t(c_en, (y[3], y[4], y[5]))
    q_bn = quat_mul(dcm_to_quat(transpose(c_en)), (y[6], y[7], y[8], y[9]))
    if q_bn[0] < 0:
        q_bn = (-q_bn[0], -q_bn[1], -q_bn[2], -q_bn[3])
    return lat, lon, h, v_ned, q_bn, c_en


@kernel
def flight_events(flags, t_old, y_old, t, y, thrust, burn_time, rail_r0, rail_axis, rail_length, h_ground):
    """The once-only flight events found at the end of a step from t_old to t (the one place of their logic).

    flags = (ignited, rail exited, burnt out, apogee, landed) before the step. Returns (new flags,
    (ignition, rail exit, burnout, apogee, touchdown) found in this step, (rail-exit speed [m/s],
    apogee height above the site [m], touchdown time [s], touchdown fraction of the step)).
    """
    ignited, rail_exited, burnout, apogee, landed = flags
    e_ign = e_rail = e_burn = e_apo = e_td = False
    v_rail = h_apo = t_td = frac = 0.0
    if not ignited and thrust > 0.0:
        ignited = e_ign = True
    if not rail_exited and not on_rail(y, rail_r0, rail_axis, rail_length):
        rail_exited = e_rail = True
        v_rail = math.sqrt(y[3] * y[3] + y[4] * y[4] + y[5] * y[5])
    if not burnout and t >= burn_time:
        burnout = e_burn = True
    if rail_exited:
        lat, lon, h = ecef_to_geodetic(y[0], y[1], y[2])
        vd = rotate_t(dcm_ned_to_ecef(lat, lon), (y[3], y[4], y[5]))[2]
        if not apogee and apogee_reached(True, burnout, vd):
            apogee = e_apo = True
            h_apo = h - h_ground
        if not landed and h - h_ground <= 0.0:
            # touchdown between t_old and t: interpolate the crossing time
            h_old = ecef_to_geodetic(y_old[0], y_old[1], y_old[2])[2]
            a0, a1 = h_old - h_ground, h - h_ground
            frac = a0 / (a0 - a1) if a0 != a1 else 1.0
            t_td = t_old + frac * (t - t_old)
            landed = e_td = True
    return (ignited, rail_exited, burnout, apogee, landed), (e_ign, e_rail, e_burn, e_apo, e_td), \
        (v_rail, h_apo, t_td, frac)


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


def build(cfg) -> tuple:
    """(DynamicsModel, its initial DynState: at rest on the rail at ignition) of a mission config."""
    model = DynamicsModel.from_config(cfg)
    return model, model.initial_state()


class DynamicsModel:
    """6-DoF vehicle dynamics (frozen once built; the state is ``DynState``).

    ``observe(state) -> VehicleState`` publishes step k; ``step(state, aero, recovery, environment)
    -> (state at k+1, events)`` (``advance``) integrates to k+1 with the loads of step k.

    Parameters
    ----------
    vehicle : the ``vehicle`` section (length, thrust misalignment)
    launch : the ``launch`` section (site, rail)
    mission : the ``mission`` section (exchange step, sub-steps, co-simulation scheme, max time)
    earth : Wgs84Earth
    mass : MassModel (with its motor)
    """

    @classmethod
    def from_config(cls, cfg) -> "DynamicsModel":
        """The dynamics of a mission config: its vehicle, launch and mission sections, Earth and mass model."""
        return cls(cfg.vehicle, cfg.launch, cfg.mission, earth_from_config(cfg), MassModel.from_config(cfg),
                   cfg.perturbation.cg_factor)

    def __init__(self, vehicle, launch, mission, earth, mass, cg_factor: float = 1.0):
        v = vehicle
        self.mass = mass
        # a dispersed CG (perturbation.cg_factor): the thrust's moment about the moved CG, as the aero model
        # takes its moments there; the published mass properties (and inertia) stay the vehicle's
        self.cg_factor = cg_factor
        self.motor = self.mass.motor
        self.earth = earth
        self.dt = mission.exchange_step_s
        self.n_sub = mission.integration_substeps
        self.scheme = mission.co_simulation
        self.max_time_s = mission.max_time_s
        # a pad hold: at rest on the rail until ignition at t_ignition; the motor's curve and the mass model
        # are in time since ignition, everything else in sim time
        self.t_ignition = mission.pad_hold_s
        self.burn_end_s = self.t_ignition + self.motor.burn_time_s
        self.length = v.length_m
        dp = math.radians(v.motor.thrust_misalignment_pitch_deg)
        dy = math.radians(v.motor.thrust_misalignment_yaw_deg)
        self.thrust_dir = (math.cos(dp) * math.cos(dy), math.cos(dp) * math.sin(dy), -math.sin(dp))
        self.nozzle_x = v.length_m
        la = launch
        self.lat0, self.lon0 = math.radians(la.latitude_deg), math.radians(la.longitude_deg)
        self.h_ground = la.altitude_m
        self.rail_length = la.rail_length_m
        self.c_en0 = frames.dcm_ned_to_ecef(self.lat0, self.lon0)
        self.rail, self.y0 = self.launch(la.elevation_deg, la.azimuth_deg)

    def launch(self, elevation_deg: float, azimuth_deg: float) -> tuple:
        """(Rail, 13-state at rest on it) for a rail at this elevation and azimuth [deg] at the site.

        The body x axis lies along the rail, wings level (3-2-1: yaw = azimuth, pitch = elevation,
        roll = 0); the aft end stands on the ground, so the CG starts (length - x_cg) up the rail."""
        el, az = math.radians(elevation_deg), math.radians(azimuth_deg)
        q_rail_ned = frames.quat_from_euler(0.0, el, az)
        axis_ned = (math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), -math.sin(el))
        axis = frames.rotate(self.c_en0, axis_ned)
        lift = self.length - self.mass.at(0.0).x_cg
        site = frames.geodetic_to_ecef(self.lat0, self.lon0, self.h_ground)
        r0 = tuple(s + lift * a for s, a in zip(site, axis))
        q_be = frames.quat_mul(frames.dcm_to_quat(self.c_en0), q_rail_ned)
        omega_b = frames.rotate_t(frames.quat_to_dcm(q_be), (0.0, 0.0, self.earth.omega))
        return Rail(r0, axis, self.rail_length), r0 + (0.0, 0.0, 0.0) + tuple(q_be) + tuple(omega_b)

    # ------------------------------------------------------------------ helpers
    def mass_at(self, t):
        return self.mass.at(t - self.t_ignition)

    def thrust(self, t):
        return self.motor.thrust(t - self.t_ignition)

    def _applied(self, loads):
        td, nozzle_x, thrust, f_cg = self.thrust_dir, self.nozzle_x, self.thrust, self.cg_factor

        def applied(t, y, c_be, mp):
            f, m = loads(t, y, c_be, mp)
            return add_thrust(f, m, thrust(t), td, mp.x_cg * f_cg, nozzle_x)
        return applied

    def on_rail(self, y) -> bool:
        return on_rail(y, self.rail.r0, self.rail.axis, self.rail.length)

    # ------------------------------------------------------------------ state
    def initial_state(self) -> DynState:
        """At rest on the rail at t = 0 (the start of the pad hold; ignition when there is none)."""
        y = self.y0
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
        flags = (ns.ignited, ns.rail_exited, ns.burnout, ns.apogee, ns.landed)
        r = self.rail
        flags, found, (v_rail, h_apo, t_td, frac) = flight_events(
            flags, old.t, old.y, ns.t, ns.y, self.thrust(ns.t), self.burn_end_s, r.r0, r.axis, r.length,
            self.h_ground)
        events = []
        ign = self.t_ignition
        for hit, ev in zip(found, (("ignition", ign, round(ign / self.dt), 0.0), ("rail_exit", ns.t, ns.step, v_rail),
                                   ("burnout", self.burn_end_s, ns.step, 0.0),
                                   ("apogee", ns.t, ns.step, h_apo), ("touchdown", t_td, ns.step, frac))):
            if hit:
                events.append(FlightEvent(*ev, "dynamics", tuple(ns.y)))
        ig, rx, bo, ap, ld = flags
        return replace(ns, ignited=ig, rail_exited=rx, burnout=bo, apogee=ap, landed=ld), events

    step = advance          # the protocol's name (rocket_core.protocol)

    def phase(self, s: DynState) -> int:
        if s.landed:
            return PHASE_LANDED
        if s.rail_exited:
            return PHASE_FLIGHT
        return PHASE_RAIL if self.thrust(s.t) > 0.0 or s.t > self.t_ignition else PHASE_PAD

    def observe(self, s: DynState) -> VehicleState:
        """The published state at t_k, with derived geodetic and NED quantities."""
        y = s.y
        r, v, q, w = y[0:3], y[3:6], y[6:10], y[10:13]
        lat, lon, h, v_ned, q_bn, c_en = observe_kinematics(y)
        g = self.earth.gravitation(r)
        om = self.earth.omega
        g_eff = (g[0] + om * om * r[0], g[1] + om * om * r[1], g[2])
        g_ned = frames.rotate_t(c_en, g_eff)
        mp = self.mass_at(s.t)
        thr = self.thrust(s.t)
        return VehicleState(
            t=s.t, step=s.step, position_ecef=tuple(r), velocity_ecef=tuple(v), q_body_to_ecef=tuple(q),
            omega_body=tuple(w), latitude_deg=math.degrees(lat), longitude_deg=math.degrees(lon), altitude_m=h,
            height_agl_m=h - self.h_ground, velocity_ned=v_ned, q_body_to_ned=q_bn, gravity_ned=g_ned,
            mass=mp.mass, x_cg=mp.x_cg, inertia=(mp.ixx, mp.iyy, mp.iyy), thrust=thr,
            thrust_force_body=tuple(thr * c for c in self.thrust_dir), specific_force_body=s.specific_force,
            phase=self.phase(s))

    def outcome(self, s: DynState):
        """Why the flight ends at this state ('touchdown', 'max_time_s reached', or, for a vehicle still on the rail
        ``RAIL_GRACE_S`` after the motor's burn, a sentence saying so: ``failed(outcome)``), or None (flying)."""
        if s.landed:
            return "touchdown"
        if not s.rail_exited and s.t >= self.burn_end_s + RAIL_GRACE_S - 1e-9:
            return (f"the vehicle never left the rail: still on it at t = {s.t:.2f} s, {RAIL_GRACE_S:g} s after the "
                    f"motor's burn ended ({self.burn_end_s:.2f} s)")
        if s.t >= self.max_time_s - 1e-9:
            return "max_time_s reached"
        return None

    @staticmethod
    def failed(outcome) -> bool:
        """True for an outcome that is not a flight (the run ends non-zero)."""
        return outcome not in (None, "touchdown", "max_time_s reached")

    def finished(self, s: DynState) -> bool:
        return self.outcome(s) is not None
