"""The lockstep schedule of one flight over the shared model kernels, and a batch of flights.

``fly`` runs the schedule's stages in the order of ``rocket_core.schedule`` (observe,
environment, aero, recovery, advance with the co-simulation scheme ``coefficient_hold``)
by calling the same kernel functions the node graph and the in-process runner call
(``rocket_core.jit``): frames and geodesy, gravitation, the equations of motion and the
RK4 pieces, mass properties, thrust, US76 / MIL-HDBK-310, mean wind, the coefficient
lookup of eqs 24-28 with the Reynolds correction, the coefficient-hold loads, thrust,
parachutes and the event logic. Only the loop that sequences them is written here; it
runs compiled (``compiled(fly)``), each flight to its own touchdown, so a finished flight
stops costing and flight i's result never depends on the others. Gust and von Karman
turbulence are flown as the environment model flies them; the turbulence noise comes from
the flight's own numpy Generator, which numba draws from exactly as numpy does.

What a Monte Carlo flight leaves out: the virtual sensors and the navigation filter (they
do not act on the trajectory), the aeroelastic increments (their effect on the nominal
apogee is 0.012 m), soundings (refused by name) and the upper atmosphere above 86 km
(status ``ABOVE_86_KM``).

Dispersions (per-flight column of ``draws``, see ``params.DRAW_COLUMNS``) act as Table 3 says:
drag (C_A and its slopes), normal force (C_N, C_Y, their moments, slopes: the centre of
pressure kept) and thrust multiplied; the CG multiplied (the database moments moved to the
flight's CG with C_m' = C_m + C_N dx / d); launch elevation and azimuth added (in the
initial state and rail); parachute C_D multiplied; dry mass multiplied (fixed parts' sums:
dry CG kept); burn time stretched at constant impulse; ejection delay added to the drogue's
delay; the mean wind scaled, rotated and a uniform wind added; the atmosphere picked; every
turbulence sigma multiplied.
"""
from __future__ import annotations

import math

import numpy as np

from rocket_aero.model import coefficient_set, disperse_coefficients
from rocket_core.earth import gravitation
from rocket_core.frames import quat_to_dcm, rotate
from rocket_core.interp import interp_or_zero
from rocket_core.jit import kernel
from rocket_core.loadmodel import ParachuteLoad, air_velocity, incidence
from rocket_dynamics.mass import mass_properties
from rocket_dynamics.model import add_thrust, flight_events, held_coefficient_loads, observe_kinematics, on_rail
from rocket_dynamics.rigid_body import eom, rk4_combine, rk4_stage
from rocket_env.atmosphere import us76_layers
from rocket_env.gust import gust_advance, gust_value
from rocket_env.mil_hdbk_310 import mil310_at
from rocket_env.turbulence import von_karman_step
from rocket_env.wind import from_direction_to_ned, wind_ned_at
from rocket_recovery.parachute import recovery_update

# the stages of rocket_core.schedule.STAGES this loop flies, in its order (each marked "# stage NAME" in
# fly); the sensors do not act on the flight and nothing is recorded per step (tests/test_schedule.py)
STAGES_FLOWN = ("observe", "environment", "aero", "recovery", "advance")
STAGES_LEFT_OUT = ("sensors", "record")

# status codes of a flight (the per-flight table names them)
OK, NON_FINITE, NO_RAIL_EXIT, MACH_CLAMPED, NO_TOUCHDOWN, ABOVE_86_KM = 0, 1, 2, 3, 4, 5
STATUS = {OK: "ok", NON_FINITE: "non-finite state", NO_RAIL_EXIT: "never left the rail",
          MACH_CLAMPED: "Mach beyond the aero tables", NO_TOUCHDOWN: "no touchdown before mission.max_time_s",
          ABOVE_86_KM: "above 86 km (no upper atmosphere in the batch path)"}

# result columns (one row per flight)
RESULTS = ("status", "apogee_m", "apogee_time_s", "max_speed_mps", "max_mach", "max_dynamic_pressure_pa",
           "max_alpha_ascent_deg", "max_beta_ascent_deg", "rail_exit_time_s", "rail_exit_speed_mps",
           "burnout_time_s", "drogue_deploy_time_s", "main_deploy_time_s", "touchdown_time_s",
           "touchdown_latitude_deg", "touchdown_longitude_deg", "steps", "mach_clamped_steps")
N_RESULTS = len(RESULTS)
N_FINAL = 13                 # the final 13-float state follows the results
# per-step history of a kept flight (--keep-traces)
TRACE = ("t_s", "latitude_deg", "longitude_deg", "height_agl_m", "speed_mps", "mach", "dynamic_pressure_pa",
         "alpha_deg", "beta_deg")


