"""Policies, exploration and the input-gain model (Doya 2000, Sec. 4, Appendix B).

Batched over a leading run axis: x (B, n), u (B, m), gains (B, n, m).
"""

from __future__ import annotations

import numpy as np

# ---------------------------------------------------------------------------------------
# output function and action cost
# ---------------------------------------------------------------------------------------


def sigmoid(z: np.ndarray) -> np.ndarray:
    """The paper's output function ``s(z) = (2/pi) arctan(pi z / 2)`` (Sec. 5)."""
    return (2.0 / np.pi) * np.arctan(0.5 * np.pi * z)


def sigmoid_inv(y: np.ndarray) -> np.ndarray:
    """``s^{-1}(y) = (2/pi) tan(pi y / 2)`` for |y| < 1."""
    return (2.0 / np.pi) * np.tan(0.5 * np.pi * y)


def action_cost(u: np.ndarray, c: float, u_max: np.ndarray) -> np.ndarray:
    """``S(u) = sum_j c int_0^{u_j} s^{-1}(v / u_max) dv`` (Eq. 23), summed over actions.

    With the arctan sigmoid this is ``-c (4 u_max / pi^2) log cos(pi u / (2 u_max))``.
    For an unbounded action (``u_max = inf``) the quadratic ``(c/2) u^2`` of Eq. 22's
    LQR case is used instead.
    """
    if c == 0:
        return np.zeros(u.shape[0])
    bounded = np.isfinite(u_max)
    um = np.where(bounded, u_max, 1.0)
    with np.errstate(divide="ignore"):
        z = np.where(bounded, u / um, 0.0)
        sig = -c * (4.0 * um / np.pi**2) * np.log(np.cos(0.5 * np.pi * z))
    quad = 0.5 * c * u**2
    return np.where(bounded, sig, quad).sum(axis=1)


# ---------------------------------------------------------------------------------------
# exploration noise
# ---------------------------------------------------------------------------------------


def noise_step(n: np.ndarray, N: np.ndarray, dt: float, tau_n: float) -> np.ndarray:
    """Low-pass filtered noise ``tau_n n_dot = -n + N(t)`` (Sec. 5), discretized exactly
    with unit stationary variance: ``n <- a n + sqrt(1 - a^2) N``, ``a = exp(-dt/tau_n)``,
    N standard normal (see docs/DEVIATIONS.md)."""
    a = np.exp(-dt / tau_n)
    return a * n + np.sqrt(1.0 - a * a) * N


def noise_scale(V: np.ndarray, sigma0: float, V0: float, V1: float) -> np.ndarray:
    """``sigma = sigma0 min[1, max[0, (V1 - V) / (V1 - V0)]]`` (Sec. 5)."""
    return sigma0 * np.clip((V1 - V) / (V1 - V0), 0.0, 1.0)


# ---------------------------------------------------------------------------------------
# policies
# ---------------------------------------------------------------------------------------


def actor_action(A: np.ndarray, sigma: np.ndarray, n: np.ndarray, u_max: np.ndarray
                 ) -> np.ndarray:
    """Continuous actor, Eq. 19 / 33: ``u = u_max s(A(x; w^A) + sigma n)``."""
    return u_max * sigmoid(A + sigma[:, None] * n)


def srv_rate(delta: np.ndarray, n: np.ndarray, b: np.ndarray, eta_actor: float
             ) -> np.ndarray:
    """SRV actor update, Eq. 20: ``w_dot^A = eta^A delta n dA/dw^A`` -> (B, L, m)."""
    return eta_actor * delta[:, None, None] * b[:, :, None] * n[:, None, :]


def value_gradient_action(dVdx: np.ndarray, gain: np.ndarray, c: float, u_max: np.ndarray,
                          sigma: np.ndarray, n: np.ndarray) -> np.ndarray:
    """Value-gradient greedy policy.

    Bounded action (Eq. 24 / 34): ``u = u_max s( (1/c) (df/du)^T (dV/dx)^T + sigma n )``.
    ``c = 0`` is the bang-bang limit, Eq. 25: ``u = u_max sign((df/du)^T (dV/dx)^T)``
    (the noise term vanishes against the 1/c-scaled gradient in that limit).
    Unbounded action (``u_max = inf``): the quadratic-cost greedy policy of Eq. 22,
    ``u = (1/c) (df/du)^T (dV/dx)^T + sigma n``.
    """
    drive = np.einsum("bnm,bn->bm", gain, dVdx)
    if c == 0:
        return u_max * np.sign(drive)
    z = drive / c + sigma[:, None] * n
    bounded = np.isfinite(u_max)
    return np.where(bounded, np.where(bounded, u_max, 1.0) * sigmoid(z), z)


def greedy_index(A_actions: np.ndarray, actions: np.ndarray) -> np.ndarray:
    """Index of the best action on the action grid (advantage updating, Sec. 4.3).

    Ties (e.g. the all-zero initial A) go to the action of smallest |u|, not to the
    first grid point, which would bias the untrained policy to -u_max.
    """
    best = A_actions.max(axis=1, keepdims=True)
    tied = A_actions >= best
    size = np.abs(actions).sum(axis=1)
    return np.argmin(np.where(tied, size[None, :], np.inf), axis=1)


def advantage_rate(A_u: np.ndarray, A_max: np.ndarray, delta: np.ndarray, bu: np.ndarray,
                   bu_star: np.ndarray, eta: float, eta_norm: float) -> np.ndarray:
    """Advantage updating, Eq. 27, as a rate on the action factors of A(x, u).

    ``A(x, u) <- max_u A(x, u) + delta`` becomes the gradient step
    ``eta (max A + delta - A(x, u)) dA/dw(x, u)``, and the constraint ``max_u A = 0`` the
    step ``-eta_norm max A dA/dw(x, u*)``. ``bu`` (B, n_u) is the u-basis of the action
    taken, ``bu_star`` that of the greedy action; the loop multiplies by the x-basis.
    """
    return (eta * (A_max + delta - A_u))[:, None] * bu - (eta_norm * A_max)[:, None] * bu_star
