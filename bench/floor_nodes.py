"""The transport floor: the graph's six processes with their models replaced by a recording.

    python bench/floor_nodes.py PARTICIPANT --ros-args -p config_file:=... [-p run_dir:=...]
    (started by bench/bench_runtime.py through rocket_bringup.launcher.run_graph; the recording is
    the MCAP file named by ROCKET_TWIN_FLOOR_MCAP, made by a real run of the same mission)

Each process is the real node shell (rocket_core.ros.participant.Participant, the dynamics node's
lockstep, the recorder unchanged) with the same topics, QoS, raw CDR subscriptions and decoding,
but instead of a model it publishes, per step, the bytes its real counterpart published at that
step in the recording: the same messages at the same rates, no physics. The dynamics role replays
the recorded states (re-encoded, as the real node encodes its state) and advances when the same
inputs and acknowledgements are in. The graph's wall time against this floor's is the cost of the
models themselves.
"""
from __future__ import annotations

import math
import os
import sys
from collections import defaultdict
from dataclasses import dataclass

from mcap.reader import make_reader

from rocket_core.ros import conversions as cv
from rocket_core.ros.participant import Participant, spin_node
from rocket_core.schedule import SENSOR_TOPICS, TOPICS, acknowledges, outputs_of

STEP_NS = 10_000_000
STEPPED = {"state": cv.STATE, "environment": cv.ENVIRONMENT, "aero_loads": cv.AERO, "aeroelastic": cv.ELASTIC,
           "recovery_loads": cv.RECOVERY}     # per-step rocket_msgs types: their step is in the message


def recording(path: str) -> dict:
    """topic key -> step -> list of the raw messages published at that step."""
    by_name = {t.name: k for k, t in TOPICS.items()}
    out = {k: defaultdict(list) for k in TOPICS}
    order = defaultdict(int)
    with open(path, "rb") as f:
        for _, channel, message in make_reader(f).iter_messages(log_time_order=False):
            key = by_name.get(channel.topic)
            if key is None:
                continue
            data = bytes(message.data)
            if key in STEPPED:
                step = STEPPED[key].decode(data)[cv.STEP]
            elif key == "ground_truth":                 # one per step, in order
                step = order[key]
                order[key] += 1
            elif key in SENSOR_TOPICS:                  # published at the first step at or after its stamp
                step = math.ceil(message.log_time / STEP_NS)
            else:
                continue                                # acks, events, status: made by the protocol
            out[key][step].append(data)
    return out


class ReplayParticipant(Participant):
    """environment, aero, recovery or virtual_sensor: the recorded outputs of step k once step k's inputs are in."""

    def __init__(self, participant: str, rec: dict):
        super().__init__(participant)
        self.rec = {k: rec[k] for k in outputs_of(participant) if k in rec}

    def on_step(self, step, inputs):
        for key, by_step in self.rec.items():
            for data in by_step.get(step, ()):
                self.publish(key, data)
        if "sensor_ack" in self.pubs and acknowledges(step):
            self.publish("sensor_ack", cv.ack_to_cdr(step, step * self.dt, self.participant))


@dataclass(frozen=True)
class ReplayState:
    step: int
    t: float
    landed: bool = False


class ReplayDynamics:
    """The dynamics model's interface over the recorded states."""

    def __init__(self, states: dict, dt: float):
        self.states = {k: cv.state_from_values(cv.STATE.decode(v[0]), dt) for k, v in states.items()}
        self.last = max(self.states)
        self.dt = dt

    def observe(self, s):
        return self.states[s.step]

    def outcome(self, s):
        return "max_time_s reached" if s.step >= self.last else None

    @staticmethod
    def failed(outcome) -> bool:
        return False

    def finished(self, s) -> bool:
        return s.step >= self.last

    def advance(self, s, aero, rec, env):
        k = s.step + 1
        return ReplayState(k, k * self.dt, k >= self.last), []


def main():
    participant = sys.argv[1]
    del sys.argv[1]
    rec = recording(os.environ["ROCKET_TWIN_FLOOR_MCAP"])
    if participant == "recorder":
        from rocket_bringup.recorder_node import RecorderNode
        sys.exit(spin_node(RecorderNode))
    if participant == "dynamics":
        from rocket_dynamics.dynamics_node import DynamicsNode

        class FloorDynamics(DynamicsNode):
            def __init__(self):
                super().__init__()
                self.model = ReplayDynamics(rec["state"], self.dt)
                self.s = ReplayState(0, 0.0)
        sys.exit(spin_node(FloorDynamics))
    sys.exit(spin_node(lambda: ReplayParticipant(participant, rec)))


if __name__ == "__main__":
    main()
