"""The control tasks of Doya (2000), Sec. 5: dynamics, input gains, rewards, trial rules.

Every task is x-dot = f(x, u) (Eq. 1) with a state reward R(x); the immediate reward of the
learner is r = R(x) - S(u) (Eq. 22-23), the action cost S being the policy's business.
``make(name, **params)`` builds a :class:`Task` from its frozen parameter dataclass:

- ``pendulum``: swing-up with limited torque (Sec. 5.1, Fig. 2),
- ``cartpole``: cart-pole swing-up (Sec. 5.2, Fig. 8), Barto et al. (1983) parameters with
  the equations of motion corrected by Florian (2007),
- ``linear``: x-dot = A x + B u with R = -x^T Q x, a linear-quadratic test problem.

All methods are batched over a leading axis (``x (B, n)``, ``u (B, m)``) and use only
elementwise numpy operations in a fixed order, so row ``b`` of a batched call equals the call
on row ``b`` alone, bit for bit. The pole angle theta is measured from upright and is
*accumulated* (never wrapped) in the state: over-rotation ``|theta| > 5 pi`` ends a trial.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

TASKS = ("pendulum", "cartpole", "linear")

UP_ANGLE = math.pi / 4  # |wrapped theta| < pi/4 counts as "up" (t_up, Sec. 5.1)


def wrap_angle(theta: np.ndarray) -> np.ndarray:
    """Wrap an accumulated angle into [-pi, pi)."""
    return np.mod(theta + np.pi, 2.0 * np.pi) - np.pi


def _column(x: np.ndarray, i: int) -> np.ndarray:
    # A contiguous copy of column i: numpy's SIMD transcendental loops may take a different
    # code path for strided input, which would break batch == loop bit-identity.
    return np.ascontiguousarray(x[:, i])


def _positive(name: str, value: float, allow_zero: bool = False) -> None:
    if not (value > 0 or (allow_zero and value == 0)):
        raise ValueError(f"{name} must be {'>= 0' if allow_zero else '> 0'}, got {value}")


class Task:
    """A control task x-dot = f(x, u) (Eq. 1) with state reward R(x) and trial rules.

    Attributes (see docs/ARCHITECTURE.md): ``name``, ``params`` (frozen dataclass), ``n``,
    ``m``, ``state_names``, ``periodic``, ``u_max (m,)``, ``rewards``, ``default_reward``,
    ``terminal_reward``, ``terminal_duration``, ``box`` (low, high of the default value
    grid), ``value_grid``, ``model_grid`` (over (x, u)), ``theta_index``.
    """

    name: ClassVar[str]
    Params: ClassVar[type]
    rewards: ClassVar[tuple[str, ...]]
    default_reward: ClassVar[str]

    params: Any
    n: int
    m: int
    state_names: tuple[str, ...]
    periodic: tuple[bool, ...]
    u_max: np.ndarray
    terminal_reward: float
    terminal_duration: float
    box: tuple[tuple[float, ...], tuple[float, ...]]
    value_grid: tuple[int, ...]
    model_grid: tuple[int, ...]
    theta_index: int

    def __init__(self, params: Any) -> None:
        self.params = params
        self.terminal_reward = float(params.terminal_reward)
        self.terminal_duration = float(params.terminal_duration)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.params!r})"

    def f(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Time derivative x-dot = f(x, u) (Eq. 1), ``(B, n)``."""
        raise NotImplementedError

    def gain(self, x: np.ndarray) -> np.ndarray:
        """Input gain df/du at x (Eq. 24), ``(B, n, m)``."""
        raise NotImplementedError

    def reward(self, x: np.ndarray, name: str | None = None) -> np.ndarray:
        """State reward R(x) (Eq. 22) of the named reward function (default: the task's)."""
        name = self.default_reward if name is None else name
        if name not in self.rewards:
            raise ValueError(f"task {self.name!r} has no reward {name!r}; valid rewards: "
                             f"{', '.join(self.rewards)}")
        return self._reward(np.asarray(x, dtype=float), name)

    def _reward(self, x: np.ndarray, name: str) -> np.ndarray:
        raise NotImplementedError

    def failed(self, x: np.ndarray) -> np.ndarray:
        """``(B,)`` bool: the state ends the trial (over-rotation, end of track, box)."""
        raise NotImplementedError

    def up(self, x: np.ndarray) -> np.ndarray:
        """``(B,)`` bool: the pole is up, |wrapped theta| < pi/4 (the t_up measure, Sec. 5.1)."""
        return np.abs(wrap_angle(_column(x, self.theta_index))) < UP_ANGLE

    def sample_x0(self, rng: np.random.Generator) -> np.ndarray:
        """A random initial state ``(n,)`` of a trial."""
        raise NotImplementedError


