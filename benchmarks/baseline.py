"""The straightforward implementation of Doya (2000): the yardstick of the speed benchmark.

One run at a time, the paper's loop written out step by step with numpy inside each step,
and every normalized Gaussian network *dense*, as Appendix B writes it: at every step all K
activations ``a_k(x) = exp(-||s (x - c_k)||^2)`` (Eq. 32) are recomputed, normalized into
``b_k = a_k / sum_l a_l``, differentiated, and the eligibility trace (Eq. 17) is a dense
K-vector decayed and added to the weights in full. Nothing is truncated, cached or compiled.

It follows the semantics of :func:`hjbrl.core.loop.run_batch` exactly (the same order of
operations, the same random draws, the terminal period after a failure (``trial.terminal``),
the same trial bookkeeping and :class:`RunResult`), so
with ``networks.tol = 0`` the two give the same trajectories and weights up to round-off
(``tests/test_baseline.py``). Only the geometry of the grids, the constants of the
configuration (:func:`hjbrl.core.loop.setup`) and the task's dynamics, rewards and trial rules
(:mod:`hjbrl.core.tasks`, integrated by RK4) are taken from the library.

Methods: ``value-gradient`` (exact or learned gain, Eq. 24/34-37) and ``actor-critic``
(Eq. 19-20, 33), each with the exponential eligibility trace (Eq. 17).
"""

from __future__ import annotations

import numpy as np

from hjbrl.core import loop, ngnet
from hjbrl.core.config import RunConfig
from hjbrl.core.integrate import rk4_step

METHODS = ("value-gradient", "actor-critic")


class DenseNet:
    """A normalized Gaussian network over the full grid of centres (Appendix B, Eq. 32)."""

    def __init__(self, grid: ngnet.Grid):
        mesh = np.meshgrid(*grid.centres, indexing="ij")
        self.c = np.stack([m.ravel() for m in mesh])  # (D, K): the centres c_k, by dimension
        self.s = grid.scale  # (D,) the diagonal s of Eq. 32
        self.periodic = grid.periodic
        self.period = grid.period
        self.K = self.c.shape[1]

    def basis(self, x: np.ndarray, deriv: bool = True
              ) -> tuple[np.ndarray, np.ndarray | None]:
        """All K basis values b_k(x) (K,) and, if ``deriv``, their gradients db_k/dx (D, K)."""
        diff = x[:, None] - self.c  # x - c_k
        for d, p in enumerate(self.period):
            if self.periodic[d]:  # the angle: the wrapped difference in [-P/2, P/2)
                diff[d] = np.mod(diff[d] + 0.5 * p, p) - 0.5 * p
        sd = self.s[:, None] * diff
        q = (sd * sd).sum(axis=0)  # ||s (x - c_k)||^2
        a = np.exp(-(q - q.min()))  # a_k, scaled by a common factor that normalization cancels
        b = a / a.sum()
        if not deriv:
            return b, None
        g = (-2.0 * self.s[:, None]) * sd  # d log a_k / dx
        return b, b * (g - (g @ b)[:, None])


def _sigmoid(z: np.ndarray) -> np.ndarray:
    return (2.0 / np.pi) * np.arctan(0.5 * np.pi * z)  # s(z), Sec. 5


