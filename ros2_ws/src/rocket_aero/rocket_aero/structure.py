"""Free-free beam finite-element model of the vehicle and its modal analysis (eqs 33 to 39).

Euler-Bernoulli two-node elements (physics-notes 9.1), DOFs per node [w, theta = dw/ds],
s the station from the nose tip. Bending is the same in the pitch (x-z) and yaw (x-y)
planes for this axisymmetric beam, so one plane's matrices serve both and the modes come
in pairs (the paper's modes 1/2 and 3/4; its mode 5, a shell "radial" mode, has no beam
counterpart).

Mass: every distributed or point mass is added through the element's Hermite shape
functions (consistent mass), so the model's mass, CG and transverse inertia equal those of
the rigid-body mass model exactly: the shells, the motor hardware and the propellant as
line masses with their sectional rotary inertia, the fins and the internal components as
point masses with their own rotary inertia (Tables 8 and 9). The propellant enters as
M(t) = M_fixed + m_p(t) M_line + j_p(t) M_rot, the grain a hollow cylinder whose inner
radius grows as the propellant burns (as the mass model), so the mass matrix is affine in
two scalars. Joints are rotational springs between two rotations at one node.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from rocket_core.geometry import Outline

_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(4)


def hermite(xi, length):
    """Hermite shape functions N(xi) [4] and their s-derivatives N'(xi) [4] on an element."""
    xi = np.asarray(xi, dtype=float)
    n = np.stack([1 - 3 * xi ** 2 + 2 * xi ** 3, length * (xi - 2 * xi ** 2 + xi ** 3),
                  3 * xi ** 2 - 2 * xi ** 3, length * (-xi ** 2 + xi ** 3)], axis=-1)
    dn = np.stack([(-6 * xi + 6 * xi ** 2) / length, 1 - 4 * xi + 3 * xi ** 2,
                   (6 * xi - 6 * xi ** 2) / length, -2 * xi + 3 * xi ** 2], axis=-1)
    return n, dn


def element_stiffness(ei, length):
    l = length
    return (ei / l ** 3) * np.array([[12, 6 * l, -12, 6 * l], [6 * l, 4 * l * l, -6 * l, 2 * l * l],
                                     [-12, -6 * l, 12, -6 * l], [6 * l, 2 * l * l, -6 * l, 4 * l * l]])


@dataclass(frozen=True)
class LineMass:
    """Mass per length mu(s) [kg/m] and rotary inertia per length j(s) [kg m] over [a, b]."""

    name: str
    a: float
    b: float
    mu: object          # callable s -> kg/m
    j: object           # callable s -> kg m (transverse inertia of the section per length)


@dataclass(frozen=True)
class PointMass:
    name: str
    s: float
    mass: float
    rotary: float       # own transverse inertia [kg m^2]


