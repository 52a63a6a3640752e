"""Physical plausibility of a mission, checked in the preflight on the built models (before any node starts).

Refused (ConfigError), because no run of such a vehicle means anything:
- thrust below the weight along the rail over the whole burn: the vehicle cannot leave the rail;
- a negative zero-lift axial force coefficient (drag) anywhere on the database's Mach grid, power on or
  off: a vehicle that its own drag pushes forward (a sign error in an override file).
Warned (printed at the start and kept in the summary), because the flight is still physics a designer
may want to see:
- a negative static margin at lift-off or at burnout mass over Mach 0.1 to 0.8 (statically unstable:
  fins too far forward, the CG too far aft): the vehicle tumbles off the rail.
The flight's own outcome (no rail exit, a rail-exit speed below ``MIN_RAIL_EXIT_SPEED_MPS``) is judged by
``rocket_core.results.summarize``.
"""
from __future__ import annotations

import math

import numpy as np

from rocket_core.config import ConfigError
from rocket_env.atmosphere import G0

MARGIN_MACH = np.linspace(0.1, 0.8, 8)       # the lift-off and early-boost regime


def check(cfg, models) -> list:
    """Refuse (ConfigError) an implausible mission; return the warnings (strings) of a doubtful one."""
    dyn = models.dynamics
    mass, motor = dyn.mass, dyn.mass.motor
    t_burn = motor.burn_time_s
    times = np.linspace(0.0, t_burn, 200)
    sin_e = math.sin(math.radians(cfg.launch.elevation_deg))
    ratio = [motor.thrust(t) / (mass.at(t).mass * G0 * sin_e) for t in times]
    k = int(np.argmax(ratio))
    if ratio[k] <= 1.0:
        raise ConfigError(
            f"implausible mission: the motor's thrust never exceeds the weight along the rail (thrust / (m g sin "
            f"{cfg.launch.elevation_deg:g} deg) at most {ratio[k]:.3f}, at t = {times[k]:.2f} s, {motor.thrust(times[k]):.1f} N "
            f"against {mass.at(times[k]).mass * G0 * sin_e:.1f} N): the vehicle cannot leave the rail; accepted: a "
            f"thrust-to-weight ratio along the rail above 1 (vehicle.motor, vehicle.components masses)")
    aero = models.aero
    mach_axis = np.asarray(aero.db.tables["ca_off"].axes["mach"], dtype=float)
    m0, x0 = mass.at(0.0).mass, mass.at(0.0).x_cg
    for powered in (False, True):
        for mach in mach_axis:
            ca = aero.coefficients(float(mach), 0.0, 0.0, m0, powered, x_cg=x0).ca
            if not ca > 0.0:
                raise ConfigError(
                    f"implausible aerodynamics: zero-lift axial force coefficient C_A = {ca:.4g} at Mach "
                    f"{mach:.3g}, power {'on' if powered else 'off'} (drag that pushes the vehicle forward); "
                    f"accepted: C_A > 0 at every Mach number (check the sign and scale of the aero override)")
    from rocket_aero.plots import cp_and_margin
    warnings = []
    for label, t in (("lift-off", 0.0), ("burnout", t_burn)):
        w = mass.at(t).mass
        margins = [cp_and_margin(aero.db, float(m), w)[1] for m in MARGIN_MACH]
        j = int(np.argmin(margins))
        if margins[j] < 0.0:
            warnings.append(f"statically unstable at {label}: static margin {margins[j]:.2f} calibres at Mach "
                            f"{MARGIN_MACH[j]:.2f} (mass {w:.2f} kg); the vehicle will not hold its attitude off "
                            f"the rail (move the fins aft or the CG forward)")
    return warnings
