"""The structural and aeroelastic report: `rocket-twin structure` (issue 5's figures).

Mesh convergence, the modes beside the paper's Table 13, the SVD basis against the exact
modes across the burn (Section 3.8.3), model updating, and the nominal flight's nose-tip
deflection against Mach (Figure 40) with and without the aeroelastic feedback. Writes PNG
figures and ``structure_report.json`` to the output folder and returns the figures.
"""
from __future__ import annotations

import json
import math
import time
from pathlib import Path

import numpy as np

from rocket_aero.modal import TimeVaryingModes
from rocket_aero.model_update import describe, fit, frequencies
from rocket_aero.structure import VehicleStructure
from rocket_core.config_tools import with_fields
from rocket_core.results import summarize

PAPER_TABLE13_MEDIUM_HZ = (11.952, 14.946, 41.452, 43.605, 55.274)
PAPER_TABLE9_PAYLOAD_IYY = 176.0418431
MESH_SIZES_M = (0.30, 0.15, 0.075, 0.03, 0.01482, 0.01)


def paired(freqs):
    """A beam's one-plane bending frequencies in the paper's mode order: each bending mode twice
    (x-z and x-y planes), so five modes are b1, b1, b2, b2, b3."""
    return [freqs[0], freqs[0], freqs[1], freqs[1], freqs[2]]


def mesh_convergence(cfg, mm):
    p0 = mm.motor.propellant_mass_kg
    rows = []
    for size in MESH_SIZES_M:
        t0 = time.perf_counter()
        st = VehicleStructure.from_config(cfg, mm, element_size=size)
        f, _ = st.modes(p0, 5)
        rows.append(dict(element_size_mm=1000 * size, elements=len(st.beam.nodes) - 1, dofs=st.beam.ndof,
                         frequencies_hz=[round(float(v), 4) for v in f],
                         seconds=round(time.perf_counter() - t0, 3)))
    ref = rows[-1]["frequencies_hz"]
    for r in rows:
        r["relative_to_finest"] = [round(a / b, 5) for a, b in zip(r["frequencies_hz"], ref)]
    return rows


def table13(cfg, mm):
    p0 = mm.motor.propellant_mass_kg
    out = {}
    for label, over in (("payload inertia from its dimensions", None),
                        ("payload inertia as printed (176.04 kg m^2)", {"payload": PAPER_TABLE9_PAYLOAD_IYY})):
        st = VehicleStructure.from_config(cfg, mm, rotary_overrides=over)
        full, _ = st.modes(p0, 3)
        burn, _ = st.modes(0.0, 3)
        payload = next(p for p in st.point_masses if p.name == "payload")
        out[label] = dict(payload_iyy_kgm2=payload.rotary,
                          fully_fuelled_hz=[round(float(v), 3) for v in paired(full)],
                          burnout_hz=[round(float(v), 3) for v in paired(burn)])
    out["paper_table13_medium_hz"] = list(PAPER_TABLE13_MEDIUM_HZ)
    return out


