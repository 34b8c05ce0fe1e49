"""Integrators: order of convergence and hand-checked single steps."""

from __future__ import annotations

import numpy as np

from hjbrl.core.integrate import euler_step, rk4_step
from hjbrl.core.tasks import make

# A few pendulum states (theta, omega) and held torques, from hanging to fast rotation.
X0 = np.array([[np.pi - 0.1, 0.0], [1.0, 2.0], [-2.0, -5.0], [0.3, 7.0], [2.5, -1.0]])
U = np.array([[2.0], [-5.0], [0.0], [5.0], [1.0]])


def _simulate(step, dt: float, duration: float) -> np.ndarray:
    f = make("pendulum").f
    x = X0.copy()
    for _ in range(round(duration / dt)):
        x = step(f, x, U, dt)
    return x


def _observed_orders(step, dt: float, duration: float, ref_dt: float) -> np.ndarray:
    """log2 of successive error ratios at dt, dt/2, dt/4, per state: shape (2, B)."""
    ref = _simulate(step, ref_dt, duration)
    err = np.array([np.abs(_simulate(step, dt / 2**k, duration) - ref).max(axis=1)
                    for k in range(3)])
    return np.log2(err[:-1] / err[1:])


def test_rk4_is_fourth_order_on_the_pendulum():
    # dt = 0.02 s is the paper's control step; the reference is RK4 at dt / 32.
    orders = _observed_orders(rk4_step, 0.02, 1.0, 0.02 / 32)
    assert orders.min() >= 3.7, orders
    assert orders.max() <= 4.3, orders


def test_euler_is_first_order_on_the_pendulum():
    orders = _observed_orders(euler_step, 0.001, 0.5, 0.001 / 64)
    assert orders.min() >= 0.9, orders
    assert orders.max() <= 1.1, orders


def test_rk4_step_by_hand_on_a_linear_scalar_system():
    # x-dot = -x + u with u = 1 held: RK4 multiplies (x - 1) by the degree-4 Taylor
    # polynomial of exp(-dt); dt = 0.5 -> 1 - 0.5 + 0.125 - 0.0208333.. + 0.0026041.. .
    def f(x, u):
        return -x + u

    x = np.array([[3.0], [1.0]])
    u = np.ones((2, 1))
    taylor = 1 - 0.5 + 0.5**2 / 2 - 0.5**3 / 6 + 0.5**4 / 24
    np.testing.assert_allclose(rk4_step(f, x, u, 0.5), [[1 + 2 * taylor], [1.0]], rtol=1e-15)
    np.testing.assert_allclose(euler_step(f, x, u, 0.5), [[2.0], [1.0]], rtol=1e-15)


def test_u_is_held_over_the_step():
    calls = []

    def f(x, u):
        calls.append(u.copy())
        return np.zeros_like(x)

    u = np.array([[0.25]])
    rk4_step(f, np.zeros((1, 2)), u, 0.1)
    assert len(calls) == 4
    assert all(np.array_equal(c, u) for c in calls)


def test_pendulum_energy_is_conserved_without_friction_and_torque():
    # mu = 0, u = 0: E = 0.5 m l^2 omega^2 + m g l cos(theta) is a constant of motion.
    # 20 s at dt = 0.02 from a grid of states over the value grid's box (|omega| <= 5 pi/2).
    task = make("pendulum", mu=0.0)
    p = task.params
    (lo_t, lo_w), (hi_t, hi_w) = task.box
    theta, omega = np.meshgrid(np.linspace(lo_t, hi_t, 9), np.linspace(lo_w, hi_w, 11))
    x = np.stack([theta.ravel(), omega.ravel()], axis=1)
    u = np.zeros((x.shape[0], 1))

    def energy(x):
        return 0.5 * p.inertia * x[:, 1] ** 2 + p.mgl * np.cos(x[:, 0])

    e0 = energy(x)
    drift = np.zeros(x.shape[0])
    for _ in range(1000):
        x = rk4_step(task.f, x, u, 0.02)
        drift = np.maximum(drift, np.abs(energy(x) - e0))
    # Measured: 7.9e-6 m g l at |omega| = 5 pi/2, 8e-7 m g l at omega = 0.
    assert drift.max() < 1e-5 * p.mgl, drift.max() / p.mgl