@kernel
def stage_derivative(t, y, coeffs, chute, rho, wind_ecef, gust, turb_v, turb_r, thrust_t, thrust_f, prop_t, prop_m, mk,
                     f_cg, thrust_dir, nozzle_x, omega, spherical, rail_active, r0, axis):
    """The right-hand side at one RK4 stage (rigid_body.derivative with the coefficient-hold loads)."""
    c = quat_to_dcm((y[6], y[7], y[8], y[9]))
    m, xc, ixx, iyy = mass_properties(t, prop_t, prop_m, mk[0], mk[1], mk[2], mk[3], mk[4], mk[5], mk[6], mk[7],
                                      mk[8])
    f, mo = held_coefficient_loads(t, y, c, coeffs, True, chute, rho, wind_ecef, gust, turb_v, turb_r)
    f, mo = add_thrust(f, mo, interp_or_zero(thrust_t, thrust_f, t), thrust_dir, xc * f_cg, nozzle_x)
    g = gravitation(y[0], y[1], y[2], spherical)
    return eom(y, c, f, mo, m, ixx, iyy, g, omega, rail_active, r0, axis)


@kernel
def fly(y0, r0, axis, rail_length, d, rng, db_values, db_index, s_ref, d_ref, rel_rough, reynolds_on, length,
        thrust_t0, thrust_f0, prop_t0, prop_m, mass0, thrust_dir, nozzle_x, omega, spherical, h_ground,
        dt, n_sub, max_time, atmo_z, atmo_t, atmo_lr, wind_kind, wind_p, wind_h, wind_n, wind_e, chutes0, gust_p,
        turb_on, turb_p, turb_row, trace, out):
    """One flight to touchdown; writes its results (RESULTS order, then the final state) into out.

    rng: the flight's turbulence stream (numpy Generator; numba draws the same numbers as numpy).
    trace: (rows, TRACE columns) to keep this flight's per-step history in, or one row (kept: none)."""
    keep = trace.shape[0] > 1
    # per-flight tables (column meanings: params.DRAW_COLUMNS)
    f_cd, f_cn, f_cg, f_chute, f_thrust, f_burn, f_dry = d[0], d[1], d[2], d[3], d[4], d[5], d[6]
    ej_delay, w_factor, w_rot, w_add_speed, w_add_from, atmo = d[7], d[8], d[9], d[10], d[11], int(d[12])
    intensity = d[13]
    g_on = gust_p[0] != 0.0
    g_len, g_amp, g_axes = (gust_p[1], gust_p[2], gust_p[3]), (gust_p[4], gust_p[5], gust_p[6]), \
        (gust_p[7], gust_p[8], gust_p[9])
    g_t0, g_h0 = gust_p[10], gust_p[11]
    g_started, g_dist = False, 0.0
    w20, span, rates = turb_p[0], turb_p[1], turb_p[2] != 0.0
    noise_scale = math.sqrt(math.pi / dt)
    tz = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    thrust_t = thrust_t0 * f_burn
    thrust_f = thrust_f0 * (f_thrust / f_burn)
    prop_t = prop_t0 * f_burn
    burn_time = thrust_t[len(thrust_t) - 1]
    mk = mass0.copy()
    for i in range(5):
        mk[i] = mass0[i] * f_dry
    chutes = chutes0.copy()
    chutes[0, 1] = chutes0[0, 1] * f_chute
    chutes[1, 1] = chutes0[1, 1] * f_chute
    chutes[0, 7] = chutes0[0, 7] + ej_delay
    cr, sr = math.cos(math.radians(w_rot)), math.sin(math.radians(w_rot))
    w_add = from_direction_to_ned(w_add_speed, w_add_from)
    zero = (0.0, 0.0, 0.0)
    r0t, axt = (r0[0], r0[1], r0[2]), (axis[0], axis[1], axis[2])
    y = (y0[0], y0[1], y0[2], y0[3], y0[4], y0[5], y0[6], y0[7], y0[8], y0[9], y0[10], y0[11], y0[12])
    t = 0.0
    step = 0
    flags = (False, False, False, False, False)
    rs = (math.nan, math.nan, math.nan, math.nan, math.nan, 0.0, 0.0)
    status = OK
    h_max = -1e300
    t_hmax = 0.0
    v_max = mach_max = q_max = 0.0
    a_run = b_run = a_asc = b_asc = 0.0
    t_rail = v_rail = t_burn = t_td = math.nan
    lat_prev = lon_prev = t_prev = lat = lon = 0.0
    clamped_steps = 0
    h_step = dt / n_sub
    while True:
        # stage observe (dynamics): the published state at t_k
        lat, lon, h, v_ned, q_bn, c_en = observe_kinematics(y)
        if h > 86000.0:
            status = ABOVE_86_KM
            break
        mass, xc, _, _ = mass_properties(t, prop_t, prop_m, mk[0], mk[1], mk[2], mk[3], mk[4], mk[5], mk[6], mk[7],
                                         mk[8])
        thrust = interp_or_zero(thrust_t, thrust_f, t)
        landed = flags[4]
        flying = flags[1] and not landed
        h_agl = h - h_ground
        # stage environment: atmosphere and mean wind
        if atmo == 0:
            _, _, rho, a_snd, mu, _ = us76_layers(h)
        else:
            _, _, rho, a_snd, mu, _ = mil310_at(h, atmo_z[atmo - 1], atmo_t[atmo - 1], atmo_lr[atmo - 1])
        wn = wind_ned_at(wind_kind, h_agl, wind_p[0], wind_p[1], wind_p[2], wind_p[3], wind_p[4], wind_h, wind_n,
                         wind_e)
        wind_ned = (w_factor * (wn[0] * cr - wn[1] * sr) + w_add[0], w_factor * (wn[0] * sr + wn[1] * cr) + w_add[1],
                    wn[2])
        # gust and turbulence (as EnvironmentModel.step): advanced once per step with the airspeed
        v_air = math.sqrt((v_ned[0] - wind_ned[0]) ** 2 + (v_ned[1] - wind_ned[1]) ** 2 + (v_ned[2] - wind_ned[2]) ** 2)
        gust = gust_value(g_on, g_started, g_dist, g_len, g_amp, g_axes)
        g_started, g_dist = gust_advance(g_on, g_started, g_dist, t, h_agl, v_air, dt, g_t0, g_h0)
        turb_v, turb_r = zero, zero
        if turb_on:
            n0 = rng.standard_normal() * noise_scale
            n1 = rng.standard_normal() * noise_scale
            n2 = rng.standard_normal() * noise_scale
            n3 = rng.standard_normal() * noise_scale
            turb_v, turb_r, _, _, tz = von_karman_step(tz, max(h_agl, 0.0), v_air, w20, turb_row, intensity, span,
                                                       rates, dt, (n0, n1, n2, n3))
        # stage aero: the coefficient set at the state (lookup at the nominal mass, moments moved to this CG)
        va = air_velocity(q_bn, v_ned, wind_ned, gust, turb_v)
        speed, alpha, beta = incidence(va)
        mach = speed / a_snd if a_snd > 0 else 0.0
        re = rho * speed * length / mu if mu > 0 else 0.0
        m_nom, xc_nom, _, _ = mass_properties(t, prop_t, prop_m, mass0[0], mass0[1], mass0[2], mass0[3], mass0[4],
                                              mass0[5], mass0[6], mass0[7], mass0[8])
        c = coefficient_set(db_values, db_index, s_ref, d_ref, rel_rough, reynolds_on, mach, alpha, beta, m_nom,
                            thrust > 0.0, re)
        c = disperse_coefficients(c, f_cd, f_cn, (xc * f_cg - xc_nom) / d_ref)
        if c.mach_clamped:
            clamped_steps += 1
        q_dyn = 0.5 * rho * speed * speed
        # stage recovery
        airspeed = math.sqrt(va[0] * va[0] + va[1] * va[1] + va[2] * va[2])
        rs, rec = recovery_update(rs, chutes, t, v_ned[2], flying, thrust, h_agl, airspeed)
        chute = ParachuteLoad(t, rec[0], rec[1], rec[2])
        # the row of step k (as rocket_core.results.RowRecorder and summarize)
        spd = math.sqrt(v_ned[0] * v_ned[0] + v_ned[1] * v_ned[1] + v_ned[2] * v_ned[2])
        v_max = max(v_max, spd)
        mach_max = max(mach_max, mach)
        q_max = max(q_max, q_dyn)
        if flags[1]:
            a_run = max(a_run, abs(alpha))
            b_run = max(b_run, abs(beta))
        if h_agl > h_max:
            h_max, t_hmax, a_asc, b_asc = h_agl, t, a_run, b_run
        if keep and step < trace.shape[0]:
            trace[step, 0], trace[step, 1], trace[step, 2], trace[step, 3] = t, math.degrees(lat), math.degrees(lon), h_agl
            trace[step, 4], trace[step, 5], trace[step, 6] = spd, mach, q_dyn
            trace[step, 7], trace[step, 8] = math.degrees(alpha), math.degrees(beta)
        if landed or t >= max_time - 1e-9:
            break
        if not (math.isfinite(y[0]) and math.isfinite(y[3]) and math.isfinite(y[10])):
            status = NON_FINITE
            break
        # stage advance (dynamics): integrate to t_k+1 with the held coefficients
        wind_ecef = rotate(c_en, wind_ned)
        y_old, t_old = y, t
        for i in range(n_sub):
            ra = on_rail(y, r0t, axt, rail_length)
            ti = t + i * h_step
            k1, _ = stage_derivative(ti, y, c, chute, rho, wind_ecef, gust, turb_v, turb_r, thrust_t, thrust_f, prop_t, prop_m, mk,
                                     f_cg, thrust_dir, nozzle_x, omega, spherical, ra, r0t, axt)
            k2, _ = stage_derivative(ti + 0.5 * h_step, rk4_stage(y, k1, 0.5 * h_step), c, chute, rho, wind_ecef,
                                     gust, turb_v, turb_r, thrust_t, thrust_f, prop_t, prop_m, mk, f_cg, thrust_dir, nozzle_x, omega,
                                     spherical, ra, r0t, axt)
            k3, _ = stage_derivative(ti + 0.5 * h_step, rk4_stage(y, k2, 0.5 * h_step), c, chute, rho, wind_ecef,
                                     gust, turb_v, turb_r, thrust_t, thrust_f, prop_t, prop_m, mk, f_cg, thrust_dir, nozzle_x, omega,
                                     spherical, ra, r0t, axt)
            k4, _ = stage_derivative(ti + h_step, rk4_stage(y, k3, h_step), c, chute, rho, wind_ecef, gust, turb_v,
                                     turb_r, thrust_t,
                                     thrust_f, prop_t, prop_m, mk, f_cg, thrust_dir, nozzle_x, omega, spherical, ra,
                                     r0t, axt)
            y = rk4_combine(y, k1, k2, k3, k4, h_step)
        step += 1
        t = step * dt
        lat_prev, lon_prev, t_prev = lat, lon, t_old
        flags, found, vals = flight_events(flags, t_old, y_old, t, y, interp_or_zero(thrust_t, thrust_f, t),
                                           burn_time, r0t, axt, rail_length, h_ground)
        if found[1]:
            t_rail, v_rail = t, vals[0]
        if found[2]:
            t_burn = burn_time
        if found[4]:
            t_td = vals[2]
    if status == OK:
        if not flags[1]:
            status = NO_RAIL_EXIT
        elif not flags[4]:
            status = NO_TOUCHDOWN
        elif clamped_steps > 0:
            status = MACH_CLAMPED
    lat_td = lon_td = math.nan
    if flags[4] and step >= 1:
        # summarize(): interpolated between the last two rows at the touchdown time
        w = (t_td - t_prev) / (t - t_prev)
        lat_td = math.degrees(lat_prev) + (math.degrees(lat) - math.degrees(lat_prev)) * w
        lon_td = math.degrees(lon_prev) + (math.degrees(lon) - math.degrees(lon_prev)) * w
    out[0] = status
    out[1], out[2], out[3], out[4], out[5] = h_max, t_hmax, v_max, mach_max, q_max
    out[6], out[7] = math.degrees(a_asc), math.degrees(b_asc)
    out[8], out[9], out[10] = t_rail, v_rail, t_burn
    out[11], out[12] = rs[3] if not math.isnan(rs[3]) else math.nan, rs[4] if not math.isnan(rs[4]) else math.nan
    out[13], out[14], out[15] = t_td, lat_td, lon_td
    out[16], out[17] = step + 1, clamped_steps
    for i in range(13):
        out[N_RESULTS + i] = y[i]


def fly_batch(fly_fn, y0, r0, axis, rail_length, draws, rngs, common, out, traces=None):
    """Every flight of a batch (leading axis of y0, r0, axis, draws, rngs and out), each to its own touchdown,
    with ``fly_fn`` = ``fly`` (plain Python) or ``compiled(fly)``; traces: per flight a trace array or None."""
    none = np.zeros((1, len(TRACE)))
    for i in range(y0.shape[0]):
        tr = traces[i] if traces is not None and traces[i] is not None else none
        fly_fn(y0[i], r0[i], axis[i], rail_length, draws[i], rngs[i], *common, tr, out[i])


def empty_results(n: int) -> np.ndarray:
    return np.full((n, N_RESULTS + N_FINAL), np.nan)
