"""Run configuration: every setting of one learning run, as frozen dataclasses.

This is the single source of truth for what a run can be told. The YAML layer
(`hjbrl.spec`) mirrors these fields with pydantic models and converts a validated spec
into a :class:`RunConfig` with :func:`from_dict`; the core never reads YAML itself.

Defaults are the paper's pendulum settings (Doya 2000, Fig. 2 caption);
:func:`paper_defaults` gives the cart-pole ones (Fig. 8 caption).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

METHODS = ("actor-critic", "value-gradient", "discrete-ac", "advantage")
GAINS = ("exact", "learned")
VALUE_RULES = ("eligibility", "residual-gradient", "td0", "symmetric")
TERMINALS = ("frozen", "boundary")


class ConfigError(ValueError):
    """A setting is out of range or unknown. ``key`` is the dotted path of the setting."""

    def __init__(self, key: str, message: str):
        super().__init__(f"{key}: {message}")
        self.key = key
        self.message = message


@dataclass(frozen=True)
class GridSpec:
    """A normalized Gaussian network's grid of centres (Appendix B).

    ``n[d]`` centres per dimension over ``[low[d], high[d]]``. On a periodic dimension
    the centres are ``low + i (high - low) / n`` (the two ends are the same point);
    elsewhere ``linspace(low, high, n)``. ``width`` is the Gaussian's width in grid
    spacings: ``a_k(x) = exp(-sum_d ((x_d - c_kd) / (width * spacing_d))^2)``.
    ``None`` for low/high takes the task's default box.
    """

    n: tuple[int, ...]
    low: tuple[float, ...] | None = None
    high: tuple[float, ...] | None = None
    width: float = 1.0


@dataclass(frozen=True)
class TaskConfig:
    """Which task (``hjbrl.core.tasks.make``), its reward and physical parameters."""

    name: str = "pendulum"
    reward: str | None = None  # None: the task's default reward
    params: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class ValueConfig:
    """Value-function learning (Sec. 3).

    rule: ``eligibility`` (Eq. 17), ``residual-gradient`` (Eq. 14), ``td0`` (Eq. 15) or
    ``symmetric`` (Eq. 12). ``euler_dt`` is the Delta-t of the backward Euler TD error
    (Eq. 13) for residual-gradient and td0; ``None`` means the control step. It must be
    a whole multiple of the control step.
    """

    rule: str = "eligibility"
    tau: float = 1.0
    kappa: float = 0.1
    eta: float = 1.0
    euler_dt: float | None = None


@dataclass(frozen=True)
class PolicyConfig:
    """Policy and exploration (Sec. 4, Appendix B).

    method: ``actor-critic`` (Eq. 19-20, 33), ``value-gradient`` (Eq. 24/25, 34),
    ``discrete-ac`` (Barto et al. 1983 boxes) or ``advantage`` (Sec. 4.3).
    gain: ``exact`` (the task's analytic df/du) or ``learned`` (Eq. 35-37), for
    value-gradient. ``c`` is the action cost (Eq. 23); c = 0 is bang-bang (Eq. 25).
    Exploration: low-pass filtered noise with time constant ``tau_n``, scaled by
    ``sigma = sigma0 * clip((V1 - V) / (V1 - V0), 0, 1)``.
    """

    method: str = "value-gradient"
    gain: str = "exact"
    c: float = 0.1
    tau_n: float = 1.0
    sigma0: float = 0.5
    V0: float = 0.0
    V1: float = 1.0
    eta_actor: float = 5.0
    eta_model: float = 10.0


@dataclass(frozen=True)
class DiscreteACConfig:
    """The discrete actor-critic baseline (Barto et al. 1983; Fig. 4A parameters)."""

    boxes: tuple[int, ...] = (30, 30)
    gamma: float = 0.98
    lam: float = 0.8
    eta: float = 1.0
    eta_actor: float = 0.1
    noise: float = 0.5  # not in the paper: sigma0 of the continuous methods (DEVIATIONS)


@dataclass(frozen=True)
class AdvantageConfig:
    """Advantage updating (Sec. 4.3, Eq. 26-27): A(x, u) on an NGnet over (x, u).

    The max over u is taken over ``n_actions`` evenly spaced actions in [-u_max, u_max].
    ``u_centres`` is the number of basis centres along u.
    """

    eta: float = 1.0
    eta_norm: float = 1.0
    n_actions: int = 21
    u_centres: int = 5


@dataclass(frozen=True)
class NetworksConfig:
    """Grids of the networks; ``None`` takes the task's default (the paper's)."""

    value: GridSpec | None = None
    actor: GridSpec | None = None
    model: GridSpec | None = None  # over (x, u)
    tol: float = 1e-6  # local-support truncation tolerance (see ngnet.window_size)


@dataclass(frozen=True)
class TrialConfig:
    """Trial protocol (Sec. 5). ``x0`` fixes the initial state (e.g. (pi, 0), Fig. 7B).

    ``terminal``: how a failure's "reward r(t) = -1 for one second" (Sec. 5.1) is applied.
    ``frozen``: learning goes on for the terminal duration with the state frozen at the
    failure and r = the terminal reward, then the trial ends. ``boundary``: the trial ends
    at once and the exact discounted value of the terminal period is the boundary value of
    Eq. 13 (see docs/DEVIATIONS.md).
    """

    duration: float = 20.0
    dt: float = 0.02
    x0: tuple[float, ...] | None = None
    success_time: float = 10.0
    terminal: str = "frozen"


@dataclass(frozen=True)
class StopConfig:
    """A run stops after ``successes`` successful trials or ``max_trials`` trials."""

    successes: int = 10
    max_trials: int = 500


@dataclass(frozen=True)
class RunConfig:
    task: TaskConfig = field(default_factory=TaskConfig)
    value: ValueConfig = field(default_factory=ValueConfig)
    policy: PolicyConfig = field(default_factory=PolicyConfig)
    discrete: DiscreteACConfig = field(default_factory=DiscreteACConfig)
    advantage: AdvantageConfig = field(default_factory=AdvantageConfig)
    networks: NetworksConfig = field(default_factory=NetworksConfig)
    trial: TrialConfig = field(default_factory=TrialConfig)
    stop: StopConfig = field(default_factory=StopConfig)

    def __post_init__(self) -> None:
        validate(self)


def _positive(key: str, value: float | None, allow_zero: bool = False) -> None:
    if value is None:
        return
    if not (value > 0 or (allow_zero and value == 0)):
        raise ConfigError(key, f"must be {'>= 0' if allow_zero else '> 0'}, got {value}")


def _choice(key: str, value: str, choices: tuple[str, ...]) -> None:
    if value not in choices:
        raise ConfigError(key, f"unknown value {value!r}; choose one of {', '.join(choices)}")


def _grid(key: str, grid: GridSpec | None) -> None:
    if grid is None:
        return
    if len(grid.n) == 0 or any(int(k) < 1 for k in grid.n):
        raise ConfigError(f"{key}.n", f"every dimension needs at least 1 centre, got {grid.n}")
    for name in ("low", "high"):
        box = getattr(grid, name)
        if box is not None and len(box) != len(grid.n):
            raise ConfigError(f"{key}.{name}", f"has {len(box)} entries, n has {len(grid.n)}")
    if grid.low is not None and grid.high is not None:
        for d, (lo, hi) in enumerate(zip(grid.low, grid.high, strict=True)):
            if not hi > lo:
                raise ConfigError(f"{key}.high", f"dimension {d}: high {hi} must exceed low {lo}")
    _positive(f"{key}.width", grid.width)


def validate(cfg: RunConfig) -> None:
    """Range and choice checks that do not need the task; raises :class:`ConfigError`."""
    v, p, t = cfg.value, cfg.policy, cfg.trial
    _choice("value.rule", v.rule, VALUE_RULES)
    _choice("policy.method", p.method, METHODS)
    _choice("policy.gain", p.gain, GAINS)
    _choice("trial.terminal", t.terminal, TERMINALS)
    for key, val in (("value.tau", v.tau), ("value.kappa", v.kappa), ("value.eta", v.eta),
                     ("value.euler_dt", v.euler_dt), ("policy.tau_n", p.tau_n),
                     ("trial.dt", t.dt), ("trial.duration", t.duration),
                     ("advantage.n_actions", cfg.advantage.n_actions),
                     ("advantage.u_centres", cfg.advantage.u_centres)):
        _positive(key, val)
    for key, val in (("policy.c", p.c), ("policy.sigma0", p.sigma0),
                     ("networks.tol", cfg.networks.tol),
                     ("policy.eta_actor", p.eta_actor), ("policy.eta_model", p.eta_model),
                     ("trial.success_time", t.success_time),
                     ("discrete.eta", cfg.discrete.eta),
                     ("discrete.eta_actor", cfg.discrete.eta_actor),
                     ("discrete.noise", cfg.discrete.noise),
                     ("advantage.eta", cfg.advantage.eta),
                     ("advantage.eta_norm", cfg.advantage.eta_norm)):
        _positive(key, val, allow_zero=True)
    if v.kappa > v.tau:
        raise ConfigError("value.kappa", f"must satisfy 0 < kappa <= tau (Eq. 17), got "
                          f"kappa={v.kappa} > tau={v.tau}")
    if p.V1 == p.V0:
        raise ConfigError("policy.V1", "V1 must differ from V0")
    if not 0 <= cfg.discrete.gamma <= 1:
        raise ConfigError("discrete.gamma", f"must be in [0, 1], got {cfg.discrete.gamma}")
    if not 0 <= cfg.discrete.lam <= 1:
        raise ConfigError("discrete.lam", f"must be in [0, 1], got {cfg.discrete.lam}")
    if any(int(k) < 1 for k in cfg.discrete.boxes):
        raise ConfigError("discrete.boxes", f"every dimension needs >= 1 box, got "
                          f"{cfg.discrete.boxes}")
    if t.dt > t.duration:
        raise ConfigError("trial.dt", f"step {t.dt} is longer than the trial {t.duration}")
    if v.euler_dt is not None:
        ratio = v.euler_dt / t.dt
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            raise ConfigError("value.euler_dt", f"must be a whole multiple of trial.dt="
                              f"{t.dt}, got {v.euler_dt}")
        if v.rule not in ("residual-gradient", "td0"):
            raise ConfigError("value.euler_dt", "only applies to the residual-gradient and "
                              "td0 rules (Eq. 13-15)")
    if cfg.stop.successes < 1:
        raise ConfigError("stop.successes", f"must be >= 1, got {cfg.stop.successes}")
    if cfg.stop.max_trials < 1:
        raise ConfigError("stop.max_trials", f"must be >= 1, got {cfg.stop.max_trials}")
    for key in ("value", "actor", "model"):
        _grid(f"networks.{key}", getattr(cfg.networks, key))


# ---------------------------------------------------------------------------------------
# dict <-> dataclass
# ---------------------------------------------------------------------------------------

_SECTIONS: dict[str, type] = {
    "task": TaskConfig, "value": ValueConfig, "policy": PolicyConfig,
    "discrete": DiscreteACConfig, "advantage": AdvantageConfig,
    "networks": NetworksConfig, "trial": TrialConfig, "stop": StopConfig,
}
_TUPLE_FIELDS = {("discrete", "boxes"), ("trial", "x0")}


def _tuple(v: Any) -> Any:
    return None if v is None else tuple(v)


def _grid_from(d: Any) -> GridSpec | None:
    if d is None or isinstance(d, GridSpec):
        return d
    d = dict(d)
    for k in ("n", "low", "high"):
        if k in d:
            d[k] = _tuple(d[k])
    return GridSpec(**d)


def from_dict(d: dict[str, Any]) -> RunConfig:
    """Build a RunConfig from nested plain dicts (missing keys take the defaults).

    Unknown keys raise :class:`ConfigError` naming the dotted key.
    """
    kwargs: dict[str, Any] = {}
    for section, value in d.items():
        if section not in _SECTIONS:
            raise ConfigError(section, f"unknown section; valid: {', '.join(_SECTIONS)}")
        cls = _SECTIONS[section]
        names = {f.name for f in dataclasses.fields(cls)}
        sub = dict(value or {})
        for k in list(sub):
            if k not in names:
                raise ConfigError(f"{section}.{k}",
                                  f"unknown key; valid: {', '.join(sorted(names))}")
            if (section, k) in _TUPLE_FIELDS:
                sub[k] = _tuple(sub[k])
            if section == "networks" and k in ("value", "actor", "model"):
                sub[k] = _grid_from(sub[k])
        kwargs[section] = cls(**sub)
    return RunConfig(**kwargs)


def to_dict(cfg: RunConfig) -> dict[str, Any]:
    """Nested plain dicts (tuples as lists), the inverse of :func:`from_dict`."""

    def plain(v: Any) -> Any:
        if isinstance(v, tuple):
            return [plain(x) for x in v]
        if isinstance(v, dict):
            return {k: plain(x) for k, x in v.items()}
        if dataclasses.is_dataclass(v):
            return {f.name: plain(getattr(v, f.name)) for f in dataclasses.fields(v)}
        return v

    return plain(cfg)


def paper_defaults(task: str) -> dict[str, Any]:
    """The paper's learning parameters for a task, as a nested dict for :func:`from_dict`.

    Pendulum: Fig. 2 caption (the dataclass defaults). Cart-pole: Fig. 8 caption
    (tau = 1.0, kappa = 0.5, c = 0.01, tau_n = 0.5, sigma0 = 0.5, V0 = 0, V1 = 1,
    eta = 5.0, eta_A = 10.0, eta_M = 10.0) with criterion 100 successful trials.
    """
    if task == "cartpole":
        return {
            "task": {"name": "cartpole"},
            "value": {"tau": 1.0, "kappa": 0.5, "eta": 5.0},
            "policy": {"c": 0.01, "tau_n": 0.5, "sigma0": 0.5, "V0": 0.0, "V1": 1.0,
                       "eta_actor": 10.0, "eta_model": 10.0},
            "stop": {"successes": 100, "max_trials": 2000},
        }
    return {"task": {"name": task}}
