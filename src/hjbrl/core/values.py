"""The continuous TD error and the value-function update rules (Doya 2000, Sec. 3).

Each rule is one small function named after the paper's symbols; all are batched over a
leading run axis and return the weight *rate* ``w_dot`` (Euler: ``w += dt * w_dot``).
Features are the local basis of :mod:`hjbrl.core.ngnet`, so the rates are given on the
window of each state; the loop scatters them into the weights.
"""

from __future__ import annotations

import numpy as np


def td_error(r: np.ndarray, V: np.ndarray, V_dot: np.ndarray, tau: float) -> np.ndarray:
    """The continuous TD error, Eq. 10: ``delta = r - V / tau + V_dot``."""
    return r - V / tau + V_dot


def td_error_euler(r: np.ndarray, V_now: np.ndarray, V_prev: np.ndarray, dt: float,
                   tau: float) -> np.ndarray:
    """Backward-Euler TD error, Eq. 13:
    ``delta(t) = r(t) + [(1 - dt/tau) V(t) - V(t - dt)] / dt``.

    It equals the conventional ``r_t + gamma V_t - V_{t-1}`` with ``gamma = 1 - dt/tau``
    and ``V_t = V(t)/dt`` (Sec. 3.2).
    """
    return r + ((1.0 - dt / tau) * V_now - V_prev) / dt


def terminal_value(tau: float, reward: float, duration: float) -> float:
    """Value at a failure after which ``r = reward`` for ``duration`` seconds and then the
    trial ends: ``int_0^T e^{-s/tau} reward ds = reward * tau * (1 - e^{-T/tau})`` (Eq. 4).

    Used as V(t) in Eq. 13 at the failure step (see docs/DEVIATIONS.md).
    """
    return reward * tau * (1.0 - np.exp(-duration / tau))


def w_dot_symmetric(delta: np.ndarray, b: np.ndarray, db: np.ndarray, x_dot: np.ndarray,
                    eta: float, tau: float) -> np.ndarray:
    """Gradient descent on E = delta^2 / 2, Eq. 12:
    ``w_dot = eta delta [ (1/tau) dV/dw - d/dw(dV/dx) x_dot ]``.

    b (B, L) = dV/dw, db (B, L, D) = d b / dx, x_dot (B, D).
    """
    return eta * delta[:, None] * (b / tau - np.einsum("bld,bd->bl", db, x_dot))


def w_dot_residual(delta: np.ndarray, b_now: np.ndarray, b_prev: np.ndarray, eta: float,
                   dt: float, tau: float) -> tuple[np.ndarray, np.ndarray]:
    """Residual gradient, Eq. 14:
    ``w_dot = eta delta [ -(1 - dt/tau) dV(x(t))/dw + dV(x(t - dt))/dw ]``.

    Returns the rates on the windows of x(t) and of x(t - dt) separately.
    """
    return -eta * (1.0 - dt / tau) * delta[:, None] * b_now, eta * delta[:, None] * b_prev


def w_dot_td0(delta: np.ndarray, b_prev: np.ndarray, eta: float) -> np.ndarray:
    """Single-step TD(0), Eq. 15: ``w_dot = eta delta dV(x(t - dt))/dw``."""
    return eta * delta[:, None] * b_prev


def trace_step(e: np.ndarray, dt: float, kappa: float) -> np.ndarray:
    """Decay part of the exponential eligibility trace, Eq. 17, Euler-discretized:
    ``e <- (1 - dt/kappa) e`` (the loop then adds ``dt * dV/dw`` on the state's window).

    With ``lambda = (1 - dt/kappa) / (1 - dt/tau)`` and ``gamma = 1 - dt/tau`` this is the
    TD(lambda) trace ``e_{t+1} = lambda gamma e_t + dV_t/dw`` of the rescaled values
    ``V_t = V/dt`` (Sec. 3.3): the continuous trace is ``dt^2`` times the discrete one.
    """
    return (1.0 - dt / kappa) * e


def td_lambda_equivalents(dt: float, tau: float, kappa: float) -> tuple[float, float]:
    """(gamma, lambda) of the discrete algorithm equal to Eq. 13/17 at step dt (Sec. 3)."""
    gamma = 1.0 - dt / tau
    return gamma, (1.0 - dt / kappa) / gamma
