"""Learning works (marked slow): the paper's pendulum swing-up and the learned gain model."""

import numpy as np
import pytest

from hjbrl.core import loop, ngnet
from hjbrl.core.config import from_dict
from hjbrl.core.integrate import rk4_step

pytestmark = pytest.mark.slow


def test_value_gradient_exact_gain_learns_the_swing_up():
    """Paper parameters (Fig. 2 caption): 10 successful trials within 300 trials for at
    least 4 of 5 seeds."""
    cfg = from_dict({"policy": {"method": "value-gradient", "gain": "exact"},
                     "stop": {"successes": 10, "max_trials": 300}})
    res = loop.run_batch(cfg, np.random.SeedSequence(12345).spawn(5))
    reached = [r.trials_to_criterion for r in res if r.reached]
    assert len(reached) >= 4, [r.trials_to_criterion for r in res]
    assert not any(r.diverged for r in res)


def test_model_eq36_recovers_the_pendulum_input_gain():
    """Eq. 36 on x_dot samples (uniform over the model's box) makes the gain of Eq. 37
    approach d omega_dot / du = 1/(m l^2) = 1 within 10% over at least 90% of the state box.

    With the paper's eta_M = 10 and 15x15x2 bases this takes ~1e5 samples (about 100 trials'
    worth); read off at u = 0 the two-centre sigmoid along u keeps a few per cent of bias.
    """
    cfg = from_dict({"policy": {"method": "value-gradient", "gain": "learned"}})
    su = loop.setup(cfg)
    task, grid, dt = su.task, su.model_grid, cfg.trial.dt
    rng = np.random.default_rng(0)
    w = np.zeros((1, grid.K, 2))
    low, high = np.array(grid.low), np.array(grid.high)
    for _ in range(100_000):
        xu = rng.uniform(low, high)[None]
        x, u = xu[:, :2], xu[:, 2:]
        x_dot = (rk4_step(task.f, x, u, dt) - x) / dt
        f = ngnet.features(grid, xu, deriv=False)
        err = x_dot - loop._local_out(w, f)
        ngnet.scatter_add(w, f, (dt * cfg.policy.eta_model) * f.b[:, :, None] * err[:, None, :])
    th, om = np.meshgrid(np.linspace(-np.pi, np.pi, 41), np.linspace(low[1], high[1], 41))
    xs = np.column_stack([th.ravel(), om.ravel()])
    G = loop._learned_gain(su, np.repeat(w, len(xs), 0), xs)[:, 1, 0]
    rel = np.abs(G - 1.0)
    assert np.mean(rel < 0.1) >= 0.9, np.quantile(rel, [0.1, 0.5, 0.9])


def test_advantage_update_eq27_learns_the_greedy_direction():
    """Eq. 27 with a fixed, trained V and random actions: the advantage function's greedy
    action agrees in sign with the value-gradient policy (Eq. 24) on most states."""
    from hjbrl.core import policies, values

    trained = loop.run_batch(from_dict({"stop": {"max_trials": 80}}),
                             [np.random.SeedSequence(3)])[0]
    cfg = from_dict({"policy": {"method": "advantage"}, "advantage": {"eta": 10.0,
                                                                       "eta_norm": 10.0}})
    su = loop.setup(cfg)
    task, dt, a = su.task, cfg.trial.dt, cfg.advantage
    wV = trained.params["value"][None]
    W = np.zeros((1, su.value_grid.K, su.u_grid.K))
    rng = np.random.default_rng(0)
    for _ in range(40_000):
        x = np.array([[rng.uniform(-np.pi, np.pi), rng.uniform(-6, 6)]])
        u = rng.uniform(-5, 5, (1, 1))
        fv = ngnet.features(su.value_grid, x, deriv=False)
        x1 = rk4_step(task.f, x, u, dt)
        r = task.reward(x, "cos") - policies.action_cost(u, cfg.policy.c, task.u_max)
        delta = values.td_error_euler(r, ngnet.value(wV, ngnet.features(su.value_grid, x1)),
                                      ngnet.value(wV, fv), dt, cfg.value.tau)
        h = np.einsum("blj,bl->bj", ngnet.gather(W, fv), fv.b)
        A_act = h @ su.actions_basis.T
        best = policies.greedy_index(A_act, su.actions)
        bu = ngnet.dense(su.u_grid, ngnet.features(su.u_grid, u, deriv=False))
        coef = dt * policies.advantage_rate((h * bu).sum(1), A_act[0, best], delta, bu,
                                            su.actions_basis[best], a.eta, a.eta_norm)
        ngnet.scatter_add(W, fv, fv.b[:, :, None] * coef[:, None, :])
    xs = np.column_stack([rng.uniform(-np.pi, np.pi, 500), rng.uniform(-6, 6, 500)])
    f = ngnet.features(su.value_grid, xs)
    _, dV = ngnet.value_grad(np.repeat(wV, 500, 0), f)
    h = np.einsum("blj,bl->bj", ngnet.gather(np.repeat(W, 500, 0), f), f.b)
    u_star = su.actions[policies.greedy_index(h @ su.actions_basis.T, su.actions), 0]
    assert np.mean(np.sign(u_star) == np.sign(dV[:, 1])) > 0.75
