"""Read a recorded run back into a FlightResult with ``mcap`` and ``rosbags`` (independent of rclpy)."""
from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

from mcap.reader import make_reader
from rosbags.highlevel import AnyReader

from rocket_core.results import RowRecorder
from rocket_core.ros.guard import InputCheck
from rocket_core.types import FlightEvent

TOPICS = ("/rocket/state", "/rocket/aero_loads", "/rocket/events", "/imu/data", "/lockstep/status")


def stamp_s(h) -> float:
    """A header's stamp [s] (rosbags message)."""
    return h.stamp.sec + h.stamp.nanosec * 1e-9


def flight_from_mcap(path: Path, accel_range: float | None = None, dt: float | None = None):
    """FlightResult of the run recorded in `path` (one row per step with state and aero).

    The recording keeps what came on the wire, a sender the run refused included (one with the run's DDS
    partition); the flight is what the nodes took. The file is read in the order the recorder heard its
    messages (the file's order: its log times are the stamps, which a sender may set), and of /rocket/state and
    /rocket/aero_loads only what the nodes' own input check (rocket_core.ros.guard.InputCheck) accepts is kept:
    steps 0, 1, 2, ... each once, finite and of physical size, stamped at their step where ``dt`` (the exchange
    step [s]) is given.

    accel_range: the accelerometer's full scale [m/s^2]; with it, the IMU samples with an axis at
    full scale are counted (``imu_saturated_samples``), else that count is -1.
    """
    checks = {"/rocket/state": InputCheck("state", dt), "/rocket/aero_loads": InputCheck("aero_loads", dt)}
    states, aeros, events = {}, {}, []
    saturated = 0
    pacing = {}
    topics = TOPICS if accel_range is not None else tuple(t for t in TOPICS if t != "/imu/data")
    # rosbags' reader for the message types (the file's own schemas), mcap's for the file's order
    with AnyReader([Path(path)]) as reader, open(path, "rb") as f:
        for schema, channel, message in make_reader(f).iter_messages(topics=list(topics), log_time_order=False):
            topic = channel.topic
            if topic in checks and checks[topic].take(message.data)[2] is not None:
                continue                                     # one the run's nodes refused
            msg = reader.deserialize(message.data, schema.name)
            if topic in checks:
                (states if topic == "/rocket/state" else aeros)[msg.step] = msg
            elif topic == "/imu/data":
                a = msg.linear_acceleration
                if accel_range is not None and max(abs(a.x), abs(a.y), abs(a.z)) >= accel_range * (1 - 1e-9):
                    saturated += 1
            elif topic == "/lockstep/status":
                if getattr(msg, "real_time_factor", 0.0) > 0.0:
                    pacing = dict(real_time_factor=float(msg.real_time_factor), late_steps=int(msg.late_steps),
                                  max_lateness_s=float(msg.max_lateness_s))
            else:
                events.append(FlightEvent(msg.name, stamp_s(msg.header), msg.step, msg.value, msg.source_node,
                                          tuple(getattr(msg, "state", ()))))
    steps = sorted(set(states) & set(aeros))
    if not steps:
        raise ValueError(f"{path}: no step with both /rocket/state and /rocket/aero_loads")
    rec = RowRecorder()
    for k in steps:
        s, a = states[k], aeros[k]
        vs = SimpleNamespace(t=stamp_s(s.header), latitude_deg=s.latitude_deg, longitude_deg=s.longitude_deg,
                             height_agl_m=s.height_agl_m, velocity_ned=tuple(s.velocity_ned_mps), mass=s.mass_kg,
                             thrust=s.thrust_n)
        coef = SimpleNamespace(mach=a.mach, alpha=a.alpha_rad, beta=a.beta_rad, mach_clamped=a.mach_clamped)
        rec.add(vs, SimpleNamespace(coefficients=coef, dynamic_pressure=a.dynamic_pressure_pa))
    rec.events = events
    last = states[steps[-1]]
    final = tuple(last.position_ecef_m) + tuple(last.velocity_ecef_mps) + tuple(last.quaternion_body_to_ecef) + \
        tuple(last.omega_body_frd_radps)
    return rec.result(final_state=tuple(float(v) for v in final),
                      imu_saturated_samples=saturated if accel_range is not None else -1, **pacing)


def topic_counts(path: Path) -> dict:
    """Messages per topic, read with rosbags."""
    with AnyReader([Path(path)]) as reader:
        return {c.topic: c.msgcount for c in reader.connections}


