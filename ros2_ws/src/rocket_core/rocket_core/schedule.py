"""The schedule: model order and wiring of one lockstep exchange step.

This is the one module that states the data flow; the node graph mirrors it topic for
topic and the in-process runner (rocket_bringup.inprocess) calls the models in this
order. Per step k:

    1. dynamics        -> /clock = t_k, /rocket/state (k), events
    2. environment     (state k)                          -> /rocket/environment (k)
    3. aero            (state k, environment k)           -> /rocket/aero_loads (k), /rocket/aeroelastic (k)
    4. recovery        (state k, environment k)           -> /rocket/recovery_loads (k), events
    5. virtual_sensor  (state k, environment k)           -> /imu/data (n per step), /gnss/fix, /gnss/vel,
                                                             /baro/pressure, /mag/field, /nav/odom,
                                                             /nav/dead_reckoning, /ground_truth/odom, ack (k)
    6. recorder        every topic                        -> ack (k) once state k is in
    7. dynamics        (aero k, recovery k, environment k) -> integrates to t_k+1

Dynamics advances from k to k+1 only when environment k, aero k and recovery k have
arrived and the sensor and recorder acknowledgements of an earlier step are in (they ack
every ACK_EVERY-th step: off the critical path, lag bounded; see ``needed_steps``).
QoS profiles are named here as plain data; rocket_core.ros.qos turns them into rclpy profiles.
"""
from __future__ import annotations

from dataclasses import dataclass

PARTICIPANTS = ("dynamics", "environment", "aero", "recovery", "virtual_sensor", "recorder")
# executables: participant -> (package, executable)
EXECUTABLES = {
    "dynamics": ("rocket_dynamics", "dynamics_node"),
    "environment": ("rocket_env", "environment_node"),
    "aero": ("rocket_aero", "aero_node"),
    "recovery": ("rocket_recovery", "recovery_node"),
    "virtual_sensor": ("rocket_virtual_sensor", "sensor_node"),
    "recorder": ("rocket_bringup", "recorder_node"),
}


@dataclass(frozen=True)
class Topic:
    name: str
    type: str
    producers: tuple
    consumers: tuple
    qos: str            # key of QOS
    per_step: bool      # one message per lockstep step


QOS = {
    # reliability, durability, depth
    "lockstep": ("reliable", "volatile", 100),
    # reliable: the recorder must lose nothing (best-effort readers match). Depth 1000: the IMU
    # publishes 4 samples per step and the sensor node may run 2 * ACK_EVERY steps behind
    # dynamics while the recorder drains its other topics.
    "sensor": ("reliable", "volatile", 1000),
    # reliable with the same depth as the lockstep topics: the recorder may lag up to 2 * ACK_EVERY
    # steps and must lose nothing; rclpy's best-effort depth-1 TimeSource subscription still matches
    "clock": ("reliable", "volatile", 100),
    "latched": ("reliable", "transient_local", 32),
}

TOPICS = {
    "clock": Topic("/clock", "rosgraph_msgs/msg/Clock", ("dynamics",), (), "clock", True),
    "state": Topic("/rocket/state", "rocket_msgs/msg/RocketState", ("dynamics",),
                   ("environment", "aero", "recovery", "virtual_sensor"), "lockstep", True),
    "environment": Topic("/rocket/environment", "rocket_msgs/msg/Environment", ("environment",),
                         ("dynamics", "aero", "recovery", "virtual_sensor"), "lockstep", True),
    "aero_loads": Topic("/rocket/aero_loads", "rocket_msgs/msg/AeroLoads", ("aero",), ("dynamics",),
                        "lockstep", True),
    "aeroelastic": Topic("/rocket/aeroelastic", "rocket_msgs/msg/AeroelasticState", ("aero",), (), "sensor", True),
    "recovery_loads": Topic("/rocket/recovery_loads", "rocket_msgs/msg/RecoveryLoads", ("recovery",),
                            ("dynamics",), "lockstep", True),
    "imu": Topic("/imu/data", "sensor_msgs/msg/Imu", ("virtual_sensor",), (), "sensor", False),
    "gnss": Topic("/gnss/fix", "sensor_msgs/msg/NavSatFix", ("virtual_sensor",), (), "sensor", False),
    "gnss_vel": Topic("/gnss/vel", "geometry_msgs/msg/TwistWithCovarianceStamped", ("virtual_sensor",), (),
                      "sensor", False),
    "baro": Topic("/baro/pressure", "sensor_msgs/msg/FluidPressure", ("virtual_sensor",), (), "sensor", False),
    "mag": Topic("/mag/field", "sensor_msgs/msg/MagneticField", ("virtual_sensor",), (), "sensor", False),
    "nav": Topic("/nav/odom", "nav_msgs/msg/Odometry", ("virtual_sensor",), (), "sensor", False),
    "dead_reckoning": Topic("/nav/dead_reckoning", "nav_msgs/msg/Odometry", ("virtual_sensor",), (), "sensor", False),
    "ground_truth": Topic("/ground_truth/odom", "nav_msgs/msg/Odometry", ("virtual_sensor",), (), "sensor", True),
    "sensor_ack": Topic("/lockstep/sensor_ack", "rocket_msgs/msg/StepAck", ("virtual_sensor",), ("dynamics",),
                        "lockstep", False),
    "recorder_ack": Topic("/lockstep/recorder_ack", "rocket_msgs/msg/StepAck", ("recorder",), ("dynamics",),
                          "lockstep", False),
    "events": Topic("/rocket/events", "rocket_msgs/msg/FlightEvent", ("dynamics", "recovery"), (), "latched", False),
    "ready": Topic("/lockstep/ready", "rocket_msgs/msg/StepAck",
                   ("environment", "aero", "recovery", "virtual_sensor", "recorder"), ("dynamics",), "latched", False),
    "status": Topic("/lockstep/status", "rocket_msgs/msg/RunStatus", ("dynamics",),
                    ("environment", "aero", "recovery", "virtual_sensor", "recorder"), "latched", False),
}

# The sensor and the recorder acknowledge every ACK_EVERY-th step. Dynamics advances from
# step k when environment, aero and recovery of step k are in and both acks of the last
# acknowledged step at least ACK_EVERY behind k (so they lag by fewer than 2 * ACK_EVERY
# steps, well inside the depth-100 queues, and stay off the critical path).
ACK_EVERY = 10
DYNAMICS_WAITS = ("environment", "aero_loads", "recovery_loads", "sensor_ack", "recorder_ack")
ACK_TOPICS = ("sensor_ack", "recorder_ack")


def needed_steps(k: int, final: bool = False) -> dict:
    """The step of each topic dynamics needs before advancing from step k (None: nothing yet).

    At the final step the acks of the last multiple of ACK_EVERY are needed.
    """
    ack = (k // ACK_EVERY) * ACK_EVERY if final else ((k - ACK_EVERY) // ACK_EVERY) * ACK_EVERY
    ack = ack if ack >= 0 else None
    return {"environment": k, "aero_loads": k, "recovery_loads": k, "sensor_ack": ack, "recorder_ack": ack}


def acknowledges(step: int) -> bool:
    """True when the sensor and the recorder acknowledge this step."""
    return step % ACK_EVERY == 0


def recorded_topics():
    """Every topic of the schedule: the recorder records them all."""
    return tuple(TOPICS.values())


def subscribers_of(key: str) -> tuple:
    """Participants that subscribe to a topic (its consumers plus the recorder)."""
    t = TOPICS[key]
    return tuple(dict.fromkeys(t.consumers + ("recorder",)))


def producer_of(key: str) -> str:
    return TOPICS[key].producers[0]
