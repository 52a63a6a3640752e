"""Aero model: rigid-body aerodynamic loads at the vehicle state from the database."""
from __future__ import annotations

import math

from rocket_core.jit import kernel
from rocket_core.loadmodel import AeroCoefficients, aero_loads, air_velocity_body, incidence
from rocket_core.types import AeroOutput

from .database import TABLE_IDS, CoefficientLookup, table_incidence, table_mach
from .drag import skin_friction
from .generator import Generator

CA_OFF, CA_ON, CN, CY, CM, CN_YAW = (TABLE_IDS[k] for k in ("ca_off", "ca_on", "cn", "cy", "cm", "cn_yaw"))
CMQ, CNR, CLP, CL_CANT, CA_FRICTION, CF_REF = (TABLE_IDS[k] for k in ("cmq", "cnr", "clp", "cl_cant", "ca_friction",
                                                                      "cf_ref"))


def build_database(cfg, mass_model):
    """The database the config names ('generated' runs the semi-empirical generator),
    with each file of ``aero.override_files`` replacing the coefficients it holds."""
    from .dbfile import apply_overrides, load_database
    if cfg.aero.database != "generated":
        db = load_database(cfg.resolve(cfg.aero.database))
    else:
        db = Generator.from_config(cfg, mass_model).build()
    return apply_overrides(db, [cfg.resolve(p) for p in cfg.aero.override_files])


class AeroModel:
    """Aerodynamic forces and moments about the CG, with the coefficient set for dynamics (a lookup:
    no state).

    Parameters
    ----------
    aero_cfg : the ``aero`` section (surface roughness, Reynolds correction)
    length_m : vehicle length (the Reynolds number's length) [m]
    database : AeroDatabase
    """

    @classmethod
    def from_config(cls, cfg, mass_model, database=None) -> "AeroModel":
        """The aero model of a mission: the database it names (generated with the mass model when
        'generated') unless one is given."""
        db = database if database is not None else build_database(cfg, mass_model)
        return cls(cfg.aero, cfg.vehicle.length_m, db, cfg.perturbation)

    def __init__(self, aero_cfg, length_m: float, database, perturbation=None):
        self.db = database
        # a dispersed vehicle (the config's ``perturbation``): the coefficient set as the Monte Carlo disperses it
        pt = perturbation
        self.dispersion = None if pt is None or pt.nominal else (pt.drag_factor, pt.normal_force_factor,
                                                                  pt.cg_factor - 1.0)
        self.lookup = CoefficientLookup(self.db)
        self.length = length_m
        self.rel_rough = aero_cfg.surface_roughness_m / self.length
        self.reynolds = aero_cfg.reynolds_correction and all(k in self.db.tables for k in ("ca_friction", "cf_ref"))

    def kernel_params(self) -> tuple:
        """The database and reference numbers :func:`coefficient_set` takes before the flight condition."""
        return (self.lookup.values, self.lookup.index, self.db.s_ref, self.db.d_ref, self.rel_rough, self.reynolds)

    def friction_increment(self, mach, reynolds):
        """C_A change from the tables' reference Reynolds number to the flight's (skin friction)."""
        v, i = self.lookup.values, self.lookup.index
        return friction_increment(v, i, self.rel_rough, self.reynolds, mach, reynolds)

    def coefficients(self, mach, alpha, beta, mass, power_on, reynolds=0.0, x_cg=None):
        """The coefficient set at a flight condition; x_cg [m from the nose], the vehicle's CG there, is needed
        only where the CG is dispersed (the moments are moved from it to the dispersed one)."""
        c = coefficient_set(*self.kernel_params(), mach, alpha, beta, mass, power_on, reynolds)
        if self.dispersion is None:
            return c
        f_cd, f_cn, dcg = self.dispersion
        if dcg and x_cg is None:
            raise ValueError("AeroModel.coefficients: the CG is dispersed (perturbation.cg_factor), so x_cg is needed")
        return disperse_coefficients(c, f_cd, f_cn, x_cg * dcg / self.db.d_ref if dcg else 0.0)

    def evaluate(self, v_air_body, omega_body, mass, thrust, env, x_cg=None):
        """(force, moment, coefficients, airspeed, q) for an air-relative velocity in body FRD."""
        speed, alpha, beta = incidence(v_air_body)
        mach = speed / env.speed_of_sound if env.speed_of_sound > 0 else 0.0
        re = env.density * speed * self.length / env.viscosity if env.viscosity > 0 else 0.0
        c = self.coefficients(mach, alpha, beta, mass, thrust > 0.0, re, x_cg)
        f, m = aero_loads(c, v_air_body, omega_body, env.density)
        return f, m, c, speed, 0.5 * env.density * speed * speed

    def step(self, state, env) -> AeroOutput:
        """Loads at the published state of step k."""
        va = air_velocity_body(state.q_body_to_ned, state.velocity_ned, env)
        f, m, c, speed, q = self.evaluate(va, env.air_rates(state.omega_body), state.mass, state.thrust, env,
                                          state.x_cg)
        return AeroOutput(state.t, state.step, f, m, speed, q, c)


