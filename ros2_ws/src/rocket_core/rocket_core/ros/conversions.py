"""Model data <-> serialised rocket_msgs messages (CDR bytes), through rocket_core.ros.cdr.

The nodes publish these bytes and read them back from raw subscriptions: no message object is
built on the lockstep's hot path. float64 fields round-trip exactly, so the node graph passes the
models exactly the inputs the in-process runner does. Times are rebuilt as step * dt, the way the
dynamics model computes them, rather than from the (nanosecond) stamp.
"""
from __future__ import annotations

from builtin_interfaces.msg import Time
from rosgraph_msgs.msg import Clock
from rocket_msgs.msg import AeroelasticState, AeroLoads, Environment, FlightEvent, RecoveryLoads, RocketState, StepAck

from rocket_core.loadmodel import AeroCoefficients, ParachuteLoad
from rocket_core.types import AeroOutput, EnvironmentSample, FlightEvent as Event, RecoveryOutput, VehicleState

from .cdr import codec

STATE, ENVIRONMENT, AERO, ELASTIC, RECOVERY, EVENT, ACK = (
    codec(c) for c in (RocketState, Environment, AeroLoads, AeroelasticState, RecoveryLoads, FlightEvent, StepAck))
STEP = STATE.field["step"]           # the step's index in every per-step rocket_msgs type (after the header)
assert all(c.field["step"] == STEP for c in (ENVIRONMENT, AERO, ELASTIC, RECOVERY, EVENT, ACK))
CLOCK = codec(Clock)
_ACK_PARTICIPANT = ACK.field["participant"]