class Beam:
    """Assembled free-free beam: stiffness K and mass matrices on the node DOFs.

    Parameters
    ----------
    nodes : increasing stations [m], the joints among them
    ei : callable s -> bending stiffness EI [N m^2] (averaged over each element by Gauss quadrature)
    joints : {station: rotational stiffness [N m/rad]}; each splits the rotation at that node
    """

    def __init__(self, nodes, ei, joints=None):
        self.nodes = np.asarray(nodes, dtype=float)
        if np.any(np.diff(self.nodes) <= 0):
            raise ValueError("beam nodes must increase")
        joints = dict(joints or {})
        # DOF numbering: w_i, theta_i (left), theta_i (right, only at a joint)
        self.w_dof, self.th_left, self.th_right = [], [], []
        self.joint_nodes = {}
        n = 0
        for i, s in enumerate(self.nodes):
            self.w_dof.append(n)
            self.th_left.append(n + 1)
            n += 2
            k = next((v for p, v in joints.items() if abs(p - s) < 1e-9), None)
            if k is not None:
                self.joint_nodes[i] = k
                self.th_right.append(n)
                n += 1
            else:
                self.th_right.append(n - 1)
        if len(self.joint_nodes) != len(joints):
            raise ValueError("every joint must sit on a node")
        self.ndof = n
        self.K = np.zeros((n, n))
        for e in range(len(self.nodes) - 1):
            a, b = self.nodes[e], self.nodes[e + 1]
            sg = 0.5 * (a + b) + 0.5 * (b - a) * _GAUSS_X
            ei_e = float(np.sum(_GAUSS_W * np.array([ei(x) for x in sg])) / 2.0)
            d = self.element_dofs(e)
            self.K[np.ix_(d, d)] += element_stiffness(ei_e, b - a)
        for i, k in self.joint_nodes.items():
            d = [self.th_left[i], self.th_right[i]]
            self.K[np.ix_(d, d)] += k * np.array([[1.0, -1.0], [-1.0, 1.0]])

    def element_dofs(self, e):
        return [self.w_dof[e], self.th_right[e], self.w_dof[e + 1], self.th_left[e + 1]]

    def locate(self, s):
        """(element, xi, length) of a station."""
        e = int(np.clip(np.searchsorted(self.nodes, s, side="right") - 1, 0, len(self.nodes) - 2))
        a, b = self.nodes[e], self.nodes[e + 1]
        return e, (s - a) / (b - a), b - a

    def interpolation(self, s):
        """Rows mapping the DOFs to w(s) and w'(s): (ndof,), (ndof,)."""
        e, xi, length = self.locate(s)
        n, dn = hermite(xi, length)
        rw, rs = np.zeros(self.ndof), np.zeros(self.ndof)
        d = self.element_dofs(e)
        rw[d] = n
        rs[d] = dn
        return rw, rs

    def point_mass_matrix(self, s, mass, rotary=0.0):
        rw, rs = self.interpolation(s)
        return mass * np.outer(rw, rw) + rotary * np.outer(rs, rs)

    def line_mass_matrix(self, a, b, mu, j):
        """Consistent mass of a line mass over [a, b] (Gauss quadrature on each element piece).

        A part beyond an end of the beam (a nozzle past the boattail) rides rigidly on the end
        node: w(s) = w_end + theta_end (s - s_end).
        """
        m = np.zeros((self.ndof, self.ndof))
        for e in range(len(self.nodes) - 1):
            lo, hi = max(a, self.nodes[e]), min(b, self.nodes[e + 1])
            if hi <= lo:
                continue
            length = self.nodes[e + 1] - self.nodes[e]
            sg = 0.5 * (lo + hi) + 0.5 * (hi - lo) * _GAUSS_X
            wg = 0.5 * (hi - lo) * _GAUSS_W
            n, dn = hermite((sg - self.nodes[e]) / length, length)
            mu_g = np.array([mu(x) for x in sg]) * wg
            j_g = np.array([j(x) for x in sg]) * wg
            d = self.element_dofs(e)
            m[np.ix_(d, d)] += n.T @ (mu_g[:, None] * n) + dn.T @ (j_g[:, None] * dn)
        for lo, hi, node, th in ((a, min(b, self.nodes[0]), 0, self.th_left[0]),
                                 (max(a, self.nodes[-1]), b, len(self.nodes) - 1, self.th_right[-1])):
            if hi <= lo:
                continue
            sg = 0.5 * (lo + hi) + 0.5 * (hi - lo) * _GAUSS_X
            wg = 0.5 * (hi - lo) * _GAUSS_W
            for x, w in zip(sg, wg):
                rw, rs = np.zeros(self.ndof), np.zeros(self.ndof)
                rw[self.w_dof[node]] = 1.0
                rw[th] = x - self.nodes[node]
                rs[th] = 1.0
                m += w * (mu(x) * np.outer(rw, rw) + j(x) * np.outer(rs, rs))
        return m

    def rigid_vectors(self):
        """Translation and rotation about the nose tip, (ndof, 2)."""
        r = np.zeros((self.ndof, 2))
        r[self.w_dof, 0] = 1.0
        r[self.w_dof, 1] = self.nodes
        r[self.th_left, 1] = 1.0
        r[self.th_right, 1] = 1.0
        return r


