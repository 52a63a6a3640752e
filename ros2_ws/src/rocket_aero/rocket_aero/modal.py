"""Time-varying modal basis over the burn (eqs 40 to 45, 52) and the modal integrator (eq. 39).

Basis: the first H elastic modes at several propellant masses are stacked (eq. 41) and
decomposed (eq. 42); the leading left singular vectors, with the two rigid-body vectors
(translation and rotation, which do not depend on the mass), form a fixed basis B. The
reduced matrices K_r = B^T K B and M_r(t) = B^T M(t) B (eq. 43; M(t) affine in the propellant
terms, so M_r(t) costs two scaled additions) give the instantaneous frequencies and shapes
N(t) = B V(t) (eqs 44, 45) from a small eigenproblem.

Integrator: the elastic state is kept in the basis coordinates (y, y'), continuous across
steps while the modes change. Each step projects it on the instantaneous mass-normalised
modes, advances every damped mode exactly over the step for a force held constant (the
discrete solution of x'' + 2 Z w x' + w^2 x = f), and maps back. Being exact, the update is
stable and accurate for any mode at any step; the d(M)/dt term of a varying mass is not modelled.
"""
from __future__ import annotations

import math

import numpy as np
import scipy.linalg

from .structure import elastic_modes


def correlation(a, b):
    """Modal correlation of eq. 52 for unit-scaled shapes: |a . b| / (|a| |b|) (1 parallel, 0 orthogonal)."""
    return float(abs(np.dot(a, b)) / (np.linalg.norm(a) * np.linalg.norm(b)))


class TimeVaryingModes:
    """Modes of a structure across the burn from a fixed SVD basis.

    Parameters
    ----------
    structure : VehicleStructure (K, mass_matrix(mp), propellant_terms(mp))
    modes : H, elastic modes retained
    basis_size : elastic SVD vectors kept (plus the two rigid vectors)
    snapshots : propellant masses [kg] of the exact analyses (eq. 41)
    """

    def __init__(self, structure, modes, basis_size, snapshots):
        self.structure = st = structure
        self.h = modes
        k = st.beam.K
        stack = []
        for mp in snapshots:
            _, phi = elastic_modes(k, st.mass_matrix(mp), st.beam.rigid_vectors(), count=modes)
            stack.append(phi / np.linalg.norm(phi, axis=0))
        u, sv, _ = np.linalg.svd(np.hstack(stack), full_matrices=False)
        self.singular_values = sv
        rigid = st.beam.rigid_vectors()
        q, _ = np.linalg.qr(np.hstack([rigid, u[:, :basis_size]]))
        self.basis = q                                   # (ndof, 2 + basis_size)
        self.k_r = q.T @ k @ q
        self.m_fixed_r = q.T @ st.m_fixed @ q
        self.m_line_r = q.T @ st.m_line @ q
        self.m_rot_r = q.T @ st.m_rot @ q

    def reduced_mass(self, mp):
        a, j = self.structure.propellant_terms(mp)
        return self.m_fixed_r + a * self.m_line_r + j * self.m_rot_r

    def at(self, mp):
        """(omega [rad/s] (H,), V (nb, H) mass-normalised on M_r, M_r) with mp kg of propellant."""
        m_r = self.reduced_mass(mp)
        w2, v = scipy.linalg.eigh(self.k_r, m_r)
        return np.sqrt(np.maximum(w2[2:2 + self.h], 0.0)), v[:, 2:2 + self.h], m_r

    def shapes(self, mp):
        """Full-DOF shapes N(t) = B V(t) and frequencies [Hz] (eq. 45)."""
        om, v, _ = self.at(mp)
        return om / (2 * math.pi), self.basis @ v

    def compare_exact(self, masses):
        """Per propellant mass: frequency error [-] and correlation (eq. 52) of each retained mode
        against the exact eigen-solution, and the exact modes' correlation with the full-mass ones."""
        st = self.structure
        _, phi0 = st.modes(masses[0], self.h)
        rows = []
        for mp in masses:
            f_ex, phi_ex = st.modes(mp, self.h)
            f_tv, phi_tv = self.shapes(mp)
            rows.append(dict(
                propellant_kg=float(mp),
                freq_exact_hz=f_ex.tolist(), freq_svd_hz=f_tv.tolist(),
                freq_error=(np.abs(f_tv - f_ex) / f_ex).tolist(),
                corr_svd_exact=[correlation(phi_tv[:, i], phi_ex[:, i]) for i in range(self.h)],
                corr_with_full=[correlation(phi0[:, i], phi_ex[:, i]) for i in range(self.h)]))
        return rows


def damped_step(omega, zeta, dt):
    """Coefficients of the exact step of x'' + 2 zeta omega x' + omega^2 x = f (f held), per mode.

    Returns (a11, a12, a21, a22, b1, b2): x+ = a11 x + a12 v + b1 f, v+ = a21 x + a22 v + b2 f.
    Underdamped (zeta < 1) modes with omega > 0.
    """
    omega = np.asarray(omega, dtype=float)
    wd = omega * math.sqrt(1.0 - zeta * zeta)
    e = np.exp(-zeta * omega * dt)
    c, s = np.cos(wd * dt), np.sin(wd * dt)
    zw = zeta * omega
    a11 = e * (c + zw / wd * s)
    a12 = e * s / wd
    a21 = -e * omega * omega / wd * s
    a22 = e * (c - zw / wd * s)
    # the static part f / omega^2 is the equilibrium the deviation decays to
    b1 = (1.0 - a11) / (omega * omega)
    b2 = -a21 / (omega * omega)
    return a11, a12, a21, a22, b1, b2


class ModalIntegrator:
    """Exact step of both bending planes in the basis coordinates (frozen: the state is the caller's).

    The state is (y, ydot), arrays (nb, 2) whose columns 0 and 1 are the pitch (x-z, w) and yaw
    (x-y, v) planes; ``initial_state()`` is at rest. The modes at a propellant mass are memoised
    (a pure function of it).
    """

    def __init__(self, modes: TimeVaryingModes, zeta: float):
        self.modes = modes
        self.zeta = zeta
        self.nb = modes.basis.shape[1]
        self._cache = None

    def initial_state(self) -> tuple:
        return np.zeros((self.nb, 2)), np.zeros((self.nb, 2))

    def _modal(self, mp, dt):
        key = (mp, dt)
        cache = self._cache
        if cache is None or cache[0] != key:
            om, v, m_r = self.modes.at(mp)
            cache = self._cache = (key, om, v, v.T @ m_r, damped_step(om, self.zeta, dt))
        return cache[1:]

    def modal_coordinates(self, y, ydot, mp, dt):
        """(omega, eta (H, 2), eta_dot (H, 2)) of state (y, ydot) on the modes at mp."""
        om, _, proj, _ = self._modal(mp, dt)
        return om, proj @ y, proj @ ydot

    def step(self, y, ydot, mp, dt, generalized_force):
        """(y, ydot) after dt from (y, ydot) with the basis-coordinate force B^T F (nb, 2) held."""
        om, v, proj, (a11, a12, a21, a22, b1, b2) = self._modal(mp, dt)
        eta, etad = proj @ y, proj @ ydot
        f = v.T @ generalized_force
        c = lambda a: a[:, None]  # noqa: E731
        eta_n = c(a11) * eta + c(a12) * etad + c(b1) * f
        etad_n = c(a21) * eta + c(a22) * etad + c(b2) * f
        return v @ eta_n, v @ etad_n
