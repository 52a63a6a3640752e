"""The strapdown's float arithmetic against independent references: scipy's rotation vectors, numpy's
matrix product and the SVD's polar factor."""
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rocket_virtual_sensor.strapdown import matmul3, orthonormalize, rotvec_to_dcm


@pytest.mark.parametrize("angle", [0.0, 1e-9, 3e-5, 9.99e-5, 1.001e-4, 0.01, 1.0, 3.0])
def test_rotvec_to_dcm_matches_scipy(angle):
    axis = np.array([0.3, -0.5, 0.81])
    phi = axis / np.linalg.norm(axis) * angle
    m = np.array(rotvec_to_dcm(tuple(phi)))
    assert np.abs(m - Rotation.from_rotvec(phi).as_matrix()).max() < 2e-16 * 8
    assert np.abs(m @ m.T - np.eye(3)).max() < 1e-15


def test_matmul3_is_the_matrix_product():
    rng = np.random.default_rng(5)
    a, b = rng.normal(size=(3, 3)), rng.normal(size=(3, 3))
    got = np.array(matmul3(tuple(map(tuple, a)), tuple(map(tuple, b))))
    assert np.abs(got - a @ b).max() < 1e-14


@pytest.mark.parametrize("eps", [1e-15, 1e-9, 1e-4, 1e-2])
def test_orthonormalize_gives_the_polar_factor(eps):
    """The nearest rotation (U V^T of the SVD) of a rotation perturbed by eps, to rounding."""
    rng = np.random.default_rng(7)
    r = Rotation.from_rotvec([0.4, -1.2, 2.0]).as_matrix()
    c = r @ (np.eye(3) + eps * rng.normal(size=(3, 3)))
    u, _, vt = np.linalg.svd(c)
    got = np.array(orthonormalize(tuple(map(tuple, c.tolist()))))
    assert np.abs(got - u @ vt).max() < 1e-14
    assert np.abs(got @ got.T - np.eye(3)).max() < 1e-15
    assert np.linalg.det(got) == pytest.approx(1.0, abs=1e-15)


def test_orthonormalize_refuses_a_matrix_far_from_a_rotation():
    with pytest.raises(ValueError, match="away from a rotation"):
        orthonormalize(((2.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)))
    assert math.isfinite(orthonormalize(((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)))[0][0])
