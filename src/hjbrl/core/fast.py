"""Compiled fast path of the trial loop (numba, the optional extra ``hjbrl[fast]``).

:func:`run_batch` gives the results of :func:`hjbrl.core.loop.run_batch` for the
configurations the paper uses most, up to round-off: one compiled kernel advances one run
through one whole trial (:func:`_trial`); Python draws the trial's random numbers from the
run's generator exactly as the reference does (``loop._start_trial``) and keeps the trial
records. Runs are learned one after the other, so a run's results are the same bits in
any batch size and grouping.

Supported (:func:`supports`): tasks ``pendulum`` and ``cartpole`` (any physical parameters
and rewards), methods ``value-gradient`` (exact gain Eq. 24/34, or the learned gain model
Eq. 35-37; ``c = 0`` is the bang-bang policy Eq. 25) and ``actor-critic`` (Eq. 19-20, 33),
the value rule ``eligibility`` (Eq. 17) with ``kappa > dt``, any grids, widths and
``networks.tol``. Everything else (the ``linear`` task, ``discrete-ac``, ``advantage``,
the residual-gradient / td0 / symmetric rules) runs on the numpy reference.

Each step follows ``loop._step`` in the same order:

1. V(x) and dV/dx at x(t) (Eq. 32);
2. the filtered noise n, its scale sigma (Sec. 5) and the action (Eq. 24/25/34 or 19/33);
3. RK4 with u held, r = R(x) - S(u) (Eq. 21-23), failure, V(x(t + dt)) with the same
   weights;
4. the TD error, Eq. 13 with Delta-t = dt (at a failure under ``trial.terminal =
   "boundary"`` with the terminal value), the trace and value update (Eq. 17), then the
   actor (Eq. 20) or model (Eq. 36) update.

After a failure under ``trial.terminal = "frozen"`` the trial goes on for the terminal
duration with the state frozen and r = the terminal reward; in those steps only the value
network learns (no policy, physics or noise is computed: they would not be used).

What differs from the reference is *how*, not *what* (docs/DEVIATIONS.md, "Speed"):

- The basis is evaluated on the same local window as the reference (``networks.tol``), but
  as a contraction of the window's weights with the one-dimensional factors rather than a
  materialized outer product. V and dV/dx at x(t + dt) with the new weights are not read
  again at the next step: they are the read at x(t + dt) plus the share of the step's
  weight update, ``alpha D sum_k E_k b_k(x(t + dt))``.
- The frozen terminal period runs as scalar recurrences (:func:`_frozen_period`): with x
  fixed, V(x(t + dt)) = V(x(t)) and each step adds the same b(x) to the trace.
- The eligibility trace is kept in a lazily scaled form, so that its decay and the dense
  update ``w += eta delta dt e`` cost nothing per step (the reference touches all K
  weights every step)::

      e = D E,      w = W + C E,

  with scalars D (the accumulated decay) and C (the accumulated coefficient). A step of
  Eq. 17, ``e <- (1 - dt/kappa) e + dt b(x)``, ``w <- w + alpha e`` (alpha = dt eta delta)
  becomes ``D <- (1 - dt/kappa) D``; on the window of x: ``E += dt b / D``,
  ``W -= C dt b / D`` (which leaves w unchanged); then ``C <- C + alpha D``. Only the
  window is touched. When D would fall below :data:`FOLD_BELOW` the form is folded back
  (``W <- W + C E``, ``E <- D E``, ``D = 1``, ``C = 0``; O(K), once every
  ``log(FOLD_BELOW) / log(1 - dt/kappa)`` steps), which bounds the round-off of the
  rescaled sums by a factor ``1 / FOLD_BELOW`` over that of the dense update.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from . import loop
from .config import RunConfig

try:
    import numba

    _NUMBA = True
except ImportError:  # pragma: no cover - the numpy reference is used instead
    numba = None
    _NUMBA = False

FOLD_BELOW = 1e-3  # fold the lazy trace when its scale D would drop below this

TASK_CODES = {"pendulum": 0, "cartpole": 1}
METHOD_CODES = {"value-gradient": 0, "actor-critic": 1}
REWARD_CODES = {("pendulum", "cos"): 0, ("pendulum", "binary"): 1,
                ("pendulum", "negative-binary"): 2, ("cartpole", "cos"): 0}

# task parameter vectors (see _task_params)
P_MU, P_MGL, P_INERTIA, P_THETA_MAX = 0, 1, 2, 3  # pendulum
C_G, C_MU_C, C_MU_P, C_M_P, C_L, C_M, C_MPL, C_X_MAX, C_THETA_MAX = range(9)  # cart-pole

# scalar settings of a trial (see _scalars)
(S_DT, S_TAU, S_KAPPA, S_ETA, S_C, S_TAU_N, S_SIGMA0, S_V0, S_V1, S_ETA_A, S_ETA_M, S_V_TERM,
 S_TERM_R, S_TERM_T, S_N_TERM, S_BOUNDARY, S_FOLD, S_LIMIT) = range(18)


def _njit(**kw):
    """``numba.njit(cache=True)``, or the plain function without numba."""
    def deco(fn):
        return numba.njit(cache=True, **kw)(fn) if _NUMBA else fn
    return deco


# ---------------------------------------------------------------------------------------
# tasks: f(x, u) (Eq. 1), the input gain df/du, rewards and trial rules, as tasks.py
# ---------------------------------------------------------------------------------------


@_njit()
def _wrap(theta):
    return np.mod(theta + np.pi, 2.0 * np.pi) - np.pi


@_njit()
def _cartpole_acc(tp, sin, cos, omega, force, s):
    """theta-ddot and the normal force N_c for s = sgn(N_c v) (tasks.CartPole._theta_acc)."""
    g, mu_c, M, mpl, m_p = tp[C_G], tp[C_MU_C], tp[C_M], tp[C_MPL], tp[C_M_P]
    w2 = omega * omega
    num = (g * sin
           + cos * ((-force - mpl * w2 * (sin + mu_c * s * cos)) / M + mu_c * g * s)
           - tp[C_MU_P] * omega / mpl)
    den = tp[C_L] * (4.0 / 3.0 - (m_p * cos / M) * (cos - mu_c * s * sin))
    theta_dd = num / den
    normal = M * g - mpl * (theta_dd * sin + w2 * cos)
    return theta_dd, normal


@_njit()
def _cartpole_solve(tp, v, theta, omega, force):
    """sin, cos, s = sgn(N_c v), theta-ddot, N_c (tasks.CartPole._solve, Florian 2007)."""
    sin, cos = np.sin(theta), np.cos(theta)
    sv = np.sign(v)
    theta_dd, normal = _cartpole_acc(tp, sin, cos, omega, force, sv)
    s = sv
    if normal < 0:
        theta_dd, normal = _cartpole_acc(tp, sin, cos, omega, force, -sv)
        s = -sv
    return sin, cos, s, theta_dd, normal


@_njit()
def task_f(task, tp, x, u, out):
    """x-dot = f(x, u) (Eq. 1) into ``out``: the pendulum (Fig. 2) or the cart-pole (Sec. 5.2)."""
    if task == 0:
        out[0] = x[1]
        out[1] = (-tp[P_MU] * x[1] + tp[P_MGL] * np.sin(x[0]) + u[0]) / tp[P_INERTIA]
    else:
        v, omega, force = x[1], x[3], u[0]
        sin, cos, s, theta_dd, normal = _cartpole_solve(tp, v, x[2], omega, force)
        out[0] = v
        out[1] = (force + tp[C_MPL] * (omega * omega * sin - theta_dd * cos)
                  - tp[C_MU_C] * normal * s) / tp[C_M]
        out[2] = omega
        out[3] = theta_dd


@_njit()
def task_gain(task, tp, x, out):
    """The exact input gain df/du at x (Eq. 24), ``out`` (n, m)."""
    out[:, :] = 0.0
    if task == 0:
        out[1, 0] = 1.0 / tp[P_INERTIA]
    else:
        sin, cos, s, _, _ = _cartpole_solve(tp, x[1], x[2], x[3], 0.0)
        M, m_p = tp[C_M], tp[C_M_P]
        c = cos - tp[C_MU_C] * s * sin
        D = 4.0 / 3.0 - (m_p * cos / M) * c
        out[1, 0] = (1.0 + m_p * cos * c / (M * D)) / M
        out[3, 0] = -cos / (M * tp[C_L] * D)


@_njit()
def task_up(task, x):
    """The pole is up: |wrapped theta| < pi/4 (t_up, Sec. 5.1)."""
    return abs(_wrap(x[0] if task == 0 else x[2])) < np.pi / 4


@_njit()
def task_reward(task, reward, x):
    """State reward R(x): pendulum cos theta / binary / negative-binary, cart-pole
    (cos theta - 1) / 2."""
    if task == 1:
        return 0.5 * (np.cos(x[2]) - 1.0)
    if reward == 0:
        return np.cos(x[0])
    up = 1.0 if task_up(task, x) else 0.0
    return up if reward == 1 else up - 1.0


@_njit()
def task_failed(task, tp, x):
    """Over-rotation |theta| > 5 pi, or the end of the track |x| > 2.4 (cart-pole)."""
    if task == 0:
        return abs(x[0]) > tp[P_THETA_MAX]
    return abs(x[0]) > tp[C_X_MAX] or abs(x[2]) > tp[C_THETA_MAX]


@_njit()
def rk4(task, tp, x, u, dt, out, k1, k2, k3, k4, tmp):
    """The classic RK4 step with u held (integrate.rk4_step), into ``out``."""
    n = x.shape[0]
    half = 0.5 * dt
    task_f(task, tp, x, u, k1)
    for i in range(n):
        tmp[i] = x[i] + half * k1[i]
    task_f(task, tp, tmp, u, k2)
    for i in range(n):
        tmp[i] = x[i] + half * k2[i]
    task_f(task, tp, tmp, u, k3)
    for i in range(n):
        tmp[i] = x[i] + dt * k3[i]
    task_f(task, tp, tmp, u, k4)
    for i in range(n):
        out[i] = x[i] + (dt / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])


# ---------------------------------------------------------------------------------------
# normalized Gaussian networks on a local window (Eq. 32, as ngnet.features)
#
# A grid is three arrays: gi (4, D) int = n, window, stride, periodic; gf (4, D) float =
# spacing, scale s, period, first centre; cen (D, max n) the centres. The features of a
# state are the tuple F = (IDX, B1, DB1, OFF, BO, G, GE, WIN):
#   IDX, B1, DB1 (D, W): per dimension, the window's centre indices, the normalized 1-D
#       factors b_{d,i} and their derivatives (ngnet.factors);
#   OFF, BO (Lo,): over the Lo cells of the window's outer dimensions 0..D-2 (row-major),
#       the flat weight offsets and the products of the outer factors;
#   G, GE (D, Lo): scratch of the contractions; WIN (D,): the window sizes.
# The basis on the window is b_k = BO[o] * B1[D-1, j] at k = OFF[o] + IDX[D-1, j]. It is
# never materialized: a read contracts the last dimension against each row of weights,
# then the outer dimensions one by one (_contract_outer).
# ---------------------------------------------------------------------------------------


@_njit()
def net_alloc(gi):
    """Empty features F of a grid (see above)."""
    D = gi.shape[1]
    W = 1
    Lo = 1
    for d in range(D):
        W = max(W, gi[1, d])
        if d < D - 1:
            Lo *= gi[1, d]
    return (np.zeros((D, W), dtype=np.int64), np.zeros((D, W)), np.zeros((D, W)),
            np.zeros(Lo, dtype=np.int64), np.ones(Lo), np.zeros((D, Lo)), np.zeros((D, Lo)),
            gi[1].copy())


@_njit()
def net_features(gi, gf, cen, x, F, deriv):
    """The local features of the state ``x`` into ``F`` (ngnet.factors / ngnet.features)."""
    IDX, B1, DB1, OFF, BO, _, _, _ = F
    D = gi.shape[1]
    for d in range(D):  # 1-D factors: b_i = a_i / sum_window a_j, db_i = b_i (g_i - sum b g)
        k, w = gi[0, d], gi[1, d]
        xd = x[d]
        z = (xd - gf[3, d]) / gf[0, d] + 0.5 * (w % 2)
        start = (int(np.floor(z)) if abs(z) < 1e15 else 0) - (w - 1) // 2  # nan-safe
        periodic = gi[3, d] != 0
        p = gf[2, d]
        if not periodic:
            start = min(max(start, 0), k - w)
        s = gf[1, d]
        qmin = np.inf
        i = start % k if periodic else start  # the centres start .. start + w - 1 (mod k)
        for j in range(w):
            IDX[d, j] = i
            diff = xd - cen[d, i]
            if periodic:  # the wrapped difference in [-P/2, P/2)
                diff = np.mod(diff + 0.5 * p, p) - 0.5 * p
            DB1[d, j] = diff  # kept for the gradient below
            q = (s * diff) ** 2
            B1[d, j] = q
            qmin = min(qmin, q)
            i += 1
            if i == k:
                i = 0
        total = 0.0
        for j in range(w):
            B1[d, j] = np.exp(-(B1[d, j] - qmin))  # a_i, shifted by the window's minimum
            total += B1[d, j]
        bg = 0.0
        for j in range(w):
            B1[d, j] = B1[d, j] / total
            if deriv:
                DB1[d, j] = -2.0 * s * s * DB1[d, j]  # g_i = d log a_i / dx_d
                bg += B1[d, j] * DB1[d, j]
        if deriv:
            for j in range(w):
                DB1[d, j] = B1[d, j] * (DB1[d, j] - bg)
    # offsets and factor products over the outer dimensions, expanded in place
    OFF[0] = 0
    BO[0] = 1.0
    P = 1
    for d in range(D - 1):
        w, stride = gi[1, d], gi[2, d]
        for o in range(P - 1, -1, -1):
            off, bo = OFF[o], BO[o]
            for j in range(w - 1, -1, -1):
                OFF[o * w + j] = off + stride * IDX[d, j]
                BO[o * w + j] = bo * B1[d, j]
        P *= w


@_njit()
def _contiguous(F):
    """Whether the window of the last dimension is a run of consecutive weights."""
    IDX, WIN = F[0], F[7]
    last = IDX.shape[0] - 1
    return IDX[last, WIN[last] - 1] - IDX[last, 0] == WIN[last] - 1


@_njit()
def _contract_outer(F, G, grad, deriv):
    """Contract G[0] (Lo,), one row sum per outer cell, with the outer dimensions' factors.

    Returns sum_o BO[o] G[0, o] and, if ``deriv``, writes into grad[d] (d < D-1) the same
    sum with dimension d's factor differentiated. Dimension by dimension from D-2 down to 0,
    in place: G[0] the plain contraction, G[1 + d] the one with db_d.
    """
    IDX, B1, DB1, OFF, BO = F[:5]
    WIN = F[7]
    D = IDX.shape[0]
    if not deriv:
        V = 0.0
        for o in range(OFF.shape[0]):
            V += BO[o] * G[0, o]
        return V
    P = OFF.shape[0]
    for d in range(D - 2, -1, -1):
        w = WIN[d]
        for q in range(P // w):
            v = 0.0
            gd = 0.0
            for j in range(w):
                v += B1[d, j] * G[0, q * w + j]
                gd += DB1[d, j] * G[0, q * w + j]
            for dd in range(d + 1, D - 1):
                t = 0.0
                for j in range(w):
                    t += B1[d, j] * G[1 + dd, q * w + j]
                G[1 + dd, q] = t
            G[0, q] = v
            G[1 + d, q] = gd
        P //= w
    for d in range(D - 1):
        grad[d] = G[1 + d, 0]
    return G[0, 0]


# The window sums below may be reassociated (vectorized) and fused multiply-adds: that changes
# their round-off, not their value, and the compiled code is the same for every run.
_FASTMATH = {"reassoc", "contract"}


@_njit(fastmath=_FASTMATH)
def net_read_lazy(Wt, E, C, F, grad, gradE, deriv, withE):
    """V(x) = sum_k w_k b_k(x) (Eq. 32) with the lazy weights w = W + C E, and, if
    ``deriv``, dV/dx = sum_k w_k db_k/dx into ``grad``. If ``withE``, also returns
    sum_k E_k b_k(x) (and its gradient into ``gradE``): (V, VE).

    Row by row of the window: s0 = sum_j w b_{D-1, j}, s1 = sum_j w db_{D-1, j}; then the
    outer dimensions contract the s0 (_contract_outer) and BO the s1.
    """
    IDX, B1, DB1, OFF, BO, G, GE, WIN = F
    last = IDX.shape[0] - 1
    wl = WIN[last]
    b, db = B1[last], DB1[last]
    cont = _contiguous(F)
    g_last = gE_last = 0.0
    for o in range(OFF.shape[0]):
        s0 = s1 = e0 = e1 = 0.0
        if cont:  # slices of a contiguous row: no index wrap-around, vectorizable
            base = OFF[o] + IDX[last, 0]
            wr, er = Wt[base:base + wl], E[base:base + wl]
            if deriv and withE:
                for j in range(wl):
                    wk = wr[j] + C * er[j]
                    s0 += wk * b[j]
                    s1 += wk * db[j]
                    e0 += er[j] * b[j]
                    e1 += er[j] * db[j]
            elif deriv:
                for j in range(wl):
                    wk = wr[j] + C * er[j]
                    s0 += wk * b[j]
                    s1 += wk * db[j]
            elif withE:
                for j in range(wl):
                    s0 += (wr[j] + C * er[j]) * b[j]
                    e0 += er[j] * b[j]
            else:
                for j in range(wl):
                    s0 += (wr[j] + C * er[j]) * b[j]
        else:
            for j in range(wl):
                k = OFF[o] + IDX[last, j]
                wk = Wt[k] + C * E[k]
                s0 += wk * b[j]
                s1 += wk * db[j]
                e0 += E[k] * b[j]
                e1 += E[k] * db[j]
        G[0, o] = s0
        GE[0, o] = e0
        g_last += BO[o] * s1
        gE_last += BO[o] * e1
    V = _contract_outer(F, G, grad, deriv)
    VE = _contract_outer(F, GE, gradE, deriv) if withE else 0.0
    if deriv:
        grad[last] = g_last
        gradE[last] = gE_last
    return V, VE


@_njit(fastmath=_FASTMATH)
def trace_add(Wt, E, F, beta, gamma):
    """E += beta b(x), W -= gamma b(x) on the window. With gamma = C beta (beta = dt / D)
    this is the lazy trace's part of Eq. 17: it adds dt b(x) to the trace e = D E and
    leaves the weights w = W + C E unchanged."""
    IDX, B1, _, OFF, BO, _, _, WIN = F
    last = IDX.shape[0] - 1
    wl = WIN[last]
    b = B1[last]
    cont = _contiguous(F)
    for o in range(OFF.shape[0]):
        cb, cw = beta * BO[o], gamma * BO[o]
        if cont:
            base = OFF[o] + IDX[last, 0]
            wr, er = Wt[base:base + wl], E[base:base + wl]
            for j in range(wl):
                er[j] += cb * b[j]
                wr[j] -= cw * b[j]
        else:
            for j in range(wl):
                k = OFF[o] + IDX[last, j]
                E[k] += cb * b[j]
                Wt[k] -= cw * b[j]


@_njit()
def net_sum_sq(F):
    """sum_k b_k(x)^2 over the window = prod_d sum_i b_{d,i}^2 (the basis factorizes)."""
    B1, WIN = F[1], F[7]
    out = 1.0
    for d in range(B1.shape[0]):
        t = 0.0
        for j in range(WIN[d]):
            t += B1[d, j] * B1[d, j]
        out *= t
    return out


@_njit()
def same_window(F1, F2):
    """Whether two states have the same local window (the same first centre per dimension)."""
    IDX1, IDX2 = F1[0], F2[0]
    for d in range(IDX1.shape[0]):  # noqa: SIM110 - a plain loop compiles to the simplest code
        if IDX1[d, 0] != IDX2[d, 0]:
            return False
    return True


@_njit(fastmath=_FASTMATH)
def trace_add_read_lazy(Wt, E, C, Ft, beta, F, grad, gradE, deriv):
    """``trace_add(Wt, E, Ft, beta, C beta)`` then ``net_read_lazy(Wt, E, C, F, grad, gradE,
    deriv, True)`` in one pass over the window, for two states with the same window
    (same_window(Ft, F)): the trace's b(x(t)) is added and V at x(t + dt) read row by row.
    """
    IDX, B1, DB1, OFF, BO, G, GE, WIN = F
    BOt, bt = Ft[4], Ft[1][IDX.shape[0] - 1]
    last = IDX.shape[0] - 1
    wl = WIN[last]
    b, db = B1[last], DB1[last]
    cont = _contiguous(F)
    g_last = gE_last = 0.0
    for o in range(OFF.shape[0]):
        s0 = s1 = e0 = e1 = 0.0
        cb = beta * BOt[o]
        if cont:
            base = OFF[o] + IDX[last, 0]
            wr, er = Wt[base:base + wl], E[base:base + wl]
            for j in range(wl):
                dE = cb * bt[j]
                ek = er[j] + dE
                wv = wr[j] - C * dE
                er[j] = ek
                wr[j] = wv
                wk = wv + C * ek
                s0 += wk * b[j]
                s1 += wk * db[j]
                e0 += ek * b[j]
                e1 += ek * db[j]
        else:
            for j in range(wl):
                k = OFF[o] + IDX[last, j]
                dE = cb * bt[j]
                E[k] += dE
                Wt[k] -= C * dE
                wk = Wt[k] + C * E[k]
                s0 += wk * b[j]
                s1 += wk * db[j]
                e0 += E[k] * b[j]
                e1 += E[k] * db[j]
        G[0, o] = s0
        GE[0, o] = e0
        g_last += BO[o] * s1
        gE_last += BO[o] * e1
    V = _contract_outer(F, G, grad, deriv)
    VE = _contract_outer(F, GE, gradE, deriv)
    if deriv:
        grad[last] = g_last
        gradE[last] = gE_last
    return V, VE


@_njit(fastmath=_FASTMATH)
def net_read_1d(w, F, dlast):
    """sum_k w_k b_k(x) for plain weights ``w`` (K,) (an actor's or model's output) and, if
    ``dlast``, its derivative in the last input dimension: returns (value, derivative)."""
    IDX, B1, DB1, OFF, BO, _, _, WIN = F
    last = IDX.shape[0] - 1
    wl = WIN[last]
    b, db = B1[last], DB1[last]
    cont = _contiguous(F)
    V = dV = 0.0
    for o in range(OFF.shape[0]):
        s0 = s1 = 0.0
        if cont:
            base = OFF[o] + IDX[last, 0]
            wr = w[base:base + wl]
            if dlast:
                for j in range(wl):
                    s0 += wr[j] * b[j]
                    s1 += wr[j] * db[j]
            else:
                for j in range(wl):
                    s0 += wr[j] * b[j]
        else:
            for j in range(wl):
                wk = w[OFF[o] + IDX[last, j]]
                s0 += wk * b[j]
                s1 += wk * db[j]
        V += BO[o] * s0
        dV += BO[o] * s1
    return V, dV


@_njit(fastmath=_FASTMATH)
def net_add_1d(w, F, coef):
    """w_k += coef b_k(x) on the window (the updates of an actor's or model's output,
    Eq. 20 and 36)."""
    IDX, B1, _, OFF, BO, _, _, WIN = F
    last = IDX.shape[0] - 1
    wl = WIN[last]
    b = B1[last]
    cont = _contiguous(F)
    for o in range(OFF.shape[0]):
        cb = coef * BO[o]
        if cont:
            base = OFF[o] + IDX[last, 0]
            wr = w[base:base + wl]
            for j in range(wl):
                wr[j] += cb * b[j]
        else:
            for j in range(wl):
                w[OFF[o] + IDX[last, j]] += cb * b[j]


@_njit()
def _out_of_range(w, limit):
    """Any weight not finite or above ``limit`` in magnitude (loop._diverged)."""
    for v in w.ravel():  # noqa: SIM110 - a plain loop compiles to the simplest code
        if not abs(v) <= limit:
            return True
    return False


@_njit()
def fold(Wt, E, C, D):
    """Fold the lazy trace into the weights: W <- W + C E (the true w), E <- D E (the true e)."""
    for k in range(Wt.shape[0]):
        Wt[k] += C * E[k]
        E[k] *= D


# ---------------------------------------------------------------------------------------
# one trial of one run
# ---------------------------------------------------------------------------------------


@_njit()
def _frozen_period(vw, ve, C, D, V, VE, F, k, ret, disc, sc):
    """The frozen terminal period after a failure (trial.terminal = "frozen"): n_term steps
    at the failed state x with r = the terminal reward, in which only the value learns
    (loop._step with x(t + dt) = x(t)). With x fixed, each step's V(x(t + dt); w(t)) is
    V(x(t); w(t)), the trace adds the same dt b(x), and V moves by the step's weight
    update alone: V <- V + dt eta delta D sum_k E_k b_k, where sum_k E_k b_k grows by
    (dt / D) sum_k b_k^2. So the steps are scalar recurrences; the window's additions to E
    and W are summed and applied once at the end (or before a fold).

    Returns (C, D, k, return, discounted return, bad) after the period.
    """
    dt, tau, eta, lam = sc[S_DT], sc[S_TAU], sc[S_ETA], 1.0 - sc[S_DT] / sc[S_KAPPA]
    r_term = sc[S_TERM_R]
    bb = net_sum_sq(F)
    a = h = 0.0  # pending: E += a b(x), W -= h b(x) on the window
    bad = False
    for _ in range(int(sc[S_N_TERM])):
        if abs(D * lam) < sc[S_FOLD]:
            trace_add(vw, ve, F, a, h)
            a = h = 0.0
            fold(vw, ve, C, D)
            VE *= D
            D, C = 1.0, 0.0
        D *= lam
        beta = dt / D
        a += beta  # the trace's e += dt b(x), Eq. 17
        h += C * beta
        VE += beta * bb
        delta = r_term + ((1.0 - dt / tau) * V - V) / dt  # Eq. 13 with V(t + dt) = V(t)
        step_w = (dt * eta * delta) * D
        C += step_w
        V = V + step_w * VE
        t_start = k * dt
        k += 1
        ret += dt * r_term
        disc += dt * np.exp(-t_start / tau) * r_term
        if not np.isfinite(delta):
            bad = True
            break
    trace_add(vw, ve, F, a, h)
    return C, D, k, ret, disc, bad


@_njit()
def _sigmoid(z):
    return (2.0 / np.pi) * np.arctan(0.5 * np.pi * z)  # s(z) = (2/pi) arctan(pi z / 2), Sec. 5


@_njit()
def _trial(task, tp, reward, method, learned, sc, u_max, x0, n0, noise,
           vw, ve, vgi, vgf, vcen, aw, agi, agf, acen, mw, mgi, mgf, mcen):
    """Learn one trial of one run from x(0) = x0, n(0) = n0 with the white noise ``noise``
    (steps, m), updating the weights in place: ``vw`` (K,) value, ``aw`` (m, K_A) actor
    (one row per action), ``mw`` (n, K_M) model (one row per state derivative, over
    (x, u) with u the last input); ``ve`` (K,) is scratch for the trace.

    Returns (steps, t_up, return, discounted return, duration, terminated, bad, diverged)
    as loop.run_batch books them: steps and duration count the physics steps (to the
    failure, if any), the returns include the terminal period; bad: a non-finite TD error;
    diverged: a weight not finite or above loop.DIVERGENCE_LIMIT.
    """
    dt, tau = sc[S_DT], sc[S_TAU]
    n, m = x0.shape[0], n0.shape[0]
    steps = noise.shape[0]
    vg = method == 0
    deriv = vg  # the value gradient is needed by the value-gradient policy only
    lam = 1.0 - dt / sc[S_KAPPA]  # decay of the trace per step, Eq. 17
    a_n = np.exp(-dt / sc[S_TAU_N])  # noise filter tau_n n_dot = -n + N, exactly discretized
    s_n = np.sqrt(1.0 - a_n * a_n)
    c = sc[S_C]
    r_term, n_term = sc[S_TERM_R], int(sc[S_N_TERM])
    boundary = sc[S_BOUNDARY] != 0.0  # the boundary value of Eq. 13 at a failure
    ends_at_failure = boundary or n_term == 0  # else: the frozen terminal period
    YES, NO = steps >= 0, steps < 0  # run-time flags: a literal would compile another variant

    # state of the trial
    x = x0.copy()
    x1 = np.empty(n)
    nz = n0.copy()
    u = np.empty(m)
    k1, k2, k3, k4, tmp = np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    dVdx, dVEdx = np.empty(vgi.shape[1]), np.empty(vgi.shape[1])
    gain = np.empty((n, m))
    # value network: features at x(t) and x(t + dt), the lazy trace (e = D E, w = W + C E)
    fv, fv1 = net_alloc(vgi), net_alloc(vgi)
    ve[:] = 0.0
    Dsc, C = 1.0, 0.0
    # actor / model networks
    fa = net_alloc(agi)
    fm = net_alloc(mgi)
    z = np.empty(mgi.shape[1])
    fhat = np.empty(n)

    net_features(vgi, vgf, vcen, x, fv, deriv)
    V, _ = net_read_lazy(vw, ve, C, fv, dVdx, dVEdx, deriv, NO)  # V(x(0)), Eq. 32
    k = 0  # steps of the trial, the terminal period included
    fail_k = 0  # physics steps up to the failure
    t_up = ret = disc = 0.0
    bad = False
    while True:
        # 1. V and dV/dx at x(t) (Eq. 32) are known: from the read at x(0), then from the
        #    previous step's read at x(t) and its weight update (below).

        # 2. exploration (Sec. 5) and the policy
        for j in range(m):
            nz[j] = a_n * nz[j] + s_n * noise[k, j]
        y = (sc[S_V1] - V) / (sc[S_V1] - sc[S_V0])
        if y < 0.0:
            y = 0.0
        elif y > 1.0:
            y = 1.0
        sigma = sc[S_SIGMA0] * y
        if vg:
            if learned:  # Eq. 37: df/du ~ sum_k w^M_k db_k(x, u)/du at u = 0 (one action)
                z[:n] = x
                z[n:] = 0.0
                net_features(mgi, mgf, mcen, z, fm, YES)
                for i in range(n):
                    gain[i, 0] = net_read_1d(mw[i], fm, YES)[1]
            else:
                task_gain(task, tp, x, gain)
            for j in range(m):
                drive = 0.0
                for i in range(n):
                    drive += gain[i, j] * dVdx[i]
                if c == 0.0:  # bang-bang, Eq. 25
                    u[j] = u_max[j] * np.sign(drive)
                else:  # Eq. 24 / 34
                    u[j] = u_max[j] * _sigmoid(drive / c + sigma * nz[j])
        else:  # actor, Eq. 19 / 33
            net_features(agi, agf, acen, x, fa, NO)
            for j in range(m):
                u[j] = u_max[j] * _sigmoid(net_read_1d(aw[j], fa, NO)[0] + sigma * nz[j])

        # 3. physics and reward r = R(x) - S(u) (Eq. 21-23)
        rk4(task, tp, x, u, dt, x1, k1, k2, k3, k4, tmp)
        r = task_reward(task, reward, x)
        if c != 0.0:
            for j in range(m):
                r -= -c * (4.0 * u_max[j] / np.pi**2) * np.log(
                    np.cos(0.5 * np.pi * u[j] / u_max[j]))
        failed = task_failed(task, tp, x1)
        net_features(vgi, vgf, vcen, x1, fv1, deriv)
        # The trace of Eq. 17, lazily: e <- lam e is D <- lam D (folded first if D would
        # fall below FOLD), e += dt b(x(t)) touches the window (and leaves w unchanged).
        # Then V(x(t + dt)) with the weights w(t), and sum_k E_k b_k(x(t + dt)) for below:
        # in one pass if x(t) and x(t + dt) share their window (most steps).
        if abs(Dsc * lam) < sc[S_FOLD]:
            fold(vw, ve, C, Dsc)
            Dsc, C = 1.0, 0.0
        Dsc *= lam
        if same_window(fv, fv1):
            V1, VE1 = trace_add_read_lazy(vw, ve, C, fv, dt / Dsc, fv1, dVdx, dVEdx, deriv)
        else:
            trace_add(vw, ve, fv, dt / Dsc, C * dt / Dsc)
            V1, VE1 = net_read_lazy(vw, ve, C, fv1, dVdx, dVEdx, deriv, YES)

        # 4. TD error, Eq. 13 (Delta-t = dt); at a failure under the boundary rule, V(t) is
        #    the value of the terminal period
        V_now = sc[S_V_TERM] if failed and boundary else V1
        delta = r + ((1.0 - dt / tau) * V_now - V) / dt
        # the value update of Eq. 17, w <- w + dt eta delta e, lazily: C <- C + dt eta delta D.
        # It adds dt eta delta D E to w, so V and dV/dx at x(t + dt) with the new weights are
        # the reads above plus dt eta delta D sum_k E_k b_k (and its gradient).
        step_w = (dt * sc[S_ETA] * delta) * Dsc
        C += step_w
        V = V1 + step_w * VE1
        if deriv:
            for i in range(dVdx.shape[0]):
                dVdx[i] += step_w * dVEdx[i]
        if not vg:  # Eq. 20: w^A += dt eta^A delta n b(x)
            for j in range(m):
                net_add_1d(aw[j], fa, dt * (sc[S_ETA_A] * delta) * nz[j])
        elif learned:  # Eq. 36: w^M += dt eta^M (x_dot - f_hat(x, u)) b(x, u)
            z[:n] = x
            z[n:] = u
            net_features(mgi, mgf, mcen, z, fm, NO)
            for i in range(n):
                fhat[i] = net_read_1d(mw[i], fm, NO)[0]
            for i in range(n):
                net_add_1d(mw[i], fm, (dt * sc[S_ETA_M]) * ((x1[i] - x[i]) / dt - fhat[i]))

        # bookkeeping (loop.run_batch)
        t_start = k * dt
        k += 1
        if task_up(task, x1):
            t_up += dt
        ret += dt * r
        disc += dt * np.exp(-t_start / tau) * r
        bad = not np.isfinite(delta)
        x, x1 = x1, x
        fv, fv1 = fv1, fv
        if failed:
            fail_k = k
            if ends_at_failure:  # the terminal period's exact value (boundary rule)
                ret += r_term * sc[S_TERM_T]
                disc += np.exp(-k * dt / tau) * sc[S_V_TERM]
            elif not bad:  # the frozen terminal period at x, then the trial ends
                C, Dsc, k, ret, disc, bad = _frozen_period(vw, ve, C, Dsc, V, VE1, fv, k,
                                                           ret, disc, sc)
        if failed or bad or k >= steps:
            break

    fold(vw, ve, C, Dsc)
    terminated = fail_k > 0
    phys = fail_k if terminated else k
    lim = sc[S_LIMIT]
    diverged = _out_of_range(vw, lim) or _out_of_range(aw, lim) or _out_of_range(mw, lim)
    return phys, t_up, ret, disc, phys * dt, terminated, bad, diverged


# ---------------------------------------------------------------------------------------
# the Python side: configuration, records, runs
# ---------------------------------------------------------------------------------------


def available() -> bool:
    """Whether numba is installed (the fast path can run)."""
    return _NUMBA


def supports(cfg: RunConfig) -> bool:
    """Whether :func:`run_batch` implements this configuration (see the module docstring)."""
    return _setup(cfg) is not None


def _setup(cfg: RunConfig):
    """loop.setup(cfg) if the fast path supports the configuration, else None."""
    p, v = cfg.policy, cfg.value
    if (cfg.task.name not in TASK_CODES or p.method not in METHOD_CODES
            or v.rule != "eligibility" or not v.kappa > cfg.trial.dt):
        return None
    try:
        su = loop.setup(cfg)
    except ValueError:
        return None  # let the reference raise its error
    if ((cfg.task.name, su.reward) not in REWARD_CODES or su.task.m != 1
            or not np.all(np.isfinite(su.task.u_max))):
        return None
    return su


def _grid_arrays(grid) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(gi, gf, cen) of an ngnet.Grid, or of a 1-centre dummy for an unused network."""
    if grid is None:
        return (np.array([[1], [1], [1], [0]], dtype=np.int64), np.ones((4, 1)),
                np.zeros((1, 1)))
    gi = np.array([grid.n, grid.window, grid.strides, grid.periodic], dtype=np.int64)
    gf = np.array([grid.spacing, grid.scale, grid.period,
                   [c[0] for c in grid.centres]], dtype=float)
    cen = np.zeros((grid.D, max(grid.n)))
    for d, c in enumerate(grid.centres):
        cen[d, : len(c)] = c
    return gi, gf, cen


