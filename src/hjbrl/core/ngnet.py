"""Normalized Gaussian networks on a grid (Doya 2000, Appendix B, Eq. 32) and boxes.

    V(x; w) = sum_k w_k b_k(x),  b_k(x) = a_k(x) / sum_l a_l(x),
    a_k(x) = exp(-|| s_k^T (x - c_k) ||^2).

With the centres on a full grid and a diagonal s_k = s, the activation is a product over
dimensions, a_k(x) = prod_d a_{d, i_d}(x_d), so the normalization factorizes too:
``b_k(x) = prod_d b_{d, i_d}(x_d)`` with ``b_{d,i} = a_{d,i} / sum_j a_{d,j}``. Every
function here computes the one-dimensional factors and forms the D-dimensional basis as
their outer product, over a *local window* of the ``W_d`` centres nearest to ``x_d``
(the Gaussians are negligible a few widths away): the truncation error is bounded by
the network's ``tol`` (see :func:`window_size`). With ``tol = 0`` the window is the
whole grid and the result is the dense network of Appendix B.

Periodic dimensions (the pendulum's angle: the state space is a cylinder) use the
wrapped difference ``x - c`` in ``[-P/2, P/2)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np


@dataclass(frozen=True)
class Grid:
    """Centres, widths and local windows of a normalized Gaussian network.

    Use :func:`make_grid`. ``scale[d] = 1 / (width * spacing_d)`` is the ``s`` of Eq. 32.
    """

    n: tuple[int, ...]
    low: tuple[float, ...]
    high: tuple[float, ...]
    periodic: tuple[bool, ...]
    width: float
    window: tuple[int, ...]

    @property
    def D(self) -> int:
        return len(self.n)

    @property
    def K(self) -> int:
        """Number of basis functions."""
        return int(np.prod(self.n))

    @property
    def L(self) -> int:
        """Number of basis functions in a local window."""
        return int(np.prod(self.window))

    @cached_property
    def spacing(self) -> np.ndarray:
        return np.array([_spacing(k, lo, hi, p) for k, lo, hi, p in
                         zip(self.n, self.low, self.high, self.periodic, strict=True)])

    @cached_property
    def scale(self) -> np.ndarray:
        return 1.0 / (self.width * self.spacing)

    @cached_property
    def centres(self) -> tuple[np.ndarray, ...]:
        out = []
        for k, lo, hi, p in zip(self.n, self.low, self.high, self.periodic, strict=True):
            out.append(lo + (hi - lo) * np.arange(k) / k if p else np.linspace(lo, hi, k))
        return tuple(out)

    @cached_property
    def period(self) -> np.ndarray:
        return np.array([hi - lo for lo, hi in zip(self.low, self.high, strict=True)])

    @cached_property
    def strides(self) -> np.ndarray:
        """Row-major strides of the flat weight index."""
        s = np.ones(self.D, dtype=np.int64)
        for d in range(self.D - 2, -1, -1):
            s[d] = s[d + 1] * self.n[d + 1]
        return s


def _spacing(k: int, lo: float, hi: float, periodic: bool) -> float:
    if periodic:
        return (hi - lo) / k
    return (hi - lo) / (k - 1) if k > 1 else (hi - lo)


def window_size(n: int, width: float, tol: float, periodic: bool) -> int:
    """Smallest number W of nearest centres whose truncation error is below ``tol``.

    For x anywhere between two centres, the unnormalized activation of the centres left
    out of the W nearest, relative to those kept, is at most ``tol`` (worst case over x
    on a fine grid of offsets, unbounded grid). ``tol = 0`` gives the whole grid.
    """
    if tol <= 0:
        return n
    offsets = np.linspace(0.0, 1.0, 201)[:, None]  # x between centre 0 and centre 1
    pos = np.arange(-60, 61)[None, :]
    q = ((offsets - pos) / width) ** 2
    order = np.argsort(q, axis=1, kind="stable")
    qs = np.take_along_axis(q, order, axis=1)
    a = np.exp(-(qs - qs[:, :1]))
    for w in range(1, n + 1):
        rel = a[:, w:].sum(axis=1) / a[:, :w].sum(axis=1)
        if rel.max() <= tol:
            return w
    return n


def make_grid(n: tuple[int, ...], low: tuple[float, ...], high: tuple[float, ...],
              periodic: tuple[bool, ...], width: float = 1.0, tol: float = 0.0) -> Grid:
    """A grid of ``n[d]`` centres over ``[low[d], high[d]]`` (see GridSpec)."""
    n = tuple(int(k) for k in n)
    window = tuple(window_size(k, width, tol, p) for k, p in zip(n, periodic, strict=True))
    return Grid(n, tuple(map(float, low)), tuple(map(float, high)), tuple(map(bool, periodic)),
                float(width), window)


# ---------------------------------------------------------------------------------------
# one-dimensional factors
# ---------------------------------------------------------------------------------------

def factors(grid: Grid, x: np.ndarray, d: int, deriv: bool = True
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """Local window of the normalized 1-D factor of dimension ``d``.

    Returns ``idx`` (B, W) centre indices, ``b`` (B, W) the normalized factors
    ``a_i / sum_window a_j`` and, if ``deriv``, ``db`` (B, W) their derivative in x_d.
    With ``g_i = d log a_i / dx = -2 s^2 (x - c_i)``: ``db_i = b_i (g_i - sum_j b_j g_j)``.
    The exponent is shifted by its minimum, so states far outside the box stay finite.
    """
    k, w = grid.n[d], grid.window[d]
    xd = x[:, d]
    c0, h = grid.centres[d][0], grid.spacing[d]
    # the W nearest centres: around the nearest one (W odd) or the two neighbours (W even)
    start = np.floor((xd - c0) / h + 0.5 * (w % 2)).astype(np.int64) - (w - 1) // 2
    if grid.periodic[d]:
        idx = np.mod(start[:, None] + np.arange(w), k)
        diff = xd[:, None] - grid.centres[d][idx]
        p = grid.period[d]
        diff = np.mod(diff + 0.5 * p, p) - 0.5 * p
    else:
        start = np.clip(start, 0, k - w)
        idx = start[:, None] + np.arange(w)
        diff = xd[:, None] - grid.centres[d][idx]
    s = grid.scale[d]
    q = (s * diff) ** 2
    a = np.exp(-(q - q.min(axis=1, keepdims=True)))
    b = a / a.sum(axis=1, keepdims=True)
    if not deriv:
        return idx, b, None
    g = -2.0 * s * s * diff
    db = b * (g - (b * g).sum(axis=1, keepdims=True))
    return idx, b, db


@dataclass(frozen=True)
class Features:
    """The local basis of a batch of states: flat weight indices, values and x-gradients.

    ``idx`` (B, L) int, ``b`` (B, L) the basis values b_k(x) on the window, ``db``
    (B, L, D) their gradients d b_k / d x_d (or ``None``).
    """

    idx: np.ndarray
    b: np.ndarray
    db: np.ndarray | None


def features(grid: Grid, x: np.ndarray, deriv: bool = True) -> Features:
    """Local basis b_k(x) (Eq. 32) and its gradient, as outer products of the 1-D factors."""
    B = x.shape[0]
    idx = np.zeros((B, 1), dtype=np.int64)
    val = np.ones((B, 1))
    grads: list[np.ndarray] = []
    for d in range(grid.D):
        i_d, b_d, db_d = factors(grid, x, d, deriv)
        idx = (idx[:, :, None] + grid.strides[d] * i_d[:, None, :]).reshape(B, -1)
        new_val = (val[:, :, None] * b_d[:, None, :]).reshape(B, -1)
        if deriv:
            grads = [(gr[:, :, None] * b_d[:, None, :]).reshape(B, -1) for gr in grads]
            grads.append((val[:, :, None] * db_d[:, None, :]).reshape(B, -1))
        val = new_val
    db = np.stack(grads, axis=-1) if deriv else None
    return Features(idx, val, db)


def dense(grid: Grid, feats: Features) -> np.ndarray:
    """Scatter local features into dense (B, K) basis values."""
    out = np.zeros((feats.b.shape[0], grid.K))
    np.put_along_axis(out, feats.idx, feats.b, axis=1)
    return out


def gather(w: np.ndarray, feats: Features) -> np.ndarray:
    """Per-run weights on the window: ``w`` (B, K) or (B, K, p) -> (B, L) or (B, L, p)."""
    if w.ndim == 2:
        return np.take_along_axis(w, feats.idx, axis=1)
    return np.take_along_axis(w, feats.idx[:, :, None], axis=1)


def value(w: np.ndarray, feats: Features) -> np.ndarray:
    """V(x; w) = sum_k w_k b_k(x) (Eq. 32), per run: w (B, K) -> (B,)."""
    return (gather(w, feats) * feats.b).sum(axis=1)


def value_grad(w: np.ndarray, feats: Features) -> tuple[np.ndarray, np.ndarray]:
    """V(x) (B,) and dV/dx = sum_k w_k db_k/dx (B, D)."""
    wl = gather(w, feats)
    return (wl * feats.b).sum(axis=1), (wl[:, :, None] * feats.db).sum(axis=1)


def scatter_add(w: np.ndarray, feats: Features, coef: np.ndarray) -> None:
    """In place ``w[r, idx[r, j]] += coef[r, j]`` (local indices are distinct per run)."""
    rows = np.arange(w.shape[0])[:, None]
    w[rows, feats.idx] += coef


# ---------------------------------------------------------------------------------------
# boxes (the discrete actor-critic's state partition, Barto et al. 1983)
# ---------------------------------------------------------------------------------------

def box_index(n: tuple[int, ...], low: tuple[float, ...], high: tuple[float, ...],
              periodic: tuple[bool, ...], x: np.ndarray) -> np.ndarray:
    """Flat index of the box containing each state: ``n[d]`` equal boxes over the range;
    periodic dimensions wrap, others clip to the edge boxes."""
    flat = np.zeros(x.shape[0], dtype=np.int64)
    for d, k in enumerate(n):
        lo, hi = low[d], high[d]
        z = (x[:, d] - lo) / (hi - lo)
        if periodic[d]:
            z = np.mod(z, 1.0)
        i = np.clip(np.floor(z * k).astype(np.int64), 0, k - 1)
        flat = flat * k + i
    return flat
