"""Frozen data exchanged between the models; each mirrors one message of rocket_msgs.

The in-process runner passes these objects directly; the node graph converts them to
and from messages in ``rocket_core.ros.conversions`` (exact for float64).
"""
from __future__ import annotations

from dataclasses import dataclass, field

from .loadmodel import AeroCoefficients, ParachuteLoad

PHASE_PAD, PHASE_RAIL, PHASE_FLIGHT, PHASE_LANDED = 0, 1, 2, 3


@dataclass(frozen=True)
class VehicleState:
    """Published vehicle state at t_k (rocket_msgs/RocketState)."""

    t: float
    step: int
    position_ecef: tuple
    velocity_ecef: tuple
    q_body_to_ecef: tuple
    omega_body: tuple
    latitude_deg: float
    longitude_deg: float
    altitude_m: float
    height_agl_m: float
    velocity_ned: tuple
    q_body_to_ned: tuple
    gravity_ned: tuple
    mass: float
    x_cg: float
    inertia: tuple
    thrust: float
    thrust_force_body: tuple
    specific_force_body: tuple
    phase: int


@dataclass(frozen=True)
class EnvironmentSample:
    """Atmosphere and wind at the vehicle (rocket_msgs/Environment)."""

    t: float
    step: int
    temperature: float
    pressure: float
    density: float
    speed_of_sound: float
    viscosity: float
    geopotential_altitude: float
    wind_ned: tuple
    gust_body: tuple = (0.0, 0.0, 0.0)
    turbulence_body: tuple = (0.0, 0.0, 0.0)
    turbulence_rates: tuple = (0.0, 0.0, 0.0)
    turbulence_sigma: tuple = (0.0, 0.0, 0.0)
    turbulence_length: tuple = (0.0, 0.0, 0.0)

    def air_rates(self, omega_body) -> tuple:
        """Body rates relative to the turbulent air (for the damping terms)."""
        r = self.turbulence_rates
        return (omega_body[0] - r[0], omega_body[1] - r[1], omega_body[2] - r[2])


@dataclass(frozen=True)
class AeroOutput:
    """Aerodynamic loads and the coefficient set (rocket_msgs/AeroLoads)."""

    t: float
    step: int
    force_body: tuple
    moment_body: tuple
    airspeed: float
    dynamic_pressure: float
    coefficients: AeroCoefficients


@dataclass(frozen=True)
class RecoveryOutput:
    """Parachute loads (rocket_msgs/RecoveryLoads)."""

    t: float
    step: int
    force_body: tuple
    chute: ParachuteLoad
    drogue_deployed: bool
    main_deployed: bool
    drogue_fill: float
    main_fill: float


@dataclass(frozen=True)
class FlightEvent:
    """A discrete event (rocket_msgs/FlightEvent): what, when, and the vehicle's state then.

    state: the 13-float state (ECEF position, ECEF velocity, quaternion body to ECEF, body rates) of
    the step at which the event was detected (empty where unknown, e.g. a recording made before it
    was added)."""

    name: str
    t: float
    step: int
    value: float = 0.0
    source: str = field(default="")
    state: tuple = ()