def _task_params(task) -> np.ndarray:
    p = task.params
    if task.name == "pendulum":
        return np.array([p.mu, p.mgl, p.inertia, p.theta_max])
    return np.array([p.g, p.mu_c, p.mu_p, p.m_p, p.l, p.total_mass, p.pole_mass_length,
                     p.x_max, p.theta_max])


def _scalars(su) -> np.ndarray:
    cfg, task = su.cfg, su.task
    v, p = cfg.value, cfg.policy
    return np.array([cfg.trial.dt, v.tau, v.kappa, v.eta, p.c, p.tau_n, p.sigma0, p.V0, p.V1,
                     p.eta_actor, p.eta_model, su.V_term, task.terminal_reward,
                     task.terminal_duration, su.n_term, float(su.boundary), FOLD_BELOW,
                     loop.DIVERGENCE_LIMIT])


def run_batch(cfg: RunConfig, seeds: Sequence[np.random.SeedSequence],
              progress: Callable[[int, int, int], None] | None = None) -> list[loop.RunResult]:
    """The results of :func:`hjbrl.core.loop.run_batch` from the compiled kernels.

    The runs are learned one after the other; ``progress(run_index, trials_done,
    successes)`` is called after every trial. Raises ``ValueError`` if the configuration
    is not supported (:func:`supports`) or numba is missing.
    """
    if not _NUMBA:
        raise ValueError("the fast path needs numba (pip install hjbrl[fast])")
    su = _setup(cfg)
    if su is None:
        raise ValueError("the fast path does not support this configuration; use "
                         "hjbrl.core.loop.run_batch")
    task, p = su.task, cfg.policy
    ac = p.method == "actor-critic"
    learned = p.method == "value-gradient" and p.gain == "learned"
    consts = (TASK_CODES[task.name], _task_params(task), REWARD_CODES[(task.name, su.reward)],
              METHOD_CODES[p.method], learned, _scalars(su), np.asarray(task.u_max, float))
    vg, ag, mg = (_grid_arrays(g) for g in (su.value_grid, su.actor_grid if ac else None,
                                            su.model_grid if learned else None))
    return [_run_one(su, consts, vg, ag, mg, seed, i, progress)
            for i, seed in enumerate(seeds)]