def run(cfg: RunConfig, seed: np.random.SeedSequence, *, max_steps: int | None = None,
        record: bool = False) -> tuple[loop.RunResult, np.ndarray | None]:
    """Learn one run; stop as :func:`hjbrl.core.loop.run_batch` does, or after ``max_steps``.

    Returns the :class:`RunResult` (a trial cut short by ``max_steps`` is not recorded) and,
    if ``record``, the states x(t) after every step, ``(total_steps, n)``.
    """
    p, v, tr = cfg.policy, cfg.value, cfg.trial
    if p.method not in METHODS or v.rule != "eligibility":
        raise ValueError(f"the baseline implements {', '.join(METHODS)} with the eligibility "
                         f"rule, not {p.method} / {v.rule}")
    su = loop.setup(cfg)
    task, dt, tau = su.task, tr.dt, v.tau
    n, m, u_max = task.n, task.m, task.u_max
    steps = su.steps_per_trial
    learned = p.method == "value-gradient" and p.gain == "learned"
    vnet = DenseNet(su.value_grid)
    anet = DenseNet(su.actor_grid) if p.method == "actor-critic" else None
    mnet = DenseNet(su.model_grid) if learned else None
    w = np.zeros(vnet.K)  # V(x) = 0 at the start
    wa = np.zeros((anet.K, m)) if anet else None
    wm = np.zeros((mnet.K, n)) if mnet else None
    rng = np.random.default_rng(seed)
    V_term = task.terminal_reward * tau * (1.0 - np.exp(-task.terminal_duration / tau))
    a_n = np.exp(-dt / p.tau_n)  # noise filter tau_n n_dot = -n + N, exact discretization
    trajectory: list[np.ndarray] = []

    def start() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        # the run's draws at a trial start: x(0), n(0), then the trial's white noise N(t)
        x0 = (np.asarray(tr.x0, dtype=float) if tr.x0 is not None
              else np.asarray(task.sample_x0(rng), dtype=float))
        return x0, rng.standard_normal(m), rng.standard_normal((steps, m))

    r_term = task.terminal_reward
    n_term = round(task.terminal_duration / dt)  # steps of the frozen terminal period
    boundary = tr.terminal == "boundary"
    ends_at_failure = boundary or n_term == 0
    records: list[tuple] = []
    successes, total, crit, diverged = 0, 0, None, False
    stop = False
    while not stop:
        x, noise_n, N = start()
        e = np.zeros(vnet.K)  # eligibility trace, Eq. 17
        t_up = ret = disc = 0.0
        k = term = fail_k = 0
        while True:
            # after a failure (frozen rule): n_term steps with x frozen and r = r_term, in
            # which only the critic learns
            frozen = term > 0
            # value and its gradient at x(t), Eq. 32
            b, db = vnet.basis(x, deriv=p.method == "value-gradient")
            V = w @ b
            failed = False
            if frozen:
                x1, r = x, r_term
            else:
                # exploration: filtered noise, sigma tapered by V (Sec. 5)
                noise_n = a_n * noise_n + np.sqrt(1.0 - a_n * a_n) * N[k]
                sigma = p.sigma0 * np.clip((p.V1 - V) / (p.V1 - p.V0), 0.0, 1.0)
                if p.method == "value-gradient":
                    dVdx = db @ w
                    if learned:  # Eq. 37: gain = sum_k w^M_k db_k(x, 0)/du
                        _, dbm = mnet.basis(np.concatenate([x, np.zeros(m)]))
                        gain = wm.T @ dbm[n:].T
                    else:
                        gain = task.gain(x[None])[0]
                    drive = gain.T @ dVdx
                    u = (u_max * np.sign(drive) if p.c == 0  # Eq. 25
                         else u_max * _sigmoid(drive / p.c + sigma * noise_n))  # Eq. 24/34
                else:
                    ba, _ = anet.basis(x, deriv=False)
                    u = u_max * _sigmoid(wa.T @ ba + sigma * noise_n)  # Eq. 19/33
                # physics (RK4, u held) and reward r = R(x) - S(u), Eq. 21-23
                x1 = rk4_step(task.f, x[None], u[None], dt)[0]
                cost = 0.0 if p.c == 0 else float(np.sum(
                    -p.c * (4.0 * u_max / np.pi**2) * np.log(np.cos(0.5 * np.pi * u / u_max))))
                r = task.reward(x[None], su.reward)[0] - cost
                failed = bool(task.failed(x1[None])[0])
            b1, _ = vnet.basis(x1, deriv=False)
            V1 = w @ b1
            # TD error, Eq. 13 with Delta-t = dt; at a failure under the boundary rule V(t)
            # is the value of the terminal period
            V_now = V_term if failed and boundary else V1
            delta = r + ((1.0 - dt / tau) * V_now - V) / dt
            # exponential eligibility trace, Eq. 17, and the value update
            e = (1.0 - dt / v.kappa) * e + dt * b
            w += dt * v.eta * delta * e
            if anet is not None and not frozen:  # Eq. 20
                wa += dt * p.eta_actor * delta * ba[:, None] * noise_n[None, :]
            if learned and not frozen:  # Eq. 36
                bm, _ = mnet.basis(np.concatenate([x, u]), deriv=False)
                err = (x1 - x) / dt - wm.T @ bm
                wm += dt * p.eta_model * bm[:, None] * err[None, :]
            # trial bookkeeping, as loop.run_batch
            t_start = k * dt
            k += 1
            if not frozen:
                total += 1
                t_up += dt * bool(task.up(x1[None])[0])
                if record:
                    trajectory.append(x1.copy())
            ret += dt * r
            disc += dt * np.exp(-t_start / tau) * r
            x = x1
            bad = not np.isfinite(delta)
            if failed:
                fail_k = k
            if ends_at_failure:
                ended = failed or k >= steps or bad
                if failed:
                    ret += r_term * task.terminal_duration
                    disc += np.exp(-k * dt / tau) * V_term
            else:
                term = n_term if failed else term - frozen
                ended = (frozen and term == 0) or (not frozen and not failed
                                                   and k >= steps) or bad
            if max_steps is not None and total >= max_steps and not frozen:
                stop = True
                break
            if ended:
                break
        if stop:
            break
        phys = fail_k if fail_k > 0 else k
        params = [w] + [a for a in (wa, wm) if a is not None]
        bad_w = bad or any(not np.all(np.isfinite(a)) or np.abs(a).max() > loop.DIVERGENCE_LIMIT
                           for a in params)
        success = bool(t_up > tr.success_time)
        successes += success
        records.append((len(records) + 1, t_up, ret, disc, phys * dt, phys, fail_k > 0,
                        success))
        if success and successes == cfg.stop.successes and crit is None:
            crit = len(records)
        diverged = diverged or bad_w
        stop = bad_w or crit is not None or len(records) >= cfg.stop.max_trials

    cols = list(zip(*records, strict=True)) if records else [()] * len(loop.TRIAL_COLUMNS)
    trials = {name: np.asarray(col) for name, col in zip(loop.TRIAL_COLUMNS, cols, strict=True)}
    out = {"value": w.copy()}
    if wa is not None:
        out["actor"] = wa.copy()
    if wm is not None:
        out["model"] = wm.copy()
    result = loop.RunResult(trials, crit, crit is not None, diverged, total, out)
    return result, (np.array(trajectory) if record else None)
