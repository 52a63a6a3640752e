"""Errors of navigation solutions against the ground truth (ROS-free; arrays in, table and plots out).

Inputs are time series in the ground truth's frames (map = launch-site ENU, base_link FLU):
positions, orientations [w, x, y, z] and body velocities. Velocity errors are compared in
ENU (each solution's velocity rotated by its own attitude), attitude errors as the rotation
angle between the estimated and the true body axes. NEES: the position error's
e^T P^-1 e against the chi-square 95 % interval for 3 degrees of freedom.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocket_core import frames

CHI2_3DOF_95 = (0.2158, 9.3484)     # chi-square 2.5 % and 97.5 % points, 3 degrees of freedom


def quat_to_dcm(q):
    return np.array(frames.quat_to_dcm(q))


@dataclass
class Series:
    """One solution (or the truth) sampled at times t."""

    t: np.ndarray
    position: np.ndarray            # (n, 3) ENU
    orientation: np.ndarray         # (n, 4) [w, x, y, z] FLU -> ENU
    velocity_body: np.ndarray       # (n, 3) FLU
    position_cov: np.ndarray = None  # (n, 3, 3) ENU, or None
    attitude_cov: np.ndarray = None  # (n, 3, 3) rotation about the ENU axes [rad^2], or None

    def velocity_enu(self):
        return np.array([quat_to_dcm(q) @ v for q, v in zip(self.orientation, self.velocity_body)])


def _match(truth: Series, est: Series):
    """Indices of the truth samples at the estimate's times (same sim-time stamps)."""
    idx = np.searchsorted(truth.t, est.t - 1e-9)
    idx = np.clip(idx, 0, len(truth.t) - 1)
    ok = np.abs(truth.t[idx] - est.t) < 1e-6
    return idx, ok


def errors(truth: Series, est: Series):
    """dict of arrays: t, position error (n, 3) and norm, velocity error norm, attitude error [deg], NEES."""
    idx, ok = _match(truth, est)
    t = est.t[ok]
    i = idx[ok]
    dp = est.position[ok] - truth.position[i]
    dv = est.velocity_enu()[ok] - truth.velocity_enu()[i]
    att = np.array([math.degrees(math.acos(max(-1.0, min(1.0, (np.trace(quat_to_dcm(a) @ quat_to_dcm(b).T) - 1) / 2))))
                    for a, b in zip(est.orientation[ok], truth.orientation[i])])
    out = dict(t=t, dp=dp, pos=np.linalg.norm(dp, axis=1), vel=np.linalg.norm(dv, axis=1), att=att)
    if est.position_cov is not None:
        cov = est.position_cov[ok]
        out["nees"] = np.array([e @ np.linalg.solve(c, e) for e, c in zip(dp, cov)])
        out["sigma"] = np.sqrt(np.trace(cov, axis1=1, axis2=2))
    if est.attitude_cov is not None:
        # the small rotation taking the truth to the estimate, about the ENU axes (the covariance's axes, as
        # nav_msgs/Odometry's pose covariance is in the parent frame): the skew part of C_est C_true^T
        d = np.array([quat_to_dcm(a) @ quat_to_dcm(b).T for a, b in zip(est.orientation[ok], truth.orientation[i])])
        th = 0.5 * np.stack([d[:, 2, 1] - d[:, 1, 2], d[:, 0, 2] - d[:, 2, 0], d[:, 1, 0] - d[:, 0, 1]], axis=1)
        out["attitude_nees"] = np.array([e @ np.linalg.solve(c, e) for e, c in zip(th, est.attitude_cov[ok])])
    return out


def outages_from_status(t, status):
    """[start, end] intervals where the GNSS status says no fix (end: the first fix again, or None)."""
    out, start = [], None
    for ti, s in zip(t, status):
        if s < 0 and start is None:
            start = ti
        elif s >= 0 and start is not None:
            out.append([start, ti])
            start = None
    if start is not None:
        out.append([start, None])
    return out


