"""The database's figure set (PNG): the paper's Figs 12, 13 and 15 to 20, CP travel and static margin.

Everything is read from the database through the runtime lookup, so the figures show what
the flight uses.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .database import CoefficientLookup

INCIDENCES_DEG = (0.0, 1.2, 2.4, 4.0)


def _mach_grid(db):
    m = np.asarray(db.tables["cn"].axes["mach"], dtype=float)
    return np.linspace(max(m[0], 0.05), m[-1], 300)


def cp_and_margin(db, mach, mass, alpha=math.radians(1.0)):
    """(x_cp [m from the nose], static margin [calibres]) from cn and cm at (Mach, mass)."""
    lk = CoefficientLookup(db)
    cn = lk.incidence_coefficient("cn", mach, alpha).value
    cm = lk.incidence_coefficient("cm", mach, alpha, mass).value
    masses, cgs = db.cg_by_mass
    x_cg = float(np.interp(mass, masses, cgs))
    x_cp = x_cg - cm / cn * db.d_ref
    return x_cp, (x_cp - x_cg) / db.d_ref


def plot_database(db, out_dir: Path, title: str = "", burn=None) -> list:
    """Write the figure set into out_dir; `burn` = (times [s], masses [kg]) for the margin against time."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    lk = CoefficientLookup(db)
    mach = _mach_grid(db)
    masses = db.tables["cm"].axes["mass"]
    m_full, m_dry = float(masses[-1]), float(masses[0])
    paths = []

    def save(fig, name):
        fig.tight_layout()
        p = out / name
        fig.savefig(p, dpi=110)
        plt.close(fig)
        paths.append(p)

    a24 = math.radians(2.4)
    cn = np.array([lk.incidence_coefficient("cn", m, a24).value for m in mach])
    ca = np.array([lk.incidence_coefficient("ca_off", m, a24).value for m in mach])
    ca_on = np.array([lk.incidence_coefficient("ca_on", m, a24).value for m in mach])
    cl = cn * math.cos(a24) - ca * math.sin(a24)
    cd = ca * math.cos(a24) + cn * math.sin(a24)
    cd_on = ca_on * math.cos(a24) + cn * math.sin(a24)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(mach, cl)
    ax.set_xlabel("Mach number [-]")
    ax.set_ylabel("lift coefficient C_L [-]")
    ax.set_title(f"{title} C_L against Mach at 2.4 deg (paper Fig. 12)")
    ax.grid(alpha=0.3)
    save(fig, "fig12_cl_mach.png")
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(mach, cd, label="motor off")
    ax.plot(mach, cd_on, label="motor thrusting")
    ax.set_xlabel("Mach number [-]")
    ax.set_ylabel("drag coefficient C_D [-]")
    ax.set_title(f"{title} C_D against Mach at 2.4 deg (paper Fig. 13)")
    ax.legend()
    ax.grid(alpha=0.3)
    save(fig, "fig13_cd_mach.png")
    families = (("ca_off", None, "axial force C_A (alpha) [-]", "fig15_ca_alpha.png", "alpha"),
                ("ca_off", None, "axial force C_A (beta) [-]", "fig16_ca_beta.png", "beta"),
                ("cy", None, "side force C_Y [-]", "fig17_cy_beta.png", "beta"),
                ("cn", None, "normal force C_N [-]", "fig18_cn_alpha.png", "alpha"),
                ("cn_yaw", m_full, "yawing moment C_n about the CG, lift-off mass [-]", "fig19_cn_beta.png", "beta"),
                ("cm", m_full, "pitching moment C_m about the CG, lift-off mass [-]", "fig20_cm_alpha.png", "alpha"))
    for name, mass, label, fname, inc in families:
        fig, ax = plt.subplots(figsize=(7, 4))
        for d in INCIDENCES_DEG:
            y = [lk.incidence_coefficient(name, m, math.radians(d), mass or 0.0).value for m in mach]
            ax.plot(mach, y, label=f"{inc} = {d:g} deg")
        ax.set_xlabel("Mach number [-]")
        ax.set_ylabel(label)
        ax.set_title(f"{title} {name} against Mach and {inc}")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        save(fig, fname)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for mass, lab in ((m_full, "lift-off"), (m_dry, "burnout")):
        xs = [cp_and_margin(db, m, mass) for m in mach]
        ax[0].plot(mach, [x[0] for x in xs], label=f"CP, {lab} ({mass:.2f} kg)")
        ax[1].plot(mach, [x[1] for x in xs], label=lab)
    for mass, lab in ((m_full, "CG lift-off"), (m_dry, "CG burnout")):
        ax[0].axhline(float(np.interp(mass, *db.cg_by_mass)), ls="--", lw=0.8, label=lab)
    ax[0].set_xlabel("Mach number [-]")
    ax[0].set_ylabel("position from the nose [m]")
    ax[0].legend(fontsize=8)
    ax[1].set_xlabel("Mach number [-]")
    ax[1].set_ylabel("static margin [calibres]")
    ax[1].legend(fontsize=8)
    for a in ax:
        a.grid(alpha=0.3)
    ax[0].set_title(f"{title} CP travel")
    ax[1].set_title("static margin (x_cp - x_cg) / d")
    save(fig, "cp_static_margin_mach.png")
    if burn is not None:
        times, mass_t, mach_t = burn
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(times, [cp_and_margin(db, m, w)[1] for m, w in zip(mach_t, mass_t)])
        ax.set_xlabel("time since ignition [s]")
        ax.set_ylabel("static margin [calibres]")
        ax.set_title(f"{title} static margin along the nominal burn")
        ax.grid(alpha=0.3)
        save(fig, "static_margin_burn.png")
    return paths
