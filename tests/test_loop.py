"""The one trial loop: determinism, batch independence, Eq. 37, divergence, terminal rule."""

import functools

import numpy as np
import pytest

from hjbrl.core import loop, ngnet
from hjbrl.core.config import from_dict

# these tests pin the numpy reference; tests/test_fast.py checks the fast path against it
run_batch = functools.partial(loop.run_batch, backend="numpy")

SHORT = {"trial": {"duration": 2.0}, "stop": {"max_trials": 3}}
METHODS = [
    {"policy": {"method": "value-gradient", "gain": "exact"}},
    {"policy": {"method": "value-gradient", "gain": "learned"}},
    {"policy": {"method": "actor-critic"}},
    {"policy": {"method": "advantage"}},
    {"policy": {"method": "discrete-ac"}},
    {"value": {"rule": "residual-gradient", "euler_dt": 0.1}},
    {"value": {"rule": "td0"}},
    {"value": {"rule": "symmetric"}},
    {"task": {"name": "cartpole"}, "networks": {"value": {"n": [3, 3, 5, 5]}}},
]


def cfg_of(extra, base=SHORT):
    d = {k: dict(v) for k, v in base.items()}
    for k, v in extra.items():
        d.setdefault(k, {}).update(v)
    return from_dict(d)


def same(a: loop.RunResult, b: loop.RunResult) -> None:
    for k in loop.TRIAL_COLUMNS:
        np.testing.assert_array_equal(a.trials[k], b.trials[k])
    assert a.params.keys() == b.params.keys()
    for k in a.params:
        assert a.params[k].tobytes() == b.params[k].tobytes()
    assert (a.trials_to_criterion, a.total_steps, a.diverged) == \
        (b.trials_to_criterion, b.total_steps, b.diverged)


@pytest.mark.parametrize("extra", METHODS, ids=lambda e: str(e)[:60])
def test_batch_equals_single_runs_bit_for_bit(extra):
    cfg = cfg_of(extra)
    seeds = np.random.SeedSequence(7).spawn(3)
    batch = run_batch(cfg, seeds)
    for s, r in zip(seeds, batch, strict=True):
        same(run_batch(cfg, [s])[0], r)
    assert all(len(r.trials["trial"]) == 3 for r in batch)


def test_same_seed_same_output_and_different_seed_differs():
    cfg = cfg_of({})
    a = run_batch(cfg, [np.random.SeedSequence(3)])[0]
    b = run_batch(cfg, [np.random.SeedSequence(3)])[0]
    c = run_batch(cfg, [np.random.SeedSequence(4)])[0]
    same(a, b)
    assert a.params["value"].tobytes() != c.params["value"].tobytes()


def test_trial_columns_are_consistent():
    r = run_batch(cfg_of({}), [np.random.SeedSequence(0)])[0]
    t = r.trials
    assert list(t["trial"]) == [1, 2, 3]
    np.testing.assert_allclose(t["duration"], t["steps"] * 0.02)
    assert (t["t_up"] <= t["duration"] + 1e-12).all()
    assert r.total_steps == t["steps"].sum()
    assert not r.reached and r.trials_to_criterion is None


def test_learned_gain_eq37_finite_difference():
    """Eq. 37: the gain read off the model equals d f_hat(x, u)/du at u = 0."""
    su = loop.setup(cfg_of({"policy": {"method": "value-gradient", "gain": "learned"}}))
    rng = np.random.default_rng(0)
    w = rng.standard_normal((6, su.model_grid.K, 2))
    x = np.column_stack([rng.uniform(-3, 3, 6), rng.uniform(-6, 6, 6)])
    G = loop._learned_gain(su, w, x)

    def f_hat(u):
        f = ngnet.features(su.model_grid, np.column_stack([x, u]), deriv=False)
        return loop._local_out(w, f)

    h = 1e-5
    fd = (f_hat(np.full(6, h)) - f_hat(np.full(6, -h))) / (2 * h)
    np.testing.assert_allclose(G[:, :, 0], fd, rtol=1e-6, atol=1e-8)


