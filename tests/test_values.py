"""TD errors and update rules of Sec. 3, on hand-computed numbers."""

import numpy as np

from hjbrl.core import values


def test_td_error_eq10_hand_numbers():
    # delta = r - V/tau + V_dot = 0.5 - 2/1 + 0.25
    assert values.td_error(np.array([0.5]), np.array([2.0]), np.array([0.25]), 1.0)[0] == -1.25


def test_eq13_equals_conventional_td_error():
    """Eq. 13 with Dt = 0.1, tau = 0.5: gamma = 1 - Dt/tau = 0.8, V_t = V(t)/Dt."""
    r, V_now, V_prev, Dt, tau = 0.3, 2.0, 1.5, 0.1, 0.5
    delta = values.td_error_euler(np.array([r]), np.array([V_now]), np.array([V_prev]), Dt, tau)[0]
    # by hand: 0.3 + ((1 - 0.2) * 2.0 - 1.5) / 0.1 = 0.3 + (1.6 - 1.5) / 0.1 = 1.3
    np.testing.assert_allclose(delta, 1.3, rtol=1e-12)
    gamma = 0.8
    conventional = r + gamma * V_now / Dt - V_prev / Dt
    np.testing.assert_allclose(delta, conventional, rtol=1e-12)


def test_eq17_discretized_equals_td_lambda_trace():
    """Euler steps of e_dot = -e/kappa + dV/dw equal the TD(lambda) trace
    e_{t+1} = lambda gamma e_t + dV_t/dw with lambda = (1 - Dt/kappa)/(1 - Dt/tau), on the
    rescaled values V_t = V/Dt (so the continuous trace is Dt^2 times the discrete one)."""
    Dt, tau, kappa = 0.02, 1.0, 0.1
    gamma, lam = values.td_lambda_equivalents(Dt, tau, kappa)
    np.testing.assert_allclose(gamma, 0.98)
    np.testing.assert_allclose(lam, 0.8 / 0.98)  # (1 - 0.2) / (1 - 0.02)
    grads = np.random.default_rng(0).standard_normal((50, 3))  # dV/dw at each step
    e_cont = np.zeros(3)
    e_disc = np.zeros(3)
    for g in grads:
        e_cont = values.trace_step(e_cont, Dt, kappa) + Dt * g
        e_disc = lam * gamma * e_disc + g / Dt  # dV_t/dw = (dV/dw)/Dt
        np.testing.assert_allclose(e_cont, Dt**2 * e_disc, rtol=1e-10, atol=1e-15)


def test_residual_and_td0_rates_hand_numbers():
    delta = np.array([2.0])
    b_now, b_prev = np.array([[0.25, 0.75]]), np.array([[0.5, 0.5]])
    now, prev = values.w_dot_residual(delta, b_now, b_prev, eta=0.1, dt=0.1, tau=0.5)
    # Eq. 14: eta delta [-(1 - dt/tau) b_now + b_prev] = 0.2 * [-0.8 b_now + b_prev]
    np.testing.assert_allclose(now, [[-0.04, -0.12]])
    np.testing.assert_allclose(prev, [[0.1, 0.1]])
    np.testing.assert_allclose(values.w_dot_td0(delta, b_prev, 0.1), [[0.1, 0.1]])


def test_residual_rule_is_gradient_descent_on_squared_eq13():
    """Eq. 14 is -eta dE/dw for E = delta^2 / 2 with delta of Eq. 13 (up to the 1/Dt the
    paper folds into eta): check on a linear V by finite differences."""
    rng = np.random.default_rng(1)
    w = rng.standard_normal(4)
    b_now, b_prev = rng.random(4), rng.random(4)
    r, Dt, tau = 0.7, 0.1, 1.0

    def E(w):
        d = values.td_error_euler(np.array([r]), np.array([w @ b_now]), np.array([w @ b_prev]),
                                  Dt, tau)
        return 0.5 * d[0] ** 2

    delta = values.td_error_euler(np.array([r]), np.array([w @ b_now]), np.array([w @ b_prev]),
                                  Dt, tau)
    now, prev = values.w_dot_residual(delta, b_now[None], b_prev[None], 1.0, Dt, tau)
    rate = (now + prev)[0]
    fd = np.array([(E(w + h) - E(w - h)) / 2e-6 for h in np.eye(4) * 1e-6])
    np.testing.assert_allclose(rate / Dt, -fd, rtol=1e-6)


def test_symmetric_rule_is_gradient_descent_on_eq11():
    """Eq. 12: w_dot = -eta dE/dw for E = (r - V/tau + dV/dx x_dot)^2 / 2, V = w.b(x)."""
    rng = np.random.default_rng(2)
    w, b, db, x_dot = rng.standard_normal(5), rng.random(5), rng.standard_normal((5, 2)), \
        rng.standard_normal(2)
    r, tau = 0.3, 0.8

    def E(w):
        return 0.5 * (r - (w @ b) / tau + (w @ db) @ x_dot) ** 2

    delta = values.td_error(np.array([r]), np.array([w @ b]), np.array([(w @ db) @ x_dot]), tau)
    rate = values.w_dot_symmetric(delta, b[None], db[None], x_dot[None], 1.0, tau)[0]
    fd = np.array([(E(w + h) - E(w - h)) / 2e-6 for h in np.eye(5) * 1e-6])
    np.testing.assert_allclose(rate, -fd, rtol=1e-6)


def test_terminal_value_hand_numbers():
    # -1 for 1 s, tau = 1: -(1 - e^-1) = -0.6321...
    np.testing.assert_allclose(values.terminal_value(1.0, -1.0, 1.0), -(1 - np.exp(-1)))
    np.testing.assert_allclose(values.terminal_value(1.0, -1.0, 0.5), -(1 - np.exp(-0.5)))
