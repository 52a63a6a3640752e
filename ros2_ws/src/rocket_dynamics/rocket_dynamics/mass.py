"""Mass, centre of gravity and inertia from the components and the motor file.

Airframe parts (nose shell, body tube, boattail shell, fins) get their mass from the
outline, wall thickness and material density; internal components are solid cylinders
(or their configured inertia); the motor is its hardware (thin case) plus the
propellant as a hollow cylinder whose inner radius grows as the .rse mass column falls
(the paper's Section 3.8 approach, Table 11 geometry). The vehicle is axisymmetric
about x, so the transverse moments are equal (Iyy = Izz) and products vanish.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocket_core.geometry import FinPlanform, Outline
from rocket_core.interp import interp_hold
from rocket_core.jit import kernel

from .motor import ThrustCurve, load_motor


@dataclass(frozen=True)
class Part:
    """A rigid part: mass [kg], axial centroid from the nose [m], Ixx and Iyy about its own centroid [kg m^2]."""

    name: str
    mass: float
    x: float
    ixx: float
    iyy: float


@dataclass(frozen=True)
class MassProperties:
    mass: float        # kg
    x_cg: float        # m from the nose
    ixx: float         # kg m^2 about the CG
    iyy: float         # = izz


def shell_of_revolution(name, x, r, thickness, density) -> Part:
    """Thin shell over the profile r(x) (trapezoidal integration)."""
    dr = np.gradient(r, x)
    dm = density * thickness * 2.0 * math.pi * r * np.sqrt(1.0 + dr * dr)
    m = float(np.trapezoid(dm, x))
    xc = float(np.trapezoid(dm * x, x) / m)
    ixx = float(np.trapezoid(dm * r * r, x))
    iyy = float(np.trapezoid(dm * (0.5 * r * r + (x - xc) ** 2), x))
    return Part(name, m, xc, ixx, iyy)


def fin_set(fins: FinPlanform, density: float) -> Part:
    """All fins of a set (equally spaced), as flat plates."""
    y, c, xle, dy = fins.strips(2000)
    dm = density * fins.thickness * c * dy                 # per fin, per strip
    m1 = float(dm.sum())
    xm = xle + 0.5 * c
    xc = float((dm * xm).sum() / m1)
    # each strip: a rod of length c along x at radius y
    ixx1 = float((dm * y * y).sum())
    ix_along = float((dm * ((xm - xc) ** 2 + c * c / 12.0)).sum())
    n = fins.count
    # averaged over equally spaced fins (n >= 3): sum of sin^2 = n/2
    return Part("fins", n * m1, xc, n * ixx1, n * ix_along + 0.5 * n * ixx1)


def solid_cylinder(name, mass, length, radius, x, inertia=None) -> Part:
    if inertia is not None:
        return Part(name, mass, x, float(inertia[0]), float(inertia[1]))
    return Part(name, mass, x, 0.5 * mass * radius ** 2, mass * (3 * radius ** 2 + length ** 2) / 12.0)


def combine(parts) -> MassProperties:
    """Mass, CG and inertia about the CG of a list of parts (parallel-axis theorem)."""
    m = sum(p.mass for p in parts)
    xc = sum(p.mass * p.x for p in parts) / m
    ixx = sum(p.ixx for p in parts)
    iyy = sum(p.iyy + p.mass * (p.x - xc) ** 2 for p in parts)
    return MassProperties(m, xc, ixx, iyy)


class MassModel:
    """Time-varying mass properties of the vehicle.

    Parameters
    ----------
    vehicle : VehicleCfg
        The validated vehicle section of the mission config.
    motor : ThrustCurve
        Thrust curve with its propellant-mass column.
    """

    @classmethod
    def from_config(cls, cfg) -> "MassModel":
        """The mass model of a mission config, with its motor loaded from the config's files (and dispersed as
        the config's ``perturbation`` says)."""
        m, pt = cfg.vehicle.motor, cfg.perturbation
        motor = load_motor(cfg.resolve(m.eng_file), cfg.resolve(m.rse_file) if m.rse_file else None)
        return cls(cfg.vehicle, motor.perturbed(pt.thrust_factor, pt.total_impulse_factor, pt.burn_time_factor))

    def __init__(self, vehicle, motor: ThrustCurve):
        self.motor = motor
        mats = vehicle.materials
        out = Outline.from_vehicle(vehicle)
        t = vehicle.body.wall_thickness_m
        parts = []
        for part, mat in (("nose", vehicle.nose.material), ("body", vehicle.body.material),
                          ("boattail", vehicle.boattail.material)):
            if part == "boattail" and out.boattail_length <= 0:
                continue
            x, r = out.segment(part)
            parts.append(shell_of_revolution(part, x, r, t, mats[mat].density_kgpm3))
        parts.append(fin_set(FinPlanform.from_vehicle(vehicle), mats[vehicle.fins.material].density_kgpm3))
        for c in vehicle.components:
            parts.append(solid_cylinder(c.name, c.mass_kg, c.length_m, c.radius_m, c.position_from_nose_m,
                                        c.inertia_kgm2))
        mc = vehicle.motor
        hw = motor.hardware_mass_kg
        L = mc.grain_length_m
        rc = mc.case_radius_m
        parts.append(Part("motor_hardware", hw, mc.position_from_nose_m, hw * rc * rc,
                          hw * (0.5 * rc * rc + L * L / 12.0)))
        self.fixed_parts = tuple(parts)
        self.motor_x = mc.position_from_nose_m
        self.grain_ro = mc.grain_outer_radius_m
        self.grain_len = L
        p0 = motor.propellant_mass_kg
        self._rho_eff_area = p0 / (mc.grain_outer_radius_m ** 2 - mc.grain_initial_inner_radius_m ** 2)
        # sums of the fixed parts for the fast path
        self._m0 = sum(p.mass for p in parts)
        self._mx0 = sum(p.mass * p.x for p in parts)
        self._mxx0 = sum(p.mass * p.x * p.x for p in parts)
        self._ixx0 = sum(p.ixx for p in parts)
        self._iyy0 = sum(p.iyy for p in parts)

    def grain_inner_radius(self, mp: float) -> float:
        """Inner grain radius [m] for a propellant mass mp [kg] (hollow-cylinder model)."""
        return math.sqrt(max(self.grain_ro ** 2 - mp / self._rho_eff_area, 0.0))

    def kernel_params(self) -> tuple:
        """The fixed numbers of :func:`mass_properties` (after its time argument and the propellant curve)."""
        return (self._m0, self._mx0, self._mxx0, self._ixx0, self._iyy0, self.motor_x, self.grain_ro,
                self._rho_eff_area, self.grain_len)

    def at(self, t: float) -> MassProperties:
        """Mass properties at time t [s] after ignition (t < 0: before ignition)."""
        return MassProperties(*mass_properties(t, self.motor.propellant_time_s, self.motor.propellant_kg,
                                               *self.kernel_params()))

    def breakdown(self):
        """The fixed parts, for reports and tests."""
        return self.fixed_parts


@kernel
def mass_properties(t, prop_time_s, prop_kg, m0, mx0, mxx0, ixx0, iyy0, motor_x, grain_ro, rho_eff_area, grain_len):
    """(mass, x_cg, Ixx, Iyy) at time t [s]: the fixed parts' sums plus the propellant as a hollow
    cylinder whose inner radius grows as its mass (the .rse column) falls."""
    mp = interp_hold(prop_time_s, prop_kg, max(t, 0.0))
    m = m0 + mp
    mx = mx0 + mp * motor_x
    xc = mx / m
    ri2 = math.sqrt(max(grain_ro ** 2 - mp / rho_eff_area, 0.0)) ** 2
    ro2 = grain_ro ** 2
    ixx = ixx0 + 0.5 * mp * (ro2 + ri2)
    # Iyy about the CG: sum(I_own) + sum(m x^2) - m xc^2
    iyy = (iyy0 + mp * (3.0 * (ro2 + ri2) + grain_len ** 2) / 12.0 + mxx0 + mp * motor_x ** 2 - m * xc * xc)
    return m, xc, ixx, iyy