# ---------------------------------------------------------------------------------------
# Pendulum (Sec. 5.1, Fig. 2)
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PendulumParams:
    """Pendulum swing-up with limited torque (Fig. 2 caption).

    theta-dot = omega, m l^2 omega-dot = -mu omega + m g l sin(theta) + u, theta from
    upright. A trial fails at ``|theta| > theta_max`` (accumulated theta, 5 pi in Sec. 5.1)
    and then earns ``terminal_reward`` for ``terminal_duration`` seconds.
    """

    m: float = 1.0
    l: float = 1.0
    g: float = 9.8
    mu: float = 0.01
    u_max: float = 5.0
    theta_max: float = 5.0 * math.pi
    terminal_reward: float = -1.0
    terminal_duration: float = 1.0

    def __post_init__(self) -> None:
        for name in ("m", "l", "u_max", "theta_max"):
            _positive(name, getattr(self, name))
        _positive("mu", self.mu, allow_zero=True)
        _positive("terminal_duration", self.terminal_duration, allow_zero=True)

    @property
    def inertia(self) -> float:
        """Moment of inertia about the pivot, m l^2."""
        return self.m * self.l * self.l

    @property
    def mgl(self) -> float:
        """Maximal load torque m g l (the task is hard when u_max < m g l)."""
        return self.m * self.g * self.l


