"""Flight results and the run summary, independent of how the flight was run.

A :class:`FlightResult` is built either by the in-process runner directly or from a
recorded MCAP file (``rocket_bringup.mcap_io``); :func:`summarize` reads only it.
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass

import numpy as np

from .pacing import LATE_TOLERANCE_S


@dataclass
class FlightResult:
    """Time series of one flight (one row per exchange step) and its events."""

    t: np.ndarray
    latitude_deg: np.ndarray
    longitude_deg: np.ndarray
    height_agl_m: np.ndarray
    speed_mps: np.ndarray
    mach: np.ndarray
    dynamic_pressure_pa: np.ndarray
    alpha_rad: np.ndarray
    beta_rad: np.ndarray
    mass_kg: np.ndarray
    thrust_n: np.ndarray
    events: list
    final_state: tuple = ()
    seed: int = 0
    config_name: str = ""
    mach_clamped_steps: int = 0
    imu_saturated_samples: int = -1          # -1: not known (no IMU record)
    real_time_factor: float = 0.0            # paced mode's factor; 0: as fast as possible
    late_steps: int = -1                     # paced mode: steps later than rocket_core.pacing.LATE_TOLERANCE_S
    max_lateness_s: float = math.nan
    outcome: str = ""                        # why the flight ended (rocket_dynamics' DynamicsModel.outcome)


class RowRecorder:
    """Collects one row per exchange step; ``result()`` makes the FlightResult."""

    COLUMNS = ("t", "latitude_deg", "longitude_deg", "height_agl_m", "speed_mps", "mach",
               "dynamic_pressure_pa", "alpha_rad", "beta_rad", "mass_kg", "thrust_n")

    def __init__(self):
        self.rows = {c: [] for c in self.COLUMNS}
        self.events = []
        self.mach_clamped = 0

    def add(self, state, aero):
        r = self.rows
        r["t"].append(state.t)
        r["latitude_deg"].append(state.latitude_deg)
        r["longitude_deg"].append(state.longitude_deg)
        r["height_agl_m"].append(state.height_agl_m)
        r["speed_mps"].append(math.sqrt(sum(v * v for v in state.velocity_ned)))
        r["mach"].append(aero.coefficients.mach)
        r["dynamic_pressure_pa"].append(aero.dynamic_pressure)
        r["alpha_rad"].append(aero.coefficients.alpha)
        r["beta_rad"].append(aero.coefficients.beta)
        r["mass_kg"].append(state.mass)
        r["thrust_n"].append(state.thrust)
        if aero.coefficients.mach_clamped:
            self.mach_clamped += 1

    def result(self, **kw) -> FlightResult:
        arrays = {c: np.asarray(v, dtype=float) for c, v in self.rows.items()}
        evs = sorted(self.events, key=lambda e: (e.t, e.name))
        return FlightResult(events=evs, mach_clamped_steps=self.mach_clamped, **arrays, **kw)


@dataclass
class Summary:
    apogee_m: float
    apogee_time_s: float
    max_speed_mps: float
    max_mach: float
    max_dynamic_pressure_pa: float
    max_alpha_deg: float
    max_beta_deg: float
    max_alpha_ascent_deg: float
    max_beta_ascent_deg: float
    burnout_time_s: float
    rail_exit_time_s: float
    rail_exit_speed_mps: float
    drogue_deploy_time_s: float
    main_deploy_time_s: float
    touchdown_time_s: float
    touchdown_latitude_deg: float
    touchdown_longitude_deg: float
    flight_time_s: float
    steps: int
    mach_clamped_steps: int
    imu_saturated_samples: int = -1
    real_time_factor: float = 0.0
    late_steps: int = -1
    max_lateness_ms: float = math.nan
    ros_domain_id: int = -1                  # the graph's ROS domain (-1: not a graph run)
    warnings: tuple = ()                     # what the user must see: the flight's and the preflight's doubts
    ignition_time_s: float = 0.0             # sim time of ignition: the pad hold (times above are sim times)

    def to_json(self) -> str:
        return json.dumps({k: (None if isinstance(v, float) and math.isnan(v) else v)
                           for k, v in asdict(self).items()}, indent=2)


# the rail-exit speed below which a summary warns: 15 m/s (50 ft/s), the usual amateur-rocketry minimum for
# fin-stabilised vehicles (the fins need airspeed to hold the attitude against a crosswind)
MIN_RAIL_EXIT_SPEED_MPS = 15.0


def _event(res, name, attr="t"):
    for e in res.events:
        if e.name == name:
            return float(getattr(e, attr))
    return math.nan


def _nan_to(v, default):
    return default if math.isnan(v) else v


def summarize(res: FlightResult) -> Summary:
    """Summary of a flight: apogee, maxima, event times and touchdown point."""
    h = res.height_agl_m
    i = int(np.argmax(h))
    td = _event(res, "touchdown")
    lat_td = lon_td = math.nan
    if not math.isnan(td) and len(res.t) >= 2:
        lat_td = float(np.interp(td, res.t[-2:], res.latitude_deg[-2:]))
        lon_td = float(np.interp(td, res.t[-2:], res.longitude_deg[-2:]))
    t_rail = _nan_to(_event(res, "rail_exit"), 0.0)     # incidence on the pad is meaningless
    flying = (res.t <= (td if not math.isnan(td) else res.t[-1])) & (res.t >= t_rail)
    t_apo = float(res.t[i])
    ascent = (res.t <= t_apo) & (res.t >= t_rail)
    v_rail = _event(res, "rail_exit", "value")
    warnings = []
    if math.isnan(_event(res, "rail_exit")):
        warnings.append(f"the vehicle never flew: it did not leave the rail (highest point {float(h[i]):.2f} m "
                        f"above the site)")
    elif v_rail < MIN_RAIL_EXIT_SPEED_MPS:
        warnings.append(f"rail exit at {v_rail:.1f} m/s, below the {MIN_RAIL_EXIT_SPEED_MPS:.0f} m/s at which the "
                        f"fins can hold the vehicle against a crosswind (a longer rail or more thrust)")
    return Summary(
        apogee_m=float(h[i]), apogee_time_s=float(res.t[i]),
        max_speed_mps=float(np.max(res.speed_mps)), max_mach=float(np.max(res.mach)),
        max_dynamic_pressure_pa=float(np.max(res.dynamic_pressure_pa)),
        max_alpha_deg=float(np.degrees(np.max(np.abs(res.alpha_rad[flying])))),
        max_beta_deg=float(np.degrees(np.max(np.abs(res.beta_rad[flying])))),
        max_alpha_ascent_deg=float(np.degrees(np.max(np.abs(res.alpha_rad[ascent])))),
        max_beta_ascent_deg=float(np.degrees(np.max(np.abs(res.beta_rad[ascent])))),
        burnout_time_s=_event(res, "burnout"), rail_exit_time_s=_event(res, "rail_exit"),
        rail_exit_speed_mps=_event(res, "rail_exit", "value"),
        drogue_deploy_time_s=_event(res, "drogue_deploy"), main_deploy_time_s=_event(res, "main_deploy"),
        touchdown_time_s=td, touchdown_latitude_deg=lat_td, touchdown_longitude_deg=lon_td,
        flight_time_s=float(res.t[-1]), steps=len(res.t), mach_clamped_steps=int(res.mach_clamped_steps),
        imu_saturated_samples=int(res.imu_saturated_samples), real_time_factor=float(res.real_time_factor),
        late_steps=int(res.late_steps), max_lateness_ms=float(res.max_lateness_s) * 1e3, warnings=tuple(warnings),
        ignition_time_s=_nan_to(_event(res, "ignition"), 0.0))


_LABELS = (
    ("apogee_m", "Apogee above site", "m", "{:.1f}"),
    ("apogee_time_s", "Time to apogee", "s", "{:.2f}"),
    ("max_speed_mps", "Max speed", "m/s", "{:.1f}"),
    ("max_mach", "Max Mach", "-", "{:.3f}"),
    ("max_dynamic_pressure_pa", "Max dynamic pressure", "kPa", "{:.1f}"),
    ("max_alpha_ascent_deg", "Max angle of attack, ascent", "deg", "{:.3f}"),
    ("max_beta_ascent_deg", "Max sideslip, ascent", "deg", "{:.3f}"),
    ("max_alpha_deg", "Max angle of attack, whole flight", "deg", "{:.3f}"),
    ("max_beta_deg", "Max sideslip, whole flight", "deg", "{:.3f}"),
    ("rail_exit_time_s", "Rail exit", "s", "{:.3f}"),
    ("rail_exit_speed_mps", "Rail exit speed", "m/s", "{:.1f}"),
    ("burnout_time_s", "Burnout", "s", "{:.3f}"),
    ("drogue_deploy_time_s", "Drogue deployment", "s", "{:.2f}"),
    ("main_deploy_time_s", "Main deployment", "s", "{:.2f}"),
    ("touchdown_time_s", "Touchdown", "s", "{:.2f}"),
    ("touchdown_latitude_deg", "Touchdown latitude", "deg", "{:.6f}"),
    ("touchdown_longitude_deg", "Touchdown longitude", "deg", "{:.6f}"),
    ("steps", "Lockstep steps", "-", "{:d}"),
    ("mach_clamped_steps", "Steps with Mach clamped", "-", "{:d}"),
    ("imu_saturated_samples", "IMU samples saturated", "-", "{:d}"),
)
_PACED = (
    ("real_time_factor", "Paced at (x real time)", "-", "{:g}"),
    ("late_steps", f"Steps late (> {LATE_TOLERANCE_S * 1e3:g} ms after deadline)", "-", "{:d}"),
    ("max_lateness_ms", "Largest lateness", "ms", "{:.2f}"),
)
_DOMAIN = (("ros_domain_id", "ROS domain (ROS_DOMAIN_ID)", "-", "{:d}"),)
_HOLD = (("ignition_time_s", "Ignition (after the pad hold)", "s", "{:.2f}"),)


def format_summary(s: Summary, title: str = "") -> str:
    """The summary as an aligned text table."""
    rows = []
    extra = (_PACED if s.real_time_factor > 0 else ()) + (_DOMAIN if s.ros_domain_id >= 0 else ())
    for key, label, unit, fmt in (_HOLD if s.ignition_time_s > 0 else ()) + _LABELS + extra:
        v = getattr(s, key)
        if key == "max_dynamic_pressure_pa":
            v = v / 1000.0
        text = "-" if isinstance(v, float) and math.isnan(v) else fmt.format(v)
        rows.append((label, text, unit))
    w0 = max(len(r[0]) for r in rows)
    w1 = max(len(r[1]) for r in rows)
    head = [title, "-" * (w0 + w1 + 8)] if title else []
    return "\n".join(head + [f"{a:<{w0}}  {b:>{w1}}  {c}" for a, b, c in rows] + [f"WARNING: {w}" for w in s.warnings])
