"""`rocket-twin navigation`: the navigation solutions against the truth, live or from an MCAP file.

Live: flies the mission in process and collects the ground truth, /nav/odom and
/nav/dead_reckoning as the sensor node computes them. From a file: reads the same topics
(and /gnss/fix for the outages) back with rosbags. Either way: the table of
rocket_virtual_sensor.evaluation, a JSON file and the error plots.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from rosbags.highlevel import AnyReader

from rocket_virtual_sensor import evaluation as ev

from .flight_from_mcap import stamp_s

NAV_TOPICS = ("/ground_truth/odom", "/nav/odom", "/nav/dead_reckoning", "/gnss/fix")


def _series(rows, with_cov):
    t = np.array([r[0] for r in rows])
    pos = np.array([r[1] for r in rows])
    q = np.array([r[2] for r in rows])
    v = np.array([r[3] for r in rows])
    full = np.array([np.array(r[4]).reshape(6, 6) for r in rows]) if with_cov else None
    return ev.Series(t, pos, q, v, full[:, :3, :3] if with_cov else None, full[:, 3:, 3:] if with_cov else None)


def live(cfg, models=None, also=None):
    """((truth, ekf, dr, outages, flight end), FlightResult) of an in-process flight.

    also: callable with run_inprocess's on_step arguments, called at every step as well.
    """
    from .inprocess import run_inprocess
    truth, ekf, dr, gnss = [], [], [], []

    def on_step(k, vs, env, aero, rec, sens, events, el):
        if also is not None:
            also(k, vs, env, aero, rec, sens, events, el)
        o = sens.truth
        truth.append((o.t, o.position_enu, o.orientation_flu_enu, o.velocity_flu))
        if sens.gnss is not None:
            gnss.append((sens.gnss.t_measured, sens.gnss.status))
        if sens.nav is not None:
            for dst, s in ((ekf, sens.nav), (dr, sens.dead_reckoning)):
                dst.append((s.t, s.position_enu, s.orientation_flu_enu, s.velocity_flu, s.pose_covariance))
    result = run_inprocess(cfg, on_step=on_step, models=models)
    g = np.array(gnss)
    return (_series(truth, False), _series(ekf, True), _series(dr, False),
            ev.outages_from_status(g[:, 0], g[:, 1]), truth[-1][0]), result


def from_mcap(path: Path):
    """The same from a recorded run; a fix's measurement time is its header stamp."""
    rows = {k: [] for k in NAV_TOPICS}
    with AnyReader([Path(path)]) as reader:
        conns = [c for c in reader.connections if c.topic in NAV_TOPICS]
        missing = set(NAV_TOPICS) - {c.topic for c in conns}
        if missing:
            raise ValueError(f"{path}: no {', '.join(sorted(missing))} recorded (navigation off?)")
        for conn, _, raw in reader.messages(connections=conns):
            m = reader.deserialize(raw, conn.msgtype)
            if conn.topic == "/gnss/fix":
                rows[conn.topic].append((stamp_s(m.header), m.status.status))
                continue
            p, q, v = m.pose.pose.position, m.pose.pose.orientation, m.twist.twist.linear
            rows[conn.topic].append((stamp_s(m.header), (p.x, p.y, p.z), (q.w, q.x, q.y, q.z), (v.x, v.y, v.z),
                                     tuple(m.pose.covariance)))
    for k in rows:
        rows[k].sort(key=lambda r: r[0])
    g = np.array(rows["/gnss/fix"])
    truth = rows["/ground_truth/odom"]
    return (_series(truth, False), _series(rows["/nav/odom"], True), _series(rows["/nav/dead_reckoning"], False),
            ev.outages_from_status(g[:, 0], g[:, 1]), truth[-1][0])


def evaluate(truth, ekf, dr, outages, flight_end, out_dir: Path, title: str):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    e_ekf, e_dr = ev.errors(truth, ekf), ev.errors(truth, dr)
    rows = ev.summarize(e_ekf, e_dr, outages, flight_end)
    rows["figures"] = [str(ev.plot(e_ekf, e_dr, outages, out_dir / "navigation_errors.png", title)),
                       str(ev.plot(e_ekf, e_dr, outages, out_dir / "navigation_errors_ascent.png",
                                   f"{title}, first 40 s", t_max=40.0))]
    (out_dir / "navigation.json").write_text(json.dumps(rows, indent=2))
    return rows
