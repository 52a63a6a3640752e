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
class Stage:
    """One model step of the lockstep schedule: the participant that runs it, the topics of step k it
    needs (all of them) and the topics it publishes."""

    name: str
    participant: str
    inputs: tuple
    outputs: tuple


@dataclass(frozen=True)
class TopicSpec:
    name: str
    type: str
    qos: str            # key of QOS
    per_step: bool      # one message per lockstep step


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

SPECS = {
    "clock": TopicSpec("/clock", "rosgraph_msgs/msg/Clock", "clock", True),
    "state": TopicSpec("/rocket/state", "rocket_msgs/msg/RocketState", "lockstep", True),
    "environment": TopicSpec("/rocket/environment", "rocket_msgs/msg/Environment", "lockstep", True),
    "aero_loads": TopicSpec("/rocket/aero_loads", "rocket_msgs/msg/AeroLoads", "lockstep", True),
    "aeroelastic": TopicSpec("/rocket/aeroelastic", "rocket_msgs/msg/AeroelasticState", "sensor", True),
    "recovery_loads": TopicSpec("/rocket/recovery_loads", "rocket_msgs/msg/RecoveryLoads", "lockstep", True),
    "imu": TopicSpec("/imu/data", "sensor_msgs/msg/Imu", "sensor", False),
    "gnss": TopicSpec("/gnss/fix", "sensor_msgs/msg/NavSatFix", "sensor", False),
    "gnss_vel": TopicSpec("/gnss/vel", "geometry_msgs/msg/TwistWithCovarianceStamped", "sensor", False),
    "baro": TopicSpec("/baro/pressure", "sensor_msgs/msg/FluidPressure", "sensor", False),
    "mag": TopicSpec("/mag/field", "sensor_msgs/msg/MagneticField", "sensor", False),
    "nav": TopicSpec("/nav/odom", "nav_msgs/msg/Odometry", "sensor", False),
    "dead_reckoning": TopicSpec("/nav/dead_reckoning", "nav_msgs/msg/Odometry", "sensor", False),
    "ground_truth": TopicSpec("/ground_truth/odom", "nav_msgs/msg/Odometry", "sensor", True),
    "tf": TopicSpec("/tf", "tf2_msgs/msg/TFMessage", "sensor", True),
    "tf_static": TopicSpec("/tf_static", "tf2_msgs/msg/TFMessage", "latched", False),
    "sensor_ack": TopicSpec("/lockstep/sensor_ack", "rocket_msgs/msg/StepAck", "lockstep", False),
    "recorder_ack": TopicSpec("/lockstep/recorder_ack", "rocket_msgs/msg/StepAck", "lockstep", False),
    "events": TopicSpec("/rocket/events", "rocket_msgs/msg/FlightEvent", "latched", False),
    "ready": TopicSpec("/lockstep/ready", "rocket_msgs/msg/StepAck", "latched", False),
    "status": TopicSpec("/lockstep/status", "rocket_msgs/msg/RunStatus", "latched", False),
}

SENSOR_TOPICS = ("imu", "gnss", "gnss_vel", "baro", "mag", "nav", "dead_reckoning", "ground_truth", "tf", "tf_static")
# The stage table: the one statement of the data flow. The in-process runner executes it in this
# order, every node takes its subscriptions and publications from it, the launch files start its
# participants, and each topic's producers and consumers below are derived from it.
STAGES = (
    Stage("observe", "dynamics", (), ("clock", "state")),
    Stage("environment", "environment", ("state",), ("environment",)),
    Stage("aero", "aero", ("state", "environment"), ("aero_loads", "aeroelastic")),
    Stage("recovery", "recovery", ("state", "environment"), ("recovery_loads", "events")),
    Stage("sensors", "virtual_sensor", ("state", "environment"), SENSOR_TOPICS + ("sensor_ack",)),
    Stage("record", "recorder", tuple(k for k in SPECS if k not in ("ready", "status", "recorder_ack")),
          ("recorder_ack",)),
    Stage("advance", "dynamics", ("environment", "aero_loads", "recovery_loads", "sensor_ack", "recorder_ack"),
          ("events",)),
)
# the start-up and end of the protocol (not model data): every other participant announces itself,
# dynamics says how the run ended
CONTROL = {"ready": (tuple(p for p in PARTICIPANTS if p != "dynamics"), ("dynamics",)),
           "status": (("dynamics",), tuple(p for p in PARTICIPANTS if p != "dynamics"))}


def _derive_topics() -> dict:
    out = {}
    for key, spec in SPECS.items():
        if key in CONTROL:
            prod, cons = CONTROL[key]
        else:
            prod = tuple(dict.fromkeys(s.participant for s in STAGES if key in s.outputs))
            cons = tuple(dict.fromkeys(s.participant for s in STAGES if key in s.inputs and s.participant != "recorder"))
        out[key] = Topic(spec.name, spec.type, prod, cons, spec.qos, spec.per_step)
    return out


TOPICS = _derive_topics()


def stages_of(participant: str) -> tuple:
    return tuple(s for s in STAGES if s.participant == participant)


def inputs_of(participant: str) -> tuple:
    """Topic keys a participant subscribes to (its stages' inputs, its own outputs left out)."""
    own = set(outputs_of(participant))
    return tuple(dict.fromkeys(k for s in stages_of(participant) for k in s.inputs if k not in own))


def outputs_of(participant: str) -> tuple:
    """Topic keys a participant publishes (its stages' outputs)."""
    return tuple(dict.fromkeys(k for s in stages_of(participant) for k in s.outputs))


def node_list() -> tuple:
    """(package, executable, node name) of every participant, in the schedule's order (the launch files)."""
    return tuple(EXECUTABLES[p] + (p,) for p in PARTICIPANTS)


# The sensor and the recorder acknowledge every ACK_EVERY-th step. Dynamics advances from
# step k when environment, aero and recovery of step k are in and both acks of the last
# acknowledged step at least ACK_EVERY behind k (so they lag by fewer than 2 * ACK_EVERY
# steps, well inside the depth-100 queues, and stay off the critical path).
ACK_EVERY = 10
DYNAMICS_WAITS = next(s.inputs for s in STAGES if s.name == "advance")
ACK_TOPICS = ("sensor_ack", "recorder_ack")


def needed_steps(k: int, final: bool = False) -> dict:
    """The step of each topic dynamics needs before advancing from step k (None: nothing yet).

    At the final step the acks of the last multiple of ACK_EVERY are needed.
    """
    ack = (k // ACK_EVERY) * ACK_EVERY if final else ((k - ACK_EVERY) // ACK_EVERY) * ACK_EVERY
    ack = ack if ack >= 0 else None
    return {"environment": k, "aero_loads": k, "recovery_loads": k, "sensor_ack": ack, "recorder_ack": ack}


def publish_delays_s(cfg) -> dict:
    """Topic key -> how long after its header stamp a message is published (sim time), for the topics whose
    stamp is a time of validity earlier than the step that publishes it: the GNSS fix and velocity, stamped
    at the measurement and published ``sensors.gnss.latency_s`` later. The recorder logs them then."""
    lat = cfg.sensors.gnss.latency_s
    return {"gnss": lat, "gnss_vel": lat}


def critical_path() -> tuple:
    """The participants dynamics waits for at every step, and dynamics: the lockstep's critical path.

    The others (the sensor node, the recorder) acknowledge every ACK_EVERY-th step and may lag.
    """
    every_step = [key for key, need in needed_steps(ACK_EVERY).items() if key not in ACK_TOPICS]
    return tuple(dict.fromkeys(("dynamics",) + tuple(producer_of(key) for key in every_step)))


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
