"""A recorded run in Rerun: ``rocket-twin view RUN.mcap`` writes ``RUN.rrd`` and opens or serves it.

The recording is read with the project's CDR codec (every topic's raw bytes, no message objects)
and logged on one timeline, ``sim_time``, with ``rerun.send_columns`` (a column per quantity, not
a call per sample). Entities (``ENTITIES``, also in the README):

- ``world/``: the launch-site ENU frame ('map'): ``world/trajectory`` (the true CG path),
  ``world/vehicle`` (the true pose per step, with ``world/vehicle/body`` a capsule along the body
  axis and ``world/vehicle/axes`` the FLU axes; drawn 150 times their size), ``world/gnss`` (the fixes), ``world/ekf`` (the
  EKF's path);
- ``flight/``: altitude, speed, Mach, dynamic pressure, alpha and beta, the parachutes' fill;
- ``loads/``: the aerodynamic force and moment (body FRD), the nose-tip deflection;
- ``sensors/``: the IMU's specific force and rate (FLU), the barometer against the true static
  pressure, the GNSS error against the truth at its stamp (ENU) with its 3-sigma bound;
- ``nav/``: the EKF's and the dead reckoning's position error (ENU) with the EKF's 3-sigma bound;
- ``events``: the flight events as log entries.

The blueprint (set in code, ``blueprint()``) opens on the 3D view beside the altitude, Mach and
dynamic pressure, with tabs for the loads, the sensors and the navigation errors.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

TIMELINE = "sim_time"
ENTITIES = ("world/trajectory", "world/vehicle", "world/vehicle/body", "world/vehicle/axes", "world/gnss",
            "world/ekf", "flight/altitude_m", "flight/speed_mps", "flight/mach", "flight/dynamic_pressure_kpa",
            "flight/alpha_beta_deg", "flight/parachute_fill", "loads/aero_force_n", "loads/aero_moment_nm",
            "loads/nose_tip_deflection_mm", "sensors/imu/specific_force_mps2", "sensors/imu/rate_radps",
            "sensors/baro/pressure_pa", "sensors/baro/true_pressure_pa", "sensors/gnss/error_enu_m", "sensors/gnss/sigma3_m",
            "nav/ekf/error_enu_m", "nav/ekf/sigma3_m", "nav/dead_reckoning/error_enu_m", "events")
TOPIC_KEYS = ("ground_truth", "state", "aero_loads", "aeroelastic", "recovery_loads", "environment", "imu", "gnss",
              "baro", "nav", "dead_reckoning", "events")


def read_topics(mcap_path: Path) -> dict:
    """topic key -> list of flat values (the codec's decode), in log-time order."""
    from mcap.reader import make_reader
    from rocket_core.ros.cdr import codec
    from rocket_core.ros.participant import msg_class
    from rocket_core.schedule import TOPICS
    by_name = {TOPICS[k].name: k for k in TOPIC_KEYS}
    codecs = {k: codec(msg_class(TOPICS[k].type)) for k in TOPIC_KEYS}
    out = {k: [] for k in TOPIC_KEYS}
    with open(mcap_path, "rb") as f:
        for _, channel, message in make_reader(f).iter_messages(topics=list(by_name), log_time_order=True):
            key = by_name[channel.topic]
            out[key].append(codecs[key].decode(message.data))
    return out


def _stamps(rows) -> np.ndarray:
    return np.array([r[0] + r[1] * 1e-9 for r in rows])


def _cols(rows, sl) -> np.ndarray:
    if not rows:
        return np.zeros((0, sl.stop - sl.start)) if isinstance(sl, slice) else np.zeros(0)
    return np.array([r[sl] for r in rows], dtype=float)


def collect(mcap_path: Path, launch) -> dict:
    """The series the views show, as numpy arrays (times in s of sim time)."""
    return collect_rows(read_topics(mcap_path), launch)


def collect_rows(rows: dict, launch, truth_before=None) -> dict:
    """The series of decoded rows (topic key -> the codec's flat values). The sensors' errors are taken against
    these rows' truth and, where given, `truth_before` = (times [s], ENU positions) (a live view: the truth of the
    slices before this one, which a GNSS fix stamped at its time of validity may need)."""
    import pymap3d
    from rocket_core.ros.cdr import codec
    from rocket_core.ros.participant import msg_class
    from rocket_core.schedule import TOPICS
    f = {k: codec(msg_class(TOPICS[k].type)).field for k in TOPIC_KEYS}
    d = {}
    truth = rows["ground_truth"]
    pose = f["ground_truth"]["pose"].start
    d["t"] = _stamps(truth)
    d["position"] = _cols(truth, slice(pose, pose + 3))
    d["quat_xyzw"] = _cols(truth, slice(pose + 3, pose + 7))
    st, fs = rows["state"], f["state"]
    d["t_state"] = _stamps(st)
    d["altitude"] = _cols(st, fs["height_agl_m"])
    d["speed"] = np.linalg.norm(_cols(st, fs["velocity_ned_mps"]), axis=1)
    ae, fa = rows["aero_loads"], f["aero_loads"]
    d["t_aero"] = _stamps(ae)
    for name in ("mach", "alpha_rad", "beta_rad", "dynamic_pressure_pa"):
        d[name] = _cols(ae, fa[name])
    d["force"], d["moment"] = _cols(ae, fa["force_body_frd_n"]), _cols(ae, fa["moment_body_frd_nm"])
    el = rows["aeroelastic"]
    d["t_elastic"] = _stamps(el)
    d["deflection"] = _cols(el, f["aeroelastic"]["nose_tip_deflection_m"])
    rc, fr = rows["recovery_loads"], f["recovery_loads"]
    d["t_recovery"] = _stamps(rc)
    d["fill"] = np.stack([_cols(rc, fr["drogue_fill_fraction"]), _cols(rc, fr["main_fill_fraction"])], axis=1)
    env = rows["environment"]
    d["t_env"] = _stamps(env)
    d["pressure_true"] = _cols(env, f["environment"]["pressure_pa"])
    imu, fi = rows["imu"], f["imu"]
    d["t_imu"] = _stamps(imu)
    d["accel"], d["gyro"] = _cols(imu, fi["linear_acceleration"]), _cols(imu, fi["angular_velocity"])
    baro = rows["baro"]
    d["t_baro"] = _stamps(baro)
    d["pressure"] = _cols(baro, f["baro"]["fluid_pressure"])
    truth_t, truth_p = d["t"], d["position"]
    if truth_before is not None:
        truth_t, truth_p = np.concatenate([truth_before[0], truth_t]), np.vstack([truth_before[1], truth_p])
    truth_at = {round(t * 100): i for i, t in enumerate(truth_t)}        # steps of 10 ms at most

    def error_enu(t, enu):
        idx = [truth_at.get(round(x * 100)) for x in t]
        ok = np.array([i is not None for i in idx], dtype=bool)
        err = np.full_like(enu, np.nan)
        if ok.any():
            err[ok] = enu[ok] - truth_p[[i for i in idx if i is not None]]
        return err
    gn, fg = rows["gnss"], f["gnss"]
    fix = [r for r in gn if r[fg["status"]][0] >= 0]
    d["t_gnss"] = _stamps(fix)
    if fix:
        lat, lon, alt = (_cols(fix, fg[k]) for k in ("latitude", "longitude", "altitude"))
        e, n, u = pymap3d.geodetic2enu(lat, lon, alt, launch.latitude_deg, launch.longitude_deg, launch.altitude_m)
        d["gnss_enu"] = np.stack([e, n, u], axis=1)
        cov = _cols(fix, fg["position_covariance"])
        d["gnss_sigma3"] = 3.0 * np.sqrt(cov[:, [0, 4, 8]])
    else:
        d["gnss_enu"] = d["gnss_sigma3"] = np.zeros((0, 3))
    d["gnss_error"] = error_enu(d["t_gnss"], d["gnss_enu"])
    for key in ("nav", "dead_reckoning"):
        r = rows[key]
        p = f[key]["pose"].start
        d[f"t_{key}"] = _stamps(r)
        d[f"{key}_enu"] = _cols(r, slice(p, p + 3)) if r else np.zeros((0, 3))
        d[f"{key}_error"] = error_enu(d[f"t_{key}"], d[f"{key}_enu"])
        cov = _cols(r, slice(p + 7, p + 43)) if r else np.zeros((0, 36))
        d[f"{key}_sigma3"] = 3.0 * np.sqrt(cov[:, [0, 7, 14]])
    fe = f["events"]
    d["events"] = [(r[0] + r[1] * 1e-9, r[fe["name"]], r[fe["source_node"]], r[fe["value"]]) for r in rows["events"]]
    return d


def _series(rr, path, t, values, names):
    if not len(t):
        return
    values = np.asarray(values, dtype=float).reshape(len(t), -1)
    rr.log(path, rr.SeriesLines(names=list(names)), static=True)
    rr.send_columns(path, indexes=[rr.TimeColumn(TIMELINE, duration=t)], columns=rr.Scalars.columns(scalars=values))


def log_run(d: dict, vehicle, first: bool = True, paths=None):
    """Log the collected series to the current Rerun recording (`vehicle`: the config's vehicle section).

    A live view logs one slice of the flight at a time: `first` False after the first (the static parts are
    logged once), `paths` = (the true path so far, the EKF's path so far), drawn whole each time."""
    import rerun as rr
    vehicle_length_m = vehicle.nose.length_m + vehicle.body.length_m + vehicle.boattail.length_m
    vehicle_radius_m = vehicle.body.diameter_m / 2.0
    path, ekf = paths if paths is not None else (d["position"], d["nav_enu"])
    if len(path):
        rr.log("world/trajectory", rr.LineStrips3D([path], colors=[[80, 160, 255]], radii=[12.0]), static=True)
    if len(ekf):
        rr.log("world/ekf", rr.LineStrips3D([ekf], colors=[[255, 170, 0]], radii=[6.0]), static=True)
    t = d["t"]
    if len(t):
        rr.send_columns("world/vehicle", indexes=[rr.TimeColumn(TIMELINE, duration=t)],
                        columns=rr.Transform3D.columns(translation=d["position"], quaternion=d["quat_xyzw"]))
    if first:
        rr.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)          # ENU
        # the vehicle drawn 150 times its size (it is 0.2 m wide on a 9 km climb), along body x (FLU)
        scale = 150.0
        rr.log("world/vehicle/body", rr.Capsules3D(lengths=[vehicle_length_m * scale],
                                                   radii=[vehicle_radius_m * scale],
                                                   translations=[[-vehicle_length_m * scale / 2, 0, 0]],
                                                   quaternions=[[0.0, 0.7071067811865476, 0.0, 0.7071067811865476]],
                                                   colors=[[70, 70, 80]]), static=True)
        axis = vehicle_length_m * scale
        rr.log("world/vehicle/axes", rr.Arrows3D(vectors=[[axis, 0, 0], [0, axis / 2, 0], [0, 0, axis / 2]],
                                                 colors=[[255, 60, 60], [60, 255, 60], [60, 60, 255]]), static=True)
    if len(d["t_gnss"]):
        rr.send_columns("world/gnss", indexes=[rr.TimeColumn(TIMELINE, duration=d["t_gnss"])],
                        columns=rr.Points3D.columns(positions=d["gnss_enu"], radii=np.full(len(d["t_gnss"]), 15.0),
                                                    colors=np.tile([60, 220, 60], (len(d["t_gnss"]), 1))
                                                    ).partition([1] * len(d["t_gnss"])))
    _series(rr, "flight/altitude_m", d["t_state"], d["altitude"], ["height above the ground [m]"])
    _series(rr, "flight/speed_mps", d["t_state"], d["speed"], ["speed [m/s]"])
    _series(rr, "flight/mach", d["t_aero"], d["mach"], ["Mach"])
    _series(rr, "flight/dynamic_pressure_kpa", d["t_aero"], d["dynamic_pressure_pa"] / 1e3, ["q [kPa]"])
    _series(rr, "flight/alpha_beta_deg", d["t_aero"], np.degrees(np.stack([d["alpha_rad"], d["beta_rad"]], axis=1)),
            ["alpha [deg]", "beta [deg]"])
    _series(rr, "flight/parachute_fill", d["t_recovery"], d["fill"], ["drogue", "main"])
    _series(rr, "loads/aero_force_n", d["t_aero"], d["force"], ["X", "Y", "Z"])
    _series(rr, "loads/aero_moment_nm", d["t_aero"], d["moment"], ["L", "M", "N"])
    _series(rr, "loads/nose_tip_deflection_mm", d["t_elastic"], d["deflection"] * 1e3, ["nose tip [mm]"])
    _series(rr, "sensors/imu/specific_force_mps2", d["t_imu"], d["accel"], ["x", "y", "z"])
    _series(rr, "sensors/imu/rate_radps", d["t_imu"], d["gyro"], ["x", "y", "z"])
    _series(rr, "sensors/baro/pressure_pa", d["t_baro"], d["pressure"], ["barometer"])
    _series(rr, "sensors/baro/true_pressure_pa", d["t_env"], d["pressure_true"], ["true static pressure"])
    for base, key in (("sensors/gnss", "gnss"), ("nav/ekf", "nav"), ("nav/dead_reckoning", "dead_reckoning")):
        t_k = d[f"t_{key}"]
        if len(t_k):
            _series(rr, f"{base}/error_enu_m", t_k, d[f"{key}_error"], ["E", "N", "U"])
            if key != "dead_reckoning":
                _series(rr, f"{base}/sigma3_m", t_k, d[f"{key}_sigma3"], ["3 sigma E", "3 sigma N", "3 sigma U"])
    for t_e, name, source, value in d["events"]:
        rr.set_time(TIMELINE, duration=t_e)
        rr.log("events", rr.TextLog(f"{name} ({source}): {value:.6g}", level="INFO"))


