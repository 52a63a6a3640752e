"""In-process runner: the same model steps in the same order as the graph, without DDS.

``mode='lockstep'`` reproduces the node graph exactly (same held-loads scheme), so
the two runners agree to round-off. ``mode='monolithic'`` is the reference of the
co-simulation error: environment, aero and parachute are evaluated at every RK4 stage.
"""
from __future__ import annotations

from dataclasses import replace

from rocket_aero.aeroelastic import AeroelasticModel
from rocket_aero.model import AeroModel
from rocket_core import frames
from rocket_core.loadmodel import air_velocity_dcm, parachute_force
from rocket_core.results import RowRecorder
from rocket_core.schedule import SENSOR_TOPICS, STAGES
from rocket_core.threads import pin_blas_threads
from rocket_dynamics.model import DynamicsModel
from rocket_env.model import EnvironmentModel
from rocket_recovery.parachute import RecoveryModel
from rocket_virtual_sensor.model import SensorModel
from rocket_virtual_sensor.navigation import build_navigation


class Models:
    """All models of one mission, built once (``warnings``: set by the launcher's preflight)."""

    warnings: tuple = ()

    def __init__(self, cfg):
        pin_blas_threads()         # before the aero database is generated (rocket_core.threads)
        self.cfg = cfg
        self.dynamics = DynamicsModel.from_config(cfg)
        self.environment = EnvironmentModel.from_config(cfg)
        self.aero = AeroModel.from_config(cfg, self.dynamics.mass)
        self.aeroelastic = AeroelasticModel.from_config(cfg, self.dynamics.mass)
        self.recovery = RecoveryModel(cfg.recovery)
        self.sensor = SensorModel.from_config(cfg, self.dynamics.earth.omega,
                                  build_navigation(cfg, self.dynamics.earth, self.dynamics.mass, self.aero))


class Monolithic:
    """Loads evaluated from the models at every RK4 stage (the co-simulation reference).

    Atmosphere, mean wind, aero and parachute drag are evaluated at the stage; the
    stochastic parts (gust, turbulence) and the aeroelastic increments are the exchange
    step's, as in the graph.
    """

    def __init__(self, models, chute, env_k, elastic=None):
        self.m = models
        self.chute = chute
        self.env_k = env_k
        fed = elastic is not None and elastic.coupling != "none"
        self.df = elastic.delta_force_body if fed else (0.0, 0.0, 0.0)
        self.dm = elastic.delta_moment_body if fed else (0.0, 0.0, 0.0)
        self.h0 = models.cfg.launch.altitude_m

    def __call__(self, t, y, c_be, mp):
        lat, lon, h = frames.ecef_to_geodetic(y[0], y[1], y[2])
        k = self.env_k
        env = replace(self.m.environment.sample(t, 0, h, h - self.h0), gust_body=k.gust_body,
                      turbulence_body=k.turbulence_body, turbulence_rates=k.turbulence_rates)
        wind = frames.rotate(frames.dcm_ned_to_ecef(lat, lon), env.wind_ned)
        va = air_velocity_dcm(c_be, (y[3], y[4], y[5]), wind, env.gust_body, env.turbulence_body)
        f, m, _, _, _ = self.m.aero.evaluate(va, env.air_rates(y[10:13]), mp.mass, self.m.dynamics.thrust(t), env,
                                          mp.x_cg)
        p = parachute_force(self.chute, t, va, env.density)
        df, dm = self.df, self.dm
        return (f[0] + p[0] + df[0], f[1] + p[1] + df[1], f[2] + p[2] + df[2]), (m[0] + dm[0], m[1] + dm[1], m[2] + dm[2])


STAGE_METHODS = {"sensors": "sensors_"}     # stage name -> _Flight method, where they differ
SENSOR_FIELDS = {"gnss_vel": "gnss", "ground_truth": "truth"}   # topic -> SensorOutputs field, where they differ


class StageIO:
    """The topics of one exchange step as the in-process runner passes them (model objects, no messages).

    ``view(stage)`` is what one stage sees: it may read only its inputs and write only its outputs of
    the stage table (rocket_core.schedule.STAGES), so the runner cannot drift from the graph's wiring.
    Events accumulate (recovery's of this step after dynamics' of the last advance)."""

    def __init__(self, carried_events=()):
        self.values = {"events": list(carried_events)}

    def view(self, stage):
        return _StageView(self.values, stage)


class _StageView:
    def __init__(self, values, stage):
        self.values, self.stage = values, stage

    def __getitem__(self, key):
        if key not in self.stage.inputs:
            raise KeyError(f"stage {self.stage.name!r} reads {key!r}, which is not among its inputs {self.stage.inputs}")
        return self.values.get(key)

    def __setitem__(self, key, value):
        if key not in self.stage.outputs:
            raise KeyError(f"stage {self.stage.name!r} writes {key!r}, which is not among its outputs "
                           f"{self.stage.outputs}")
        if key == "events":
            self.values["events"].extend(value)
        else:
            self.values[key] = value