def mass_properties(beam: Beam, m):
    """(mass, x_cg, Iyy about the CG) of a mass matrix."""
    r = beam.rigid_vectors()
    mm = r.T @ m @ r
    mass = mm[0, 0]
    x_cg = mm[0, 1] / mass
    return mass, x_cg, mm[1, 1] - mass * x_cg ** 2


def elastic_modes(k, m, rigid, count=None):
    """Undamped elastic modes of K phi = omega^2 M phi, the rigid-body modes separated exactly.

    The eigenproblem is solved on the M-orthogonal complement of the rigid vectors (which K
    must annihilate: a free-free model), so no eigenvalue threshold decides what is rigid.
    Returns (omega [rad/s], shapes (ndof, count)), shapes mass-normalised (phi^T M phi = 1).
    """
    kr = k @ rigid
    if np.abs(kr).max() > 1e-9 * np.abs(k).max() * max(1.0, np.abs(rigid).max()):
        raise ValueError("the stiffness matrix restrains a rigid-body motion (not a free-free model)")
    q = scipy.linalg.null_space((m @ rigid).T)
    w2, psi = scipy.linalg.eigh(q.T @ k @ q, q.T @ m @ q)
    if w2[0] <= 0:
        raise ValueError(f"the free-free model has a mechanism: elastic eigenvalue {w2[0]:.3g}")
    stop = count
    return np.sqrt(w2[:stop]), q @ psi[:, :stop]


def mesh(stations, element_size):
    """Nodes: every given station, each interval divided into elements no longer than element_size."""
    st = np.unique(np.asarray(stations, dtype=float))
    out = [st[0]]
    for a, b in zip(st[:-1], st[1:]):
        n = max(1, int(math.ceil((b - a) / element_size - 1e-9)))
        out.extend(np.linspace(a, b, n + 1)[1:])
    return np.array(out)


def tube_section(r_out, thickness):
    """(area, second moment of area) of a circular tube, solid where the wall fills it."""
    ri = max(r_out - thickness, 0.0)
    return math.pi * (r_out ** 2 - ri ** 2), 0.25 * math.pi * (r_out ** 4 - ri ** 4)


