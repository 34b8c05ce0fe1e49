"""One-step integrators of the system dynamics x-dot = f(x, u) (Doya 2000, Eq. 1).

Both steps hold the action ``u`` constant over the step (zero-order hold), as a
controller acting every ``dt`` does. They are batched over a leading axis: ``x`` is
``(B, n)``, ``u`` is ``(B, m)`` and ``f(x, u)`` returns ``(B, n)``. Only elementwise
operations are used, so row ``b`` of a batched step equals the step of row ``b`` alone,
bit for bit (given an ``f`` with the same property).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

Dynamics = Callable[[np.ndarray, np.ndarray], np.ndarray]


def rk4_step(f: Dynamics, x: np.ndarray, u: np.ndarray, dt: float) -> np.ndarray:
    """The classic fourth-order Runge-Kutta step from ``x`` over ``dt`` with ``u`` held.

    ``x(t + dt) = x + dt/6 (k1 + 2 k2 + 2 k3 + k4)`` with ``k1 = f(x, u)``,
    ``k2 = f(x + dt/2 k1, u)``, ``k3 = f(x + dt/2 k2, u)``, ``k4 = f(x + dt k3, u)``.
    The global error is O(dt^4) for smooth ``f``.
    """
    half = 0.5 * dt
    k1 = f(x, u)
    k2 = f(x + half * k1, u)
    k3 = f(x + half * k2, u)
    k4 = f(x + dt * k3, u)
    return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def euler_step(f: Dynamics, x: np.ndarray, u: np.ndarray, dt: float) -> np.ndarray:
    """The forward Euler step ``x(t + dt) = x + dt f(x, u)`` (global error O(dt))."""
    return x + dt * f(x, u)
