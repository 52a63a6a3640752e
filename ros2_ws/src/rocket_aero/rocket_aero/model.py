"""Aero model: rigid-body aerodynamic loads at the vehicle state from the database."""
from __future__ import annotations

import math

from rocket_core import frames
from rocket_core.loadmodel import AeroCoefficients, aero_loads, incidence
from rocket_core.types import AeroOutput

from .database import CoefficientLookup
from .generator import Generator, skin_friction


def build_database(cfg, mass_model):
    """The database the config names ('generated' runs the semi-empirical generator),
    with each file of ``aero.override_files`` replacing the coefficients it holds."""
    from .dbfile import apply_overrides, load_database
    if cfg.aero.database != "generated":
        db = load_database(cfg.resolve(cfg.aero.database))
    else:
        db = Generator(cfg, mass_model).build()
    return apply_overrides(db, [cfg.resolve(p) for p in cfg.aero.override_files])


class AeroModel:
    """Aerodynamic forces and moments about the CG, with the coefficient set for dynamics.

    Parameters
    ----------
    cfg : MissionConfig
    mass_model : MassModel (only for generating the database)
    """

    def __init__(self, cfg, mass_model, database=None):
        self.db = database if database is not None else build_database(cfg, mass_model)
        self.lookup = CoefficientLookup(self.db)
        self.clamped_steps = 0
        self.length = cfg.vehicle.length_m
        self.rel_rough = cfg.aero.surface_roughness_m / self.length
        self.reynolds = cfg.aero.reynolds_correction and all(k in self.db.tables for k in ("ca_friction", "cf_ref"))

    def friction_increment(self, mach, reynolds):
        """C_A change from the tables' reference Reynolds number to the flight's (skin friction)."""
        if not self.reynolds or reynolds <= 0.0:
            return 0.0
        lk = self.lookup
        cf_ref = lk.mach_coefficient("cf_ref", mach).value
        ca_f = lk.mach_coefficient("ca_friction", mach).value
        return ca_f * (skin_friction(reynolds, mach, self.rel_rough) / cf_ref - 1.0)

    def coefficients(self, mach, alpha, beta, mass, power_on, reynolds=0.0):
        lk = self.lookup
        ca_tab = "ca_on" if power_on else "ca_off"
        ca_a = lk.incidence_coefficient(ca_tab, mach, alpha)
        ca_b = lk.incidence_coefficient(ca_tab, mach, beta)
        ca_0 = lk.incidence_coefficient(ca_tab, mach, 0.0)
        cn = lk.incidence_coefficient("cn", mach, alpha)
        cy = lk.incidence_coefficient("cy", mach, beta)
        cm = lk.incidence_coefficient("cm", mach, alpha, mass)
        cnw = lk.incidence_coefficient("cn_yaw", mach, beta, mass)
        cmq = lk.mach_coefficient("cmq", mach, mass)
        cnr = lk.mach_coefficient("cnr", mach, mass)
        clp = lk.mach_coefficient("clp", mach)
        clc = lk.mach_coefficient("cl_cant", mach)
        return AeroCoefficients(
            mach=mach, alpha=alpha, beta=beta, s_ref=self.db.s_ref, d_ref=self.db.d_ref,
            ca=ca_a.value + ca_b.value - ca_0.value + self.friction_increment(mach, reynolds), cn=cn.value, cy=cy.value, cm=cm.value, cn_yaw=cnw.value,
            cl_roll=clc.value, dca_dalpha=ca_a.slope, dca_dbeta=ca_b.slope, dcn_dalpha=cn.slope,
            dcm_dalpha=cm.slope, dcy_dbeta=cy.slope, dcn_yaw_dbeta=cnw.slope, cmq=cmq.value, cnr=cnr.value,
            clp=clp.value,
            mach_clamped=any(x.mach_clamped for x in (ca_a, cn, cy, cm, cnw, cmq, cnr, clp, clc)))

    def evaluate(self, v_air_body, omega_body, mass, thrust, env):
        """(force, moment, coefficients, airspeed, q) for an air-relative velocity in body FRD."""
        speed, alpha, beta = incidence(v_air_body)
        mach = speed / env.speed_of_sound if env.speed_of_sound > 0 else 0.0
        re = env.density * speed * self.length / env.viscosity if env.viscosity > 0 else 0.0
        c = self.coefficients(mach, alpha, beta, mass, thrust > 0.0, re)
        f, m = aero_loads(c, v_air_body, omega_body, env.density)
        return f, m, c, speed, 0.5 * env.density * speed * speed

    def step(self, state, env) -> AeroOutput:
        """Loads at the published state of step k."""
        v_air_ned = tuple(a - b for a, b in zip(state.velocity_ned, env.wind_ned))
        va = env.air_body(frames.rotate_t(frames.quat_to_dcm(state.q_body_to_ned), v_air_ned))
        f, m, c, speed, q = self.evaluate(va, env.air_rates(state.omega_body), state.mass, state.thrust, env)
        if c.mach_clamped:
            self.clamped_steps += 1
        return AeroOutput(state.t, state.step, f, m, speed, q, c)


def static_margin_calibres(db, mach, mass):
    """(x_cg - x_cp)/d from the tables (negative = stable), at small incidence."""
    lk = CoefficientLookup(db)
    a = math.radians(1.0)
    cn = lk.incidence_coefficient("cn", mach, a).value
    cm = lk.incidence_coefficient("cm", mach, a, mass).value
    return cm / cn