def svd_study(cfg, mm, out_dir, plt):
    sc = cfg.structure
    st = VehicleStructure.from_config(cfg, mm)
    p0 = mm.motor.propellant_mass_kg
    tv = TimeVaryingModes(st, sc.modes, sc.basis_size, np.linspace(p0, 0.0, sc.snapshots))
    masses = np.linspace(p0, 0.0, 41)
    rows = tv.compare_exact(masses)
    motor = mm.motor
    times = np.interp(-masses, [-v for v in motor.propellant_kg], motor.propellant_time_s)
    corr = np.array([r["corr_svd_exact"] for r in rows])
    err = np.array([r["freq_error"] for r in rows])
    full = np.array([r["corr_with_full"] for r in rows])
    fex = np.array([r["freq_exact_hz"] for r in rows])
    ftv = np.array([r["freq_svd_hz"] for r in rows])
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    for i in range(sc.modes):
        ax[0].plot(times, fex[:, i], label=f"mode {i + 1} exact")
        ax[0].plot(times, ftv[:, i], "k.", ms=3)
        ax[1].plot(times, full[:, i], label=f"mode {i + 1}")
        ax[2].plot(times, corr[:, i], label=f"mode {i + 1}")
    ax[0].set(xlabel="burn time [s]", ylabel="frequency [Hz]", title="elastic frequencies (dots: SVD basis)")
    ax[1].set(xlabel="burn time [s]", ylabel="correlation R [-]", title="eq. 52: exact mode vs fully fuelled")
    ax[2].set(xlabel="burn time [s]", ylabel="correlation [-]", title="SVD basis vs exact mode")
    ax[2].ticklabel_format(useOffset=False)
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    path = out_dir / "modes_across_burn.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    sweep = []
    for nb in sorted({sc.modes, sc.modes + 1, sc.modes + 2, 2 * sc.modes, sc.basis_size}):
        t2 = TimeVaryingModes(st, sc.modes, nb, np.linspace(p0, 0.0, sc.snapshots)).compare_exact(masses)
        sweep.append(dict(basis_size=nb, min_correlation=min(min(r["corr_svd_exact"]) for r in t2),
                          max_frequency_error=max(max(r["freq_error"]) for r in t2)))
    return dict(min_correlation=float(corr.min()), max_frequency_error=float(err.max()), basis_sweep=sweep,
                min_correlation_with_full_mass=float(full.min()), basis_vectors=int(tv.basis.shape[1]),
                singular_values=[round(float(v), 5) for v in tv.singular_values[:sc.basis_size + 2]],
                paper=dict(min_correlation=0.97, max_frequency_error=0.026), figure=str(path))


def updating(cfg, mm):
    joints = [{"position_from_nose_m": cfg.vehicle.nose.length_m, "stiffness_nm_per_rad": 1e9},
              {"position_from_nose_m": cfg.vehicle.nose.length_m + cfg.vehicle.body.length_m,
               "stiffness_nm_per_rad": 1e9}]
    cj = with_fields(cfg, "structure", joints=joints)
    truth = {"joint_stiffness": 3.0e4}
    rt = fit(cj, mm, frequencies(cj, mm, truth, 2), ["joint_stiffness"], start={"joint_stiffness": 1e7})
    paper_joint = fit(cj, mm, [PAPER_TABLE13_MEDIUM_HZ[0]], ["joint_stiffness"])
    paper_modulus = fit(cfg, mm, [PAPER_TABLE13_MEDIUM_HZ[0]], ["modulus_scale"])
    # the paper's first two distinct bending modes (its modes 1 and 3; 2 and 4 are their other planes)
    paper_two = fit(cj, mm, [PAPER_TABLE13_MEDIUM_HZ[0], PAPER_TABLE13_MEDIUM_HZ[2]], ["joint_stiffness", "modulus_scale"])
    out = dict(joints_at_m=[j["position_from_nose_m"] for j in joints],
               round_trip=dict(true=truth, fitted=rt.values, error=abs(rt.values["joint_stiffness"] / 3.0e4 - 1)),
               paper_first_mode_joint=dict(fitted=paper_joint.values, text=describe(paper_joint)),
               paper_modes_1_and_3=dict(fitted=paper_two.values, text=describe(paper_two)),
               paper_first_mode_modulus=dict(fitted=paper_modulus.values, text=describe(paper_modulus),
                                             effective_s_glass_modulus_pa=paper_modulus.values["modulus_scale"]
                                             * cfg.vehicle.materials[cfg.vehicle.body.material].youngs_modulus_pa))
    mu = cfg.structure.model_update
    if mu is not None:
        res = fit(cfg, mm, mu.targets_hz, list(mu.parameters))
        out["configured"] = dict(fitted=res.values, text=describe(res))
    return out


def _fly(cfg, coupling, run_inprocess):
    c = with_fields(cfg, "structure", coupling=coupling)
    rows = []

    def on_step(k, vs, env, aero, rec, sens, events, el):
        rows.append((vs.t, aero.coefficients.mach, el.nose_tip_body[1], el.nose_tip_body[2],
                     aero.coefficients.alpha, vs.altitude_m, aero.dynamic_pressure, vs.x_cg, vs.mass))
    res = run_inprocess(c, on_step=on_step)
    return summarize(res), np.array(rows)