class VehicleStructure:
    """The Ad Astra II (or any mission file's vehicle) as a beam with a time-varying mass matrix.

    Parameters
    ----------
    vehicle, structure : the ``vehicle`` and ``structure`` sections
    mass_model : MassModel (fins, components, motor: the same parts as the rigid-body model)
    element_size, modulus_scale, joint_stiffness : overrides of the config (for studies and
        model updating); joint_stiffness replaces every joint's stiffness.
    rotary_overrides : {component name: own transverse inertia [kg m^2]}, e.g. Table 9's
        payload value as printed (which the config refuses as impossible for its dimensions).
    """

    @classmethod
    def from_config(cls, cfg, mass_model, **overrides) -> "VehicleStructure":
        """The structure of a mission config (its vehicle and structure sections), with study overrides."""
        return cls(cfg.vehicle, cfg.structure, mass_model, **overrides)

    def __init__(self, vehicle, structure, mass_model, element_size=None, modulus_scale=None, joint_stiffness=None,
                 rotary_overrides=None):
        v, sc = vehicle, structure
        self.outline = out = Outline.from_vehicle(v)
        self.length = out.length
        self.element_size = element_size or sc.element_size_m
        self.modulus_scale = modulus_scale if modulus_scale is not None else sc.modulus_scale
        mats = v.materials
        t_body = v.body.wall_thickness_m
        walls = {"nose": sc.nose_wall_thickness_m or t_body, "body": t_body,
                 "boattail": sc.boattail_wall_thickness_m or t_body}
        sections = [("nose", 0.0, out.nose_length, v.nose.material),
                    ("body", out.nose_length, out.nose_length + out.body_length, v.body.material)]
        if out.boattail_length > 0:
            sections.append(("boattail", out.nose_length + out.body_length, out.length, v.boattail.material))
        self.sections = sections
        joints = {j.position_from_nose_m: (joint_stiffness if joint_stiffness is not None else j.stiffness_nm_per_rad)
                  for j in sc.joints}
        stations = [0.0, out.length] + [a for _, a, _, _ in sections] + list(joints)
        nodes = mesh(stations, self.element_size)

        def section_of(s):
            for name, a, b, mat in sections:
                if s <= b + 1e-12:
                    return name, mat
            return sections[-1][0], sections[-1][3]

        def ei(s):
            name, mat = section_of(s)
            _, i = tube_section(float(out.r(s)), walls[name])
            return self.modulus_scale * mats[mat].youngs_modulus_pa * i

        self.beam = beam = Beam(nodes, ei, joints)
        # shells: the mass model's thin shell (rho t 2 pi r sqrt(1 + r'^2)), section inertia r^2/2 per mass
        m_fixed = np.zeros((beam.ndof, beam.ndof))
        for name, a, b, mat in sections:
            rho, t = mats[mat].density_kgpm3, walls[name]
            xs = np.linspace(a, b, 2001)
            slope = np.gradient(out.r(xs), xs)

            def mu(s, rho=rho, t=t, xs=xs, slope=slope):
                return rho * t * 2 * math.pi * float(out.r(s)) * math.sqrt(1 + float(np.interp(s, xs, slope)) ** 2)

            m_fixed += beam.line_mass_matrix(a, b, mu, lambda s, mu=mu: 0.5 * float(out.r(s)) ** 2 * mu(s))
        overrides = dict(rotary_overrides or {})
        self.point_masses = []
        for p in mass_model.breakdown():
            if p.name in ("nose", "body", "boattail", "motor_hardware"):
                continue
            rot = overrides.pop(p.name, p.iyy)
            self.point_masses.append(PointMass(p.name, p.x, p.mass, rot))
            m_fixed += beam.point_mass_matrix(p.x, p.mass, rot)
        if overrides:
            raise ValueError(f"rotary_overrides names unknown components {sorted(overrides)}")
        mc = v.motor
        lg, xm = mc.grain_length_m, mc.position_from_nose_m
        a, b = xm - 0.5 * lg, xm + 0.5 * lg
        hw = mass_model.motor.hardware_mass_kg
        rc = mc.case_radius_m
        m_fixed += beam.line_mass_matrix(a, b, lambda s: hw / lg, lambda s: hw / lg * 0.5 * rc * rc)
        self.m_fixed = m_fixed
        # propellant: per kg (line) and per kg m^2 of section inertia j_p = m_p (ro^2 + ri^2) / 4
        self.m_line = beam.line_mass_matrix(a, b, lambda s: 1.0 / lg, lambda s: 0.0)
        self.m_rot = beam.line_mass_matrix(a, b, lambda s: 0.0, lambda s: 1.0 / lg)
        self.mass_model = mass_model

    def propellant_terms(self, mp):
        """(m_p, j_p) of the affine mass matrix for mp kg of propellant."""
        ri = self.mass_model.grain_inner_radius(mp)
        return mp, 0.25 * mp * (self.mass_model.grain_ro ** 2 + ri ** 2)

    def mass_matrix(self, mp):
        a, j = self.propellant_terms(mp)
        return self.m_fixed + a * self.m_line + j * self.m_rot

    def modes(self, mp, count=None):
        """(frequencies [Hz], shapes) of the elastic modes with mp kg of propellant."""
        om, phi = elastic_modes(self.beam.K, self.mass_matrix(mp), self.beam.rigid_vectors(), count=count)
        return om / (2 * math.pi), phi
