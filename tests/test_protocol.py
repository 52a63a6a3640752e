"""The flight-model protocol (rocket_core.protocol): build once, step with explicit state.

A model that kept state of its own between steps (as the environment's gust and turbulence
and the aeroelastic modal integrator once did) fails the first test: stepping the same
state again after another step would no longer give the same answer.
"""
import copy
import math

import numpy as np
import pytest

from rocket_core.protocol import STATEFUL, FlightModel, build


@pytest.fixture(scope="module")
def gusty(default_cfg):
    """The default mission with the gust (starting at 1 s) and turbulence on, flown 6 s in process, with
    every model's inputs of steps 200 and 500 kept."""
    from rocket_bringup.inprocess import Models, run_inprocess
    from rocket_core.config_tools import with_fields
    env = default_cfg.environment.model_dump()
    env["gust"].update(enabled=True, start_time_s=1.0)
    env["turbulence"].update(enabled=True)
    cfg = with_fields(with_fields(default_cfg, "environment", **env), "mission", max_time_s=6.0)
    kept = {}

    def on_step(k, state, environment, aero, rec, sensors, events, elastic):
        if k in (200, 500):
            kept[k] = (state, environment, aero, rec)
    models = Models(cfg)
    run_inprocess(cfg, on_step=on_step, models=models, sensors=False)
    return cfg, models, kept


def _same(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return np.array_equal(np.asarray(a), np.asarray(b))
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if hasattr(a, "__dataclass_fields__"):
        return type(a) is type(b) and all(_same(getattr(a, f), getattr(b, f)) for f in a.__dataclass_fields__)
    if isinstance(a, float) and math.isnan(a):
        return isinstance(b, float) and math.isnan(b)
    if isinstance(a, np.random.Generator):
        return a.bit_generator.state == b.bit_generator.state
    return a == b


def _inputs(name, models, kept_k):
    """The inputs of a model's step at a kept step (as the in-process runner gives them)."""
    vs, env, aero, rec = kept_k
    return {"environment": (vs,), "aeroelastic": (vs, models.aero.step(vs, env)), "recovery": (vs, env),
            "dynamics": (aero, rec, env)}[name]


@pytest.mark.parametrize("name", sorted(STATEFUL))
def test_a_step_depends_only_on_its_state_and_inputs(gusty, name):
    """Step state A, then another state B, then A again with the same inputs: the same answer (the model
    kept nothing from the step between); B gives another. build() gives (model, model.initial_state())."""
    cfg, models, kept = gusty
    model = getattr(models, name)
    assert isinstance(model, FlightModel)
    fresh, s0 = build(name, cfg, models.dynamics.mass)
    assert type(fresh) is type(model) and _same(s0, fresh.initial_state())
    a = model.initial_state()
    b, _ = model.step(copy.deepcopy(a), *_inputs(name, models, kept[200]))
    b, _ = model.step(b, *_inputs(name, models, kept[500]))
    first = model.step(copy.deepcopy(a), *_inputs(name, models, kept[200]))
    model.step(copy.deepcopy(b), *_inputs(name, models, kept[500]))
    again = model.step(copy.deepcopy(a), *_inputs(name, models, kept[200]))
    assert _same(first, again)
    if name != "recovery":          # in the ascent recovery's state does not move (nothing triggered yet)
        other = model.step(copy.deepcopy(b), *_inputs(name, models, kept[200]))
        assert not _same(first[1], other[1])


def test_each_event_carries_the_state_of_its_step(nominal_inprocess, default_cfg):
    """FlightEvent(name, t, step, value, source, state): the apogee event's state is at the apogee height
    (its value) to within the 10 ms step's climb; the touchdown's is at the ground; a deployment's is
    descending; rail exit's speed is the event's value."""
    from rocket_core import frames
    ev = {e.name: e for e in nominal_inprocess.events}
    assert {"ignition", "rail_exit", "burnout", "apogee", "drogue_deploy", "main_deploy", "touchdown"} <= set(ev)
    h0 = default_cfg.launch.altitude_m

    def height(e):
        return frames.ecef_to_geodetic(*e.state[0:3])[2] - h0

    def speed(e):
        return math.sqrt(sum(v * v for v in e.state[3:6]))
    for e in nominal_inprocess.events:
        assert len(e.state) == 13 and all(math.isfinite(v) for v in e.state), e.name
        q = e.state[6:10]
        assert math.isclose(sum(c * c for c in q), 1.0, rel_tol=1e-9)
    assert height(ev["apogee"]) == pytest.approx(ev["apogee"].value, abs=0.05)
    assert height(ev["touchdown"]) <= 0.0 < height(ev["main_deploy"])
    assert speed(ev["rail_exit"]) == pytest.approx(ev["rail_exit"].value, rel=0.02)
    for name in ("drogue_deploy", "main_deploy"):
        lat, lon, _ = frames.ecef_to_geodetic(*ev[name].state[0:3])
        v_down = frames.rotate_t(frames.dcm_ned_to_ecef(lat, lon), ev[name].state[3:6])[2]
        assert v_down > 0.0, name
