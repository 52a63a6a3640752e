"""Plots of a flight (PNG, matplotlib Agg): they read a FlightResult, nothing else."""
from __future__ import annotations

from pathlib import Path

import numpy as np


def plot_flight(res, out_dir: Path, title: str = "") -> list:
    """Write alpha_beta.png and trajectory.png into out_dir; returns the paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    t = res.t
    ev = {e.name: e.t for e in res.events}
    end = ev.get("drogue_deploy", t[-1])
    asc = (t <= end) & (t >= ev.get("rail_exit", 0.0))
    paths = []
    fig, ax = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    ax[0].plot(t[asc], np.degrees(res.alpha_rad[asc]), lw=0.7)
    ax[0].set_ylabel("angle of attack alpha [deg]")
    ax[1].plot(t[asc], np.degrees(res.beta_rad[asc]), lw=0.7, color="tab:orange")
    ax[1].set_ylabel("sideslip beta [deg]")
    ax[1].set_xlabel("time since ignition [s]")
    for a in ax:
        a.axhline(3.6, ls="--", lw=0.8, color="grey")
        a.axhline(-3.6, ls="--", lw=0.8, color="grey")
        a.grid(alpha=0.3)
    ax[0].set_title((title + ": " if title else "") + "incidence from rail exit to drogue deployment (dashed: paper's 3.6 deg)")
    fig.tight_layout()
    p = out_dir / "alpha_beta.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    paths.append(p)
    fig, ax = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    ax[0].plot(t, res.height_agl_m / 1000.0)
    ax[0].set_ylabel("height above site [km]")
    ax[1].plot(t, res.speed_mps)
    ax[1].set_ylabel("speed [m/s]")
    ax[2].plot(t, res.mach)
    ax[2].set_ylabel("Mach [-]")
    ax[2].set_xlabel("time since ignition [s]")
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    p = out_dir / "trajectory.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    paths.append(p)
    return paths