def flight_study(cfg, out_dir, plt, run_inprocess, models):
    out = {}
    runs = {}
    for label, base in (("nominal", cfg),
                        ("moderate turbulence", with_fields(cfg, "environment", turbulence={
                            **cfg.environment.turbulence.model_dump(), "enabled": True}))):
        for coupling in ("none", "one_way", "two_way"):
            s, r = _fly(base, coupling, run_inprocess)
            runs[(label, coupling)] = (s, r)
        s0, r0 = runs[(label, "none")]
        s1, r1 = runs[(label, "one_way")]
        s2, r2 = runs[(label, "two_way")]
        asc = r1[:, 0] <= s1.apogee_time_s
        mag = np.hypot(r1[:, 2], r1[:, 3])
        i = int(np.argmax(np.where(asc, mag, -1.0)))
        j = int(np.argmax(mag))
        out[label] = dict(
            max_nose_tip_deflection_ascent_m=float(mag[i]), at_t_s=float(r1[i, 0]), at_mach=float(r1[i, 1]),
            max_nose_tip_deflection_flight_m=float(mag[j]), flight_at_t_s=float(r1[j, 0]),
            apogee_m={"none": s0.apogee_m, "one_way": s1.apogee_m, "two_way": s2.apogee_m},
            max_alpha_ascent_deg={"none": s0.max_alpha_ascent_deg, "one_way": s1.max_alpha_ascent_deg,
                                  "two_way": s2.max_alpha_ascent_deg},
            two_way_vs_one_way_deflection=float(np.max(np.abs(np.hypot(r2[:, 2], r2[:, 3]) - mag)) / float(mag.max())))
    # loop gain of the two-way coupling at the nominal max-q condition
    s1, r1 = runs[("nominal", "one_way")]
    k = int(np.argmax(r1[:, 6]))
    ae = models.aeroelastic if models is not None else None
    if ae is not None and ae.enabled:
        c = models.aero.coefficients(r1[k, 1], max(abs(r1[k, 4]), math.radians(1.0)), 0.0, r1[k, 8], True,
                                     x_cg=models.dynamics.mass_at(r1[k, 0]).x_cg)
        out["two_way_loop_gain_at_max_q"] = dict(
            mach=float(r1[k, 1]), dynamic_pressure_pa=float(r1[k, 6]),
            gain=ae.loop_gain(c, r1[k, 6], r1[k, 7], ae.propellant(r1[k, 0])))
    fig, ax = plt.subplots(1, 2, figsize=(13, 4.4))
    for n, label in enumerate(("nominal", "moderate turbulence")):
        s1, r1 = runs[(label, "one_way")]
        asc = r1[:, 0] <= s1.apogee_time_s
        r = r1[asc]
        top = int(np.argmax(r[:, 1]))            # burn and climb to max Mach, then the coast down in Mach
        for part, sl, style in (("to max Mach", slice(0, top + 1), "-"), ("coast", slice(top, None), "--")):
            ax[n].plot(r[sl, 1], 1e6 * r[sl, 3], style, color="C0", lw=0.8, label=f"w (pitch plane, body z), {part}")
            ax[n].plot(r[sl, 1], 1e6 * r[sl, 2], style, color="C1", lw=0.8, label=f"v (yaw plane, body y), {part}")
        for m_ in (0.8, 1.2):
            ax[n].axvline(m_, color="grey", ls=":", lw=0.8)
        ax[n].set(xlabel="Mach number [-]", ylabel="nose-tip elastic deflection [um]",
                  title=f"{label}: nose tip, ascent (one-way coupling)")
        ax[n].grid(alpha=0.3)
        ax[n].legend(fontsize=8)
    fig.tight_layout()
    path = out_dir / "nose_tip_deflection_mach.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    out["figure"] = str(path)
    return out


