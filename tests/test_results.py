"""Results files: declared columns, atomic writes, deterministic npz, aggregation by hand."""

from __future__ import annotations

import io
import os
import time

import numpy as np
import pytest
import scipy.stats

from hjbrl import results
from hjbrl.core import loop


def test_trial_columns_match_the_core():
    assert results.TRIAL_COLUMNS == loop.TRIAL_COLUMNS
    assert results.TRIALS_COLUMNS[:2] == ("condition", "seed")


def test_csv_refuses_unknown_and_missing_columns():
    assert results.csv_text(("a", "b"), [{"a": 1, "b": 0.1}]) == "a,b\n1,0.1\n"
    with pytest.raises(ValueError, match=r"unknown \['c'\]"):
        results.csv_text(("a", "b"), [{"a": 1, "b": 2, "c": 3}])
    with pytest.raises(ValueError, match=r"missing \['b'\]"):
        results.csv_text(("a", "b"), [{"a": 1}])


@pytest.mark.parametrize(("value", "text"), [
    (None, ""), (True, "true"), (np.bool_(False), "false"), (np.int64(3), "3"),
    (0.1, "0.1"), (np.float64(1 / 3), "0.3333333333333333"), (np.float32(0.5), "0.5"),
    (float("inf"), "inf"), ("x", "x"),
])
def test_cells_are_shortest_round_trip(value, text):
    assert results.format_value(value) == text


def test_atomic_write_leaves_the_old_file_when_interrupted(tmp_path, monkeypatch):
    path = tmp_path / "a.csv"
    results.write_atomic(path, "old\n")

    def boom(fd):
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "fsync", boom)
    with pytest.raises(KeyboardInterrupt):
        results.write_atomic(path, "new and longer\n")
    monkeypatch.undo()
    assert path.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.csv"]  # no temp file left


def test_stale_temp_files_are_removed(tmp_path):
    (tmp_path / "runs").mkdir()
    (tmp_path / "runs" / ".trials.csv.abc.tmp").write_text("partial")
    (tmp_path / "keep.csv").write_text("x")
    results.remove_stale_temps(tmp_path)
    assert [p.name for p in tmp_path.rglob("*") if p.is_file()] == ["keep.csv"]


def test_npz_is_deterministic_and_loadable(tmp_path):
    params = {"value": np.arange(6.0).reshape(2, 3), "actor": np.ones((2, 1), np.float32)}
    first = results.npz_bytes(params)
    time.sleep(1.1)  # np.savez would stamp a new time here
    assert results.npz_bytes(params) == first
    with np.load(io.BytesIO(first)) as data:
        assert sorted(data.files) == ["actor", "value"]
        np.testing.assert_array_equal(data["value"], params["value"])
        assert data["actor"].dtype == np.float32
    nested = {"a": {"b": np.zeros(2)}, "c": np.ones(1)}
    assert results.unflatten_params(results.flatten_params(nested)).keys() == nested.keys()


def test_iqm_is_the_25_percent_trimmed_mean():
    assert results.iqm(np.array([1.0, 2.0, 3.0, 100.0])) == 2.5  # middle half: 2, 3
    assert results.iqm(np.array([5.0])) == 5.0
    rng = np.random.default_rng(0)
    for n in (2, 3, 7, 10, 13):
        x = rng.normal(size=n)
        assert results.iqm(x) == pytest.approx(scipy.stats.trim_mean(x, 0.25))


def test_summarize_by_hand():
    out = results.summarize([3, 5, None, 8], max_trials=20, samples=2000)
    # censored run counts as 20: values 3, 5, 8, 20
    assert out["n_runs"] == 4 and out["n_reached"] == 3 and out["n_censored"] == 1
    assert out["censored"] is True and out["max_trials"] == 20
    assert out["mean"] == 9.0
    assert out["median"] == 6.5
    assert out["iqm"] == 6.5  # trims 3 and 20
    for stat in ("mean", "median", "iqm"):
        assert 3 <= out[f"{stat}_lo"] <= out[stat] <= out[f"{stat}_hi"] <= 20


