"""The batch runner's hot path in two libraries: numpy over a batch axis, and the numba-compiled kernels.

    python bench/bench_hot_path.py [--sizes 1 16 256 4096] [--steps 200]

The hot path is one exchange step of the coefficient-hold scheme: two RK4 sub-steps, each four
evaluations of the equations of motion with the held aerodynamic coefficients, parachute,
thrust, mass properties and J2 gravitation (the part that costs ~90 % of a flight). Both
versions start from the same N states (the nominal state 1 s after ignition, perturbed) and
the same coefficient set, and must agree to 1e-12; the figure is the wall time per flight and
exchange step, best of 3. numpy: every operation on arrays of N flights. numba: the project's
own kernels (rocket_core.jit, the code the batch runner flies) looped over the N flights.
Results: bench/results/hot_path.json.
"""
from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "ros2_ws" / "src" / "rocket_bringup" / "config" / "ad_astra_ii.yaml"


# ---------------------------------------------------------------- numpy, batch axis first
def np_quat_to_dcm(q):
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    return np.stack([np.stack([w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
                     np.stack([2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)], -1),
                     np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z], -1)], 1)


def np_derivative(t, y, p):
    """The coefficient-hold right-hand side for N states y (N x 13)."""
    from rocket_core.earth import WGS84_GM, WGS84_J2
    from rocket_core.frames import WGS84_A
    c = np_quat_to_dcm(y[:, 6:10])
    mp = np.interp(max(t, 0.0), p["prop_t"], p["prop_m"])
    m0, mx0, mxx0, ixx0, iyy0, mx, ro, rho_a, gl = p["mass"]
    mass = m0 + mp
    xc = (mx0 + mp * mx) / mass
    ri2 = max(ro * ro - mp / rho_a, 0.0)
    ixx = ixx0 + 0.5 * mp * (ro * ro + ri2)
    iyy = iyy0 + mp * (3 * (ro * ro + ri2) + gl * gl) / 12 + mxx0 + mp * mx * mx - mass * xc * xc
    va = np.einsum("nji,nj->ni", c, y[:, 3:6] - p["wind"])
    speed = np.sqrt((va * va).sum(1))
    alpha = np.arctan2(va[:, 2], va[:, 0])
    beta = np.arcsin(np.clip(va[:, 1] / speed, -1, 1))
    k = p
    da, db = alpha - k["alpha"], beta - k["beta"]
    qs = 0.5 * k["rho"] * speed * speed * k["s_ref"]
    kk = k["d_ref"] / (2 * speed)
    ca = k["ca"] + k["dca_da"] * da + k["dca_db"] * db
    cn = k["cn"] + k["dcn"] * da
    cy = k["cy"] + k["dcy"] * db
    cm = k["cm"] + k["dcm"] * da + k["cmq"] * y[:, 11] * kk
    cnw = k["cnw"] + k["dcnw"] * db + k["cnr"] * y[:, 12] * kk
    cl = k["cl_roll"] + k["clp"] * y[:, 10] * kk
    f = np.stack([-qs * ca, qs * cy, -qs * cn], 1)
    mo = np.stack([qs * k["d_ref"] * cl, qs * k["d_ref"] * cm, qs * k["d_ref"] * cnw], 1)
    thr = np.interp(t, p["thrust_t"], p["thrust_f"], left=0.0, right=0.0)
    f[:, 0] += thr
    r = y[:, 0:3]
    r2 = (r * r).sum(1)
    kg = -WGS84_GM / (r2 * np.sqrt(r2))
    cj = 1.5 * WGS84_J2 * WGS84_A ** 2 / r2
    zz = 5 * r[:, 2] ** 2 / r2
    g = np.stack([kg * r[:, 0] * (1 + cj * (1 - zz)), kg * r[:, 1] * (1 + cj * (1 - zz)),
                  kg * r[:, 2] * (1 + cj * (3 - zz))], 1)
    w = p["omega"]
    a = np.einsum("nij,nj->ni", c, f) / mass + g
    a[:, 0] += 2 * w * y[:, 4] + w * w * r[:, 0]
    a[:, 1] += -2 * w * y[:, 3] + w * w * r[:, 1]
    pe = y[:, 10] - c[:, 2, 0] * w
    qe = y[:, 11] - c[:, 2, 1] * w
    re = y[:, 12] - c[:, 2, 2] * w
    qw, qx, qy, qz = y[:, 6], y[:, 7], y[:, 8], y[:, 9]
    dq = 0.5 * np.stack([-qx * pe - qy * qe - qz * re, qw * pe + qy * re - qz * qe, qw * qe - qx * re + qz * pe,
                         qw * re + qx * qe - qy * pe], 1)
    dw = np.stack([mo[:, 0] / ixx, (mo[:, 1] - (ixx - iyy) * y[:, 12] * y[:, 10]) / iyy,
                   (mo[:, 2] - (iyy - ixx) * y[:, 10] * y[:, 11]) / iyy], 1)
    return np.concatenate([y[:, 3:6], a, dq, dw], 1)