def structure_report(cfg, mm, out_dir: Path, models=None, flights: bool = True) -> dict:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from .inprocess import run_inprocess
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    rep = dict(mesh_convergence=mesh_convergence(cfg, mm), table13=table13(cfg, mm),
               svd=svd_study(cfg, mm, out_dir, plt), model_updating=updating(cfg, mm))
    if flights:
        rep["flight"] = flight_study(cfg, out_dir, plt, run_inprocess, models)
    (out_dir / "structure_report.json").write_text(json.dumps(rep, indent=2, default=float))
    return rep


def format_report(rep: dict) -> str:
    lines = ["Mesh convergence (fully fuelled, first five one-plane bending frequencies, Hz):"]
    for r in rep["mesh_convergence"]:
        lines.append(f"  {r['element_size_mm']:7.2f} mm  {r['elements']:4d} elements  "
                     + "  ".join(f"{f:9.3f}" for f in r["frequencies_hz"]) + f"   ({r['seconds']} s)")
    lines.append("Paper-ordered modes (b1 x-z, b1 x-y, b2, b2, b3), Hz; paper Table 13 medium: "
                 + ", ".join(str(v) for v in rep["table13"]["paper_table13_medium_hz"]))
    for k, v in rep["table13"].items():
        if isinstance(v, dict):
            lines.append(f"  {k} (payload Iyy {v['payload_iyy_kgm2']:.4g} kg m^2): fully fuelled {v['fully_fuelled_hz']}, "
                         f"burnout {v['burnout_hz']}")
    s = rep["svd"]
    lines.append(f"SVD basis ({s['basis_vectors']} vectors) vs exact across the burn: min correlation "
                 f"{s['min_correlation']:.5f} (paper ~0.97), max frequency error {100 * s['max_frequency_error']:.3f} % "
                 f"(paper ~2.6 %); exact modes vs fully fuelled: min correlation {s['min_correlation_with_full_mass']:.4f}")
    for b in s["basis_sweep"]:
        lines.append(f"  basis of {b['basis_size']} elastic vectors: min correlation {b['min_correlation']:.5f}, "
                     f"max frequency error {100 * b['max_frequency_error']:.3f} %")
    u = rep["model_updating"]
    lines.append(f"Model updating round trip: joint stiffness 3e4 -> {u['round_trip']['fitted']['joint_stiffness']:.6g} "
                 f"N m/rad ({100 * u['round_trip']['error']:.3g} %)")
    lines.append(f"Paper's first mode by joints at {u['joints_at_m']} m: {u['paper_first_mode_joint']['text']}")
    lines.append(f"Paper's first mode by the modulus: {u['paper_first_mode_modulus']['text']}")
    lines.append(f"Paper's modes 1 and 3 by joints and modulus: {u['paper_modes_1_and_3']['text']}")
    if "configured" in u:
        lines.append(f"Configured update: {u['configured']['text']}")
    for label, f in rep.get("flight", {}).items():
        if not isinstance(f, dict) or "apogee_m" not in f:
            continue
        lines.append(f"{label}: max nose-tip deflection on the ascent {f['max_nose_tip_deflection_ascent_m']:.3e} m "
                     f"(t {f['at_t_s']:.2f} s, Mach {f['at_mach']:.3f}); whole flight {f['max_nose_tip_deflection_flight_m']:.3e} m "
                     f"(t {f['flight_at_t_s']:.2f} s); apogee none/one-way/two-way "
                     + " / ".join(f"{v:.3f}" for v in f["apogee_m"].values()) + " m; max alpha ascent "
                     + " / ".join(f"{v:.4f}" for v in f["max_alpha_ascent_deg"].values()) + " deg")
    g = rep.get("flight", {}).get("two_way_loop_gain_at_max_q")
    if g:
        lines.append(f"Two-way loop gain at max q (Mach {g['mach']:.3f}, {g['dynamic_pressure_pa'] / 1e3:.1f} kPa): {g['gain']:.3e}")
    return "\n".join(lines)