def summarize(err_ekf, err_dr, outages, flight_end=None):
    """The evaluation table: errors over the flight and at the end of each outage."""
    def at(e, t):
        k = int(np.argmin(np.abs(e["t"] - t)))
        return float(e["pos"][k])

    rows = {}
    for name, e in (("ekf", err_ekf), ("dead_reckoning", err_dr)):
        r = dict(rms_position_m=float(np.sqrt(np.mean(e["pos"] ** 2))), max_position_m=float(e["pos"].max()),
                 rms_velocity_mps=float(np.sqrt(np.mean(e["vel"] ** 2))), max_velocity_mps=float(e["vel"].max()),
                 rms_attitude_deg=float(np.sqrt(np.mean(e["att"] ** 2))), max_attitude_deg=float(e["att"].max()),
                 final_position_m=float(e["pos"][-1]))
        lo, hi = CHI2_3DOF_95
        if "nees" in e:
            r["nees_fraction_in_95"] = float(np.mean((e["nees"] > lo) & (e["nees"] < hi)))
        if "attitude_nees" in e:
            r["attitude_nees_fraction_in_95"] = float(np.mean((e["attitude_nees"] > lo) & (e["attitude_nees"] < hi)))
        rows[name] = r
    ends = []
    for start, end in outages:
        t_end = end if end is not None else (flight_end if flight_end is not None else err_ekf["t"][-1])
        ends.append(dict(start_s=start, end_s=t_end, ekf_position_m=at(err_ekf, t_end),
                         dead_reckoning_position_m=at(err_dr, t_end),
                         ratio=at(err_dr, t_end) / max(at(err_ekf, t_end), 1e-9)))
    rows["outages"] = ends
    return rows


def format_table(rows) -> str:
    lines = ["| solution | RMS / max position [m] | RMS / max velocity [m/s] | RMS / max attitude [deg] | NEES in 95 %: "
             "position / attitude |", "| --- | --- | --- | --- | --- |"]
    for name in ("ekf", "dead_reckoning"):
        r = rows[name]
        nees = (f"{100 * r['nees_fraction_in_95']:.1f} % / {100 * r['attitude_nees_fraction_in_95']:.1f} %"
                if "nees_fraction_in_95" in r else "-")
        lines.append(f"| {name} | {r['rms_position_m']:.3g} / {r['max_position_m']:.3g} | "
                     f"{r['rms_velocity_mps']:.3g} / {r['max_velocity_mps']:.3g} | "
                     f"{r['rms_attitude_deg']:.3g} / {r['max_attitude_deg']:.3g} | {nees} |")
    for o in rows["outages"]:
        lines.append(f"GNSS outage {o['start_s']:.2f} s to {o['end_s']:.2f} s: position error at its end "
                     f"{o['ekf_position_m']:.3g} m (EKF) against {o['dead_reckoning_position_m']:.3g} m "
                     f"(dead reckoning), {o['ratio']:.1f} x smaller")
    return "\n".join(lines)


def plot(err_ekf, err_dr, outages, path, title="", t_max=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(3, 1, figsize=(10, 9), sharex=True)
    for e, label in ((err_ekf, "EKF (model-aided)"), (err_dr, "IMU-only dead reckoning")):
        sel = e["t"] <= (t_max if t_max is not None else e["t"][-1])
        ax[0].semilogy(e["t"][sel], np.maximum(e["pos"][sel], 1e-4), label=label)
        ax[1].semilogy(e["t"][sel], np.maximum(e["vel"][sel], 1e-5), label=label)
        ax[2].plot(e["t"][sel], e["att"][sel], label=label)
    if "sigma" in err_ekf:
        sel = err_ekf["t"] <= (t_max if t_max is not None else err_ekf["t"][-1])
        ax[0].semilogy(err_ekf["t"][sel], err_ekf["sigma"][sel], "k:", lw=0.8, label="EKF 1-sigma (position)")
    for a in ax:
        for start, end in outages:
            a.axvspan(start, end if end is not None else a.get_xlim()[1], color="red", alpha=0.12)
        a.grid(alpha=0.3, which="both")
    ax[0].set(ylabel="position error [m]", title=f"{title} (shaded: GNSS outage)")
    ax[1].set(ylabel="velocity error [m/s]")
    ax[2].set(ylabel="attitude error [deg]", xlabel="time [s]")
    ax[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