def np_exchange_step(t, y, p, dt, n_sub):
    h = dt / n_sub
    for i in range(n_sub):
        ti = t + i * h
        k1 = np_derivative(ti, y, p)
        k2 = np_derivative(ti + 0.5 * h, y + 0.5 * h * k1, p)
        k3 = np_derivative(ti + 0.5 * h, y + 0.5 * h * k2, p)
        k4 = np_derivative(ti + h, y + h * k3, p)
        y = y + h / 6 * (k1 + k4) + h / 3 * (k2 + k3)
        y[:, 6:10] /= np.sqrt((y[:, 6:10] ** 2).sum(1))[:, None]
    return y


# ---------------------------------------------------------------- numba, the project's kernels
def numba_exchange_step():
    import numba
    from rocket_bringup.batch.flight import stage_derivative
    from rocket_core.jit import compiled
    from rocket_dynamics.rigid_body import rk4_combine, rk4_stage
    sd, stage, combine = compiled(stage_derivative), compiled(rk4_stage), compiled(rk4_combine)

    @numba.njit(cache=False)
    def step(t, ys, c, chute, rho, wind, zero, tt, tf, pt, pm, mk, td, nz, om, dt, n_sub, r0, ax, out):
        h = dt / n_sub
        for j in range(ys.shape[0]):
            y = (ys[j, 0], ys[j, 1], ys[j, 2], ys[j, 3], ys[j, 4], ys[j, 5], ys[j, 6], ys[j, 7], ys[j, 8], ys[j, 9],
                 ys[j, 10], ys[j, 11], ys[j, 12])
            for i in range(n_sub):
                ti = t + i * h
                k1, _ = sd(ti, y, c, chute, rho, wind, zero, zero, zero, tt, tf, pt, pm, mk, 1.0, td, nz, om, False,
                           False, r0, ax)
                k2, _ = sd(ti + 0.5 * h, stage(y, k1, 0.5 * h), c, chute, rho, wind, zero, zero, zero, tt, tf, pt,
                           pm, mk, 1.0, td, nz, om, False, False, r0, ax)
                k3, _ = sd(ti + 0.5 * h, stage(y, k2, 0.5 * h), c, chute, rho, wind, zero, zero, zero, tt, tf, pt,
                           pm, mk, 1.0, td, nz, om, False, False, r0, ax)
                k4, _ = sd(ti + h, stage(y, k3, h), c, chute, rho, wind, zero, zero, zero, tt, tf, pt, pm, mk, 1.0,
                           td, nz, om, False, False, r0, ax)
                y = combine(y, k1, k2, k3, k4, h)
            for i in range(13):
                out[j, i] = y[i]
    return step


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[1, 16, 256, 4096])
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "hot_path.json")
    args = ap.parse_args()
    from rocket_bringup.inprocess import Models, run_inprocess
    from rocket_core.config import load_config
    from rocket_core.loadmodel import ParachuteLoad
    from rocket_core.frames import rotate
    cfg = load_config(CONFIG)
    cfg1 = cfg.model_copy(update={"mission": cfg.mission.model_copy(update={"max_time_s": 1.0})})
    m = Models(cfg1)
    seen = {}
    run_inprocess(cfg1, models=m, sensors=False,
                  on_step=lambda k, vs, env, aero, rec, *r: seen.update(vs=vs, env=env, aero=aero))
    vs, env, c = seen["vs"], seen["env"], seen["aero"].coefficients
    dyn = m.dynamics
    y1 = np.array(vs.position_ecef + vs.velocity_ecef + vs.q_body_to_ecef + vs.omega_body)
    mot = dyn.motor
    lat, lon = math.radians(vs.latitude_deg), math.radians(vs.longitude_deg)
    from rocket_core.frames import dcm_ned_to_ecef
    wind = rotate(dcm_ned_to_ecef(lat, lon), env.wind_ned)
    p = {"prop_t": np.array(mot.propellant_time_s), "prop_m": np.array(mot.propellant_kg),
         "thrust_t": np.array(mot.time_s), "thrust_f": np.array(mot.thrust_n), "mass": dyn.mass.kernel_params(),
         "wind": np.array(wind), "omega": dyn.earth.omega, "rho": env.density, "s_ref": c.s_ref, "d_ref": c.d_ref,
         "alpha": c.alpha, "beta": c.beta, "ca": c.ca, "dca_da": c.dca_dalpha, "dca_db": c.dca_dbeta, "cn": c.cn,
         "dcn": c.dcn_dalpha, "cy": c.cy, "dcy": c.dcy_dbeta, "cm": c.cm, "dcm": c.dcm_dalpha, "cnw": c.cn_yaw,
         "dcnw": c.dcn_yaw_dbeta, "cmq": c.cmq, "cnr": c.cnr, "clp": c.clp, "cl_roll": c.cl_roll}
    nb = numba_exchange_step()
    t0 = vs.t
    rng = np.random.default_rng(0)
    res = {"command": f"python bench/bench_hot_path.py --sizes {' '.join(map(str, args.sizes))} --steps {args.steps}",
           "date": time.strftime("%Y-%m-%d"), "per_flight_step_us": {}}
    chute = ParachuteLoad(0.0, 0.0, 0.0, 0.0)
    common = (c, chute, env.density, tuple(wind), (0.0, 0.0, 0.0), np.array(mot.time_s), np.array(mot.thrust_n),
              np.array(mot.propellant_time_s), np.array(mot.propellant_kg), np.array(dyn.mass.kernel_params()),
              dyn.thrust_dir, dyn.nozzle_x, dyn.earth.omega, dyn.dt, dyn.n_sub, dyn.rail.r0, dyn.rail.axis)
    out = np.empty((1, 13))
    nb(t0, y1[None, :], *common, out)                           # compile
    for n in args.sizes:
        ys = np.repeat(y1[None, :], n, 0)
        ys[:, 3:6] += rng.normal(0, 0.5, (n, 3))
        out = np.empty_like(ys)
        steps = max(2, args.steps if n <= 256 else args.steps // 10)
        best = {"numpy": math.inf, "numba": math.inf}
        for _ in range(3):
            y = ys.copy()
            t = time.perf_counter()
            for k in range(steps):
                y = np_exchange_step(t0 + k * dyn.dt, y, p, dyn.dt, dyn.n_sub)
            best["numpy"] = min(best["numpy"], (time.perf_counter() - t) / (steps * n) * 1e6)
            y_np = y
            y = ys.copy()
            t = time.perf_counter()
            for k in range(steps):
                nb(t0 + k * dyn.dt, y, *common, out)
                y, out = out, y
            best["numba"] = min(best["numba"], (time.perf_counter() - t) / (steps * n) * 1e6)
        err = float(np.max(np.abs(y_np - y) / np.maximum(np.abs(y), 1e-3)))
        res["per_flight_step_us"][str(n)] = {**best, "max_rel_difference": err, "steps": steps}
        print(f"N = {n:5d}: numpy {best['numpy']:9.2f} us, numba {best['numba']:7.3f} us per flight-step "
              f"(difference {err:.1e})")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
