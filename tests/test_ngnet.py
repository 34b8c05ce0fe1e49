"""Normalized Gaussian network (Appendix B): the factorized local basis against the
dense formula of Eq. 32, finite-difference gradients, and truncation."""

import numpy as np
import pytest

from hjbrl.core import ngnet

PI = np.pi


def pendulum_grid(tol=0.0, width=1.0):
    return ngnet.make_grid((15, 15), (-PI, -2.5 * PI), (PI, 2.5 * PI), (True, False), width, tol)


def dense_eq32(grid, x):
    """b_k(x) = a_k / sum_l a_l with a_k = exp(-||s (x - c_k)||^2), written out in full."""
    mesh = np.meshgrid(*grid.centres, indexing="ij")
    c = np.stack([m.ravel() for m in mesh], axis=1)  # (K, D)
    diff = x[:, None, :] - c[None]
    for d in range(grid.D):
        if grid.periodic[d]:
            p = grid.period[d]
            diff[..., d] = np.mod(diff[..., d] + p / 2, p) - p / 2
    a = np.exp(-((diff * grid.scale) ** 2).sum(-1))
    return a / a.sum(1, keepdims=True)


def test_centres_and_spacing_hand_values():
    g = pendulum_grid()
    assert g.K == 225
    np.testing.assert_allclose(g.spacing, [2 * PI / 15, 5 * PI / 14])
    np.testing.assert_allclose(g.centres[0][:2], [-PI, -PI + 2 * PI / 15])
    np.testing.assert_allclose(g.centres[1][[0, -1]], [-2.5 * PI, 2.5 * PI])
    np.testing.assert_allclose(g.scale, 1 / g.spacing)


def test_factorized_basis_equals_dense_formula():
    g = pendulum_grid(tol=0.0)
    rng = np.random.default_rng(0)
    x = np.column_stack([rng.uniform(-7, 7, 50), rng.uniform(-10, 10, 50)])
    np.testing.assert_allclose(ngnet.dense(g, ngnet.features(g, x)), dense_eq32(g, x),
                               atol=1e-14)


def test_periodic_dimension_wraps():
    g = pendulum_grid()
    x = np.array([[0.3, 1.0], [0.3 + 2 * PI, 1.0], [0.3 - 4 * PI, 1.0]])
    b = ngnet.dense(g, ngnet.features(g, x))
    np.testing.assert_allclose(b[1], b[0], atol=1e-12)
    np.testing.assert_allclose(b[2], b[0], atol=1e-12)


@pytest.mark.parametrize("tol", [0.0, 1e-6])
def test_grad_x_finite_difference(tol):
    g = ngnet.make_grid((7, 6, 9), (-2, -3, -PI), (2, 3, PI), (False, False, True), 1.0, tol)
    rng = np.random.default_rng(1)
    w = rng.standard_normal((20, g.K))
    x = np.column_stack([rng.uniform(-2.5, 2.5, 20), rng.uniform(-3, 3, 20),
                         rng.uniform(-4, 4, 20)])
    _, dV = ngnet.value_grad(w, ngnet.features(g, x))
    h = 1e-6
    for d in range(3):
        e = np.zeros(3)
        e[d] = h
        fd = (ngnet.value(w, ngnet.features(g, x + e))
              - ngnet.value(w, ngnet.features(g, x - e))) / (2 * h)
        np.testing.assert_allclose(dV[:, d], fd, rtol=1e-6, atol=1e-7)


def test_grad_w_finite_difference():
    """dV/dw_k = b_k(x): V is linear in w, so a finite difference in w is exact."""
    g = pendulum_grid(tol=1e-6)
    rng = np.random.default_rng(2)
    x = rng.uniform(-3, 3, (4, 2))
    w = rng.standard_normal((4, g.K))
    f = ngnet.features(g, x)
    b = ngnet.dense(g, f)
    for k in rng.choice(g.K, 10, replace=False):
        dw = np.zeros_like(w)
        dw[:, k] = 1e-3
        fd = (ngnet.value(w + dw, f) - ngnet.value(w - dw, f)) / 2e-3
        np.testing.assert_allclose(fd, b[:, k], rtol=1e-8, atol=1e-12)


def test_truncation_within_tolerance():
    """The local window changes no basis value by more than the tolerance."""
    for tol in (1e-4, 1e-6, 1e-8):
        g, gd = pendulum_grid(tol), pendulum_grid(0.0)
        assert g.L < gd.L
        rng = np.random.default_rng(3)
        x = np.column_stack([rng.uniform(-PI, PI, 500), rng.uniform(-8, 8, 500)])
        err = np.abs(ngnet.dense(g, ngnet.features(g, x)) - ngnet.dense(gd, ngnet.features(gd, x)))
        assert err.max() <= 2 * tol


def test_window_sizes_for_width_one():
    # hand check: W centres leave out at worst exp(-(W/2)^2)-ish of the mass
    assert ngnet.window_size(15, 1.0, 1e-6, True) == 8
    assert ngnet.window_size(7, 1.0, 1e-6, False) == 7  # capped by the grid
    assert ngnet.window_size(15, 1.0, 0.0, True) == 15


def test_far_outside_box_stays_finite():
    g = pendulum_grid(1e-6)
    x = np.array([[0.0, 1e3], [0.0, -1e4]])
    f = ngnet.features(g, x)
    assert np.isfinite(f.b).all() and np.isfinite(f.db).all()
    np.testing.assert_allclose(f.b.sum(1), 1.0)


def test_box_index_hand_values():
    n, lo, hi = (30, 30), (-PI, -2.5 * PI), (PI, 2.5 * PI)
    x = np.array([[-PI, -2.5 * PI], [PI - 1e-9, 2.5 * PI], [PI + 0.01, 0.0], [0.0, 100.0]])
    idx = ngnet.box_index(n, lo, hi, (True, False), x)
    assert idx.tolist() == [0, 29 * 30 + 29, 0 * 30 + 15, 15 * 30 + 29]
