"""Beam FE model, modes, time-varying basis, load mapping, modal dynamics, model updating."""
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from rocket_aero.loadmap import mpr_matrix, resultant
from rocket_aero.modal import ModalIntegrator, TimeVaryingModes, damped_step
from rocket_aero.model_update import fit, frequencies
from rocket_aero.structure import Beam, VehicleStructure, elastic_modes, mass_properties
from rocket_core.config_tools import with_fields


@pytest.fixture(scope="module")
def vehicle(mission):
    cfg, mm = mission
    return cfg, mm, VehicleStructure.from_config(cfg, mm)


def test_uniform_free_free_beam_matches_the_analytic_frequencies():
    # beta L = 4.7300, 7.8532, 10.9956 for a free-free Euler-Bernoulli beam: omega = (beta L)^2 sqrt(EI / (mu L^4))
    length, ei, mu = 2.941, 1.379851e5, 10.2006
    beam = Beam(np.linspace(0.0, length, 41), lambda s: ei)
    m = beam.line_mass_matrix(0.0, length, lambda s: mu, lambda s: 0.0)
    om, _ = elastic_modes(beam.K, m, beam.rigid_vectors(), count=3)
    beta_l = np.sqrt(om * math.sqrt(mu / ei)) * length
    assert beta_l == pytest.approx([4.7300, 7.8532, 10.9956], rel=1e-3)
    assert om[0] / (2 * math.pi) == pytest.approx(47.88, rel=1e-3)      # physics-notes 9.2


def test_a_restrained_beam_is_refused_as_not_free_free():
    beam = Beam(np.linspace(0.0, 1.0, 5), lambda s: 1.0)
    k = beam.K.copy()
    k[0, 0] += 1e3                       # a spring to ground at the tip
    with pytest.raises(ValueError, match="free-free"):
        elastic_modes(k, np.eye(beam.ndof), beam.rigid_vectors())


def test_structure_carries_the_mass_model_mass_cg_and_inertia(vehicle):
    cfg, mm, st = vehicle
    p0 = mm.motor.propellant_mass_kg
    for mp, t in ((p0, 0.0), (0.0, 100.0)):
        rigid = mm.at(t)
        mass, x_cg, iyy = mass_properties(st.beam, st.mass_matrix(mp))
        assert mass == pytest.approx(rigid.mass, rel=1e-6)
        assert x_cg == pytest.approx(rigid.x_cg, rel=1e-6)
        assert iyy == pytest.approx(rigid.iyy, rel=1e-5)
    # the paper's CG travel (Section 3.2)
    assert mass_properties(st.beam, st.mass_matrix(p0))[1] == pytest.approx(2.0965, abs=1e-3)
    assert mass_properties(st.beam, st.mass_matrix(0.0))[1] == pytest.approx(1.9288, abs=1e-3)


def test_elastic_modes_are_mass_orthogonal_to_the_rigid_body_motion(vehicle):
    _, mm, st = vehicle
    m = st.mass_matrix(mm.motor.propellant_mass_kg)
    _, phi = st.modes(mm.motor.propellant_mass_kg, 4)
    r = st.beam.rigid_vectors()
    assert np.abs(r.T @ m @ phi).max() < 1e-9 * np.abs(r.T @ m @ r).max()
    assert phi.T @ m @ phi == pytest.approx(np.eye(4), abs=1e-9)


def test_svd_basis_follows_the_exact_modes_across_the_burn(vehicle):
    # the paper's Section 3.8.3: minimum correlation about 0.97, frequency error at most about 2.6 %
    cfg, mm, st = vehicle
    sc = cfg.structure
    p0 = mm.motor.propellant_mass_kg
    tv = TimeVaryingModes(st, sc.modes, sc.basis_size, np.linspace(p0, 0.0, sc.snapshots))
    rows = tv.compare_exact(np.linspace(p0, 0.0, 23))      # between the snapshots too
    assert min(min(r["corr_svd_exact"]) for r in rows) > 0.97
    assert max(max(r["freq_error"]) for r in rows) < 0.026
    # at a snapshot the basis holds the exact mode: correlation 1
    assert min(rows[0]["corr_svd_exact"]) == pytest.approx(1.0, abs=1e-6)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(0.0, 2.941), st.floats(-1e4, 1e4)), min_size=1, max_size=40),
       st.floats(1.8, 2.2))
def test_load_mapping_conserves_force_and_moment(loads, x_cg):
    beam = Beam(np.linspace(0.0, 2.941, 31), lambda s: 1e5, joints=None)
    s = np.array([p for p, _ in loads])
    f = np.array([q for _, q in loads])
    nodal = mpr_matrix(beam, s) @ f
    total, moment = resultant(beam, nodal, x_cg)
    scale = np.abs(f).sum() + 1.0
    assert total == pytest.approx(f.sum(), abs=1e-9 * scale)
    assert moment == pytest.approx(np.dot(f, s - x_cg), abs=1e-9 * scale * 3.0)


def _full_basis(st, mp):
    n_el = st.beam.ndof - 2
    return TimeVaryingModes(st, n_el, n_el, [mp])


