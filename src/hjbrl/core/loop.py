"""The one trial loop: every method and task, B independent runs advanced in lockstep.

Each step (control and learning step ``dt``, Sec. 5) for every active run:

1. the value network's local basis at x(t) gives V and, when needed, dV/dx;
2. the exploration noise is filtered and scaled (Sec. 5) and the method's policy acts
   (Eq. 19/33, 24/25/34, Sec. 4.3, or the discrete boxes);
3. the physics advance by RK4 with u held; r = R(x) - S(u) (Eq. 21, 23);
4. the TD error (Eq. 13 with Delta-t = dt, or Eq. 10 for the symmetric rule) updates the
   value weights by the configured rule (Eq. 12, 14, 15 or 17) and the method's other
   networks (Eq. 20, 36, 27), all by Euler steps of ``dt``.

A run's trial ends after ``trial.duration`` or, on a failure, after the terminal period:
the state frozen, r = the terminal reward, only the value function learning (the paper's
"terminated with a reward r(t) = -1 for one second"; ``trial.terminal: boundary`` instead
ends the trial at once with :func:`hjbrl.core.values.terminal_value` as the boundary value).
A run then starts its next trial at once, whatever the other runs are doing.
Each run draws randomness only from its own generator (initial state, initial noise and
the trial's noise sequence, drawn at the trial's start in that order), so its results are
the same bits in any batch.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from . import ngnet, policies, values
from .config import GridSpec, RunConfig
from .integrate import rk4_step
from .tasks import Task, make

TRIAL_COLUMNS = ("trial", "t_up", "return", "discounted_return", "duration", "steps",
                 "terminated", "success")

DIVERGENCE_LIMIT = 1e6  # |weight| above this marks a run diverged


@dataclass
class RunResult:
    trials: dict[str, np.ndarray]
    trials_to_criterion: int | None
    reached: bool
    diverged: bool
    total_steps: int
    params: dict[str, np.ndarray] = field(default_factory=dict)


# ---------------------------------------------------------------------------------------
# set-up: resolve the task and the networks of a configuration
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Setup:
    cfg: RunConfig
    task: Task
    value_grid: ngnet.Grid
    actor_grid: ngnet.Grid | None
    model_grid: ngnet.Grid | None
    u_grid: ngnet.Grid | None  # advantage updating: the action axis
    actions: np.ndarray | None  # advantage updating: the action grid (n_a, m)
    actions_basis: np.ndarray | None  # ... and its u-basis (n_a, u_centres)
    boxes: tuple | None
    steps_per_trial: int
    euler_m: int  # Delta-t of Eq. 13 in control steps
    V_term: float  # discounted value of the terminal period (boundary rule, accounting)
    n_term: int  # steps of the frozen terminal period (frozen rule)

    @property
    def boundary(self) -> bool:
        return self.cfg.trial.terminal == "boundary"

    @property
    def reward(self) -> str:
        return self.cfg.task.reward or self.task.default_reward


def _grid(spec: GridSpec | None, default_n: tuple[int, ...], low, high, periodic, tol: float
          ) -> ngnet.Grid:
    spec = spec or GridSpec(n=tuple(default_n))
    if len(spec.n) != len(low):
        raise ValueError(f"grid has {len(spec.n)} dimensions, the task needs {len(low)}")
    return ngnet.make_grid(spec.n, spec.low or low, spec.high or high, periodic,
                           spec.width, tol)


def setup(cfg: RunConfig) -> Setup:
    """Resolve task, grids and derived constants; raises ValueError on a bad combination."""
    task = make(cfg.task.name, **cfg.task.params)
    reward = cfg.task.reward or task.default_reward
    if reward not in task.rewards:
        raise ValueError(f"task.reward: unknown reward {reward!r} for task {task.name}; "
                         f"choose one of {', '.join(task.rewards)}")
    if cfg.trial.x0 is not None and len(cfg.trial.x0) != task.n:
        raise ValueError(f"trial.x0: has {len(cfg.trial.x0)} entries, the task state has "
                         f"{task.n}")
    low, high = task.box
    tol = cfg.networks.tol
    vgrid = _grid(cfg.networks.value, task.value_grid, low, high, task.periodic, tol)
    p = cfg.policy
    agrid = mgrid = ugrid = actions = actions_basis = boxes = None
    if p.method == "actor-critic":
        agrid = _grid(cfg.networks.actor, tuple(vgrid.n), vgrid.low, vgrid.high,
                      task.periodic, tol)
    if p.method == "value-gradient" and p.gain == "learned":
        if not np.all(np.isfinite(task.u_max)):
            raise ValueError("policy.gain: a learned gain needs a bounded action range")
        mlow = tuple(vgrid.low) + tuple(-task.u_max)
        mhigh = tuple(vgrid.high) + tuple(task.u_max)
        mgrid = _grid(cfg.networks.model, task.model_grid, mlow, mhigh,
                      tuple(task.periodic) + (False,) * task.m, tol)
    if p.method == "advantage":
        if task.m != 1 or not np.all(np.isfinite(task.u_max)):
            raise ValueError("policy.method: advantage updating needs one bounded action")
        um = float(task.u_max[0])
        ugrid = ngnet.make_grid((cfg.advantage.u_centres,), (-um,), (um,), (False,), 1.0, 0.0)
        actions = np.linspace(-um, um, cfg.advantage.n_actions)[:, None]
        actions_basis = ngnet.dense(ugrid, ngnet.features(ugrid, actions, deriv=False))
    if p.method == "discrete-ac":
        if task.m != 1:
            raise ValueError("policy.method: the discrete actor-critic needs one action")
        if len(cfg.discrete.boxes) != task.n:
            raise ValueError(f"discrete.boxes: has {len(cfg.discrete.boxes)} entries, the "
                             f"task state has {task.n}")
        boxes = (tuple(cfg.discrete.boxes), low, high, task.periodic)
    dt = cfg.trial.dt
    steps = round(cfg.trial.duration / dt)
    euler_m = round((cfg.value.euler_dt or dt) / dt)
    V_term = values.terminal_value(cfg.value.tau, task.terminal_reward, task.terminal_duration)
    n_term = round(task.terminal_duration / dt)
    return Setup(cfg, task, vgrid, agrid, mgrid, ugrid, actions, actions_basis, boxes, steps,
                 euler_m, V_term, n_term)


# ---------------------------------------------------------------------------------------
# per-run state, batched
# ---------------------------------------------------------------------------------------


def _init_params(su: Setup, B: int) -> dict[str, np.ndarray]:
    """Zero-initialised parameters (V(x) = 0 at the start, Sec. 5.1)."""
    task, p = su.task, su.cfg.policy
    out = {"value": np.zeros((B, su.value_grid.K))}
    if p.method == "actor-critic":
        out["actor"] = np.zeros((B, su.actor_grid.K, task.m))
    if su.model_grid is not None:
        out["model"] = np.zeros((B, su.model_grid.K, task.n))
    if p.method == "advantage":
        out["advantage"] = np.zeros((B, su.value_grid.K, su.u_grid.K))
    if p.method == "discrete-ac":
        nb = int(np.prod(su.boxes[0]))
        out = {"value": np.zeros((B, nb)), "actor": np.zeros((B, nb))}
    return out


def _feats(su: Setup, x: np.ndarray) -> ngnet.Features:
    deriv = su.cfg.policy.method == "value-gradient" or su.cfg.value.rule == "symmetric"
    return ngnet.features(su.value_grid, x, deriv=deriv)


def _take(f: ngnet.Features, keep: np.ndarray) -> ngnet.Features:
    return ngnet.Features(f.idx[keep], f.b[keep], None if f.db is None else f.db[keep])


def _put(f: ngnet.Features, ids: np.ndarray, new: ngnet.Features) -> None:
    f.idx[ids] = new.idx
    f.b[ids] = new.b
    if f.db is not None:
        f.db[ids] = new.db


class _Batch:
    """Arrays of the active runs, leading axis = active run."""

    def __init__(self, su: Setup, params: dict[str, np.ndarray], x: np.ndarray):
        B, task = x.shape[0], su.task
        self.params = params
        self.x = x
        self.k = np.zeros(B, dtype=np.int64)  # step within the trial
        self.term = np.zeros(B, dtype=np.int64)  # steps left in the frozen terminal period
        self.fail_k = np.zeros(B, dtype=np.int64)  # physics steps before the failure
        self.n = np.zeros((B, task.m))  # filtered noise
        self.noise = np.zeros((B, su.steps_per_trial, task.m))
        self.t_up = np.zeros(B)
        self.ret = np.zeros(B)
        self.disc = np.zeros(B)
        rule, method = su.cfg.value.rule, su.cfg.policy.method
        self.e = np.zeros_like(params["value"]) if (
            rule == "eligibility" or method == "discrete-ac") else None
        self.ea = np.zeros_like(params["actor"]) if method == "discrete-ac" else None
        self.hist = np.zeros((B, su.euler_m, task.n)) if su.euler_m > 1 else None
        self.fv = None if method == "discrete-ac" else _feats(su, x)

    _ARRAYS = ("x", "k", "term", "fail_k", "n", "noise", "t_up", "ret", "disc", "e", "ea",
               "hist")

    def keep(self, keep: np.ndarray) -> None:
        for name in self._ARRAYS:
            a = getattr(self, name)
            if a is not None:
                setattr(self, name, a[keep])
        self.params = {k: v[keep] for k, v in self.params.items()}
        if self.fv is not None:
            self.fv = _take(self.fv, keep)


def _start_trial(su: Setup, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray,
                                                                np.ndarray]:
    """Initial state, initial filtered noise and the trial's white noise, in that order."""
    x0 = (np.asarray(su.cfg.trial.x0, dtype=float) if su.cfg.trial.x0 is not None
          else np.asarray(su.task.sample_x0(rng), dtype=float))
    n0 = rng.standard_normal(su.task.m)
    buf = rng.standard_normal((su.steps_per_trial, su.task.m))
    return x0, n0, buf


