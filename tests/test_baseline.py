"""The straightforward dense baseline (benchmarks/baseline.py) against the library.

With networks.tol -> 0 (the window is the whole grid) and the same seed, the baseline and
hjbrl.core.loop draw the same random numbers (x0, n0, then the trial's noise) and must give
the same trajectories, trial records and weights up to round-off (~1e-9)."""

from __future__ import annotations

import numpy as np
import pytest
from benchmarks import baseline

from hjbrl.core import config, loop, ngnet

DENSE = 1e-300  # networks.tol must be > 0; this small a tolerance gives the whole grid


def _cfg(name, method="value-gradient", gain="exact", duration=4.0, max_trials=2):
    d = config.paper_defaults(name)
    d["policy"] = {**d.get("policy", {}), "method": method, "gain": gain}
    d["networks"] = {"tol": DENSE}
    d["trial"] = {"duration": duration}
    d["stop"] = {"successes": 100, "max_trials": max_trials}
    return config.from_dict(d)


def _reference_trajectory(cfg, seed, steps):
    """x(t) after each of the first ``steps`` steps of the first trial, from loop._step."""
    su = loop.setup(cfg)
    x0, n0, buf = loop._start_trial(su, np.random.default_rng(seed))
    bt = loop._Batch(su, loop._init_params(su, 1), x0[None].copy())
    loop._reset(su, bt, np.arange(1), x0[None], n0[None], buf[None])
    xs = []
    for _ in range(steps):
        loop._step(su, bt)
        bt.k += 1
        xs.append(bt.x[0].copy())
    return np.array(xs), {k: v[0] for k, v in bt.params.items()}


def test_dense_basis_is_eq32():
    grid = ngnet.make_grid((7, 9), (-1, -2), (1, 2), (False, True), 1.2, 0.0)
    net = baseline.DenseNet(grid)
    rng = np.random.default_rng(0)
    for x in rng.uniform(-3, 3, (10, 2)):
        b, db = net.basis(x)
        f = ngnet.features(grid, x[None])
        np.testing.assert_allclose(b, ngnet.dense(grid, f)[0], atol=1e-15)
        for d in range(2):
            dense_db = np.zeros(grid.K)
            dense_db[f.idx[0]] = f.db[0, :, d]
            np.testing.assert_allclose(db[d], dense_db, atol=1e-14)


@pytest.mark.parametrize("name, steps", [("pendulum", 300), ("cartpole", 100)])
def test_baseline_trajectory_matches_library(name, steps):
    cfg = _cfg(name, duration=steps * 0.02, max_trials=1)
    seed = np.random.SeedSequence(4)
    xs_ref, w_ref = _reference_trajectory(cfg, seed, steps)
    res, xs = baseline.run(cfg, seed, max_steps=steps, record=True)
    n = min(len(xs), len(xs_ref))  # the trial may end earlier by a failure
    assert n > 50
    np.testing.assert_allclose(xs[:n], xs_ref[:n], rtol=0, atol=1e-9)
    if n == steps:
        np.testing.assert_allclose(res.params["value"], w_ref["value"], rtol=0,
                                   atol=1e-9 * np.abs(w_ref["value"]).max())


@pytest.mark.parametrize("name, method, gain", [
    ("pendulum", "value-gradient", "exact"),
    ("pendulum", "value-gradient", "learned"),
    ("pendulum", "actor-critic", "exact"),
    ("cartpole", "value-gradient", "exact"),
])
def test_baseline_runs_match_library(name, method, gain):
    cfg = _cfg(name, method, gain, duration=4.0 if name == "pendulum" else 2.0)
    seed = np.random.SeedSequence(9)
    ref = loop.run_batch(cfg, [seed], backend="numpy")[0]
    got, _ = baseline.run(cfg, seed)
    assert got.total_steps == ref.total_steps
    for col in loop.TRIAL_COLUMNS:
        np.testing.assert_allclose(got.trials[col], ref.trials[col], rtol=0, atol=1e-9)
    assert ref.params.keys() == got.params.keys()
    for k in ref.params:
        np.testing.assert_allclose(got.params[k], ref.params[k], rtol=0,
                                   atol=1e-9 * np.abs(ref.params[k]).max())


def test_baseline_rejects_other_methods():
    with pytest.raises(ValueError, match="baseline implements"):
        baseline.run(config.from_dict({"value": {"rule": "td0"}}), np.random.SeedSequence(0))


def test_bench_table_and_verdicts():
    """The benchmark's table and target verdicts from made-up measurements (no timing)."""
    from benchmarks import bench

    rows = [{"task": "pendulum", "method": "value-gradient", "gain": "exact",
             "baseline": 10_000.0, "numpy": 20_000.0, "fast": 600_000.0},
            {"task": "cartpole", "method": "value-gradient", "gain": "exact",
             "baseline": 1_000.0, "numpy": 2_000.0, "fast": 90_000.0}]
    scaling = [{"grid": "7x7x15x15", "K": 11025, "L": 3136, "fast_us": 8.0, "base_us": 900.0}]
    worker = {"rss_mb": 160.0, "import_s": 0.2, "first_call_s": 0.3}
    text = bench._table({"rows": rows, "scaling": scaling, "rss_mb": 170.0},
                        [("cart-pole", worker)])
    assert "pendulum fast/baseline >= 50x: 60x MET" in text
    assert "cart-pole >= 100,000 run-steps/s: 90,000 NOT MET" in text
    assert "160 MB MET" in text
    assert "11,025" in text and "3,136" in text


def test_bench_rejects_unknown_names():
    from hjbrl import bench

    with pytest.raises(ValueError, match="unknown task"):
        bench.main("acrobot", None)
    with pytest.raises(ValueError, match="unknown method"):
        bench.main(None, "q-learning")
