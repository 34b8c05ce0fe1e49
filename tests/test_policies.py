"""Policies of Sec. 4: the sigmoid feedback law is the greedy action of Eq. 18 with the
action cost of Eq. 23, and the quadratic case coincides with the discounted LQR."""

import numpy as np
import scipy.linalg

from hjbrl.core import policies, tasks


def test_sigmoid_hand_values_and_inverse():
    np.testing.assert_allclose(policies.sigmoid(np.array([0.0, 1.0])),
                               [0.0, (2 / np.pi) * np.arctan(np.pi / 2)])
    y = np.linspace(-0.99, 0.99, 11)
    np.testing.assert_allclose(policies.sigmoid(policies.sigmoid_inv(y)), y, atol=1e-12)


def test_action_cost_derivative_is_c_sinv():
    """S'(u) = c s^{-1}(u / u_max) (Eq. 23), by central differences."""
    c, um = 0.1, np.array([5.0])
    u = np.linspace(-4.9, 4.9, 21)[:, None]
    h = 1e-6
    fd = (policies.action_cost(u + h, c, um) - policies.action_cost(u - h, c, um)) / (2 * h)
    np.testing.assert_allclose(fd, c * policies.sigmoid_inv(u[:, 0] / 5.0), rtol=1e-6, atol=1e-9)
    assert policies.action_cost(np.zeros((1, 1)), c, um)[0] == 0.0


def test_eq24_maximizes_the_hamiltonian():
    """u of Eq. 24 = argmax_u [ -S(u) + dV/dx f(x, u) ] (Eq. 18/21), by grid search."""
    task = tasks.make("pendulum")
    rng = np.random.default_rng(0)
    x = np.column_stack([rng.uniform(-np.pi, np.pi, 8), rng.uniform(-5, 5, 8)])
    dVdx = rng.standard_normal((8, 2)) * 2
    c = 0.1
    u = policies.value_gradient_action(dVdx, task.gain(x), c, task.u_max, np.zeros(8),
                                       np.zeros((8, 1)))
    grid = np.linspace(-4.9999, 4.9999, 200001)
    for i in range(8):
        xs = np.repeat(x[i:i + 1], grid.size, 0)
        H = -policies.action_cost(grid[:, None], c, task.u_max) + \
            (task.f(xs, grid[:, None]) * dVdx[i]).sum(1)
        assert abs(grid[np.argmax(H)] - u[i, 0]) < 1e-3


def test_bang_bang_limit_eq25():
    gain = np.array([[[0.0], [1.0]], [[0.0], [1.0]]])
    dVdx = np.array([[1.0, 0.3], [1.0, -0.2]])
    u = policies.value_gradient_action(dVdx, gain, 0.0, np.array([5.0]), np.ones(2),
                                       np.ones((2, 1)))
    np.testing.assert_array_equal(u[:, 0], [5.0, -5.0])


def test_greedy_policy_coincides_with_discounted_lqr():
    """Linear task, R = -x'Qx, S(u) = (c/2) u'u: V = -x'Px with P from the CARE on
    (A - I/(2 tau), B, Q, c/2) makes Eq. 22 the LQR law u = -(2/c) B'P x, and V satisfies
    the discounted HJB (Eq. 6)."""
    A = np.array([[0.0, 1.0], [-1.0, -0.5]])
    B = np.array([[0.0], [1.0]])
    Q = np.diag([1.0, 0.5])
    task = tasks.make("linear", A=A.tolist(), B=B.tolist(), Q=Q.tolist())
    tau, c = 1.0, 0.2
    P = scipy.linalg.solve_continuous_are(A - np.eye(2) / (2 * tau), B, Q, np.array([[c / 2]]))
    K = (2 / c) * B.T @ P
    rng = np.random.default_rng(3)
    x = rng.uniform(-1, 1, (10, 2))
    dVdx = -2 * x @ P  # P symmetric
    u = policies.value_gradient_action(dVdx, task.gain(x), c, task.u_max, np.zeros(10),
                                       np.zeros((10, 1)))
    np.testing.assert_allclose(u, -x @ K.T, rtol=1e-10, atol=1e-12)
    # HJB residual: V/tau = R(x) - S(u*) + dV/dx f(x, u*)
    V = -np.einsum("bi,ij,bj->b", x, P, x)
    rhs = task.reward(x, "quadratic") - policies.action_cost(u, c, task.u_max) + \
        (dVdx * task.f(x, u)).sum(1)
    np.testing.assert_allclose(V / tau, rhs, atol=1e-10)


def test_noise_filter_unit_stationary_variance():
    rng = np.random.default_rng(4)
    n = rng.standard_normal((20000, 1))
    for _ in range(300):
        n = policies.noise_step(n, rng.standard_normal(n.shape), 0.02, 1.0)
    assert abs(n.var() - 1.0) < 0.05
    # autocorrelation over tau_n is e^-1
    n0 = n.copy()
    for _ in range(50):
        n = policies.noise_step(n, rng.standard_normal(n.shape), 0.02, 1.0)
    assert abs(np.mean(n0 * n) - np.exp(-1)) < 0.03


def test_noise_scale_hand_values():
    V = np.array([-1.0, 0.0, 0.5, 1.0, 2.0])
    np.testing.assert_allclose(policies.noise_scale(V, 0.5, 0.0, 1.0), [0.5, 0.5, 0.25, 0, 0])


def test_greedy_index_ties_go_to_smallest_action():
    actions = np.linspace(-5, 5, 11)[:, None]
    A = np.zeros((3, 11))
    A[1, 2] = 1.0
    A[2, [0, 9]] = 2.0  # tie between -5 and +4: +4 is smaller
    assert policies.greedy_index(A, actions).tolist() == [5, 2, 9]


def test_advantage_rate_eq27_hand_numbers():
    # target max A + delta = 0.5 + 0.25, A(x, u) = 0.5: step 1.0 * 0.25 on bu; constraint
    # pushes A(x, u*) = max A = 0.5 down with 2.0 * 0.5 on bu*
    rate = policies.advantage_rate(np.array([0.5]), np.array([0.5]), np.array([0.25]),
                                   np.array([[1.0, 0.0]]), np.array([[0.0, 1.0]]), 1.0, 2.0)
    np.testing.assert_allclose(rate, [[0.25, -1.0]])