def _reset(su: Setup, bt: _Batch, ids: np.ndarray, x0: np.ndarray, n0: np.ndarray,
           buf: np.ndarray) -> None:
    bt.x[ids] = x0
    bt.n[ids] = n0
    bt.noise[ids] = buf
    bt.k[ids] = 0
    bt.term[ids] = 0
    bt.fail_k[ids] = 0
    bt.t_up[ids] = 0.0
    bt.ret[ids] = 0.0
    bt.disc[ids] = 0.0
    if bt.e is not None:
        bt.e[ids] = 0.0
    if bt.ea is not None:
        bt.ea[ids] = 0.0
    if bt.hist is not None:
        bt.hist[ids] = 0.0
        bt.hist[ids, 0] = x0
    if bt.fv is not None:
        _put(bt.fv, ids, _feats(su, x0))


# ---------------------------------------------------------------------------------------
# the step
# ---------------------------------------------------------------------------------------


def _local_out(w: np.ndarray, f: ngnet.Features) -> np.ndarray:
    """Vector-output network on the window: w (B, K, p) -> (B, p)."""
    return np.einsum("blp,bl->bp", ngnet.gather(w, f), f.b)


def _learned_gain(su: Setup, w_model: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Input gain read off the model at u = 0, Eq. 37: sum_k w^M_k db_k(x, 0)/du."""
    m = su.task.m
    f0 = ngnet.features(su.model_grid, np.concatenate([x, np.zeros((x.shape[0], m))], 1))
    return np.einsum("bli,blj->bij", ngnet.gather(w_model, f0), f0.db[:, :, su.task.n:])


def _step(su: Setup, bt: _Batch, learn: bool = True, explore: bool = True
          ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Advance every run of the batch by one step. Returns (u, r, failed, up, delta)."""
    cfg, task = su.cfg, su.task
    v, p = cfg.value, cfg.policy
    dt, tau = cfg.trial.dt, v.tau
    x, P = bt.x, bt.params
    B = x.shape[0]
    rows = np.arange(B)
    u_max = task.u_max
    frozen = bt.term > 0  # in the terminal period after a failure: no physics, r = r_term
    live = ~frozen
    k_noise = np.minimum(bt.k, su.steps_per_trial - 1)

    if p.method == "discrete-ac":
        return _step_discrete(su, bt, learn, explore)

    # 1. value and its gradient at x(t)
    fv = bt.fv
    if fv.db is not None:
        V, dVdx = ngnet.value_grad(P["value"], fv)
    else:
        V, dVdx = ngnet.value(P["value"], fv), None

    # 2. exploration and the policy
    bt.n = policies.noise_step(bt.n, bt.noise[rows, k_noise], dt, p.tau_n)
    sigma = (policies.noise_scale(V, p.sigma0, p.V0, p.V1) if explore else np.zeros(B))
    fa = None
    if p.method == "actor-critic":
        fa = ngnet.features(su.actor_grid, x, deriv=False)
        u = policies.actor_action(_local_out(P["actor"], fa), sigma, bt.n, u_max)
    elif p.method == "value-gradient":
        gain = (task.gain(x) if p.gain == "exact" else _learned_gain(su, P["model"], x))
        u = policies.value_gradient_action(dVdx, gain, p.c, u_max, sigma, bt.n)
    else:  # advantage updating, Sec. 4.3
        bu_act = su.actions_basis
        h = np.einsum("blj,bl->bj", ngnet.gather(P["advantage"], fv), fv.b)  # (B, n_u)
        A_act = (h[:, None, :] * bu_act[None]).sum(-1)  # no BLAS: same bits in any batch
        best = policies.greedy_index(A_act, su.actions)
        u_star = su.actions[best]
        u = np.clip(u_star + sigma[:, None] * u_max * bt.n, -u_max, u_max)

    # 3. physics and reward
    x1 = np.where(frozen[:, None], x, rk4_step(task.f, x, u, dt))
    r = np.where(frozen, task.terminal_reward,
                 task.reward(x, su.reward) - policies.action_cost(u, p.c, u_max))
    failed = task.failed(x1) & live
    boundary = failed if su.boundary else np.zeros(B, dtype=bool)
    fv1 = _feats(su, x1)
    V1 = ngnet.value(P["value"], fv1)

    # 4. TD error (Eq. 13); under the boundary rule V(t) at a failure is the terminal value
    m = su.euler_m
    if m == 1:
        V_prev, f_prev, valid = V, fv, np.ones(B, dtype=bool)
    else:
        slot = (bt.k + 1) % m
        x_prev = bt.hist[rows, slot]
        f_prev = _feats(su, x_prev)
        V_prev = ngnet.value(P["value"], f_prev)
        valid = bt.k + 1 >= m
        bt.hist[rows, slot] = x1
    Dt = m * dt
    V_now = np.where(boundary, su.V_term, V1)
    delta = values.td_error_euler(r, V_now, V_prev, Dt, tau)
    if v.rule == "symmetric":
        x_dot = np.where(frozen[:, None], 0.0, task.f(x, u))
        delta = np.where(boundary, delta, values.td_error(r, V, (dVdx * x_dot).sum(1), tau))

    if learn:
        w = P["value"]
        if v.rule == "eligibility":  # Eq. 17
            bt.e = values.trace_step(bt.e, dt, v.kappa)
            ngnet.scatter_add(bt.e, fv, dt * fv.b)
            w += (dt * v.eta * delta)[:, None] * bt.e
        elif v.rule == "td0":  # Eq. 15
            ngnet.scatter_add(w, f_prev, dt * values.w_dot_td0(delta * valid, f_prev.b, v.eta))
        elif v.rule == "residual-gradient":  # Eq. 14
            now, prev = values.w_dot_residual(delta * valid, fv1.b, f_prev.b, v.eta, Dt, tau)
            ngnet.scatter_add(w, fv1, dt * now * ~boundary[:, None])
            ngnet.scatter_add(w, f_prev, dt * prev)
        else:  # symmetric, Eq. 12 (Eq. 15 at a failure, where x_dot is undefined)
            rate = values.w_dot_symmetric(delta, fv.b, fv.db, x_dot, v.eta, tau)
            rate = np.where(boundary[:, None], values.w_dot_td0(delta, fv.b, v.eta), rate)
            ngnet.scatter_add(w, fv, dt * rate)

        # the policy and the model learn only from real transitions, not the frozen period
        if p.method == "actor-critic":  # Eq. 20
            ngnet.scatter_add(P["actor"], fa, dt * policies.srv_rate(delta * (live & valid),
                                                                     bt.n, fa.b, p.eta_actor))
        elif p.method == "value-gradient" and p.gain == "learned":  # Eq. 36
            fm = ngnet.features(su.model_grid, np.concatenate([x, u], 1), deriv=False)
            err = ((x1 - x) / dt - _local_out(P["model"], fm)) * live[:, None]
            ngnet.scatter_add(P["model"], fm,
                              (dt * p.eta_model) * fm.b[:, :, None] * err[:, None, :])
        elif p.method == "advantage":  # Eq. 27 and the constraint max_u A = 0
            a = cfg.advantage
            bu = ngnet.dense(su.u_grid, ngnet.features(su.u_grid, u, deriv=False))
            A_u = (h * bu).sum(1)
            A_max = A_act[rows, best]
            coef = dt * policies.advantage_rate(A_u, A_max, delta, bu, bu_act[best], a.eta,
                                                a.eta_norm) * (live & valid)[:, None]
            ngnet.scatter_add(P["advantage"], fv, fv.b[:, :, None] * coef[:, None, :])

    bt.x = x1
    bt.fv = fv1
    return u, r, failed, task.up(x1), delta


def _step_discrete(su: Setup, bt: _Batch, learn: bool, explore: bool):
    """Discrete actor-critic on boxes (Barto, Sutton & Anderson 1983; Fig. 4A).

    ACE: ``rhat = r + gamma p(s') - p(s)``, trace ``xbar <- lam xbar + (1 - lam) 1[s]``,
    ``v += eta rhat xbar``. ASE: ``y = sign(w[s] + noise N)``,
    ``e <- lam e + (1 - lam) y 1[s]``, ``w += eta_A rhat e``. Per-step reward R(x), so the
    values are in units of V/dt (Sec. 3.2). Failures: the frozen terminal period as for
    the continuous methods (critic only), or under the boundary rule p(s') replaced by the
    per-step value of the terminal reward, ``reward (1 - gamma^T) / (1 - gamma)``.
    """
    cfg, task, d = su.cfg, su.task, su.cfg.discrete
    dt = cfg.trial.dt
    x, P = bt.x, bt.params
    B = x.shape[0]
    rows = np.arange(B)
    s = ngnet.box_index(*su.boxes, x)
    frozen = bt.term > 0
    live = ~frozen
    pref = P["actor"][rows, s]
    N = bt.noise[rows, np.minimum(bt.k, su.steps_per_trial - 1), 0]
    y = np.where(pref + (d.noise * N if explore else 0.0) >= 0, 1.0, -1.0)
    u = task.u_max * y[:, None]
    x1 = np.where(frozen[:, None], x, rk4_step(task.f, x, u, dt))
    r = np.where(frozen, task.terminal_reward, task.reward(x, su.reward))
    failed = task.failed(x1) & live
    s1 = ngnet.box_index(*su.boxes, x1)
    p_term = task.terminal_reward * (1 - d.gamma**su.n_term) / (1 - d.gamma)
    p1 = np.where(failed & su.boundary, p_term, P["value"][rows, s1])
    rhat = r + d.gamma * p1 - P["value"][rows, s]
    if learn:
        bt.e *= d.lam
        bt.e[rows, s] += 1 - d.lam
        bt.ea *= d.lam
        bt.ea[rows, s] += (1 - d.lam) * y * live
        P["value"] += (d.eta * rhat)[:, None] * bt.e
        P["actor"] += (d.eta_actor * rhat * live)[:, None] * bt.ea
    bt.x = x1
    return u, r, failed, task.up(x1), rhat


# ---------------------------------------------------------------------------------------
# runs
# ---------------------------------------------------------------------------------------


def _diverged(params: dict[str, np.ndarray]) -> np.ndarray:
    bad = None
    for w in params.values():
        flat = w.reshape(w.shape[0], -1)
        b = ~np.isfinite(flat).all(1) | (np.abs(flat).max(1) > DIVERGENCE_LIMIT)
        bad = b if bad is None else bad | b
    return bad


BACKENDS = ("auto", "numpy", "fast")


def backend_for(cfg: RunConfig, backend: str | None = None) -> str:
    """Which implementation runs ``cfg``: ``fast`` (the compiled path of
    :mod:`hjbrl.core.fast`, checked against this module) when numba is installed and the
    configuration is one it supports, else ``numpy`` (this module). ``backend`` (or the
    environment variable ``HJBRL_BACKEND``) forces one: ``numpy`` always works, ``fast``
    raises if it cannot run ``cfg``."""
    import os

    choice = backend or os.environ.get("HJBRL_BACKEND") or "auto"
    if choice not in BACKENDS:
        raise ValueError(f"HJBRL_BACKEND: unknown backend {choice!r}; choose one of "
                         f"{', '.join(BACKENDS)}")
    if choice == "numpy":
        return "numpy"
    from . import fast

    ok = fast.available() and fast.supports(cfg)
    if choice == "fast" and not ok:
        raise ValueError(f"HJBRL_BACKEND=fast: the fast path needs numba and supports "
                         f"{fast.SUPPORTED}")
    return "fast" if ok else "numpy"


def run_batch(cfg: RunConfig, seeds: Sequence[np.random.SeedSequence], *,
              progress: Callable[[int, int, int], None] | None = None,
              backend: str | None = None) -> list[RunResult]:
    """Learn ``len(seeds)`` independent runs of one configuration in lockstep.

    Each run goes trial after trial until ``stop.successes`` successful trials
    (t_up > ``trial.success_time``), ``stop.max_trials`` trials, or divergence.
    ``progress(run_index, trials_done, successes)`` is called after every trial.
    The work goes to :func:`backend_for`'s choice; a run's results depend only on its
    config, seed and backend, never on the batch.
    """
    if backend_for(cfg, backend) == "fast":
        from . import fast

        return fast.run_batch(cfg, seeds, progress=progress)
    return _run_batch_numpy(cfg, seeds, progress)


def _run_batch_numpy(cfg: RunConfig, seeds: Sequence[np.random.SeedSequence],
                     progress: Callable[[int, int, int], None] | None) -> list[RunResult]:
    su = setup(cfg)
    B = len(seeds)
    rngs = [np.random.default_rng(s) for s in seeds]
    starts = [_start_trial(su, g) for g in rngs]
    bt = _Batch(su, _init_params(su, B), np.stack([s[0] for s in starts]))
    _reset(su, bt, np.arange(B), *(np.stack(a) for a in zip(*starts, strict=True)))

    records: list[list[tuple]] = [[] for _ in range(B)]
    successes = np.zeros(B, dtype=np.int64)
    steps_total = np.zeros(B, dtype=np.int64)
    crit: list[int | None] = [None] * B
    diverged = np.zeros(B, dtype=bool)
    final: dict[int, dict[str, np.ndarray]] = {}
    active = np.arange(B)  # run id of each batch row
    dt, tau = cfg.trial.dt, cfg.value.tau
    task = su.task

    while active.size:
        t_start = bt.k * dt
        frozen = bt.term > 0
        with np.errstate(over="ignore", invalid="ignore"):  # divergence is detected below
            _, r, failed, up, delta = _step(su, bt)
        bt.k += 1
        bt.t_up += dt * up * ~frozen
        bt.ret += dt * r
        bt.disc += dt * np.exp(-t_start / tau) * r
        steps_total[active] += ~frozen
        bad = ~np.isfinite(delta)
        bt.fail_k = np.where(failed, bt.k, bt.fail_k)
        if su.boundary or su.n_term == 0:
            # the trial ends at the failure; its terminal period enters as a boundary value
            ended = failed | (bt.k >= su.steps_per_trial) | bad
            bt.ret += failed * task.terminal_reward * task.terminal_duration
            bt.disc += failed * np.exp(-bt.k * dt / tau) * su.V_term
        else:
            # the frozen terminal period: n_term more learning steps, then the trial ends
            bt.term = np.where(failed, su.n_term, np.maximum(bt.term - frozen, 0))
            ended = (frozen & (bt.term == 0)) | (~frozen & ~failed
                                                 & (bt.k >= su.steps_per_trial)) | bad
        if not ended.any():
            continue
        rows = np.nonzero(ended)[0]
        terminated = bt.fail_k[rows] > 0
        phys = np.where(terminated, bt.fail_k[rows], bt.k[rows])
        T_end = phys * dt
        bad_w = _diverged({k: v[rows] for k, v in bt.params.items()}) | bad[rows]
        finished = np.zeros(active.size, dtype=bool)
        cont_rows, cont_starts = [], []
        for j, row in enumerate(rows):
            rid = int(active[row])
            success = bool(bt.t_up[row] > cfg.trial.success_time)
            successes[rid] += success
            records[rid].append((len(records[rid]) + 1, bt.t_up[row], bt.ret[row],
                                 bt.disc[row], T_end[j], int(phys[j]), bool(terminated[j]),
                                 success))
            if success and successes[rid] == cfg.stop.successes and crit[rid] is None:
                crit[rid] = len(records[rid])
            if progress is not None:
                progress(rid, len(records[rid]), int(successes[rid]))
            if bad_w[j]:
                diverged[rid] = True
            if (bad_w[j] or crit[rid] is not None
                    or len(records[rid]) >= cfg.stop.max_trials):
                finished[row] = True
                final[rid] = {k: v[row].copy() for k, v in bt.params.items()}
            else:
                cont_rows.append(row)
                cont_starts.append(_start_trial(su, rngs[rid]))
        if cont_rows:
            _reset(su, bt, np.array(cont_rows),
                   *(np.stack(a) for a in zip(*cont_starts, strict=True)))
        if finished.any():
            keep = ~finished
            bt.keep(keep)
            active = active[keep]

    out = []
    for rid in range(B):
        cols = list(zip(*records[rid], strict=True))
        trials = {name: np.asarray(col) for name, col in zip(TRIAL_COLUMNS, cols, strict=True)}
        out.append(RunResult(trials, crit[rid], crit[rid] is not None, bool(diverged[rid]),
                             int(steps_total[rid]), final[rid]))
    return out


# ---------------------------------------------------------------------------------------
# using a trained run
# ---------------------------------------------------------------------------------------


def _frozen_batch(su: Setup, params: dict[str, np.ndarray], x0: np.ndarray) -> _Batch:
    B = x0.shape[0]
    batched = {k: np.repeat(np.asarray(v)[None], B, axis=0) for k, v in params.items()}
    bt = _Batch(su, batched, x0.astype(float).copy())
    zeros = np.zeros((B, su.task.m))
    _reset(su, bt, np.arange(B), bt.x.copy(), zeros,
           np.zeros((B, su.steps_per_trial, su.task.m)))
    return bt


def rollout(cfg: RunConfig, params: dict[str, np.ndarray], x0: np.ndarray,
            duration: float | None = None) -> dict[str, np.ndarray]:
    """Run a trained policy from ``x0`` (n,) with noise off and no learning.

    Returns ``t`` (T+1,), ``x`` (T+1, n) and ``u`` (T, m); stops early on failure.
    """
    su = setup(cfg)
    steps = round((duration or cfg.trial.duration) / cfg.trial.dt)
    bt = _frozen_batch(su, params, np.asarray(x0, dtype=float)[None])
    xs, us = [bt.x[0].copy()], []
    for _ in range(steps):
        bt.k = np.minimum(bt.k, su.steps_per_trial - 1)
        u, _, failed, _, _ = _step(su, bt, learn=False, explore=False)
        xs.append(bt.x[0].copy())
        us.append(u[0].copy())
        if failed[0]:
            break
    return {"t": np.arange(len(xs)) * cfg.trial.dt, "x": np.array(xs), "u": np.array(us)}


def evaluate(cfg: RunConfig, params: dict[str, np.ndarray], x0: np.ndarray
             ) -> dict[str, np.ndarray]:
    """One greedy episode (noise off, no learning) from each row of ``x0`` (E, n).

    Returns per-episode ``return``, ``discounted_return``, ``t_up`` and ``success``.
    """
    su = setup(cfg)
    x0 = np.atleast_2d(np.asarray(x0, dtype=float))
    E = x0.shape[0]
    bt = _frozen_batch(su, params, x0)
    dt, tau, task = cfg.trial.dt, cfg.value.tau, su.task
    ret, disc, t_up = np.zeros(E), np.zeros(E), np.zeros(E)
    alive = np.ones(E, dtype=bool)
    for k in range(su.steps_per_trial):
        _, r, failed, up, _ = _step(su, bt, learn=False, explore=False)
        bt.k = np.minimum(bt.k + 1, su.steps_per_trial - 1)
        ret += alive * dt * r
        disc += alive * dt * np.exp(-k * dt / tau) * r
        t_up += alive * dt * up
        newly = alive & failed
        ret += newly * task.terminal_reward * task.terminal_duration
        disc += newly * np.exp(-(k + 1) * dt / tau) * su.V_term
        alive &= ~failed
        if not alive.any():
            break
    return {"return": ret, "discounted_return": disc, "t_up": t_up,
            "success": t_up > cfg.trial.success_time}