def test_bootstrap_is_seeded_and_degenerate_cases_are_exact():
    x = [4, 9, 12, 13, 30, 31, 50]
    assert results.bootstrap_ci(x, "median") == results.bootstrap_ci(x, "median")
    assert results.bootstrap_ci(x, "mean", seed=1) != results.bootstrap_ci(x, "mean")
    assert results.bootstrap_ci([7, 7, 7], "mean") == (7.0, 7.0)
    empty = results.summarize([], max_trials=10)
    assert empty["n_runs"] == 0 and empty["median"] is None and empty["censored"] is False
    one = results.summarize([4], max_trials=10)
    assert (one["median"], one["median_lo"], one["median_hi"]) == (4.0, 4.0, 4.0)


def test_bootstrap_ci_covers_the_mean_of_a_known_distribution():
    rng = np.random.default_rng(123)
    hits = 0
    for _ in range(60):
        x = rng.normal(10.0, 2.0, size=30)
        lo, hi = results.bootstrap_ci(x, "mean", samples=1000, seed=int(rng.integers(1 << 30)))
        hits += lo <= 10.0 <= hi
    assert 50 <= hits <= 60  # nominal 95% coverage, loosely


def _record(condition, seed, ttc):
    return results.RunRecord(condition=condition, seed=seed, status="done", trials=2,
                             trials_to_criterion=ttc, reached=ttc is not None, total_steps=10,
                             wall_s=0.5)


def _trials(n):
    return {"trial": np.arange(1, n + 1), "t_up": np.linspace(0, 1, n),
            "return": np.zeros(n), "discounted_return": np.zeros(n),
            "duration": np.ones(n), "steps": np.full(n, 50), "terminated": np.zeros(n, bool),
            "success": np.ones(n, bool)}


def test_combined_files_do_not_depend_on_the_order_runs_were_written(tmp_path):
    runs = [("b", 1, 2), ("a", 0, None), ("b", 0, 1), ("a", 1, 2)]
    for d, order in ((tmp_path / "x", runs), (tmp_path / "y", runs[::-1])):
        for condition, seed, ttc in order:
            results.write_run(d, _record(condition, seed, ttc), _trials(2), {"w": np.ones(3)})
        results.write_combined(d, ["b", "a"], {"a": 5, "b": 5})
    for name in ("trials.csv", "runs.csv", "summary.csv"):
        assert (tmp_path / "x" / name).read_bytes() == (tmp_path / "y" / name).read_bytes()
    lines = (tmp_path / "x" / "runs.csv").read_text().splitlines()
    assert lines[0] == ",".join(results.RUNS_COLUMNS)
    assert [line.split(",")[:2] for line in lines[1:]] == [["b", "0"], ["b", "1"], ["a", "0"],
                                                           ["a", "1"]]
    summary = results.read_csv(tmp_path / "x" / "summary.csv")
    assert [r["condition"] for r in summary] == ["b", "a"]
    assert summary[1]["n_censored"] == "1" and summary[1]["censored"] == "true"


def test_a_run_without_run_json_is_not_finished(tmp_path):
    results.write_run(tmp_path, _record("a", 0, 1), _trials(1), {"w": np.ones(1)})
    assert list(results.finished_runs(tmp_path, ["a"])) == [("a", 0)]
    (results.run_dir(tmp_path, "a", 0) / "run.json").unlink()
    assert results.finished_runs(tmp_path, ["a"]) == {}


def test_trials_csv_is_csv_text_of_the_trial_rows():
    rng = np.random.default_rng(0)
    n = 7
    trials = {"trial": np.arange(1, n + 1), "t_up": rng.random(n) * 20,
              "return": np.r_[rng.standard_normal(n - 2), np.nan, -0.0],
              "discounted_return": rng.standard_normal(n) * 1e-12,
              "duration": np.full(n, 20.0), "steps": rng.integers(0, 1000, n),
              "terminated": rng.random(n) < 0.5, "success": np.zeros(n, dtype=bool)}
    for condition in ("vg-exact", "a,b \"quoted\""):
        expected = results.csv_text(results.TRIALS_COLUMNS,
                                    results.trial_rows(condition, 3, trials))
        assert results.trials_csv(condition, 3, trials) == expected
    empty = {k: v[:0] for k, v in trials.items()}
    assert results.trials_csv("c", 0, empty) == ",".join(results.TRIALS_COLUMNS) + "\n"
    with pytest.raises(ValueError, match="lack columns"):
        results.trials_csv("c", 0, {"trial": [1]})