def _eye(d):
    """A camera that frames the whole trajectory from the side (east-south of its middle, slightly above)."""
    import rerun.blueprint as rrb
    if d is None or not len(d["position"]):
        return None
    lo, hi = d["position"].min(axis=0), d["position"].max(axis=0)
    mid, span = (lo + hi) / 2.0, float(max(hi - lo)) or 100.0
    return rrb.EyeControls3D(position=mid + np.array([0.6, -1.1, 0.1]) * span, look_target=mid, eye_up=[0, 0, 1])


def blueprint(d=None):
    """The first view: the 3D trajectory beside the flight's time series (tabs: loads, sensors, navigation)."""
    import rerun.blueprint as rrb

    def series(origin, name):
        return rrb.TimeSeriesView(origin=origin, name=name)
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial3DView(origin="world", name="trajectory (launch-site ENU)", eye_controls=_eye(d)),
            rrb.Vertical(
                rrb.Tabs(
                    rrb.Vertical(series("flight/altitude_m", "altitude"),
                                 series("flight/mach", "Mach"),
                                 series("flight/dynamic_pressure_kpa", "dynamic pressure"),
                                 series("flight/alpha_beta_deg", "alpha, beta"), name="flight"),
                    rrb.Vertical(series("loads", "loads"), name="loads"),
                    rrb.Vertical(series("sensors/imu", "IMU"),
                                 series("sensors/baro", "barometer"),
                                 series("sensors/gnss", "GNSS error"), name="sensors"),
                    rrb.Vertical(series("nav/ekf", "EKF error, 3 sigma"),
                                 series("nav/dead_reckoning", "dead reckoning error"),
                                 name="navigation"),
                ),
                rrb.TextLogView(origin="events", name="events"),
                row_shares=[4, 1],
            ),
            column_shares=[3, 2],
        ),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        rrb.TimePanel(state="collapsed"),
    )