class Pendulum(Task):
    """Pendulum swing-up (Sec. 5.1). State (theta, omega), action the torque u."""

    name = "pendulum"
    Params = PendulumParams
    rewards = ("cos", "binary", "negative-binary")
    default_reward = "cos"
    params: PendulumParams

    def __init__(self, params: PendulumParams) -> None:
        super().__init__(params)
        self.n, self.m = 2, 1
        self.state_names = ("theta", "omega")
        self.periodic = (True, False)
        self.u_max = np.array([params.u_max])
        self.box = ((-math.pi, -2.5 * math.pi), (math.pi, 2.5 * math.pi))  # Fig. 3 caption
        self.value_grid = (15, 15)
        self.model_grid = (15, 15, 2)
        self.theta_index = 0

    def f(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """theta-dot = omega; omega-dot = (-mu omega + m g l sin theta + u) / (m l^2) (Fig. 2)."""
        p = self.params
        theta, omega = _column(x, 0), _column(x, 1)
        out = np.empty((x.shape[0], 2))
        out[:, 0] = omega
        out[:, 1] = (-p.mu * omega + p.mgl * np.sin(theta) + u[:, 0]) / p.inertia
        return out

    def gain(self, x: np.ndarray) -> np.ndarray:
        """df/du = (0, 1 / (m l^2)), independent of the state."""
        out = np.zeros((x.shape[0], 2, 1))
        out[:, 1, 0] = 1.0 / self.params.inertia
        return out

    def _reward(self, x: np.ndarray, name: str) -> np.ndarray:
        theta = _column(x, 0)
        if name == "cos":  # R = cos(theta), the height of the tip (Sec. 5.1)
            return np.cos(theta)
        up = np.abs(wrap_angle(theta)) < UP_ANGLE
        if name == "binary":  # Sec. 5.1, Fig. 7B
            return up.astype(float)
        return up.astype(float) - 1.0  # negative-binary: 0 if up else -1

    def failed(self, x: np.ndarray) -> np.ndarray:
        """Over-rotation |theta| > 5 pi on the accumulated angle (Sec. 5.1)."""
        return np.abs(x[:, 0]) > self.params.theta_max

    def sample_x0(self, rng: np.random.Generator) -> np.ndarray:
        """x(0) = (theta0, 0), theta0 uniform in [-pi, pi] (Sec. 5.1)."""
        return np.array([rng.uniform(-math.pi, math.pi), 0.0])


# ---------------------------------------------------------------------------------------
# Cart-pole (Sec. 5.2, Fig. 8)
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CartPoleParams:
    """Cart-pole swing-up (Sec. 5.2) with the physical parameters of Barto et al. (1983).

    ``l`` is the pole's *half*-length (a uniform rod of length 2 l, inertia (4/3) m_p l^2
    about the pivot). ``mu_c`` is a Coulomb friction coefficient of the cart on the track
    and ``mu_p`` a viscous friction coefficient at the pivot, as in Barto et al. (1983). The
    trial fails at ``|x| > x_max`` or ``|theta| > theta_max`` and then earns
    ``terminal_reward`` for ``terminal_duration`` seconds.
    """

    m_c: float = 1.0
    m_p: float = 0.1
    l: float = 0.5
    g: float = 9.8
    mu_c: float = 0.0005
    mu_p: float = 0.000002
    u_max: float = 10.0
    x_max: float = 2.4
    theta_max: float = 5.0 * math.pi
    terminal_reward: float = -1.0
    terminal_duration: float = 0.5

    def __post_init__(self) -> None:
        for name in ("m_c", "m_p", "l", "u_max", "x_max", "theta_max"):
            _positive(name, getattr(self, name))
        for name in ("mu_c", "mu_p", "terminal_duration"):
            _positive(name, getattr(self, name), allow_zero=True)

    @property
    def total_mass(self) -> float:
        """m_c + m_p."""
        return self.m_c + self.m_p

    @property
    def pole_mass_length(self) -> float:
        """m_p l (pole mass times half-length)."""
        return self.m_p * self.l


class CartPole(Task):
    """Cart-pole swing-up (Sec. 5.2). State (x, v, theta, omega), action the force u (N).

    theta is measured from upright, positive in the direction of +x at the tip, so gravity
    accelerates a positive theta further (as in the pendulum) and a push u > 0 on the cart
    gives the upright pole a *negative* angular acceleration: d omega-dot / du =
    -cos(theta) / (M l D) < 0 for |theta| < pi/2 and > 0 for |theta| > pi/2 (Fig. 9B).
    """

    name = "cartpole"
    Params = CartPoleParams
    rewards = ("cos",)
    default_reward = "cos"
    params: CartPoleParams

    def __init__(self, params: CartPoleParams) -> None:
        super().__init__(params)
        self.n, self.m = 4, 1
        self.state_names = ("x", "v", "theta", "omega")
        self.periodic = (False, False, True, False)
        self.u_max = np.array([params.u_max])
        # v and omega: the paper gives no box; see docs/DEVIATIONS.md ("Tasks").
        self.box = ((-params.x_max, -3.0, -math.pi, -4.0 * math.pi),
                    (params.x_max, 3.0, math.pi, 4.0 * math.pi))
        self.value_grid = (7, 7, 15, 15)
        self.model_grid = (2, 2, 4, 2, 2)
        self.theta_index = 2

    def _theta_acc(self, sin: np.ndarray, cos: np.ndarray, omega: np.ndarray,
                   force: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """theta-ddot and the normal force N_c given s = sgn(N_c x-dot) (Florian 2007).

        theta-ddot = [g sin + cos((-F - m_p l w^2 (sin + mu_c s cos)) / M + mu_c g s)
                      - mu_p w / (m_p l)] / (l D),
        D = 4/3 - (m_p cos / M)(cos - mu_c s sin),
        N_c = M g - m_p l (theta-ddot sin + w^2 cos).
        """
        p = self.params
        M, mpl = p.total_mass, p.pole_mass_length
        w2 = omega * omega
        num = (p.g * sin
               + cos * ((-force - mpl * w2 * (sin + p.mu_c * s * cos)) / M + p.mu_c * p.g * s)
               - p.mu_p * omega / mpl)
        den = p.l * (4.0 / 3.0 - (p.m_p * cos / M) * (cos - p.mu_c * s * sin))
        theta_dd = num / den
        normal = M * p.g - mpl * (theta_dd * sin + w2 * cos)
        return theta_dd, normal

    def _solve(self, x: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, ...]:
        """sin, cos, s = sgn(N_c v), theta-ddot and N_c, choosing the sign of N_c."""
        v, theta, omega = _column(x, 1), _column(x, 2), _column(x, 3)
        force = np.ascontiguousarray(u[:, 0])
        sin, cos = np.sin(theta), np.cos(theta)
        sv = np.sign(v)
        # Assume N_c > 0 (the cart pressed onto the track); where that gives N_c < 0,
        # recompute with the other sign (Florian 2007, Sec. 4).
        theta_dd, normal = self._theta_acc(sin, cos, omega, force, sv)
        s = sv
        neg = normal < 0
        if np.any(neg):
            theta_dd2, normal2 = self._theta_acc(sin, cos, omega, force, -sv)
            theta_dd = np.where(neg, theta_dd2, theta_dd)
            normal = np.where(neg, normal2, normal)
            s = np.where(neg, -sv, sv)
        return v, omega, force, sin, cos, s, theta_dd, normal

    def f(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Cart-pole dynamics of Barto et al. (1983) as corrected by Florian (2007).

        x-ddot = [u + m_p l (w^2 sin - theta-ddot cos) - mu_c N_c sgn(N_c v)] / M with
        theta-ddot and N_c from :meth:`_theta_acc`; M = m_c + m_p.
        """
        p = self.params
        v, omega, force, sin, cos, s, theta_dd, normal = self._solve(x, u)
        x_dd = (force + p.pole_mass_length * (omega * omega * sin - theta_dd * cos)
                - p.mu_c * normal * s) / p.total_mass
        out = np.empty((x.shape[0], 4))
        out[:, 0] = v
        out[:, 1] = x_dd
        out[:, 2] = omega
        out[:, 3] = theta_dd
        return out

    def gain(self, x: np.ndarray, u: np.ndarray | None = None) -> np.ndarray:
        """Exact df/du = (0, dv-dot/du, 0, d omega-dot/du) (Eq. 24; Fig. 9B).

        With s = sgn(N_c v) fixed the dynamics are affine in u:
        d omega-dot/du = -cos / (M l D), dv-dot/du = [1 + m_p cos (cos - mu_c s sin) / (M D)] / M.
        The sign of N_c is taken at ``u`` (default u = 0); it is negative only when the pole
        is flung up fast enough to lift the cart (w^2 cos > M g / (m_p l), |w| > 14.7 rad/s
        for the default parameters), and f is only piecewise affine in u across that.
        """
        p = self.params
        if u is None:
            u = np.zeros((x.shape[0], 1))
        _, _, _, sin, cos, s, _, _ = self._solve(x, u)
        M = p.total_mass
        c = cos - p.mu_c * s * sin
        D = 4.0 / 3.0 - (p.m_p * cos / M) * c
        out = np.zeros((x.shape[0], 4, 1))
        out[:, 1, 0] = (1.0 + p.m_p * cos * c / (M * D)) / M
        out[:, 3, 0] = -cos / (M * p.l * D)
        return out

    def _reward(self, x: np.ndarray, name: str) -> np.ndarray:
        return 0.5 * (np.cos(_column(x, 2)) - 1.0)  # R = (cos theta - 1) / 2 (Sec. 5.2)

    def failed(self, x: np.ndarray) -> np.ndarray:
        """End of track |x| > 2.4 or over-rotation |theta| > 5 pi (Sec. 5.2)."""
        p = self.params
        return (np.abs(x[:, 0]) > p.x_max) | (np.abs(x[:, 2]) > p.theta_max)

    def sample_x0(self, rng: np.random.Generator) -> np.ndarray:
        """theta0 uniform in [-pi, pi], cart at rest at the centre (Sec. 5.2)."""
        return np.array([0.0, 0.0, rng.uniform(-math.pi, math.pi), 0.0])

    def energy(self, x: np.ndarray) -> np.ndarray:
        """Total mechanical energy of cart and pole (conserved without friction and force).

        E = M v^2 / 2 + m_p l v w cos + (2/3) m_p l^2 w^2 + m_p g l cos.
        """
        p = self.params
        v, theta, omega = _column(x, 1), _column(x, 2), _column(x, 3)
        mpl = p.pole_mass_length
        return (0.5 * p.total_mass * v * v + mpl * v * omega * np.cos(theta)
                + (2.0 / 3.0) * mpl * p.l * omega * omega + mpl * p.g * np.cos(theta))


# ---------------------------------------------------------------------------------------
# Linear-quadratic test problem
# ---------------------------------------------------------------------------------------


def _matrix(name: str, value: Any) -> tuple[tuple[float, ...], ...]:
    a = np.asarray(value, dtype=float)
    if a.ndim != 2:
        raise ValueError(f"{name} must be a 2-D nested list, got shape {a.shape}")
    return tuple(tuple(float(v) for v in row) for row in a)


def _box(name: str, value: Any, n: int) -> tuple[tuple[float, ...], tuple[float, ...]]:
    if len(value) != 2:
        raise ValueError(f"{name} must be (low, high), got {value!r}")
    low, high = (np.broadcast_to(np.asarray(v, dtype=float), (n,)) for v in value)
    if not np.all(high > low):
        raise ValueError(f"{name}: high {tuple(high)} must exceed low {tuple(low)}")
    return tuple(float(v) for v in low), tuple(float(v) for v in high)


@dataclass(frozen=True)
class LinearParams:
    """x-dot = A x + B u, R(x) = -x^T Q x.

    Matrices are nested lists (stored as tuples). ``box`` = (low, high) of the state box:
    leaving it fails the trial; it is also the default value grid. ``x0_box`` = (low, high)
    of the uniform initial states. Scalar low/high broadcast over the state dimensions.
    ``up_radius``: ``up(x)`` is ``|x| < up_radius`` (Euclidean norm).
    """

    A: Sequence[Sequence[float]] = ((0.0, 1.0), (0.0, 0.0))
    B: Sequence[Sequence[float]] = ((0.0,), (1.0,))
    Q: Sequence[Sequence[float]] = ((1.0, 0.0), (0.0, 1.0))
    box: Sequence[Any] = ((-5.0, -5.0), (5.0, 5.0))
    x0_box: Sequence[Any] = ((-1.0, -1.0), (1.0, 1.0))
    up_radius: float = 0.1
    terminal_reward: float = -1.0
    terminal_duration: float = 1.0

    def __post_init__(self) -> None:
        A, B, Q = _matrix("A", self.A), _matrix("B", self.B), _matrix("Q", self.Q)
        n = len(A)
        if any(len(row) != n for row in A):
            raise ValueError(f"A must be square, got {len(A)} rows of {len(A[0])}")
        if len(B) != n:
            raise ValueError(f"B must have {n} rows (the rows of A), got {len(B)}")
        if len(Q) != n or any(len(row) != n for row in Q):
            raise ValueError(f"Q must be {n} x {n}")
        object.__setattr__(self, "A", A)
        object.__setattr__(self, "B", B)
        object.__setattr__(self, "Q", Q)
        object.__setattr__(self, "box", _box("box", self.box, n))
        object.__setattr__(self, "x0_box", _box("x0_box", self.x0_box, n))
        _positive("up_radius", self.up_radius)
        _positive("terminal_duration", self.terminal_duration, allow_zero=True)

    @property
    def n(self) -> int:
        """State dimension (rows of A)."""
        return len(self.A)

    @property
    def m(self) -> int:
        """Action dimension (columns of B)."""
        return len(self.B[0])


class Linear(Task):
    """Linear dynamics x-dot = A x + B u with quadratic reward R = -x^T Q x, u unbounded."""

    name = "linear"
    Params = LinearParams
    rewards = ("quadratic",)
    default_reward = "quadratic"
    params: LinearParams

    def __init__(self, params: LinearParams) -> None:
        super().__init__(params)
        self.n, self.m = params.n, params.m
        self.state_names = tuple(f"x{i}" for i in range(self.n))
        self.periodic = (False,) * self.n
        self.u_max = np.full(self.m, np.inf)
        self.box = params.box
        per_dim = 15 if self.n <= 2 else 7
        self.value_grid = (per_dim,) * self.n
        self.model_grid = (per_dim,) * self.n + (2,) * self.m
        self.theta_index = 0
        self._A = np.array(params.A)
        self._B = np.array(params.B)
        self._Q = np.array(params.Q)
        self._low = np.array(params.box[0])
        self._high = np.array(params.box[1])

    def f(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """x-dot = A x + B u, summed in a fixed order (no BLAS: bit-identical per row)."""
        out = np.zeros((x.shape[0], self.n))
        for j in range(self.n):
            out += x[:, j : j + 1] * self._A[:, j]
        for k in range(self.m):
            out += u[:, k : k + 1] * self._B[:, k]
        return out

    def gain(self, x: np.ndarray) -> np.ndarray:
        """df/du = B at every state."""
        return np.broadcast_to(self._B, (x.shape[0], self.n, self.m)).copy()

    def _reward(self, x: np.ndarray, name: str) -> np.ndarray:
        out = np.zeros(x.shape[0])
        for i in range(self.n):
            for j in range(self.n):
                if self._Q[i, j] != 0.0:
                    out -= self._Q[i, j] * x[:, i] * x[:, j]
        return out

    def failed(self, x: np.ndarray) -> np.ndarray:
        """The state left the box."""
        return np.any((x < self._low) | (x > self._high), axis=1)

    def up(self, x: np.ndarray) -> np.ndarray:
        """|x| < up_radius (Euclidean norm): "at the goal", the analogue of the pole up."""
        sq = np.zeros(x.shape[0])
        for i in range(self.n):
            sq += x[:, i] * x[:, i]
        return sq < self.params.up_radius ** 2

    def sample_x0(self, rng: np.random.Generator) -> np.ndarray:
        """Uniform in x0_box."""
        low, high = self.params.x0_box
        return rng.uniform(low, high)


# ---------------------------------------------------------------------------------------
# Factory
# ---------------------------------------------------------------------------------------

_CLASSES: dict[str, type[Task]] = {"pendulum": Pendulum, "cartpole": CartPole, "linear": Linear}


def make(name: str, **params: Any) -> Task:
    """Build the task ``name`` (one of :data:`TASKS`) with parameters overriding defaults.

    ``make("pendulum", mu=0.0)``. An unknown task or parameter raises ``ValueError``
    listing the valid ones.
    """
    if name not in _CLASSES:
        raise ValueError(f"unknown task {name!r}; valid tasks: {', '.join(TASKS)}")
    cls = _CLASSES[name]
    valid = [f.name for f in dataclasses.fields(cls.Params)]
    unknown = sorted(set(params) - set(valid))
    if unknown:
        raise ValueError(f"unknown parameter(s) {', '.join(map(repr, unknown))} for task "
                         f"{name!r}; valid parameters: {', '.join(valid)}")
    return cls(cls.Params(**params))