def test_modal_dynamics_settle_to_the_static_fe_deflection(vehicle):
    _, mm, st = vehicle
    beam = st.beam
    tv = _full_basis(st, 0.0)
    integ = ModalIntegrator(tv, zeta=0.05)
    rng = np.random.default_rng(3)
    load = np.zeros(beam.ndof)
    load[beam.w_dof] = rng.normal(0.0, 50.0, len(beam.nodes))
    y, ydot = integ.initial_state()
    for _ in range(1500):
        y, ydot = integ.step(y, ydot, 0.0, 0.01, np.stack([tv.basis.T @ load, np.zeros(tv.basis.shape[1])], axis=1))
    u_modal = tv.basis @ y[:, 0]
    # the FE model's static deflection of a free body (inertia relief): K u = F - M R a, R^T M u = 0
    m = st.mass_matrix(0.0)
    r = beam.rigid_vectors()
    n = beam.ndof
    a = np.block([[beam.K, m @ r], [r.T @ m, np.zeros((2, 2))]])
    u_static = np.linalg.solve(a, np.concatenate([load, np.zeros(2)]))[:n]
    assert np.linalg.norm(u_modal - u_static) < 1e-6 * np.linalg.norm(u_static)


def test_free_vibration_decays_at_the_configured_damping_ratio():
    omega, zeta, dt = 2 * math.pi * 55.0, 0.02, 1e-4
    a11, a12, a21, a22, _, _ = damped_step(np.array([omega]), zeta, dt)
    x, v, xs = 1.0, 0.0, []
    for _ in range(20000):
        x, v = float(a11[0] * x + a12[0] * v), float(a21[0] * x + a22[0] * v)
        xs.append(x)
    xs = np.array(xs)
    peaks = [i for i in range(1, len(xs) - 1) if xs[i - 1] < xs[i] > xs[i + 1]]
    delta = math.log(xs[peaks[0]] / xs[peaks[5]]) / 5.0          # logarithmic decrement
    assert delta / math.sqrt(4 * math.pi ** 2 + delta ** 2) == pytest.approx(zeta, rel=1e-3)
    # period of the damped oscillation
    assert (peaks[5] - peaks[0]) * dt / 5 == pytest.approx(2 * math.pi / (omega * math.sqrt(1 - zeta ** 2)), abs=dt)


def test_exact_step_is_stable_for_a_mode_far_above_the_step_rate():
    a11, a12, a21, a22, _, _ = damped_step(np.array([2 * math.pi * 5000.0]), 0.02, 0.01)
    eig = np.linalg.eigvals(np.array([[a11[0], a12[0]], [a21[0], a22[0]]]))
    assert np.all(np.abs(eig) <= 1.0)


def test_rigid_rotation_is_an_incidence_change(vehicle):
    """Rotating the whole body by delta changes the loads exactly as the database's incidence slopes."""
    from rocket_aero.aeroelastic import AeroelasticModel, ElasticState
    from rocket_aero.model import AeroModel
    from rocket_core.types import AeroOutput
    cfg, mm, _ = vehicle
    ae = AeroelasticModel.from_config(cfg, mm)
    aero_model = AeroModel.from_config(cfg, mm)
    c = aero_model.coefficients(1.5, math.radians(2.0), math.radians(1.0), mm.at(2.0).mass, True)
    delta = 1e-3
    r = ae.structure.beam.rigid_vectors()[:, 1]        # w = s, w' = 1: tail down, nose up
    y = np.stack([ae.modes.basis.T @ r * delta, ae.modes.basis.T @ r * 2 * delta], axis=1)
    deformed = ElasticState(y, np.zeros_like(y))

    class S:
        t, step, x_cg, thrust_force_body = 2.0, 200, mm.at(2.0).x_cg, (0.0, 0.0, 0.0)
    aero = AeroOutput(2.0, 200, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 500.0, 1e5, c)
    _, (fed, out) = ae.step(deformed, S, aero)
    assert out.delta_cn == pytest.approx(c.dcn_dalpha * delta, rel=1e-9)
    assert out.delta_cm == pytest.approx(c.dcm_dalpha * delta, rel=1e-9)
    assert out.delta_cy == pytest.approx(c.dcy_dbeta * 2 * delta, rel=1e-9)
    assert out.delta_cn_yaw == pytest.approx(c.dcn_yaw_dbeta * 2 * delta, rel=1e-9)
    # one-way coupling (the default): the increments are fed into the loads dynamics receives
    assert cfg.structure.coupling == "one_way"
    assert fed.coefficients.cn == pytest.approx(c.cn + out.delta_cn, rel=1e-12)
    assert fed.force_body[2] == pytest.approx(-1e5 * c.s_ref * out.delta_cn, rel=1e-9)
    assert fed.moment_body[1] == pytest.approx(1e5 * c.s_ref * c.d_ref * out.delta_cm, rel=1e-9)


def test_model_updating_recovers_a_known_joint_stiffness(vehicle):
    cfg, mm, _ = vehicle
    joints = [{"position_from_nose_m": 0.695, "stiffness_nm_per_rad": 1e9},
              {"position_from_nose_m": 2.81, "stiffness_nm_per_rad": 1e9}]
    c2 = with_fields(cfg, "structure", joints=joints)
    truth = {"joint_stiffness": 3.0e4}
    targets = frequencies(c2, mm, truth, 2)
    res = fit(c2, mm, targets, ["joint_stiffness"], start={"joint_stiffness": 1e7})
    assert res.values["joint_stiffness"] == pytest.approx(3.0e4, rel=0.01)
    # two parameters from two frequencies
    truth2 = {"joint_stiffness": 8.0e4, "modulus_scale": 0.6}
    res2 = fit(c2, mm, frequencies(c2, mm, truth2, 2), ["joint_stiffness", "modulus_scale"])
    assert res2.values["joint_stiffness"] == pytest.approx(8.0e4, rel=0.01)
    assert res2.values["modulus_scale"] == pytest.approx(0.6, rel=0.01)