def _run_one(su, consts, vg, ag, mg, seed, rid, progress) -> loop.RunResult:
    cfg, task = su.cfg, su.task
    ac, learned = cfg.policy.method == "actor-critic", consts[4]
    w = np.zeros(su.value_grid.K)  # V(x) = 0 at the start, as loop._init_params
    aw = np.zeros((task.m, su.actor_grid.K if ac else 1))  # the actor, one row per action
    mw = np.zeros((task.n, su.model_grid.K if learned else 1))  # the model, one row per x_i
    trace = np.zeros(su.value_grid.K)
    rng = np.random.default_rng(seed)
    records: list[tuple] = []
    successes, total, crit, diverged = 0, 0, None, False
    while True:
        x0, n0, buf = loop._start_trial(su, rng)
        k, t_up, ret, disc, T_end, terminated, bad, out_of_range = _trial(
            *consts, x0, n0, buf, w, trace, *vg, aw, *ag, mw, *mg)
        total += k
        bad_w = out_of_range or bad
        success = bool(t_up > cfg.trial.success_time)
        successes += success
        records.append((len(records) + 1, t_up, ret, disc, T_end, int(k), bool(terminated),
                        success))
        if success and successes == cfg.stop.successes and crit is None:
            crit = len(records)
        if progress is not None:
            progress(rid, len(records), successes)
        diverged = diverged or bad_w
        if bad_w or crit is not None or len(records) >= cfg.stop.max_trials:
            break
    cols = list(zip(*records, strict=True))
    trials = {name: np.asarray(col) for name, col in zip(loop.TRIAL_COLUMNS, cols, strict=True)}
    params = {"value": w}
    if ac:
        params["actor"] = np.ascontiguousarray(aw.T)
    if learned:
        params["model"] = np.ascontiguousarray(mw.T)
    return loop.RunResult(trials, crit, crit is not None, diverged, total, params)


__all__ = ["FOLD_BELOW", "available", "run_batch", "supports"]