def stamp_pair(t: float) -> tuple:
    """(sec, nanosec) of a sim time."""
    sec = int(t // 1.0)
    ns = int(round((t - sec) * 1e9))
    if ns >= 1_000_000_000:
        sec, ns = sec + 1, ns - 1_000_000_000
    return sec, ns


def stamp(t: float) -> Time:
    sec, ns = stamp_pair(t)
    return Time(sec=sec, nanosec=ns)


def _fields(c, names) -> tuple:
    return tuple(c.field[n] for n in names)


def _read(v, idx) -> list:
    return [v[i] for i in idx]


def state_to_cdr(s: VehicleState) -> bytes:
    return STATE.encode((*stamp_pair(s.t), "ecef", s.step, *s.position_ecef, *s.velocity_ecef, *s.q_body_to_ecef,
                         *s.omega_body, s.latitude_deg, s.longitude_deg, s.altitude_m, s.height_agl_m,
                         *s.velocity_ned, *s.q_body_to_ned, *s.gravity_ned, s.mass, s.x_cg, *s.inertia, s.thrust,
                         *s.thrust_force_body, *s.specific_force_body, s.phase))


_STATE = _fields(STATE, ("position_ecef_m", "velocity_ecef_mps", "quaternion_body_to_ecef", "omega_body_frd_radps",
                         "latitude_deg", "longitude_deg", "altitude_m", "height_agl_m", "velocity_ned_mps",
                         "quaternion_body_to_ned", "gravity_ned_mps2", "mass_kg", "cg_from_nose_m",
                         "inertia_body_kgm2", "thrust_n", "thrust_force_body_frd_n", "specific_force_body_frd_mps2",
                         "phase"))


def state_from_values(v: tuple, dt: float) -> VehicleState:
    """VehicleState of RocketState's flat values (STATE.decode)."""
    k = v[STEP]
    return VehicleState(k * dt, k, *_read(v, _STATE))


def env_to_cdr(e: EnvironmentSample) -> bytes:
    return ENVIRONMENT.encode((*stamp_pair(e.t), "ned", e.step, e.temperature, e.pressure, e.density,
                               e.speed_of_sound, e.viscosity, e.geopotential_altitude, *e.wind_ned, *e.gust_body,
                               *e.turbulence_body, *e.turbulence_rates, *e.turbulence_sigma, *e.turbulence_length))


_ENV = _fields(ENVIRONMENT, ("temperature_k", "pressure_pa", "density_kgpm3", "speed_of_sound_mps",
                             "dynamic_viscosity_pas", "geopotential_altitude_m", "wind_ned_mps", "gust_body_mps",
                             "turbulence_body_mps", "turbulence_rates_body_radps", "turbulence_sigma_mps",
                             "turbulence_length_m"))


def env_from_values(v: tuple, dt: float) -> EnvironmentSample:
    k = v[STEP]
    return EnvironmentSample(k * dt, k, *_read(v, _ENV))


_COEF = ("ca", "cn", "cy", "cm", "cn_yaw", "cl_roll", "dca_dalpha", "dca_dbeta", "dcn_dalpha", "dcm_dalpha",
         "dcy_dbeta", "dcn_yaw_dbeta", "cmq", "cnr", "clp")
assert AeroCoefficients._fields[5:-1] == _COEF


def aero_to_cdr(a: AeroOutput) -> bytes:
    c = a.coefficients
    return AERO.encode((*stamp_pair(a.t), "base_link_frd", a.step, *a.force_body, *a.moment_body, c.mach, c.alpha,
                        c.beta, a.airspeed, a.dynamic_pressure, c.s_ref, c.d_ref, *c[5:-1], c.mach_clamped))


_AERO = _fields(AERO, ("force_body_frd_n", "moment_body_frd_nm", "airspeed_mps", "dynamic_pressure_pa"))
_AERO_COEF = _fields(AERO, ("mach", "alpha_rad", "beta_rad", "reference_area_m2", "reference_length_m") + _COEF
                     + ("mach_clamped",))


def aero_from_values(v: tuple, dt: float) -> AeroOutput:
    k = v[STEP]
    return AeroOutput(k * dt, k, *_read(v, _AERO), AeroCoefficients(*_read(v, _AERO_COEF)))


def elastic_to_cdr(e) -> bytes:
    """rocket_aero.aeroelastic.ElasticOutput -> rocket_msgs/AeroelasticState."""
    return ELASTIC.encode((*stamp_pair(e.t), "base_link_frd", e.step, e.coupling, tuple(e.frequencies_hz),
                           tuple(e.eta_pitch), tuple(e.eta_pitch_rate), tuple(e.eta_yaw), tuple(e.eta_yaw_rate),
                           *e.nose_tip_body, e.nose_tip_deflection, e.delta_cn, e.delta_cm, e.delta_cy,
                           e.delta_cn_yaw, *e.delta_force_body, *e.delta_moment_body))


def recovery_to_cdr(r: RecoveryOutput) -> bytes:
    return RECOVERY.encode((*stamp_pair(r.t), "base_link_frd", r.step, *r.force_body, r.chute.drag_area,
                            r.chute.drag_area_rate, r.chute.drag_area_max, r.drogue_deployed, r.main_deployed,
                            r.drogue_fill, r.main_fill))


_RECOVERY_FORCE = RECOVERY.field["force_body_frd_n"]
_RECOVERY = _fields(RECOVERY, ("drag_area_m2", "drag_area_rate_m2ps", "drag_area_max_m2"))
_RECOVERY_REST = _fields(RECOVERY, ("drogue_deployed", "main_deployed", "drogue_fill_fraction", "main_fill_fraction"))


def recovery_from_values(v: tuple, dt: float) -> RecoveryOutput:
    k = v[STEP]
    t = k * dt
    return RecoveryOutput(t, k, v[_RECOVERY_FORCE], ParachuteLoad(t, *_read(v, _RECOVERY)),
                          *_read(v, _RECOVERY_REST))


def event_to_cdr(e: Event) -> bytes:
    return EVENT.encode((*stamp_pair(e.t), "", e.step, e.name, e.source, float(e.value),
                         tuple(float(x) for x in e.state)))


def ack_to_cdr(step: int, t: float, participant: str) -> bytes:
    return ACK.encode((*stamp_pair(t), "", step, participant))


def clock_to_cdr(t: float) -> bytes:
    return CLOCK.encode(stamp_pair(t))


def ack_from_cdr(data) -> tuple:
    """(step, participant) of a serialised StepAck."""
    v = ACK.decode(data)
    return v[STEP], v[_ACK_PARTICIPANT]


# the per-step inputs a node reads: topic key -> (codec, flat values -> model data)
READERS = {"state": (STATE, state_from_values), "environment": (ENVIRONMENT, env_from_values),
           "aero_loads": (AERO, aero_from_values), "recovery_loads": (RECOVERY, recovery_from_values)}


def read_input(key: str, data, dt: float) -> tuple:
    """(step, model data) of a serialised per-step input (a key of READERS)."""
    codec, read = READERS[key]
    v = codec.decode(data)
    return v[STEP], read(v, dt)