class _Flight:
    """The state one in-process flight carries between steps, and one function per stage of the table."""

    def __init__(self, cfg, m, mode, on_step, sensors):
        self.cfg, self.m, self.mode, self.on_step, self.sensors = cfg, m, mode, on_step, sensors
        self.s = m.dynamics.initial_state()
        self.rs = m.recovery.initial_state()
        self.es = m.environment.initial_state()
        self.ae = m.aeroelastic.initial_state()
        self.rows = RowRecorder()
        self.sens = None
        self.elastic = None

    def observe(self, io):
        vs = self.m.dynamics.observe(self.s)
        io["state"], io["clock"] = vs, vs.t

    def environment(self, io):
        self.es, io["environment"] = self.m.environment.step(self.es, io["state"])

    def aero(self, io):
        vs = io["state"]
        self.ae, (aero, self.elastic) = self.m.aeroelastic.step(self.ae, vs, self.m.aero.step(vs, io["environment"]))
        io["aero_loads"], io["aeroelastic"] = aero, self.elastic

    def recovery(self, io):
        self.rs, (io["recovery_loads"], io["events"]) = self.m.recovery.step(self.rs, io["state"], io["environment"])

    def sensors_(self, io):
        self.sens = self.m.sensor.step(io["state"], io["environment"]) if self.sensors else None
        out = self.sens
        for key in SENSOR_TOPICS:            # the sample each topic's message is made from (None: not this step)
            io[key] = getattr(out, SENSOR_FIELDS.get(key, key)) if out is not None else None
        io["sensor_ack"] = io["state"].step

    def record(self, io):
        vs, aero, events = io["state"], io["aero_loads"], io["events"]
        self.rows.add(vs, aero)
        self.rows.events.extend(events)
        if self.on_step is not None:
            self.on_step(self.s.step, vs, io["environment"], aero, io["recovery_loads"], self.sens, list(events),
                         io["aeroelastic"])
        io["recorder_ack"] = vs.step

    def advance(self, io):
        env, rec = io["environment"], io["recovery_loads"]
        loads = Monolithic(self.m, rec.chute, env, self.elastic) if self.mode == "monolithic" else None
        self.s, pending = self.m.dynamics.advance(self.s, io["aero_loads"], rec, env, loads=loads)
        io["events"] = pending


def run_inprocess(cfg, mode: str = "lockstep", on_step=None, models: Models | None = None, sensors: bool = True):
    """Fly a mission in one process: the stage table (rocket_core.schedule.STAGES) executed in order.

    Parameters
    ----------
    cfg : MissionConfig
    mode : 'lockstep' or 'monolithic'
    on_step : callable(k, state, env, aero, rec, sensors, events, elastic), optional
        Called once per exchange step with every model output of that step.
    sensors : False skips the virtual sensors and the navigation filters (they do not act on the
        flight, so the trajectory is the same; ``sensors`` is then None in on_step). They cost
        about four fifths of the in-process run.

    Returns
    -------
    FlightResult
    """
    pin_blas_threads()             # the same bytes as the graph's nodes (rocket_core.threads)
    m = models or Models(cfg)
    f = _Flight(cfg, m, mode, on_step, sensors)
    steps = {s.name: getattr(f, STAGE_METHODS.get(s.name, s.name)) for s in STAGES}
    carried = []
    while True:
        io = StageIO(carried)
        for stage in STAGES:
            if stage.name == "advance":
                if m.dynamics.finished(f.s):        # the step at touchdown (or max time) is the last
                    return f.rows.result(final_state=f.s.y, seed=cfg.mission.seed, config_name=cfg.mission.name,
                                         imu_saturated_samples=m.sensor.accel.saturated if sensors else -1,
                                         outcome=m.dynamics.outcome(f.s))
                n_before = len(io.values["events"])
            steps[stage.name](io.view(stage))
        carried = io.values["events"][n_before:]      # dynamics' events of the advance go with the next step


def serialised_inputs(cfg) -> dict:
    """The per-step lockstep inputs of a flight (the keys of rocket_core.ros.conversions.READERS), serialised as
    their producers send them in the node graph: topic key -> one CDR message per step, in step order."""
    from rocket_core.ros import conversions as cv
    out = {k: [] for k in cv.READERS}

    def on_step(k, vs, env, aero, rec, *rest):
        out["state"].append(cv.state_to_cdr(vs))
        out["environment"].append(cv.env_to_cdr(env))
        out["aero_loads"].append(cv.aero_to_cdr(aero))
        out["recovery_loads"].append(cv.recovery_to_cdr(rec))
    run_inprocess(cfg, on_step=on_step, sensors=False)
    return out
