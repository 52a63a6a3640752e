"""Message <-> model-data conversions for the shared rocket_msgs types.

float64 fields round-trip exactly, so the node graph passes the models exactly the
inputs the in-process runner does. Times are rebuilt as step * dt, the way the
dynamics model computes them, rather than from the (nanosecond) stamp.
"""
from __future__ import annotations

import numpy as np
from builtin_interfaces.msg import Time
from rocket_msgs.msg import AeroelasticState, AeroLoads, Environment, FlightEvent, RecoveryLoads, RocketState, StepAck

from rocket_core.loadmodel import AeroCoefficients, ParachuteLoad
from rocket_core.types import AeroOutput, EnvironmentSample, FlightEvent as Event, RecoveryOutput, VehicleState


def stamp(t: float) -> Time:
    sec = int(t // 1.0)
    ns = int(round((t - sec) * 1e9))
    if ns >= 1_000_000_000:
        sec, ns = sec + 1, ns - 1_000_000_000
    return Time(sec=sec, nanosec=ns)


def stamp_to_s(st) -> float:
    return st.sec + st.nanosec * 1e-9


def _a(v) -> np.ndarray:
    return np.array(v, dtype=np.float64)


def _stepped(cls, t: float, step: int, frame_id: str):
    """A new message of a per-step type with its header and step filled in."""
    m = cls()
    m.header.stamp = stamp(t)
    m.header.frame_id = frame_id
    m.step = step
    return m


def state_to_msg(s: VehicleState) -> RocketState:
    m = _stepped(RocketState, s.t, s.step, "ecef")
    m.position_ecef_m = _a(s.position_ecef)
    m.velocity_ecef_mps = _a(s.velocity_ecef)
    m.quaternion_body_to_ecef = _a(s.q_body_to_ecef)
    m.omega_body_frd_radps = _a(s.omega_body)
    m.latitude_deg, m.longitude_deg, m.altitude_m, m.height_agl_m = (
        s.latitude_deg, s.longitude_deg, s.altitude_m, s.height_agl_m)
    m.velocity_ned_mps = _a(s.velocity_ned)
    m.quaternion_body_to_ned = _a(s.q_body_to_ned)
    m.gravity_ned_mps2 = _a(s.gravity_ned)
    m.mass_kg, m.cg_from_nose_m = s.mass, s.x_cg
    m.inertia_body_kgm2 = _a(s.inertia)
    m.thrust_n = s.thrust
    m.thrust_force_body_frd_n = _a(s.thrust_force_body)
    m.specific_force_body_frd_mps2 = _a(s.specific_force_body)
    m.phase = s.phase
    return m


def _t(v) -> tuple:
    return tuple(float(x) for x in v)


def state_from_msg(m: RocketState, dt: float) -> VehicleState:
    return VehicleState(
        t=m.step * dt, step=m.step, position_ecef=_t(m.position_ecef_m), velocity_ecef=_t(m.velocity_ecef_mps),
        q_body_to_ecef=_t(m.quaternion_body_to_ecef), omega_body=_t(m.omega_body_frd_radps),
        latitude_deg=m.latitude_deg, longitude_deg=m.longitude_deg, altitude_m=m.altitude_m,
        height_agl_m=m.height_agl_m, velocity_ned=_t(m.velocity_ned_mps), q_body_to_ned=_t(m.quaternion_body_to_ned),
        gravity_ned=_t(m.gravity_ned_mps2), mass=m.mass_kg, x_cg=m.cg_from_nose_m, inertia=_t(m.inertia_body_kgm2),
        thrust=m.thrust_n, thrust_force_body=_t(m.thrust_force_body_frd_n),
        specific_force_body=_t(m.specific_force_body_frd_mps2), phase=int(m.phase))


def env_to_msg(e: EnvironmentSample) -> Environment:
    m = _stepped(Environment, e.t, e.step, "ned")
    m.temperature_k, m.pressure_pa, m.density_kgpm3 = e.temperature, e.pressure, e.density
    m.speed_of_sound_mps, m.dynamic_viscosity_pas = e.speed_of_sound, e.viscosity
    m.geopotential_altitude_m = e.geopotential_altitude
    m.wind_ned_mps = _a(e.wind_ned)
    m.gust_body_mps = _a(e.gust_body)
    m.turbulence_body_mps = _a(e.turbulence_body)
    m.turbulence_rates_body_radps = _a(e.turbulence_rates)
    m.turbulence_sigma_mps = _a(e.turbulence_sigma)
    m.turbulence_length_m = _a(e.turbulence_length)
    return m


def env_from_msg(m: Environment, dt: float) -> EnvironmentSample:
    return EnvironmentSample(m.step * dt, m.step, m.temperature_k, m.pressure_pa, m.density_kgpm3,
                             m.speed_of_sound_mps, m.dynamic_viscosity_pas, m.geopotential_altitude_m,
                             _t(m.wind_ned_mps), _t(m.gust_body_mps), _t(m.turbulence_body_mps),
                             _t(m.turbulence_rates_body_radps), _t(m.turbulence_sigma_mps),
                             _t(m.turbulence_length_m))


_COEF = ("ca", "cn", "cy", "cm", "cn_yaw", "cl_roll", "dca_dalpha", "dca_dbeta", "dcn_dalpha", "dcm_dalpha",
         "dcy_dbeta", "dcn_yaw_dbeta", "cmq", "cnr", "clp")


def aero_to_msg(a: AeroOutput) -> AeroLoads:
    c = a.coefficients
    m = _stepped(AeroLoads, a.t, a.step, "base_link_frd")
    m.force_body_frd_n = _a(a.force_body)
    m.moment_body_frd_nm = _a(a.moment_body)
    m.mach, m.alpha_rad, m.beta_rad = c.mach, c.alpha, c.beta
    m.airspeed_mps, m.dynamic_pressure_pa = a.airspeed, a.dynamic_pressure
    m.reference_area_m2, m.reference_length_m = c.s_ref, c.d_ref
    for k in _COEF:
        setattr(m, k, getattr(c, k))
    m.mach_clamped = bool(c.mach_clamped)
    return m


def aero_from_msg(m: AeroLoads, dt: float) -> AeroOutput:
    c = AeroCoefficients(mach=m.mach, alpha=m.alpha_rad, beta=m.beta_rad, s_ref=m.reference_area_m2,
                         d_ref=m.reference_length_m, mach_clamped=bool(m.mach_clamped),
                         **{k: getattr(m, k) for k in _COEF})
    return AeroOutput(m.step * dt, m.step, _t(m.force_body_frd_n), _t(m.moment_body_frd_nm), m.airspeed_mps,
                      m.dynamic_pressure_pa, c)


def elastic_to_msg(e) -> AeroelasticState:
    """rocket_aero.aeroelastic.ElasticOutput -> rocket_msgs/AeroelasticState."""
    m = _stepped(AeroelasticState, e.t, e.step, "base_link_frd")
    m.coupling = e.coupling
    m.frequencies_hz = list(e.frequencies_hz)
    m.modal_pitch, m.modal_pitch_rate = list(e.eta_pitch), list(e.eta_pitch_rate)
    m.modal_yaw, m.modal_yaw_rate = list(e.eta_yaw), list(e.eta_yaw_rate)
    m.nose_tip_deflection_body_frd_m = _a(e.nose_tip_body)
    m.nose_tip_deflection_m = e.nose_tip_deflection
    m.delta_cn, m.delta_cm, m.delta_cy, m.delta_cn_yaw = e.delta_cn, e.delta_cm, e.delta_cy, e.delta_cn_yaw
    m.delta_force_body_frd_n = _a(e.delta_force_body)
    m.delta_moment_body_frd_nm = _a(e.delta_moment_body)
    return m


def recovery_to_msg(r: RecoveryOutput) -> RecoveryLoads:
    m = _stepped(RecoveryLoads, r.t, r.step, "base_link_frd")
    m.force_body_frd_n = _a(r.force_body)
    m.drag_area_m2, m.drag_area_rate_m2ps, m.drag_area_max_m2 = (
        r.chute.drag_area, r.chute.drag_area_rate, r.chute.drag_area_max)
    m.drogue_deployed, m.main_deployed = bool(r.drogue_deployed), bool(r.main_deployed)
    m.drogue_fill_fraction, m.main_fill_fraction = r.drogue_fill, r.main_fill
    return m


def recovery_from_msg(m: RecoveryLoads, dt: float) -> RecoveryOutput:
    t = m.step * dt
    return RecoveryOutput(t, m.step, _t(m.force_body_frd_n),
                          ParachuteLoad(t, m.drag_area_m2, m.drag_area_rate_m2ps, m.drag_area_max_m2),
                          bool(m.drogue_deployed), bool(m.main_deployed), m.drogue_fill_fraction,
                          m.main_fill_fraction)


def event_to_msg(e: Event) -> FlightEvent:
    m = FlightEvent()
    m.header.stamp = stamp(e.t)
    m.step = e.step
    m.name, m.source_node, m.value = e.name, e.source, float(e.value)
    m.state = [float(v) for v in e.state]
    return m


def event_from_msg(m: FlightEvent) -> Event:
    return Event(m.name, stamp_to_s(m.header.stamp), m.step, m.value, m.source_node, tuple(m.state))


def ack(step: int, t: float, participant: str) -> StepAck:
    m = StepAck()
    m.header.stamp = stamp(t)
    m.step = step
    m.participant = participant
    return m