@kernel
def friction_increment(values, index, rel_rough, reynolds_on, mach, reynolds):
    """C_A change from the tables' reference Reynolds number to the flight's (skin friction)."""
    if not reynolds_on or reynolds <= 0.0:
        return 0.0
    cf_ref = table_mach(values, index, CF_REF, mach, 0.0)[0]
    ca_f = table_mach(values, index, CA_FRICTION, mach, 0.0)[0]
    return ca_f * (skin_friction(reynolds, mach, rel_rough) / cf_ref - 1.0)


@kernel
def coefficient_set(values, index, s_ref, d_ref, rel_rough, reynolds_on, mach, alpha, beta, mass, power_on,
                    reynolds):
    """The coefficient set (eqs 24-28) at (Mach, alpha, beta [rad], mass [kg]), power on or off,
    with the skin friction at the flight's Reynolds number (0: the tables' reference)."""
    ca_tab = CA_ON if power_on else CA_OFF
    ca_a = table_incidence(values, index, ca_tab, mach, alpha, 0.0)
    ca_b = table_incidence(values, index, ca_tab, mach, beta, 0.0)
    ca_0 = table_incidence(values, index, ca_tab, mach, 0.0, 0.0)
    cn = table_incidence(values, index, CN, mach, alpha, 0.0)
    cy = table_incidence(values, index, CY, mach, beta, 0.0)
    cm = table_incidence(values, index, CM, mach, alpha, mass)
    cnw = table_incidence(values, index, CN_YAW, mach, beta, mass)
    cmq = table_mach(values, index, CMQ, mach, mass)
    cnr = table_mach(values, index, CNR, mach, mass)
    clp = table_mach(values, index, CLP, mach, 0.0)
    clc = table_mach(values, index, CL_CANT, mach, 0.0)
    fr = friction_increment(values, index, rel_rough, reynolds_on, mach, reynolds)
    clamped = (ca_a[2] or cn[2] or cy[2] or cm[2] or cnw[2] or cmq[2] or cnr[2] or clp[2] or clc[2])
    return AeroCoefficients(mach, alpha, beta, s_ref, d_ref, ca_a[0] + ca_b[0] - ca_0[0] + fr, cn[0], cy[0], cm[0],
                            cnw[0], clc[0], ca_a[1], ca_b[1], cn[1], cm[1], cy[1], cnw[1], cmq[0], cnr[0], clp[0],
                            clamped)


def static_margin_calibres(db, mach, mass):
    """(x_cg - x_cp)/d from the tables (negative = stable), at small incidence."""
    lk = CoefficientLookup(db)
    a = math.radians(1.0)
    cn = lk.incidence_coefficient("cn", mach, a).value
    cm = lk.incidence_coefficient("cm", mach, a, mass).value
    return cm / cn


@kernel
def disperse_coefficients(c, f_cd, f_cn, dx_over_d):
    """Table 3 multiplications of a coefficient set: C_A by f_cd; C_N, C_Y and their moments by f_cn
    (the centre of pressure kept); the moments moved from the tables' CG to one dx aft (dx / d)."""
    cn, dcn, cy, dcy = c.cn * f_cn, c.dcn_dalpha * f_cn, c.cy * f_cn, c.dcy_dbeta * f_cn
    return AeroCoefficients(c.mach, c.alpha, c.beta, c.s_ref, c.d_ref, c.ca * f_cd, cn, cy,
                            c.cm * f_cn + cn * dx_over_d, c.cn_yaw * f_cn + cy * dx_over_d, c.cl_roll,
                            c.dca_dalpha * f_cd, c.dca_dbeta * f_cd, dcn, c.dcm_dalpha * f_cn + dcn * dx_over_d, dcy,
                            c.dcn_yaw_dbeta * f_cn + dcy * dx_over_d, c.cmq, c.cnr, c.clp, c.mach_clamped)