def mcap_to_rrd(mcap_path: Path, rrd_path: Path, cfg) -> Path:
    """Convert a recording to a .rrd file (the blueprint included)."""
    import rerun as rr
    d = collect(Path(mcap_path), cfg.launch)
    rec = rr.RecordingStream("rocket_twin", recording_id=Path(mcap_path).stem)
    rec.save(str(rrd_path), default_blueprint=blueprint(d))
    with rec:
        log_run(d, cfg.vehicle)
    rec.flush()
    rec.disconnect()
    return Path(rrd_path)


def serve(mcap_path: Path, cfg, web_port: int = 9090, grpc_port: int = 9876, open_browser: bool = True,
          ready=print):
    """Serve a recording to a browser with rerun-sdk's own web viewer (gRPC server + web viewer), until
    interrupted."""
    import time

    import rerun as rr
    d = collect(Path(mcap_path), cfg.launch)
    rec = rr.RecordingStream("rocket_twin", recording_id=Path(mcap_path).stem)
    with rec:
        url = rr.serve_grpc(grpc_port=grpc_port, default_blueprint=blueprint(d), recording=rec)
        log_run(d, cfg.vehicle)
        rr.serve_web_viewer(web_port=web_port, open_browser=open_browser, connect_to=url)
        from urllib.parse import quote
        ready(f"viewer: http://localhost:{web_port}/?url={quote(url, safe='')}  (data: {url}); Ctrl-C to stop")
        try:
            while True:
                time.sleep(0.5)
        except KeyboardInterrupt:
            pass
