"""Aeroelastic model run by the aero node at every exchange step (the paper's Sections 2.6 to 2.8).

Per step k, from the rigid loads of the database:

1. the normal and side force split into the body distribution and the fins (loadmap), both
   planes, plus the thrust's lateral component at the nozzle, mapped to the beam nodes (MPR);
2. the deformed shape of step k (the elastic state at t_k) changes the local incidence along
   the body by the elastic slope, alpha(s) = alpha + w'(s), beta(s) = beta + v'(s) (w along
   body z, v along body y, s aft from the nose), and the fins by their root chord's rotation;
   with the local normal-force slopes, fitted like the loads to the database's dC_N/dalpha and
   dC_m/dalpha, this gives the load increments dC_N, dC_m, dC_Y, dC_n;
3. ``coupling``: 'none' reports the increments only; 'one_way' (the paper's Section 2.8) adds
   them to the loads fed to the flight while the structure is driven by the rigid loads;
   'two_way' drives the structure with the increments too;
4. the modal state advances exactly from t_k to t_k+1 with those loads held (modal.py).

The structure is free-free: the elastic modes are mass-orthogonal to the rigid-body ones, so
uniform gravity and the rigid-body accelerations (inertia relief) need no separate term.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocket_core.loadmodel import AeroCoefficients
from rocket_core.types import AeroOutput

from .generator import Generator
from .loadmap import LoadShapes, mpr_matrix, split_body_fins
from .modal import ModalIntegrator, TimeVaryingModes
from .structure import VehicleStructure


@dataclass(frozen=True)
class ElasticOutput:
    """The aeroelastic state at t_k (rocket_msgs/AeroelasticState)."""

    t: float
    step: int
    coupling: str
    frequencies_hz: tuple
    eta_pitch: tuple
    eta_pitch_rate: tuple
    eta_yaw: tuple
    eta_yaw_rate: tuple
    nose_tip_body: tuple          # elastic deflection of the nose tip in body FRD [m]: (0, v, w)
    delta_cn: float = 0.0
    delta_cm: float = 0.0
    delta_cy: float = 0.0
    delta_cn_yaw: float = 0.0
    delta_force_body: tuple = (0.0, 0.0, 0.0)
    delta_moment_body: tuple = (0.0, 0.0, 0.0)

    @property
    def nose_tip_deflection(self) -> float:
        return math.hypot(self.nose_tip_body[1], self.nose_tip_body[2])


@dataclass(frozen=True)
class ElasticState:
    """The modal state carried between exchange steps: basis coordinates and their rates (nb, 2),
    columns the pitch and yaw planes (empty when the structure is off)."""

    y: np.ndarray = None
    ydot: np.ndarray = None


def build(cfg, mass_model) -> tuple:
    """(AeroelasticModel, its initial ElasticState) of a mission config."""
    model = AeroelasticModel.from_config(cfg, mass_model)
    return model, model.initial_state()


class AeroelasticModel:
    """Structure, time-varying modes and load mapping of one vehicle (frozen once built).

    ``step(state, vehicle, aero) -> (state, (aero, ElasticOutput))`` once per exchange step; the
    modal state is the ``ElasticState``.

    Parameters
    ----------
    structure : the ``structure`` section (modes, basis, damping, coupling)
    vehicle, aero : the ``vehicle`` and ``aero`` sections (the beam, the load shapes' generator)
    dt : exchange step [s]
    mass_model : MassModel
    mach_points : Mach points of the load shapes (default: the aero section's database points)
    """

    @classmethod
    def from_config(cls, cfg, mass_model, mach_points=None) -> "AeroelasticModel":
        return cls(cfg.structure, cfg.vehicle, cfg.aero, cfg.mission.exchange_step_s, mass_model, mach_points,
                   cfg.mission.pad_hold_s)

    def __init__(self, structure, vehicle, aero, dt, mass_model, mach_points=None, t_ignition=0.0):
        sc = structure
        self.enabled = sc.enabled
        self.coupling = sc.coupling if sc.enabled else "none"
        self.dt = dt
        self.mass_model = mass_model
        self.t_ignition = t_ignition          # sim time of ignition (after a pad hold)
        if not self.enabled:
            return
        self.structure = st = VehicleStructure(vehicle, sc, mass_model)
        p0 = mass_model.motor.propellant_mass_kg
        self.modes = TimeVaryingModes(st, sc.modes, sc.basis_size, np.linspace(p0, 0.0, sc.snapshots))
        self.integrator = ModalIntegrator(self.modes, sc.damping_ratio)
        gen = Generator(vehicle, aero, mass_model)
        self.shapes = LoadShapes(gen, mach_points if mach_points is not None else aero.mach_points)
        beam, b = st.beam, self.modes.basis
        sh = self.shapes
        s_st = sh.stations
        bt_st = b.T @ mpr_matrix(beam, s_st)                                     # (nb, n_st)
        slope_st = np.array([beam.interpolation(s)[1] for s in s_st]) @ b        # (n_st, nb)
        f = gen.fins
        le, te = f.root_le_x, f.root_le_x + f.root_chord
        self.fin_slope = (beam.interpolation(te)[0] - beam.interpolation(le)[0]) / f.root_chord @ b  # (nb,)
        self.nose_row = beam.interpolation(0.0)[0] @ b
        self.bt_nozzle = b.T @ mpr_matrix(beam, [st.length])[:, 0]
        # per Mach point of the shapes, everything the step needs is linear in the shape, so it is
        # precomputed and interpolated with the shapes' Mach weights
        self.pre = dict(
            force=sh.shape @ bt_st.T,                                  # (n_mach, nb): B^T T shape
            slope=sh.shape @ slope_st,                                 # sum shape_i w'_i  -> (n_mach, nb)
            slope_s=(sh.shape * s_st) @ slope_st,                      # sum shape_i s_i w'_i
            feedback=np.einsum("ks,ms,sn->kmn", bt_st, sh.shape, slope_st).transpose(1, 0, 2),  # (n_mach, nb, nb)
            fin=np.array([b.T @ mpr_matrix(beam, [x])[:, 0] for x in sh.fin_cp]),            # (n_mach, nb)
            body_cp=sh.body_cp, fin_cp=sh.fin_cp)

    def initial_state(self) -> ElasticState:
        """At rest (undeformed)."""
        return ElasticState(*self.integrator.initial_state()) if self.enabled else ElasticState()

    def _interp(self, key, i, w):
        a = self.pre[key]
        return (1.0 - w) * a[i] + w * a[i + 1]

    def propellant(self, t):
        """Propellant left [kg] at sim time t."""
        return self.mass_model.motor.propellant(max(t - self.t_ignition, 0.0))

    def step(self, es: ElasticState, state, aero: AeroOutput):
        """(ElasticState at k+1, (aero output with the increments applied per the coupling, ElasticOutput))
        at step k: the deformed shape of state es gives the increments; the modes advance over the step
        under the loads of step k."""
        if not self.enabled:
            return es, (aero, ElasticOutput(state.t, state.step, "none", (), (), (), (), (), (0.0, 0.0, 0.0)))
        c = aero.coefficients
        mp = self.propellant(state.t)
        i, w = self.shapes.weights(c.mach)
        xb, xf = self._interp("body_cp", i, w), self._interp("fin_cp", i, w)
        x_cg, d = state.x_cg, c.d_ref
        qs = aero.dynamic_pressure * c.s_ref
        # deformed shape at t_k: local incidence changes (pitch: w' -> alpha, yaw: v' -> beta)
        y = es.y
        sum_slope = self._interp("slope", i, w) @ y          # (2,): sum shape_i slope_i, per plane
        sum_slope_s = self._interp("slope_s", i, w) @ y      # sum shape_i s_i slope_i
        fin_slope = self.fin_slope @ y
        a1, b1 = split_body_fins(c.dcn_dalpha, c.dcm_dalpha * d, x_cg, xb, xf)
        a1y, b1y = split_body_fins(c.dcy_dbeta, c.dcn_yaw_dbeta * d, x_cg, xb, xf)
        mom = x_cg * sum_slope - sum_slope_s                 # sum shape_i (x_cg - s_i) slope_i
        dcn = a1 * sum_slope[0] + b1 * fin_slope[0]
        dcm = (a1 * mom[0] + b1 * (x_cg - xf) * fin_slope[0]) / d
        dcy = a1y * sum_slope[1] + b1y * fin_slope[1]
        dcnw = (a1y * mom[1] + b1y * (x_cg - xf) * fin_slope[1]) / d
        # structural loads (generalized, basis coordinates): rigid, plus the increments if two-way
        a, bf = split_body_fins(c.cn, c.cm * d, x_cg, xb, xf)
        ay, bfy = split_body_fins(c.cy, c.cn_yaw * d, x_cg, xb, xf)
        g_body, g_fin = self._interp("force", i, w), self._interp("fin", i, w)
        tf = state.thrust_force_body
        # C_N acts along -z (pitch plane), C_Y along +y (yaw plane)
        g_pitch = -qs * (a * g_body + bf * g_fin) + tf[2] * self.bt_nozzle
        g_yaw = qs * (ay * g_body + bfy * g_fin) + tf[1] * self.bt_nozzle
        if self.coupling == "two_way":
            fb = self._interp("feedback", i, w) @ y          # (nb, 2): B^T T (shape * slope)
            g_pitch = g_pitch - qs * (a1 * fb[:, 0] + b1 * fin_slope[0] * g_fin)
            g_yaw = g_yaw + qs * (a1y * fb[:, 1] + b1y * fin_slope[1] * g_fin)
        gen_force = np.stack([g_pitch, g_yaw], axis=1)
        om, eta, etad = self.integrator.modal_coordinates(es.y, es.ydot, mp, self.dt)
        nose = self.nose_row @ y
        df = (0.0, qs * dcy, -qs * dcn)
        dm = (0.0, qs * d * dcm, qs * d * dcnw)
        out = ElasticOutput(state.t, state.step, self.coupling, tuple(om / (2 * math.pi)),
                            tuple(eta[:, 0]), tuple(etad[:, 0]), tuple(eta[:, 1]), tuple(etad[:, 1]),
                            (0.0, float(nose[1]), float(nose[0])), float(dcn), float(dcm), float(dcy),
                            float(dcnw), df, dm)
        es = ElasticState(*self.integrator.step(es.y, es.ydot, mp, self.dt, gen_force))
        if self.coupling == "none":
            return es, (aero, out)
        f, m = aero.force_body, aero.moment_body
        # explicit constructors: dataclasses.replace costs more than the rest of this step
        cf = AeroCoefficients(
            mach=c.mach, alpha=c.alpha, beta=c.beta, s_ref=c.s_ref, d_ref=c.d_ref, ca=c.ca, cn=c.cn + dcn,
            cy=c.cy + dcy, cm=c.cm + dcm, cn_yaw=c.cn_yaw + dcnw, cl_roll=c.cl_roll, dca_dalpha=c.dca_dalpha,
            dca_dbeta=c.dca_dbeta, dcn_dalpha=c.dcn_dalpha, dcm_dalpha=c.dcm_dalpha, dcy_dbeta=c.dcy_dbeta,
            dcn_yaw_dbeta=c.dcn_yaw_dbeta, cmq=c.cmq, cnr=c.cnr, clp=c.clp, mach_clamped=c.mach_clamped)
        fed = AeroOutput(aero.t, aero.step, (f[0], f[1] + df[1], f[2] + df[2]), (m[0], m[1] + dm[1], m[2] + dm[2]),
                         aero.airspeed, aero.dynamic_pressure, cf)
        return es, (fed, out)

    def loop_gain(self, c, dynamic_pressure, x_cg, propellant_kg):
        """Spectral radius of the static two-way loop (deflection -> load increments -> deflection)
        in the pitch plane at one flight condition; below 1 the two-way coupling converges
        (no static divergence), and the two-way correction is about gain / (1 - gain) of the deflection."""
        i, w = self.shapes.weights(c.mach)
        xb, xf = self._interp("body_cp", i, w), self._interp("fin_cp", i, w)
        a1, b1 = split_body_fins(c.dcn_dalpha, c.dcm_dalpha * c.d_ref, x_cg, xb, xf)
        qs = dynamic_pressure * c.s_ref
        g = -qs * (a1 * self._interp("feedback", i, w) + b1 * np.outer(self._interp("fin", i, w), self.fin_slope))
        om, v, _ = self.modes.at(propellant_kg)
        loop = (v.T @ g @ v) / (om ** 2)[:, None]
        return float(np.max(np.abs(np.linalg.eigvals(loop))))
