"""Compiled fast path of the trial loop (numba, the optional extra ``hjbrl[fast]``).

:func:`run_batch` gives the results of :func:`hjbrl.core.loop.run_batch` for the
configurations the paper uses, up to round-off: one compiled kernel advances one run
through one whole trial; Python draws the trial's random numbers from the run's generator
exactly as the reference does (``loop._start_trial``) and keeps the trial records. Runs are
learned one after the other, so a run's results are the same bits in any batch size and
grouping.

Supported (:func:`supports`, :data:`SUPPORTED`): tasks ``pendulum`` and ``cartpole`` (any
physical parameters and rewards), any grids, widths and ``networks.tol``, and

- methods ``value-gradient`` (exact gain Eq. 24/34, or the learned gain model Eq. 35-37;
  ``c = 0`` is the bang-bang policy Eq. 25) and ``actor-critic`` (Eq. 19-20, 33) with the
  value rule ``eligibility`` (Eq. 17) and ``kappa > dt``: :func:`_trial`, with a lazily
  scaled trace;
- the same methods with ``td0`` (Eq. 15) or ``residual-gradient`` (Eq. 14), each with
  ``value.euler_dt`` = M dt, M >= 1 (actor-critic: M = 1 only, see :func:`_setup`), with
  ``symmetric`` (Eq. 12), or with ``eligibility`` and ``kappa = dt``, whose trace is
  dt b(x(t)) after every step: :func:`_trial_plain`;
- ``discrete-ac``, the boxes actor-critic of Barto et al. (1983): :func:`_trial_discrete`.

Everything else (the ``linear`` task, ``advantage``, kappa < dt) runs on the numpy
reference.

Each step of the continuous methods follows ``loop._step`` in the same order:

1. V(x) and dV/dx at x(t) (Eq. 32);
2. the filtered noise n, its scale sigma (Sec. 5) and the action (Eq. 24/25/34 or 19/33;
   :func:`_act`);
3. RK4 with u held, r = R(x) - S(u) (Eq. 21-23), failure, V(x(t + dt)) with the same
   weights;
4. the TD error, Eq. 13 over Delta-t (at a failure under ``trial.terminal =
   "boundary"`` with the terminal value) or Eq. 10 (symmetric rule), the value update of
   the rule, then the actor (Eq. 20) or model (Eq. 36) update (:func:`_learn_policy`).

After a failure under ``trial.terminal = "frozen"`` the trial goes on for the terminal
duration with the state frozen and r = the terminal reward; in those steps only the value
network learns (no policy, physics or noise is computed: they would not be used).

What differs from the reference is *how*, not *what* (docs/DEVIATIONS.md, "Speed"). In all
continuous kernels the basis is evaluated on the same local window as the reference
(``networks.tol``), but as a contraction of the window's weights with the one-dimensional
factors rather than a materialized outer product, and only the window is touched. The
kernels run on borrowed views of their arrays (:func:`_borrow`, below), so that their many
helper calls cost no atomic reference counting; that changes no arithmetic.

:func:`_trial_plain` (no trace) is otherwise the reference's step: V and dV/dx are read
afresh at every step, TD(0) and the residual gradient read V(x(t + dt - Delta-t)) from a
ring buffer of the past states (``loop._Batch.hist``), and each rule's rate is added on
its window(s); Eq. 12's d/dw (dV/dx) x_dot is formed from the factors
(:func:`net_outer_deriv`, :func:`net_add_symmetric`).

:func:`_trial_discrete` keeps dense tables, as the reference; since both traces are zero at
a trial's start, their decay and the table updates run over the boxes visited so far in the
trial, with the reference's arithmetic for each box.

In :func:`_trial` (the eligibility trace, kappa > dt):

- V and dV/dx at x(t + dt) with the new weights are not read again at the next step: they
  are the read at x(t + dt) plus the share of the step's weight update,
  ``alpha D sum_k E_k b_k(x(t + dt))``.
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
R_ELIGIBILITY, R_TD0, R_RESIDUAL, R_SYMMETRIC = range(4)
RULE_CODES = {"eligibility": R_ELIGIBILITY, "td0": R_TD0, "residual-gradient": R_RESIDUAL,
              "symmetric": R_SYMMETRIC}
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
# borrowed arrays: no reference counting inside a kernel
#
# A compiled function increments and decrements the reference count of each array it is
# given (an atomic operation on the array's memory record) on entry and exit. The step of
# a trial calls about twenty helpers on some thirty arrays (the features F are a tuple of
# eight), so these counts cost about as much as the arithmetic: ~0.9 of the ~2 us of a
# pendulum step, measured with perf (docs/DEVIATIONS.md, "Speed"). The kernels therefore
# run on *borrowed* views: the same data, shape and strides with no memory record, whose
# counts are no-ops. A view is valid only while its owner is alive: the kernels borrow
# only their arguments (in the entry functions _trial_entry etc.), which the Python
# caller holds for the whole call, and take their scratch arrays from a workspace the
# caller allocates (_workspace), never from an allocation inside the kernel.
# ---------------------------------------------------------------------------------------


def _borrow_value(context, builder, ty, value):
    """LLVM: ``value`` of type ``ty`` with every array in it (recursively through tuples)
    replaced by a view with no memory record."""
    if isinstance(ty, numba.types.Array):
        src = context.make_array(ty)(context, builder, value=value)
        out = context.make_array(ty)(context, builder)
        populate_array(out, data=src.data, shape=src.shape, strides=src.strides,
                       itemsize=src.itemsize, meminfo=None)
        return out._getvalue()
    if isinstance(ty, numba.types.BaseTuple):
        for i, t in enumerate(ty):
            item = _borrow_value(context, builder, t, builder.extract_value(value, i))
            value = builder.insert_value(value, item, i)
    return value


if _NUMBA:
    from numba.extending import intrinsic
    from numba.np.arrayobj import populate_array

    @intrinsic
    def _borrow(typingctx, value):
        """``value`` (an array, or a tuple of arrays, tuples and scalars) with its arrays
        borrowed: see above. Only for arrays whose owner outlives the use."""
        def codegen(context, builder, signature, args):
            return _borrow_value(context, builder, value, args[0])
        return value(value), codegen
else:  # pragma: no cover - the kernels run as plain Python, on the arrays themselves
    def _borrow(value):
        return value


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
def net_read(w, F, grad, deriv):
    """V(x) = sum_k w_k b_k(x) (Eq. 32) for plain weights ``w`` (K,) and, if ``deriv``,
    dV/dx = sum_k w_k db_k/dx into ``grad`` (D,): net_read_lazy without the trace."""
    IDX, B1, DB1, OFF, BO, G, _, WIN = F
    last = IDX.shape[0] - 1
    wl = WIN[last]
    b, db = B1[last], DB1[last]
    cont = _contiguous(F)
    g_last = 0.0
    for o in range(OFF.shape[0]):
        s0 = s1 = 0.0
        if cont:
            base = OFF[o] + IDX[last, 0]
            wr = w[base:base + wl]
            if deriv:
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
        G[0, o] = s0
        g_last += BO[o] * s1
    V = _contract_outer(F, G, grad, deriv)
    if deriv:
        grad[last] = g_last
    return V


@_njit()
def net_outer_deriv(F, v, P, out):
    """The derivative along ``v`` (D,) of the outer factor products BO (Lo,) of the features
    F: out[o] = sum_{d < D-1} v_d d BO[o] / dx_d, expanded dimension by dimension in place as
    BO is (net_features; ``P`` (Lo,) is scratch for the partial products)."""
    IDX, B1, DB1 = F[0], F[1], F[2]
    WIN = F[7]
    P[0] = 1.0
    out[0] = 0.0
    size = 1
    for d in range(IDX.shape[0] - 1):
        w = WIN[d]
        for o in range(size - 1, -1, -1):
            p, q = P[o], out[o]
            for j in range(w - 1, -1, -1):
                out[o * w + j] = q * B1[d, j] + p * v[d] * DB1[d, j]
                P[o * w + j] = p * B1[d, j]
        size *= w


@_njit(fastmath=_FASTMATH)
def net_add_symmetric(w, F, coef, dt, tau, v_last, BOD):
    """w_k += dt coef [b_k(x) / tau - sum_d v_d db_k/dx_d] on the window: the Euler step of
    the rate of Eq. 12 with x_dot = v and coef = eta delta (values.w_dot_symmetric, in its
    order: coef times the bracket, then dt). ``BOD`` is net_outer_deriv(F, v) and ``v_last``
    the last component of v: b_k = BO[o] b_j, and its derivative along v is
    BOD[o] b_j + BO[o] v_last db_j."""
    IDX, B1, DB1, OFF, BO, _, _, WIN = F
    last = IDX.shape[0] - 1
    wl = WIN[last]
    b, db = B1[last], DB1[last]
    cont = _contiguous(F)
    for o in range(OFF.shape[0]):
        cb = BO[o] / tau - BOD[o]
        cd = BO[o] * v_last
        if cont:
            base = OFF[o] + IDX[last, 0]
            wr = w[base:base + wl]
            for j in range(wl):
                wr[j] += dt * (coef * (cb * b[j] - cd * db[j]))
        else:
            for j in range(wl):
                w[OFF[o] + IDX[last, j]] += dt * (coef * (cb * b[j] - cd * db[j]))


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
def _workspace(n, m, vgi, agi, mgi, M):
    """The scratch arrays of a continuous kernel (_trial, _trial_plain), allocated once per
    run by the caller so that the kernel can borrow them: x, x(t + dt), the noise n, u,
    RK4's five, x_dot, dV/dx and a second gradient, the gain (n, m), the ring buffer of
    past states (M, n), the value's features at x(t), x(t + dt) and x(t + dt - Delta-t),
    Eq. 12's two scratch rows, the actor's and the model's features, the model's input
    (x, u) and output."""
    D = vgi.shape[1]
    fv = net_alloc(vgi)
    Lo = fv[3].shape[0]
    return (np.empty(n), np.empty(n), np.empty(m), np.empty(m),
            np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n),
            np.empty(n), np.empty(D), np.empty(D), np.empty((n, m)), np.empty((M, n)),
            fv, net_alloc(vgi), net_alloc(vgi), np.empty(Lo), np.empty(Lo),
            net_alloc(agi), net_alloc(mgi), np.empty(mgi.shape[1]), np.empty(n))


@_njit()
def _discrete_workspace(n, boxes):
    """The scratch arrays of _trial_discrete: x, x(t + dt), u, RK4's five, the two traces
    and the visited flags and list of the boxes."""
    return (np.empty(n), np.empty(n), np.empty(1), np.empty(n), np.empty(n), np.empty(n),
            np.empty(n), np.empty(n), np.empty(boxes), np.empty(boxes),
            np.empty(boxes, dtype=np.bool_), np.empty(boxes, dtype=np.int64))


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
def _act(task, tp, vg, learned, sc, u_max, a_n, s_n, x, V, dVdx, nz, N, u, gain, z, fm, mw,
         mgi, mgf, mcen, fa, aw, agi, agf, acen):
    """Step 2 of loop._step, into ``u``: the filtered noise n <- a n + sqrt(1 - a^2) N, its
    scale sigma (Sec. 5) and the action of the value-gradient policy (``vg``: Eq. 24/34,
    bang-bang Eq. 25 at c = 0; the exact gain, or the learned one of Eq. 37 if ``learned``)
    or of the actor (Eq. 19/33; fills the actor's features ``fa``, used by its update)."""
    n, m = x.shape[0], u.shape[0]
    c = sc[S_C]
    YES, NO = m >= 0, m < 0  # run-time flags: a literal would compile another variant
    for j in range(m):
        nz[j] = a_n * nz[j] + s_n * N[j]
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


@_njit()
def _reward(task, reward, c, u_max, x, u):
    """r = R(x) - S(u) (Eq. 21), S(u) = -c (4 u_max / pi^2) log cos(pi u / (2 u_max)) of
    Eq. 23 for each action (policies.action_cost)."""
    r = task_reward(task, reward, x)
    if c != 0.0:
        for j in range(u.shape[0]):
            r -= -c * (4.0 * u_max[j] / np.pi**2) * np.log(
                np.cos(0.5 * np.pi * u[j] / u_max[j]))
    return r


@_njit()
def _learn_policy(vg, learned, sc, delta, nz, fa, aw, x, x1, u, z, fm, fhat, mw, mgi, mgf,
                  mcen):
    """The end of step 4 of loop._step, on a real transition x -> x1 under u: the actor
    (Eq. 20, on the features ``fa`` of x) or the gain model (Eq. 36) learns."""
    dt = sc[S_DT]
    n, m = x.shape[0], u.shape[0]
    NO = m < 0  # a run-time flag: a literal would compile another variant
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


@_njit()
def _trial(task, tp, reward, method, learned, sc, u_max, x0, n0, noise,
           vw, ve, vgi, vgf, vcen, aw, agi, agf, acen, mw, mgi, mgf, mcen, ws):
    """Learn one trial of one run from x(0) = x0, n(0) = n0 with the white noise ``noise``
    (steps, m), updating the weights in place: ``vw`` (K,) value, ``aw`` (m, K_A) actor
    (one row per action), ``mw`` (n, K_M) model (one row per state derivative, over
    (x, u) with u the last input); ``ve`` (K,) is scratch for the trace, ``ws`` the
    workspace (_workspace). Called through _trial_entry, on borrowed arrays.

    Returns (steps, t_up, return, discounted return, duration, terminated, bad, diverged)
    as loop.run_batch books them: steps and duration count the physics steps (to the
    failure, if any), the returns include the terminal period; bad: a non-finite TD error;
    diverged: a weight not finite or above loop.DIVERGENCE_LIMIT.
    """
    dt, tau = sc[S_DT], sc[S_TAU]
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

    # state of the trial; value network: features at x(t) and x(t + dt), the lazy trace
    # (e = D E, w = W + C E); actor / model networks: features, the model's input and output
    x, x1, nz, u, k1, k2, k3, k4, tmp, _, dVdx, dVEdx, gain, _, fv, fv1, _, _, _, fa, fm, z, \
        fhat = ws
    x[:] = x0
    nz[:] = n0
    ve[:] = 0.0
    Dsc, C = 1.0, 0.0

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
        _act(task, tp, vg, learned, sc, u_max, a_n, s_n, x, V, dVdx, nz, noise[k], u, gain,
             z, fm, mw, mgi, mgf, mcen, fa, aw, agi, agf, acen)

        # 3. physics and reward r = R(x) - S(u) (Eq. 21-23)
        rk4(task, tp, x, u, dt, x1, k1, k2, k3, k4, tmp)
        r = _reward(task, reward, c, u_max, x, u)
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
        if not vg or learned:  # the value-gradient policy with the exact gain has no weights
            _learn_policy(vg, learned, sc, delta, nz, fa, aw, x, x1, u, z, fm, fhat, mw, mgi,
                          mgf, mcen)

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


@_njit()
def _trial_plain(task, tp, reward, method, learned, rule, M, sc, u_max, x0, n0, noise,
                 vw, vgi, vgf, vcen, aw, agi, agf, acen, mw, mgi, mgf, mcen, ws):
    """One trial as :func:`_trial` (its arguments, with the rule code and M = euler_dt / dt
    after ``learned`` and without the trace's scratch; its returns; called through
    _trial_plain_entry) for the value rules
    without a trace (``rule``, RULE_CODES): TD(0) (Eq. 15) and the
    residual gradient (Eq. 14) with the backward-Euler TD error over Delta-t = M dt
    (Eq. 13), the symmetric rule (Eq. 12 with the TD error of Eq. 10), and Eq. 17 with
    kappa = dt, whose trace is e = dt b(x(t)) after every step.

    Each rule adds its rate on one or two local windows, so the weights are plain and V and
    dV/dx are read afresh at every step, as loop._step does. The frozen terminal period
    runs through the same steps with x(t + dt) = x(t), r = the terminal reward, no policy
    and no physics.
    """
    dt, tau, eta = sc[S_DT], sc[S_TAU], sc[S_ETA]
    D = vgi.shape[1]
    steps = noise.shape[0]
    vg = method == 0
    symmetric = rule == R_SYMMETRIC
    deriv = vg or symmetric  # dV/dx: the value-gradient policy and Eq. 10/12
    a_n = np.exp(-dt / sc[S_TAU_N])  # noise filter tau_n n_dot = -n + N, exactly discretized
    s_n = np.sqrt(1.0 - a_n * a_n)
    c = sc[S_C]
    r_term, n_term = sc[S_TERM_R], int(sc[S_N_TERM])
    boundary = sc[S_BOUNDARY] != 0.0  # the boundary value of Eq. 13 at a failure
    ends_at_failure = boundary or n_term == 0  # else: the frozen terminal period
    Dt = M * dt  # the Delta-t of Eq. 13-15
    NO = steps < 0  # a run-time flag: a literal would compile another variant

    # state of the trial; the ring buffer of the past states (loop._Batch.hist): slot j
    # holds the latest x(i dt) with i = j mod M, so x(t + dt - Delta-t) is read from slot
    # (k + 1) mod M at step k; value network: features at x(t), x(t + dt),
    # x(t + dt - Delta-t), Eq. 12's scratch; actor / model networks
    x, x1, nz, u, k1, k2, k3, k4, tmp, x_dot, dVdx, scratch, gain, hist, fv, fv1, fp, P, \
        BOD, fa, fm, z, fhat = ws
    x[:] = x0
    nz[:] = n0
    u[:] = 0.0
    x_dot[:] = 0.0
    hist[:, :] = 0.0
    hist[0] = x0

    net_features(vgi, vgf, vcen, x, fv, deriv)
    k = 0  # steps of the trial, the terminal period included
    fail_k = 0  # physics steps up to the failure
    term = 0  # steps left in the frozen terminal period (live while 0)
    t_up = ret = disc = 0.0
    bad = False
    while True:
        live = term == 0
        # 1. V and dV/dx at x(t) with the weights w(t) (Eq. 32)
        V = net_read(vw, fv, dVdx, deriv)
        if live:
            # 2. exploration (Sec. 5) and the policy
            _act(task, tp, vg, learned, sc, u_max, a_n, s_n, x, V, dVdx, nz, noise[k], u,
                 gain, z, fm, mw, mgi, mgf, mcen, fa, aw, agi, agf, acen)
            # 3. physics and reward r = R(x) - S(u) (Eq. 21-23); V(x(t + dt)) with w(t)
            rk4(task, tp, x, u, dt, x1, k1, k2, k3, k4, tmp)  # k1 = f(x, u)
            r = _reward(task, reward, c, u_max, x, u)
            failed = task_failed(task, tp, x1)
            net_features(vgi, vgf, vcen, x1, fv1, deriv)
            V1 = net_read(vw, fv1, scratch, NO)
            f_now = fv1
            x_dot[:] = k1
        else:  # the frozen terminal period: x(t + dt) = x(t), x_dot = 0
            x1[:] = x
            r = r_term
            failed = False
            V1 = V
            f_now = fv
            x_dot[:] = 0.0
        at_boundary = failed and boundary

        # 4. TD error, Eq. 13 over Delta-t, against V(x(t + dt - Delta-t)) with w(t); at a
        #    failure under the boundary rule V(t + dt) is the value of the terminal period.
        #    No update in the first Delta-t of a trial (loop: ``valid``).
        if M == 1:
            V_prev, f_prev, valid = V, fv, True
        else:
            slot = (k + 1) % M
            net_features(vgi, vgf, vcen, hist[slot], fp, NO)
            V_prev, f_prev, valid = net_read(vw, fp, scratch, NO), fp, k + 1 >= M
            hist[slot] = x1
        V_now = sc[S_V_TERM] if at_boundary else V1
        delta = r + ((1.0 - Dt / tau) * V_now - V_prev) / Dt
        if symmetric and not at_boundary:  # Eq. 10: delta = r - V / tau + dV/dx f(x, u)
            V_dot = 0.0
            for i in range(D):
                V_dot += dVdx[i] * x_dot[i]
            delta = r - V / tau + V_dot

        # The value update, an Euler step w <- w + dt w_dot of the rule's rate. The scalar
        # factors are formed in the reference's order (eta delta first), so that a diverging
        # run overflows at the same step (the basis values are <= 1).
        if rule == R_ELIGIBILITY:  # Eq. 17 with kappa = dt: w += dt eta delta (dt b(x(t)))
            net_add_1d(vw, fv, (dt * eta * delta) * dt)
        elif rule == R_TD0:  # Eq. 15: w_dot = eta delta b(x(t + dt - Delta-t))
            if valid:
                net_add_1d(vw, f_prev, dt * (eta * delta))
        elif rule == R_RESIDUAL:  # Eq. 14: eta delta [-(1 - Dt/tau) b(x(t + dt)) + b(x_prev)]
            if valid:
                if not at_boundary:  # V(t + dt) = V_term does not depend on w
                    net_add_1d(vw, f_now, dt * (-eta * (1.0 - Dt / tau) * delta))
                net_add_1d(vw, f_prev, dt * (eta * delta))
        elif at_boundary:  # the symmetric rule at a failure: Eq. 15 (x_dot is not defined)
            net_add_1d(vw, fv, dt * (eta * delta))
        else:  # Eq. 12: w_dot = eta delta [b(x) / tau - (db/dx) x_dot]
            net_outer_deriv(fv, x_dot, P, BOD)
            net_add_symmetric(vw, fv, eta * delta, dt, tau, x_dot[D - 1], BOD)
        if live and (not vg or learned):  # only from real transitions; the exact gain: none
            _learn_policy(vg, learned, sc, delta, nz, fa, aw, x, x1, u, z, fm, fhat, mw, mgi,
                          mgf, mcen)

        # bookkeeping (loop.run_batch)
        t_start = k * dt
        k += 1
        if live and task_up(task, x1):
            t_up += dt
        ret += dt * r
        disc += dt * np.exp(-t_start / tau) * r
        bad = not np.isfinite(delta)
        if live:
            x, x1 = x1, x
            fv, fv1 = fv1, fv
        if failed:
            fail_k = k
            if ends_at_failure:  # the terminal period's exact value (boundary rule)
                ret += r_term * sc[S_TERM_T]
                disc += np.exp(-k * dt / tau) * sc[S_V_TERM]
            else:
                term = n_term
        elif not live:
            term -= 1
        if (bad or (failed and ends_at_failure) or (not live and term == 0)
                or (live and not failed and k >= steps)):
            break

    terminated = fail_k > 0
    phys = fail_k if terminated else k
    lim = sc[S_LIMIT]
    diverged = _out_of_range(vw, lim) or _out_of_range(aw, lim) or _out_of_range(mw, lim)
    return phys, t_up, ret, disc, phys * dt, terminated, bad, diverged


# ---------------------------------------------------------------------------------------
# the discrete actor-critic on boxes (loop._step_discrete)
# ---------------------------------------------------------------------------------------


@_njit()
def box_index(nb, low, high, periodic, x):
    """The flat index of the box of ``x`` (ngnet.box_index): ``nb[d]`` equal boxes over
    [low[d], high[d]], periodic dimensions wrap, the others clip to the edge boxes."""
    flat = 0
    for d in range(nb.shape[0]):
        k = nb[d]
        z = (x[d] - low[d]) / (high[d] - low[d])
        if periodic[d]:
            z = np.mod(z, 1.0)
        f = np.floor(z * k)
        i = 0 if not f >= 0.0 else (k - 1 if f > k - 1 else int(f))  # nan: box 0, as numpy
        flat = flat * k + i
    return flat


@_njit()
def _trial_discrete(task, tp, reward, sc, dsc, nb, low, high, periodic, u_max, x0, noise,
                    pv, pa, ws):
    """One trial of the discrete actor-critic (Barto, Sutton & Anderson 1983; Fig. 4A), as
    loop._step_discrete, updating the tables in place: ``pv`` the critic's (ACE) values p(s),
    ``pa`` the actor's (ASE) preferences w(s), one per box. ``dsc`` = (gamma, lam, eta,
    eta_A, noise, p_term), ``ws`` the workspace (_discrete_workspace); returns as
    :func:`_trial`. Called through _trial_discrete_entry, on borrowed arrays.

    Each step: ``y = sign(w[s] + noise N)``, u = u_max y; ``rhat = r + gamma p(s') - p(s)``
    (at a failure under the boundary rule p(s') = p_term, the per-step value of the terminal
    period); the traces ``xbar <- lam xbar + (1 - lam) 1[s]``, ``e <- lam e + (1 - lam) y
    1[s]`` and ``p += eta rhat xbar``, ``w += eta_A rhat e``. Both traces are zero at the
    trial's start, so they and the updates are computed on the boxes visited so far in the
    trial (in the order of the reference's dense loops for each box). In the frozen
    terminal period only the critic learns (the actor's increments are zero there).
    """
    dt, tau = sc[S_DT], sc[S_TAU]
    gamma, lam, eta, eta_a, sd, p_term = dsc[0], dsc[1], dsc[2], dsc[3], dsc[4], dsc[5]
    steps = noise.shape[0]
    r_term, n_term = sc[S_TERM_R], int(sc[S_N_TERM])
    boundary = sc[S_BOUNDARY] != 0.0
    ends_at_failure = boundary or n_term == 0  # else: the frozen terminal period
    x, x1, u, k1, k2, k3, k4, tmp, xbar, e, seen, visited = ws  # xbar, e: the ACE, ASE traces
    x[:] = x0
    xbar[:] = 0.0
    e[:] = 0.0
    seen[:] = False
    n_seen = 0

    s = box_index(nb, low, high, periodic, x)
    k = fail_k = term = 0
    t_up = ret = disc = 0.0
    bad = False
    while True:
        live = term == 0
        y = 0.0
        if live:
            y = 1.0 if pa[s] + sd * noise[k, 0] >= 0.0 else -1.0  # the ASE's action
            u[0] = u_max[0] * y
            rk4(task, tp, x, u, dt, x1, k1, k2, k3, k4, tmp)
            r = task_reward(task, reward, x)  # per-step reward R(x), values in units V/dt
            failed = task_failed(task, tp, x1)
            s1 = box_index(nb, low, high, periodic, x1)
        else:  # the frozen terminal period
            r = r_term
            failed = False
            s1 = s
        p1 = p_term if failed and boundary else pv[s1]
        rhat = r + gamma * p1 - pv[s]  # the ACE's internal reinforcement
        if not seen[s]:
            seen[s] = True
            visited[n_seen] = s
            n_seen += 1
        cv, ca = eta * rhat, eta_a * rhat
        for i in range(n_seen):
            j = visited[i]
            xb = xbar[j] * lam
            if j == s:
                xb += 1.0 - lam
            xbar[j] = xb
            pv[j] += cv * xb
            if live:
                ej = e[j] * lam
                if j == s:
                    ej += (1.0 - lam) * y
                e[j] = ej
                pa[j] += ca * ej

        # bookkeeping (loop.run_batch)
        t_start = k * dt
        k += 1
        if live and task_up(task, x1):
            t_up += dt
        ret += dt * r
        disc += dt * np.exp(-t_start / tau) * r
        bad = not np.isfinite(rhat)
        if live:
            x, x1 = x1, x
            s = s1
        if failed:
            fail_k = k
            if ends_at_failure:
                ret += r_term * sc[S_TERM_T]
                disc += np.exp(-k * dt / tau) * sc[S_V_TERM]
            else:
                term = n_term
        elif not live:
            term -= 1
        if (bad or (failed and ends_at_failure) or (not live and term == 0)
                or (live and not failed and k >= steps)):
            break

    terminated = fail_k > 0
    phys = fail_k if terminated else k
    diverged = _out_of_range(pv, sc[S_LIMIT]) or _out_of_range(pa, sc[S_LIMIT])
    return phys, t_up, ret, disc, phys * dt, terminated, bad, diverged


@_njit()
def _trial_entry(*args):
    """_trial(*args) on borrowed arrays (see _borrow): the caller owns them for the call."""
    return _trial(*_borrow(args))


@_njit()
def _trial_plain_entry(*args):
    """_trial_plain(*args) on borrowed arrays."""
    return _trial_plain(*_borrow(args))


@_njit()
def _trial_discrete_entry(*args):
    """_trial_discrete(*args) on borrowed arrays."""
    return _trial_discrete(*_borrow(args))


# ---------------------------------------------------------------------------------------
# the Python side: configuration, records, runs
# ---------------------------------------------------------------------------------------


def available() -> bool:
    """Whether numba is installed (the fast path can run)."""
    return _NUMBA


def supports(cfg: RunConfig) -> bool:
    """Whether :func:`run_batch` implements this configuration (see the module docstring)."""
    return _setup(cfg) is not None


SUPPORTED = ("the pendulum and the cart-pole with value-gradient (exact or learned gain) or "
             "actor-critic under the eligibility rule (kappa >= dt), td0, residual-gradient "
             "(actor-critic: euler_dt = dt only) or symmetric, and the discrete actor-critic")


def _kernel(cfg: RunConfig) -> str | None:
    """The kernel that runs ``cfg``: ``trace`` (:func:`_trial`), ``plain``
    (:func:`_trial_plain`), ``discrete`` (:func:`_trial_discrete`) or None."""
    p, v, dt = cfg.policy, cfg.value, cfg.trial.dt
    if cfg.task.name not in TASK_CODES:
        return None
    if p.method == "discrete-ac":
        return "discrete"
    if p.method not in METHOD_CODES:
        return None
    if v.rule != "eligibility":
        return "plain"
    if v.kappa > dt:
        return "trace"
    # kappa = dt: the trace decays to zero every step (1 - dt/kappa = 0, as the reference
    # computes it), so it is dt b(x(t)) and the lazy scale D would be zero
    return "plain" if 1.0 - dt / v.kappa == 0.0 else None


def _setup(cfg: RunConfig):
    """(loop.setup(cfg), kernel) if the fast path supports the configuration, else None."""
    kind = _kernel(cfg)
    if kind is None:
        return None
    try:
        su = loop.setup(cfg)
    except ValueError:
        return None  # let the reference raise its error
    if ((cfg.task.name, su.reward) not in REWARD_CODES or su.task.m != 1
            or not np.all(np.isfinite(su.task.u_max))):
        return None
    if cfg.policy.method == "actor-critic" and su.euler_m > 1:
        # the reference's actor learns in the first Delta-t too, from a TD error against
        # the empty ring buffer (docs/DEVIATIONS.md, "Speed"): left to the reference
        return None
    return su, kind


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
    plan = _setup(cfg)
    if plan is None:
        raise ValueError("the fast path does not support this configuration; use "
                         "hjbrl.core.loop.run_batch")
    su, kind = plan
    learner = _discrete if kind == "discrete" else _continuous
    return [_run_one(su, learner(su, kind), seed, i, progress)
            for i, seed in enumerate(seeds)]


def _continuous(su, kind: str):
    """A new run of a continuous method: (trial(x0, n0, noise), params()) over its weights,
    zero at the start (V(x) = 0, as loop._init_params)."""
    cfg, task, p = su.cfg, su.task, su.cfg.policy
    ac = p.method == "actor-critic"
    learned = p.method == "value-gradient" and p.gain == "learned"
    head = (TASK_CODES[task.name], _task_params(task), REWARD_CODES[(task.name, su.reward)],
            METHOD_CODES[p.method], learned)
    tail = (_scalars(su), np.asarray(task.u_max, float))
    vg, ag, mg = (_grid_arrays(g) for g in (su.value_grid, su.actor_grid if ac else None,
                                            su.model_grid if learned else None))
    w = np.zeros(su.value_grid.K)
    aw = np.zeros((task.m, su.actor_grid.K if ac else 1))  # the actor, one row per action
    mw = np.zeros((task.n, su.model_grid.K if learned else 1))  # the model, one row per x_i
    ws = _workspace(task.n, task.m, vg[0], ag[0], mg[0], su.euler_m)
    if kind == "trace":
        trace = np.zeros(su.value_grid.K)

        def trial(x0, n0, noise):
            return _trial_entry(*head, *tail, x0, n0, noise, w, trace, *vg, aw, *ag, mw, *mg,
                                ws)
    else:
        rule = (RULE_CODES[cfg.value.rule], su.euler_m)

        def trial(x0, n0, noise):
            return _trial_plain_entry(*head, *rule, *tail, x0, n0, noise, w, *vg, aw, *ag, mw,
                                      *mg, ws)

    def params():
        out = {"value": w}
        if ac:
            out["actor"] = np.ascontiguousarray(aw.T)
        if learned:
            out["model"] = np.ascontiguousarray(mw.T)
        return out

    return trial, params


def _discrete(su, kind: str):
    """A new run of the discrete actor-critic: (trial, params()) over its tables (zero)."""
    task, d = su.task, su.cfg.discrete
    nb, low, high, periodic = su.boxes
    pv, pa = np.zeros(int(np.prod(nb))), np.zeros(int(np.prod(nb)))
    p_term = task.terminal_reward * (1 - d.gamma**su.n_term) / (1 - d.gamma)  # as the loop
    args = (TASK_CODES[task.name], _task_params(task), REWARD_CODES[(task.name, su.reward)],
            _scalars(su), np.array([d.gamma, d.lam, d.eta, d.eta_actor, d.noise, p_term]),
            np.array(nb, dtype=np.int64), np.array(low, dtype=float),
            np.array(high, dtype=float), np.array(periodic, dtype=np.bool_),
            np.asarray(task.u_max, float))

    ws = _discrete_workspace(task.n, pv.shape[0])

    def trial(x0, n0, noise):
        return _trial_discrete_entry(*args, x0, noise, pv, pa, ws)

    return trial, lambda: {"value": pv, "actor": pa}


def _run_one(su, learner, seed, rid, progress) -> loop.RunResult:
    cfg = su.cfg
    trial, params = learner
    rng = np.random.default_rng(seed)
    records: list[tuple] = []
    successes, total, crit, diverged = 0, 0, None, False
    while True:
        x0, n0, buf = loop._start_trial(su, rng)
        k, t_up, ret, disc, T_end, terminated, bad, out_of_range = trial(x0, n0, buf)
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
    return loop.RunResult(trials, crit, crit is not None, diverged, total, params())


__all__ = ["FOLD_BELOW", "SUPPORTED", "available", "run_batch", "supports"]
