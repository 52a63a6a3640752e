"""Outputs of a Monte Carlo run, in one folder.

* ``flights.csv`` and ``flights.parquet``: one row per flight, every drawn input, the
  results (``flight.RESULTS``), the touchdown's local east / north / range from the site
  and the status with its reason;
* ``touchdown.png``: touchdown points on a local east/north grid [m] with the 1, 2 and 3
  sigma ellipses of their covariance; ``touchdown.geojson`` and ``touchdown.kml``: the
  points and the ellipses on the map;
* ``apogee_range_histograms.png``; ``convergence.png``: running mean and standard deviation
  of apogee and range against the number of flights;
* ``summary.json`` and ``summary.txt`` (printed): statistics like the single-run summary.

Ellipses: for the sample mean mu and covariance C of (east, north), the k-sigma ellipse is
{x : (x - mu)^T C^-1 (x - mu) = k^2}; a 2-D Gaussian puts 1 - exp(-k^2 / 2) of its points
inside (39.3 %, 86.5 %, 98.9 %).
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from .engine import MonteCarloRun, touchdown_en
from .flight import STATUS

SIGMAS = (1, 2, 3)


def local_en(run: MonteCarloRun, cfg) -> tuple:
    """(east, north) [m] of each touchdown from the launch site (local ENU, WGS-84)."""
    return touchdown_en(run.results, cfg)


def ellipse(mean, cov, k: float, n: int = 181) -> np.ndarray:
    """Points (n x 2) of the k-sigma ellipse of a 2-D covariance."""
    vals, vecs = np.linalg.eigh(np.asarray(cov, float))
    th = np.linspace(0.0, 2.0 * math.pi, n)
    circle = np.stack([np.cos(th), np.sin(th)])
    return (np.asarray(mean, float)[:, None] + k * vecs @ (np.sqrt(np.maximum(vals, 0.0))[:, None] * circle)).T


def inside(points, mean, cov, k: float) -> np.ndarray:
    """Mask of the points inside the k-sigma ellipse (Mahalanobis distance <= k)."""
    d = np.asarray(points, float) - np.asarray(mean, float)
    m2 = np.einsum("ij,jk,ik->i", d, np.linalg.inv(cov), d)
    return m2 <= k * k


def ellipse_axes(cov) -> tuple:
    """(semi-major [m], semi-minor [m], bearing of the major axis [deg clockwise from north]) at 1 sigma."""
    vals, vecs = np.linalg.eigh(np.asarray(cov, float))
    major = vecs[:, 1]
    bearing = math.degrees(math.atan2(major[0], major[1])) % 180.0
    return math.sqrt(max(vals[1], 0.0)), math.sqrt(max(vals[0], 0.0)), bearing


def flight_table(run: MonteCarloRun, cfg) -> dict:
    """The per-flight table as named columns."""
    e, n = local_en(run, cfg)
    cols = {"flight": np.arange(run.n)}
    cols.update({f"input_{k}": np.asarray(v) for k, v in run.inputs.items()})
    cols.update({k: np.asarray(v) for k, v in run.results.items()})
    cols["touchdown_east_m"], cols["touchdown_north_m"] = e, n
    cols["touchdown_range_m"] = np.hypot(e, n)
    cols["status_reason"] = np.array([STATUS[int(s)] for s in run.results["status"]])
    return cols


def statistics(run: MonteCarloRun, cfg) -> dict:
    """Summary statistics over the flights that landed (status ok)."""
    r = run.results
    ok = r["status"] == 0
    e, n = local_en(run, cfg)
    rng = np.hypot(e, n)
    out = {"flights": int(run.n), "flights_ok": int(ok.sum()),
           "failed": {STATUS[int(s)]: int((r["status"] == s).sum()) for s in np.unique(r["status"]) if s != 0},
           "sampler": run.sampler, "seed": run.seed, "wall_s": run.wall_s, "warm_up_s": run.warm_up_s,
           "flights_per_s": run.n / run.wall_s if run.wall_s > 0 else math.nan, "workers": run.workers,
           "cluster_start_s": run.meta.get("cluster_start_s", 0.0),
           "stopped_by_rule": run.stopped_by_rule}
    for key in ("apogee_m", "max_speed_mps", "max_mach", "max_dynamic_pressure_pa", "max_alpha_ascent_deg",
                "touchdown_time_s"):
        x = r[key][ok]
        out[key] = _stats(x)
    out["touchdown_range_m"] = _stats(rng[ok])
    if ok.sum() >= 3:
        pts = np.stack([e[ok], n[ok]], axis=1)
        mu, cov = pts.mean(axis=0), np.cov(pts.T)
        a, b, brg = ellipse_axes(cov)
        out["touchdown_mean_east_north_m"] = [float(mu[0]), float(mu[1])]
        out["touchdown_cov_en_m2"] = cov.tolist()
        out["ellipse_1sigma"] = {"semi_major_m": a, "semi_minor_m": b, "major_axis_bearing_deg": brg}
        out["inside_ellipse_fraction"] = {f"{k}sigma": float(inside(pts, mu, cov, k).mean()) for k in SIGMAS}
    return out


def _stats(x) -> dict:
    x = np.asarray(x, float)
    if len(x) == 0:
        return {"mean": None, "std": None, "min": None, "max": None, "p05": None, "p95": None}
    return {"mean": float(np.mean(x)), "std": float(np.std(x, ddof=1)) if len(x) > 1 else 0.0,
            "min": float(np.min(x)), "max": float(np.max(x)), "p05": float(np.percentile(x, 5)),
            "p95": float(np.percentile(x, 95))}


def format_statistics(s: dict, title: str = "") -> str:
    """The statistics as an aligned text table (as the single-run summary)."""
    rows = [("Flights (ok / all)", f"{s['flights_ok']} / {s['flights']}", "-")]
    for reason, k in s["failed"].items():
        rows.append((f"  failed: {reason}", f"{k}", "-"))
    for key, label, unit, scale, fmt in (
            ("apogee_m", "Apogee above site", "m", 1, "{:.1f}"), ("max_speed_mps", "Max speed", "m/s", 1, "{:.1f}"),
            ("max_mach", "Max Mach", "-", 1, "{:.3f}"), ("max_dynamic_pressure_pa", "Max dynamic pressure", "kPa",
                                                         1e-3, "{:.1f}"),
            ("max_alpha_ascent_deg", "Max angle of attack, ascent", "deg", 1, "{:.2f}"),
            ("touchdown_time_s", "Touchdown time", "s", 1, "{:.2f}"),
            ("touchdown_range_m", "Touchdown range from the site", "m", 1, "{:.1f}")):
        v = s[key]
        if v["mean"] is None:
            rows.append((label, "-", unit))
            continue
        rows.append((label, f"{fmt.format(v['mean'] * scale)} +- {fmt.format(v['std'] * scale)} "
                            f"[{fmt.format(v['p05'] * scale)}, {fmt.format(v['p95'] * scale)}]", unit))
    if "ellipse_1sigma" in s:
        el = s["ellipse_1sigma"]
        rows.append(("Touchdown 1-sigma ellipse", f"{el['semi_major_m']:.1f} x {el['semi_minor_m']:.1f} along "
                                                  f"{el['major_axis_bearing_deg']:.1f}", "m, deg"))
        f = s["inside_ellipse_fraction"]
        rows.append(("Inside 1/2/3-sigma", f"{100 * f['1sigma']:.1f} / {100 * f['2sigma']:.1f} / "
                                           f"{100 * f['3sigma']:.1f}", "%"))
    rows.append(("Sampler, seed", f"{s['sampler']}, {s['seed']}", "-"))
    rows.append(("Wall time (flights/s)", f"{s['wall_s']:.2f} ({s['flights_per_s']:.2f})", "s"))
    rows.append(("Warm-up (compile or cache)", f"{s['warm_up_s']:.2f}", "s"))
    if s.get("cluster_start_s"):
        rows.append(("Dask cluster start (workers ready)", f"{s['cluster_start_s']:.2f}", "s"))
    w0 = max(len(r[0]) for r in rows)
    w1 = max(len(r[1]) for r in rows)
    head = [title, "-" * (w0 + w1 + 8)] if title else []
    return "\n".join(head + [f"{a:<{w0}}  {b:>{w1}}  {c}" for a, b, c in rows]) + "\n" \
        "(mean +- standard deviation [5th, 95th percentile] over the flights that landed)"


def _to_lonlat(cfg, east, north):
    import pymap3d
    la = cfg.launch
    lat, lon, _ = pymap3d.enu2geodetic(east, north, 0.0, la.latitude_deg, la.longitude_deg, la.altitude_m)
    return np.asarray(lon, float), np.asarray(lat, float)


def write_geo(run: MonteCarloRun, cfg, folder: Path, stats: dict):
    """touchdown.geojson and touchdown.kml: the points and the 1, 2, 3 sigma ellipses."""
    ok = run.results["status"] == 0
    lat, lon = run.results["touchdown_latitude_deg"], run.results["touchdown_longitude_deg"]
    feats = [{"type": "Feature", "geometry": {"type": "Point", "coordinates": [float(lon[i]), float(lat[i])]},
              "properties": {"flight": int(i), "apogee_m": float(run.results["apogee_m"][i])}}
             for i in np.flatnonzero(ok)]
    rings = {}
    if "touchdown_cov_en_m2" in stats:
        mu, cov = stats["touchdown_mean_east_north_m"], stats["touchdown_cov_en_m2"]
        for k in SIGMAS:
            pts = ellipse(mu, cov, k)
            lo, la = _to_lonlat(cfg, pts[:, 0], pts[:, 1])
            rings[k] = list(zip(lo.tolist(), la.tolist()))
            feats.append({"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [rings[k]]},
                          "properties": {"sigma": k, "expected_fraction": 1.0 - math.exp(-k * k / 2.0)}})
    (folder / "touchdown.geojson").write_text(json.dumps({"type": "FeatureCollection", "features": feats}))
    marks = "".join(f"<Placemark><name>{f['properties']['flight']}</name><Point><coordinates>"
                    f"{f['geometry']['coordinates'][0]:.8f},{f['geometry']['coordinates'][1]:.8f},0</coordinates>"
                    f"</Point></Placemark>" for f in feats if f["geometry"]["type"] == "Point")
    polys = "".join(f"<Placemark><name>{k} sigma</name><Polygon><outerBoundaryIs><LinearRing><coordinates>"
                    + " ".join(f"{a:.8f},{b:.8f},0" for a, b in ring)
                    + "</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>" for k, ring in rings.items())
    (folder / "touchdown.kml").write_text('<?xml version="1.0" encoding="UTF-8"?>\n'
                                          '<kml xmlns="http://www.opengis.net/kml/2.2"><Document>'
                                          f"<name>{cfg.mission.name} touchdown</name>{marks}{polys}</Document></kml>\n")


def write_plots(run: MonteCarloRun, cfg, folder: Path, stats: dict):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = run.results["status"] == 0
    e, n = local_en(run, cfg)
    fig, ax = plt.subplots(figsize=(7, 7))
    ax.scatter(e[ok], n[ok], s=6, alpha=0.5, color="0.45", label=f"touchdown ({ok.sum()} flights)")
    ax.plot([0], [0], "k^", label="launch site")
    if "touchdown_cov_en_m2" in stats:
        for k in SIGMAS:
            pts = ellipse(stats["touchdown_mean_east_north_m"], stats["touchdown_cov_en_m2"], k)
            ax.plot(pts[:, 0], pts[:, 1], label=f"{k} sigma ({100 * (1 - math.exp(-k * k / 2)):.1f} %)")
    ax.set_xlabel("east of the launch site [m]")
    ax.set_ylabel("north of the launch site [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.4)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(f"{cfg.mission.name}: touchdown dispersion ({run.sampler}, seed {run.seed})")
    fig.savefig(folder / "touchdown.png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    fig, axs = plt.subplots(1, 2, figsize=(11, 4))
    axs[0].hist(run.results["apogee_m"][ok], bins=40)
    axs[0].set_xlabel("apogee above the site [m]")
    axs[1].hist(np.hypot(e, n)[ok], bins=40)
    axs[1].set_xlabel("touchdown range from the site [m]")
    for a in axs:
        a.set_ylabel("flights")
        a.grid(True, alpha=0.4)
    fig.savefig(folder / "apogee_range_histograms.png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    fig, axs = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for j, (x, name) in enumerate(((run.results["apogee_m"], "apogee [m]"), (np.hypot(e, n), "range [m]"))):
        x = np.where(ok, x, np.nan)
        k = np.cumsum(np.isfinite(x))
        s1 = np.nancumsum(x)
        s2 = np.nancumsum(x * x)
        with np.errstate(invalid="ignore", divide="ignore"):
            mean = s1 / k
            std = np.sqrt(np.maximum(s2 / k - mean ** 2, 0.0) * k / np.maximum(k - 1, 1))
        nn = np.arange(1, len(x) + 1)
        axs[0, j].plot(nn, mean)
        axs[0, j].fill_between(nn, mean - 1.96 * std / np.sqrt(k), mean + 1.96 * std / np.sqrt(k), alpha=0.3)
        axs[0, j].set_ylabel(f"mean {name}")
        axs[1, j].plot(nn, std)
        axs[1, j].set_ylabel(f"std {name}")
        axs[1, j].set_xlabel("flights")
        for a in axs[:, j]:
            a.grid(True, alpha=0.4)
    fig.suptitle("Convergence (band: 95 % confidence of the mean)")
    fig.savefig(folder / "convergence.png", dpi=110, bbox_inches="tight")
    plt.close(fig)


def write_outputs(run: MonteCarloRun, cfg, folder) -> dict:
    """Write every output of a run into folder; returns the statistics."""
    import pyarrow as pa
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    table = pa.table(flight_table(run, cfg))
    pq.write_table(table, folder / "flights.parquet")
    pacsv.write_csv(table, folder / "flights.csv")
    stats = statistics(run, cfg)
    stats["meta"] = run.meta
    (folder / "summary.json").write_text(json.dumps(stats, indent=2))
    text = format_statistics(stats, f"Monte Carlo: {cfg.mission.name}")
    (folder / "summary.txt").write_text(text + "\n")
    write_geo(run, cfg, folder, stats)
    write_plots(run, cfg, folder, stats)
    if run.traces:
        write_traces(run, folder)
    return stats


def write_traces(run: MonteCarloRun, folder: Path):
    """traces.parquet (one row per kept flight and step) and trajectories.png."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pyarrow as pa
    import pyarrow.parquet as pq
    from .flight import TRACE
    ids = sorted(run.traces)
    cols = {"flight": np.concatenate([np.full(len(run.traces[i]), i) for i in ids])}
    for j, name in enumerate(TRACE):
        cols[name] = np.concatenate([run.traces[i][:, j] for i in ids])
    pq.write_table(pa.table(cols), folder / "traces.parquet")
    fig, axs = plt.subplots(1, 3, figsize=(15, 4))
    for i in ids:
        tr = run.traces[i]
        axs[0].plot(tr[:, 0], tr[:, 3], lw=0.8)
        axs[1].plot(tr[:, 0], tr[:, 4], lw=0.8)
        axs[2].plot(tr[:, 0], tr[:, 7], lw=0.8)
    for a, lab in zip(axs, ("height above the site [m]", "speed [m/s]", "angle of attack [deg]")):
        a.set_xlabel("time [s]")
        a.set_ylabel(lab)
        a.grid(True, alpha=0.4)
    fig.suptitle(f"{len(ids)} kept flights (--keep-traces)")
    fig.savefig(folder / "trajectories.png", dpi=110, bbox_inches="tight")
    plt.close(fig)
