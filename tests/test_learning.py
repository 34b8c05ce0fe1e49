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
