"""Tasks: dynamics, input gains, rewards and trial rules, against hand and physics checks."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hjbrl.core.integrate import rk4_step
from hjbrl.core.tasks import TASKS, CartPoleParams, make, wrap_angle


def _random_states(task, rng, count):
    lo, hi = np.array(task.box[0]), np.array(task.box[1])
    return rng.uniform(lo, hi, (count, task.n))


def _random_actions(task, rng, count):
    bound = np.where(np.isfinite(task.u_max), task.u_max, 5.0)
    return rng.uniform(-bound, bound, (count, task.m))


# ---------------------------------------------------------------------------------------
# make
# ---------------------------------------------------------------------------------------


def test_tasks_tuple_and_make():
    assert TASKS == ("pendulum", "cartpole", "linear")
    for name in TASKS:
        task = make(name)
        assert task.name == name
        assert len(task.state_names) == task.n == len(task.periodic)
        assert len(task.box[0]) == len(task.box[1]) == task.n
        assert len(task.value_grid) == task.n
        assert len(task.model_grid) == task.n + task.m
        assert task.u_max.shape == (task.m,)
        assert task.default_reward in task.rewards
        assert task.periodic[task.theta_index] == (name != "linear")


def test_make_unknown_task_names_it_and_lists_the_valid_ones():
    with pytest.raises(ValueError, match="'pendulm'") as info:
        make("pendulm")
    assert all(name in str(info.value) for name in TASKS)


def test_make_unknown_parameter_names_it_and_lists_the_valid_ones():
    with pytest.raises(ValueError, match="'mass'") as info:
        make("pendulum", mass=2.0)
    message = str(info.value)
    assert all(name in message for name in ("m", "l", "g", "mu", "u_max"))
    with pytest.raises(ValueError, match="'L'"):
        make("cartpole", L=1.0)


def test_make_overrides_physical_parameters():
    task = make("pendulum", mu=0.0, u_max=2.0)
    assert task.params.mu == 0.0
    assert task.u_max.tolist() == [2.0]
    with pytest.raises(ValueError, match="m must be > 0"):
        make("pendulum", m=0.0)


def test_unknown_reward_raises():
    with pytest.raises(ValueError, match="'sin'"):
        make("pendulum").reward(np.zeros((1, 2)), "sin")


def test_paper_defaults():
    p = make("pendulum")
    assert (p.params.m, p.params.l, p.params.g, p.params.mu, p.params.u_max) == (
        1.0, 1.0, 9.8, 0.01, 5.0)
    assert p.box == ((-math.pi, -2.5 * math.pi), (math.pi, 2.5 * math.pi))
    assert (p.value_grid, p.model_grid, p.periodic) == ((15, 15), (15, 15, 2), (True, False))
    assert (p.terminal_reward, p.terminal_duration) == (-1.0, 1.0)
    c = make("cartpole")
    assert (c.value_grid, c.model_grid) == ((7, 7, 15, 15), (2, 2, 4, 2, 2))
    assert c.periodic == (False, False, True, False)
    assert (c.terminal_reward, c.terminal_duration, c.theta_index) == (-1.0, 0.5, 2)
    assert c.u_max.tolist() == [10.0]
    assert c.box[0][0] == -2.4 and c.box[1][0] == 2.4


# ---------------------------------------------------------------------------------------
# Gains against finite differences; batch == loop
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", TASKS)
def test_gain_matches_central_differences_of_f_in_u(name):
    task = make(name)
    rng = np.random.default_rng(1)
    x = _random_states(task, rng, 400)
    if name == "cartpole":
        # Cart velocities of both signs, away from the Coulomb-friction kink at v = 0.
        x[:, 1] = rng.choice([-1.0, 1.0], 400) * rng.uniform(0.05, 3.0, 400)
        assert (x[:, 1] > 0).sum() > 100 and (x[:, 1] < 0).sum() > 100
    u = np.zeros((400, task.m))
    h = 1e-3
    fd = np.empty((400, task.n, task.m))
    for k in range(task.m):
        du = np.zeros_like(u)
        du[:, k] = h
        fd[:, :, k] = (task.f(x, u + du) - task.f(x, u - du)) / (2 * h)
    np.testing.assert_allclose(task.gain(x), fd, rtol=1e-7, atol=1e-9)


def test_cartpole_gain_at_a_nonzero_force_matches_differences():
    task = make("cartpole")
    rng = np.random.default_rng(2)
    x = _random_states(task, rng, 200)
    x[:, 1] = rng.choice([-1.0, 1.0], 200) * rng.uniform(0.05, 3.0, 200)
    u = _random_actions(task, rng, 200)
    h = 1e-3
    fd = (task.f(x, u + h) - task.f(x, u - h)) / (2 * h)
    np.testing.assert_allclose(task.gain(x, u)[:, :, 0], fd, rtol=1e-7, atol=1e-9)


@pytest.mark.parametrize("name", TASKS)
def test_batched_calls_equal_single_row_calls_bit_for_bit(name):
    task = make(name)
    rng = np.random.default_rng(3)
    x = _random_states(task, rng, 101)
    x[:, task.theta_index] *= 4.0  # accumulated angles beyond [-pi, pi] too
    u = _random_actions(task, rng, 101)
    f, g = task.f(x, u), task.gain(x)
    r = {name: task.reward(x, name) for name in task.rewards}
    failed, up = task.failed(x), task.up(x)
    for i in range(x.shape[0]):
        xi, ui = x[i : i + 1], u[i : i + 1]
        assert np.array_equal(task.f(xi, ui)[0], f[i])
        assert np.array_equal(task.gain(xi)[0], g[i])
        assert all(np.array_equal(task.reward(xi, k)[0], r[k][i]) for k in r)
        assert task.failed(xi)[0] == failed[i] and task.up(xi)[0] == up[i]


# ---------------------------------------------------------------------------------------
# Pendulum
# ---------------------------------------------------------------------------------------


def test_pendulum_f_by_hand():
    task = make("pendulum", m=2.0, l=0.5, g=10.0, mu=0.1)
    x = np.array([[math.pi / 2, 3.0], [0.0, -1.0]])
    u = np.array([[1.0], [0.0]])
    # m l^2 = 0.5, m g l = 10: omega-dot = (-0.3 + 10 + 1) / 0.5 = 21.4; (0.1 + 0) / 0.5 = 0.2.
    np.testing.assert_allclose(task.f(x, u), [[3.0, 21.4], [-1.0, 0.2]], rtol=1e-14)
    np.testing.assert_allclose(task.gain(x)[:, :, 0], [[0.0, 2.0], [0.0, 2.0]])
    assert task.params.inertia == 0.5 and task.params.mgl == 10.0


def test_pendulum_rewards_and_trial_rules():
    task = make("pendulum")
    theta = np.array([0.0, 0.7, 0.8, math.pi, 2 * math.pi + 0.1, -2 * math.pi - 0.9,
                      5 * math.pi + 0.01, -5 * math.pi - 0.01])
    x = np.stack([theta, np.zeros_like(theta)], axis=1)
    up = [True, True, False, False, True, False, False, False]
    np.testing.assert_allclose(task.reward(x), np.cos(theta))
    np.testing.assert_array_equal(task.reward(x, "binary"), np.array(up, float))
    np.testing.assert_array_equal(task.reward(x, "negative-binary"), np.array(up, float) - 1)
    np.testing.assert_array_equal(task.up(x), up)
    np.testing.assert_array_equal(task.failed(x), [False] * 6 + [True, True])


def test_pendulum_sample_x0():
    task = make("pendulum")
    rng = np.random.default_rng(4)
    x0 = np.array([task.sample_x0(rng) for _ in range(2000)])
    assert x0.shape == (2000, 2)
    assert np.all(x0[:, 1] == 0.0)
    assert np.all(np.abs(x0[:, 0]) <= math.pi)
    assert x0[:, 0].min() < -3.0 and x0[:, 0].max() > 3.0


def test_wrap_angle():
    np.testing.assert_allclose(wrap_angle(np.array([0.5, 2 * math.pi + 0.5, -math.pi - 0.5])),
                               [0.5, 0.5, math.pi - 0.5])


# ---------------------------------------------------------------------------------------
# Cart-pole
# ---------------------------------------------------------------------------------------


def test_cartpole_derived_constants_by_hand():
    p = CartPoleParams()
    assert p.total_mass == pytest.approx(1.1, abs=1e-15)
    assert p.pole_mass_length == pytest.approx(0.05, abs=1e-15)
    q = CartPoleParams(m_c=2.0, m_p=0.5, l=0.25)
    assert (q.total_mass, q.pole_mass_length) == (2.5, 0.125)


def test_cartpole_gain_by_hand_upright_and_hanging():
    # theta = 0, at rest: M x-ddot = u - m_p l theta-ddot, (4/3) l theta-ddot = -x-ddot
    # -> x-ddot = u / (M - 3/4 m_p) = u / 1.025 = 40/41 u, theta-ddot = -60/41 u.
    task = make("cartpole")
    x = np.array([[0.0, 0.0, 0.0, 0.0], [0.0, 0.0, math.pi, 0.0]])
    g = task.gain(x)[:, :, 0]
    np.testing.assert_allclose(g, [[0, 40 / 41, 0, -60 / 41], [0, 40 / 41, 0, 60 / 41]],
                               rtol=1e-12, atol=1e-15)


def test_cartpole_gain_changes_sign_between_upright_and_hanging():
    # Fig. 9B: d omega-dot / du < 0 with the pole up (|theta| < pi/2), > 0 when down.
    task = make("cartpole")
    rng = np.random.default_rng(5)
    x = _random_states(task, rng, 1000)
    x[:, 2] = rng.uniform(-3 * math.pi, 3 * math.pi, 1000)
    gw = task.gain(x)[:, 3, 0]
    upright = np.abs(wrap_angle(x[:, 2])) < math.pi / 2
    keep = np.abs(np.cos(x[:, 2])) > 1e-3
    assert np.all(gw[upright & keep] < 0) and np.all(gw[~upright & keep] > 0)
    assert np.all(task.gain(x)[:, 1, 0] > 0)  # pushing always accelerates the cart


def test_cartpole_gravity_has_the_pendulum_sign():
    # From a small positive theta at rest, theta grows (and at the linear rate).
    task = make("cartpole")
    p = task.params
    x = np.array([[0.0, 0.0, 0.01, 0.0], [0.0, 0.0, -0.01, 0.0]])
    u = np.zeros((2, 1))
    theta_dd = task.f(x, u)[:, 3]
    # At rest, no force: theta-ddot = g sin(theta) / (l (4/3 - m_p cos^2(theta) / M)).
    exact = p.g * math.sin(0.01) / (p.l * (4 / 3 - p.m_p * math.cos(0.01) ** 2 / p.total_mass))
    np.testing.assert_allclose(theta_dd, [exact, -exact], rtol=1e-12)
    for _ in range(25):
        x = rk4_step(task.f, x, u, 0.02)
    assert x[0, 2] > 0.03 and x[0, 3] > 0
    assert x[1, 2] < -0.03 and x[1, 3] < 0
    # Without friction the linearised solution theta = 0.01 cosh(sqrt(k) t),
    # k = g / (l (4/3 - m_p / M)), holds to 1% at t = 0.5 s. (The cart's Coulomb
    # friction, mu_c g = 0.0049 rad/s^2 against g theta = 0.098, slows the fall by ~4%.)
    free = make("cartpole", mu_c=0.0, mu_p=0.0)
    x = np.array([[0.0, 0.0, 0.01, 0.0]])
    for _ in range(25):
        x = rk4_step(free.f, x, u[:1], 0.02)
    k = p.g / (p.l * (4 / 3 - p.m_p / p.total_mass))
    assert x[0, 2] == pytest.approx(0.01 * math.cosh(math.sqrt(k) * 0.5), rel=0.01)


def test_cartpole_energy_and_momentum_are_conserved_without_friction_and_force():
    task = make("cartpole", mu_c=0.0, mu_p=0.0)
    p = task.params
    rng = np.random.default_rng(6)
    x = _random_states(task, rng, 100)
    x[:, 0] = 0.0
    u = np.zeros((100, 1))

    def momentum(x):
        return p.total_mass * x[:, 1] + p.pole_mass_length * x[:, 3] * np.cos(x[:, 2])

    e0, m0 = task.energy(x), momentum(x)
    de = dm = 0.0
    for _ in range(1000):  # 5 s at dt = 0.005
        x = rk4_step(task.f, x, u, 0.005)
        de = max(de, np.abs(task.energy(x) - e0).max())
        dm = max(dm, np.abs(momentum(x) - m0).max())
    mgl = p.pole_mass_length * p.g
    assert de < 1e-6 * mgl, de / mgl
    assert dm < 1e-6, dm
    # The energy actually moves: the test would see a wrong coupling term.
    assert np.abs(x[:, 1]).max() > 0.1


def test_cartpole_satisfies_newton_euler_with_friction():
    # Independent check of Florian's (2007) solution: rebuild the pivot forces from the
    # accelerations and check each body's equations, Coulomb friction mu_c |N_c| sgn(v).
    task = make("cartpole", mu_c=0.05, mu_p=0.01)  # large friction to make errors visible
    p = task.params
    rng = np.random.default_rng(7)
    x = _random_states(task, rng, 300)
    x[:, 3] = rng.uniform(-20.0, 20.0, 300)  # includes N_c < 0 (cart lifted) states
    u = _random_actions(task, rng, 300)
    xdot = task.f(x, u)
    v, th, w = x[:, 1], x[:, 2], x[:, 3]
    a, b = xdot[:, 1], xdot[:, 3]
    s, c = np.sin(th), np.cos(th)
    H = p.m_p * (a + p.l * (b * c - w**2 * s))  # horizontal force of cart on pole
    V = p.m_p * p.g - p.m_p * p.l * (b * s + w**2 * c)  # vertical force of cart on pole
    N = p.m_c * p.g + V  # normal force of the track on the cart
    assert (N < 0).sum() > 10 and (N > 0).sum() > 100
    np.testing.assert_allclose(p.m_c * a, u[:, 0] - H - p.mu_c * np.abs(N) * np.sign(v),
                               atol=1e-10)
    torque = p.l * s * V - p.l * c * H - p.mu_p * w  # about the pole's centre of mass
    np.testing.assert_allclose(p.m_p * p.l**2 / 3 * b, torque, atol=1e-10)


def test_cartpole_reward_and_trial_rules():
    task = make("cartpole")
    x = np.array([[0.0, 0, 0.0, 0], [2.39, 0, math.pi, 0], [-2.41, 0, 0, 0],
                  [0.0, 0, 5 * math.pi + 0.1, 0], [0.0, 0, 2 * math.pi + 0.5, 0]])
    np.testing.assert_allclose(task.reward(x), [0.0, -1.0, 0.0, (-math.cos(0.1) - 1) / 2,
                                             (math.cos(0.5) - 1) / 2],
                               atol=1e-15)
    np.testing.assert_array_equal(task.failed(x), [False, False, True, True, False])
    np.testing.assert_array_equal(task.up(x), [True, False, True, False, True])
    x0 = task.sample_x0(np.random.default_rng(8))
    assert x0.shape == (4,) and x0[0] == x0[1] == x0[3] == 0.0 and abs(x0[2]) <= math.pi


# ---------------------------------------------------------------------------------------
# Linear
# ---------------------------------------------------------------------------------------


def test_linear_f_gain_reward_by_hand():
    task = make("linear", A=[[0, 1], [-2, -3]], B=[[1, 0], [0, 2]], Q=[[1, 0.5], [0.5, 2]],
                box=(-10, 10), x0_box=[[-1, -2], [1, 2]])
    assert (task.n, task.m) == (2, 2)
    x = np.array([[1.0, 2.0], [-3.0, 0.5]])
    u = np.array([[0.5, -1.0], [2.0, 3.0]])
    # A x + B u: (2 + 0.5, -2 - 6 - 2) = (2.5, -10); (0.5 + 2, 6 - 1.5 + 6) = (2.5, 10.5)
    np.testing.assert_array_equal(task.f(x, u), [[2.5, -10.0], [2.5, 10.5]])
    np.testing.assert_array_equal(task.gain(x), [[[1, 0], [0, 2]]] * 2)
    # x^T Q x = 1 + 2 * 0.5 * 2 + 2 * 4 = 11; 9 - 1.5 + 0.5 = 8
    np.testing.assert_array_equal(task.reward(x), [-11.0, -8.0])
    assert task.box == ((-10.0, -10.0), (10.0, 10.0))
    assert np.all(np.isinf(task.u_max))


def test_linear_defaults_and_trial_rules():
    task = make("linear")
    assert (task.n, task.m, task.periodic) == (2, 1, (False, False))
    np.testing.assert_array_equal(task.f(np.array([[1.0, 2.0]]), np.array([[3.0]])),
                                  [[2.0, 3.0]])
    x = np.array([[0.05, 0.05], [0.1, 0.0], [5.0, -5.0], [5.01, 0.0], [0.0, -6.0]])
    np.testing.assert_array_equal(task.up(x), [True, False, False, False, False])
    np.testing.assert_array_equal(task.failed(x), [False, False, False, True, True])
    rng = np.random.default_rng(9)
    x0 = np.array([task.sample_x0(rng) for _ in range(500)])
    assert x0.shape == (500, 2) and np.all(np.abs(x0) <= 1.0)
    assert (task.value_grid, task.model_grid) == ((15, 15), (15, 15, 2))


def test_linear_rejects_inconsistent_shapes():
    with pytest.raises(ValueError, match="B must have 2 rows"):
        make("linear", B=[[1.0]])
    with pytest.raises(ValueError, match="square"):
        make("linear", A=[[0.0, 1.0]])