def test_failure_ends_the_trial_early():
    """Over-rotation ends the trial before its duration; the terminal value of the
    boundary rule is -tau (1 - e^{-T/tau})."""
    cfg = cfg_of({"policy": {"method": "value-gradient", "c": 0.0},
                  "trial": {"x0": [0.0, 30.0], "duration": 5.0}})
    r = run_batch(cfg, [np.random.SeedSequence(0)])[0]
    assert r.trials["terminated"][0]
    assert r.trials["duration"][0] < 5.0
    su = loop.setup(cfg)
    np.testing.assert_allclose(su.V_term, -(1 - np.exp(-1.0)))


def test_divergence_is_marked_and_stops_the_run():
    cfg = cfg_of({"value": {"rule": "symmetric", "eta": 1e6}})
    r = run_batch(cfg, [np.random.SeedSequence(1), np.random.SeedSequence(2)])
    assert all(x.diverged for x in r)
    assert all(len(x.trials["trial"]) == 1 for x in r)


def test_stops_at_criterion():
    # success_time 0: every trial with any time up counts, so the criterion comes quickly
    cfg = cfg_of({"trial": {"success_time": 0.0, "x0": [0.0, 0.0]},
                  "stop": {"successes": 2, "max_trials": 10}})
    r = run_batch(cfg, [np.random.SeedSequence(0)])[0]
    assert r.reached and r.trials_to_criterion == 2 and len(r.trials["trial"]) == 2


def test_evaluate_and_rollout_greedy_from_upright():
    cfg = cfg_of({})
    r = run_batch(cfg, [np.random.SeedSequence(0)])[0]
    ev = loop.evaluate(cfg, r.params, np.array([[0.0, 0.0], [np.pi, 0.0]]))
    assert set(ev) == {"return", "discounted_return", "t_up", "success"}
    assert ev["t_up"].shape == (2,)
    ro = loop.rollout(cfg, r.params, np.array([np.pi, 0.0]), duration=1.0)
    assert ro["x"].shape == (51, 2) and ro["u"].shape == (50, 1)
    np.testing.assert_allclose(ro["x"][0], [np.pi, 0.0])


def test_bad_combinations_raise():
    with pytest.raises(ValueError, match="reward"):
        loop.setup(cfg_of({"task": {"reward": "nope"}}))
    with pytest.raises(ValueError, match="x0"):
        loop.setup(cfg_of({"trial": {"x0": [0.0]}}))


def test_frozen_and_boundary_terminal_rules_account_the_same_penalty():
    """Both readings of 'terminated with a reward r(t) = -1 for one second' give the trial
    the same return (-1 x 1 s after the failure) and the same duration; the discounted
    return differs only by the Riemann sum of the frozen period (O(dt))."""
    base = {"policy": {"method": "value-gradient", "c": 0.0},
            "trial": {"x0": [0.0, 30.0], "duration": 5.0}, "stop": {"max_trials": 1}}
    out = {}
    for mode in ("frozen", "boundary"):
        cfg = cfg_of({**base, "trial": {**base["trial"], "terminal": mode}})
        out[mode] = run_batch(cfg, [np.random.SeedSequence(0)])[0].trials
    f, b = out["frozen"], out["boundary"]
    assert f["terminated"][0] and b["terminated"][0]
    assert f["steps"][0] == b["steps"][0] and f["duration"][0] == b["duration"][0]
    np.testing.assert_allclose(f["return"], b["return"], rtol=1e-9)
    np.testing.assert_allclose(f["discounted_return"], b["discounted_return"], rtol=2e-2)


def test_frozen_terminal_period_pulls_the_failure_value_down():
    """With the frozen rule the failure state's value is learned towards -tau (r = -1 with
    the state still); the boundary rule's target is -tau (1 - e^{-T/tau})."""
    base = {"policy": {"method": "value-gradient", "c": 0.0},
            "trial": {"x0": [0.0, 30.0], "duration": 5.0}, "stop": {"max_trials": 1}}
    vals = {}
    for mode in ("frozen", "boundary"):
        cfg = cfg_of({**base, "trial": {**base["trial"], "terminal": mode}})
        su = loop.setup(cfg)
        r = run_batch(cfg, [np.random.SeedSequence(0)])[0]
        ro = loop.rollout(cfg, r.params, np.array([0.0, 30.0]), duration=5.0)
        vals[mode] = ngnet.value(r.params["value"][None], ngnet.features(su.value_grid,
                                                                         ro["x"][-1:]))[0]
    assert vals["frozen"] < vals["boundary"] < 0
