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
from rocket_core.loadmodel import parachute_force
from rocket_core.results import RowRecorder
from rocket_dynamics.model import DynamicsModel
from rocket_env.model import EnvironmentModel
from rocket_recovery.parachute import RecoveryModel
from rocket_virtual_sensor.model import SensorModel, build_navigation


class Models:
    """All models of one mission, built once."""

    def __init__(self, cfg):
        self.cfg = cfg
        self.dynamics = DynamicsModel(cfg)
        self.environment = EnvironmentModel(cfg)
        self.aero = AeroModel(cfg, self.dynamics.mass)
        self.aeroelastic = AeroelasticModel(cfg, self.dynamics.mass)
        self.recovery = RecoveryModel(cfg)
        self.sensor = SensorModel(cfg, self.dynamics.earth.omega,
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
        va = env.air_body(frames.rotate_t(c_be, (y[3] - wind[0], y[4] - wind[1], y[5] - wind[2])))
        f, m, _, _, _ = self.m.aero.evaluate(va, env.air_rates(y[10:13]), mp.mass, self.m.dynamics.thrust(t), env)
        p = parachute_force(self.chute, t, va, env.density)
        df, dm = self.df, self.dm
        return (f[0] + p[0] + df[0], f[1] + p[1] + df[1], f[2] + p[2] + df[2]), (m[0] + dm[0], m[1] + dm[1], m[2] + dm[2])


def run_inprocess(cfg, mode: str = "lockstep", on_step=None, models: Models | None = None, sensors: bool = True):
    """Fly a mission in one process.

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
    m = models or Models(cfg)
    dyn = m.dynamics
    s = dyn.initial_state()
    rs = m.recovery.initial_state()
    rec_rows = RowRecorder()
    pending = []
    while True:
        vs = dyn.observe(s)                          # 1
        env = m.environment.step(vs)                 # 2
        aero, elastic = m.aeroelastic.step(vs, m.aero.step(vs, env))   # 3
        rs, rec, ev_r = m.recovery.step(rs, vs, env)  # 4
        sens = m.sensor.step(vs, env) if sensors else None   # 5
        events = pending + ev_r
        rec_rows.add(vs, aero)
        rec_rows.events.extend(events)
        if on_step is not None:
            on_step(s.step, vs, env, aero, rec, sens, events, elastic)
        if dyn.finished(s):
            break
        loads = Monolithic(m, rec.chute, env, elastic) if mode == "monolithic" else None
        s, pending = dyn.advance(s, aero, rec, env, loads=loads)   # 7
    return rec_rows.result(final_state=s.y, seed=cfg.mission.seed, config_name=cfg.mission.name,
                           imu_saturated_samples=m.sensor.accel.saturated if sensors else -1)
