"""The reproduction report: claim kinds on hand-made trials to criterion (with censored
runs), the censoring-aware bootstrap, and REPRODUCTION.md from a hand-written results
folder."""

import math
from pathlib import Path

import numpy as np
import pytest

from hjbrl import report, results
from hjbrl import spec as spec_mod
from hjbrl.report import FAILS, HOLDS, INCONCLUSIVE, outcomes

FAST = {"samples": 2000, "seed": 0}


def o(name, ttc, max_trials=100):
    return outcomes(name, ttc, max_trials)


# --- outcomes and the bootstrap --------------------------------------------------------


def test_outcomes_count_censored_runs_at_max_trials():
    g = o("a", [10, None, 30, None], max_trials=50)
    np.testing.assert_array_equal(g.trials, [10, 50, 30, 50])
    np.testing.assert_array_equal(g.censored, [False, True, False, True])
    assert (g.n, g.n_reached, g.n_censored) == (4, 2, 2)
    assert g.median == 40.0  # (30 + 50) / 2
    assert g.median_is_bound  # the upper middle run is censored
    assert not o("b", [10, 20, None]).median_is_bound  # median 20, exact
    assert o("c", [10, None]).median_is_bound


def test_extremes_put_censored_runs_at_max_trials_and_at_infinity():
    low, high = report.extremes(o("a", [5, None, None], max_trials=9))
    np.testing.assert_array_equal(low, [5, 9, 9])
    assert high[0] == 5 and high[1] > report.UNBOUNDED and high[2] > high[1]


def test_single_group_median_ci_is_the_results_bootstrap_and_deterministic():
    g = o("a", [12, 15, 9, 30, 22, 18, 11])
    e = report.bootstrap((g,), report._median, (1,))
    assert e.value_lo == e.value_hi == 15.0
    assert (e.lo, e.hi) == results.bootstrap_ci(g.trials, "median")  # same seed, same draws
    assert report.bootstrap((g,), report._median, (1,)) == e
    a, b = report.resample([g.trials, g.trials[:3]], samples=50, seed=3)
    assert a.shape == (50, 7) and b.shape == (50, 3)
    again = report.resample([g.trials, g.trials[:3]], samples=50, seed=3)
    assert all(np.array_equal(x, y) for x, y in zip((a, b), again, strict=True))
    assert not np.array_equal(report.resample([g.trials], samples=50, seed=4)[0], a)


def test_bootstrap_ci_of_a_ratio_covers_the_observed_range():
    num, den = o("n", [50, 60, 70]), o("d", [10, 12, 14])
    e = report.bootstrap((num, den), lambda a, b: report._median(a) / report._median(b),
                         (1, -1), **FAST)
    assert e.value_lo == e.value_hi == 5.0
    assert 50 / 14 <= e.lo <= 5.0 <= e.hi <= 70 / 10


def test_censored_numerator_leaves_the_ratio_open_above():
    num, den = o("n", [None, None, None], max_trials=100), o("d", [10, 12, 14])
    e = report.bootstrap((num, den), lambda a, b: report._median(a) / report._median(b),
                         (1, -1), **FAST)
    assert e.value_lo == pytest.approx(100 / 12) and e.value_hi == math.inf
    assert e.lo >= 100 / 14 and e.hi == math.inf


# --- verdict rules ---------------------------------------------------------------------


def test_interval_and_above_verdicts():
    assert report.interval_verdict(3.0, 7.0, 2.5, 10.0) == HOLDS
    assert report.interval_verdict(2.5, 10.0, 2.5, 10.0) == HOLDS  # closed range
    assert report.interval_verdict(1.0, 2.0, 2.5, 10.0) == FAILS
    assert report.interval_verdict(11.0, math.inf, 2.5, 10.0) == FAILS
    assert report.interval_verdict(2.0, 3.0, 2.5, 10.0) == INCONCLUSIVE
    assert report.interval_verdict(0.0, math.inf, 2.5, 10.0) == INCONCLUSIVE
    assert report.interval_verdict(math.nan, 1.0, 0.0, 2.0) == INCONCLUSIVE
    assert report.above_verdict(0.1, 5.0, 0.0) == HOLDS
    assert report.above_verdict(-3.0, -0.1, 0.0) == FAILS
    assert report.above_verdict(0.0, 0.0, 0.0) == INCONCLUSIVE  # equal: not > 0
    assert report.above_verdict(-math.inf, math.inf, 1.0) == INCONCLUSIVE


def test_combine():
    assert report.combine([HOLDS, HOLDS]) == HOLDS
    assert report.combine([HOLDS, INCONCLUSIVE]) == INCONCLUSIVE
    assert report.combine([HOLDS, FAILS, INCONCLUSIVE]) == FAILS
    assert report.combine([]) == INCONCLUSIVE


# --- the claim kinds -------------------------------------------------------------------


def test_ratio_test():
    num, den = o("discrete", [50, 60, 70]), o("ac", [10, 12, 14])
    j = report.ratio_test(num, den, 2.5, 10.0, **FAST)
    assert j.verdict == HOLDS and j.measures[0].value == 5.0
    assert report.ratio_test(num, den, 1.0, 2.0, **FAST).verdict == FAILS
    assert report.ratio_test(num, den, 5.5, 20.0, **FAST).verdict == INCONCLUSIVE


def test_ratio_test_with_censored_runs():
    num, den = o("discrete", [None, None, None], max_trials=100), o("ac", [10, 12, 14])
    # the ratio is at least 100/14 = 7.1 however long the censored runs would have taken
    assert report.ratio_test(num, den, 2.5, 10.0, **FAST).verdict == INCONCLUSIVE
    assert report.ratio_test(num, den, 1.0, 5.0, **FAST).verdict == FAILS
    both = report.ratio_test(o("a", [None] * 3), o("b", [None] * 3), 0.5, 2.0, **FAST)
    assert both.verdict == INCONCLUSIVE  # nothing is known about a ratio of two censored
    m = both.measures[0]
    assert (m.value, m.value_hi, m.lo, m.hi) == (0.0, math.inf, 0.0, math.inf)


def test_comparable_and_range_tests():
    a, b = o("exact", [100, 110, 120]), o("learned", [105, 115, 125])
    assert report.comparable_test(a, b, 0.5, 2.0, **FAST).verdict == HOLDS
    assert report.comparable_test(a, o("slow", [500, 520, 540]), 0.5, 2.0,
                                  **FAST).verdict == FAILS
    assert report.range_test([a], 100, 1000, **FAST).verdict == HOLDS
    assert report.range_test([a], 200, 1000, **FAST).verdict == FAILS
    assert report.range_test([a, o("c", [None] * 3)], 100, 1000, **FAST).verdict == \
        INCONCLUSIVE  # the censored one's median is >= 100, maybe above 1000


def test_order_test():
    fast, mid, slow = o("vg", [10, 11, 12]), o("vgl", [20, 21, 22]), o("ac", [40, 41, 42])
    j = report.order_test([fast, mid, slow], **FAST)
    assert j.verdict == HOLDS
    assert [m.value for m in j.measures] == [10.0, 20.0]
    assert report.order_test([slow, mid, fast], **FAST).verdict == FAILS
    assert report.order_test([fast, o("same", [10, 11, 12])], **FAST).verdict == INCONCLUSIVE
    # censored at 30 means "more than 30", which is more than 21: the order still holds
    assert report.order_test([fast, mid, o("ac", [None] * 3, 30)], **FAST).verdict == HOLDS
    with pytest.raises(report.ReportError):
        report.order_test([fast], **FAST)


def test_pairs():
    a, b, c, d = (o(n, [1]) for n in "abcd")
    names = lambda ps: [(x.condition, y.condition) for x, y in ps]  # noqa: E731
    assert names(report.pairs([a, b], [c, d])) == [("a", "c"), ("b", "d")]
    assert names(report.pairs([a, b], [c])) == [("a", "c"), ("b", "c")]
    assert names(report.pairs([a], [c, d])) == [("a", "c"), ("a", "d")]
    assert len(report.pairs([a, b], [a, b, c])) == 6


def test_worse_test():
    slow, fast = o("dt=1.0", [None, 90, None]), o("dt=0.1", [20, 25, 30])
    j = report.worse_test([slow], [fast], **FAST)
    assert j.verdict == HOLDS  # at least 90/30 = 3 times more trials
    assert j.measures[0].value == pytest.approx(100 / 25) and j.measures[0].value_hi == math.inf
    assert report.worse_test([fast], [slow], **FAST).verdict == FAILS
    j2 = report.worse_test([slow, o("td0 1.0", [50, 55, 60])],
                           [fast, o("td0 0.1", [50, 54, 58])], **FAST)
    assert len(j2.measures) == 2 and j2.verdict == INCONCLUSIVE  # the second pair ties
    assert [g.condition for g in j2.groups] == ["dt=1.0", "td0 1.0", "dt=0.1", "td0 0.1"]


def test_spread_test():
    wide = o("c=0", [10, 30, 50, 70, 90, 110, 130, 150], max_trials=500)
    narrow = o("c=0.1", [48, 49, 50, 51, 52, 53, 54, 55], max_trials=500)
    j = report.spread_test([wide], [narrow], **FAST)
    assert j.measures[0].value == pytest.approx(70.0 - 3.5)  # IQR 70, IQR 3.5
    assert j.verdict == HOLDS
    assert report.spread_test([narrow], [wide], **FAST).verdict == FAILS
    # half censored: the upper quartile is unknown, so the spread could be anything larger
    cens = o("c=0 short", [10, 12, None, None], max_trials=14)
    assert report.spread_test([cens], [narrow], **FAST).measures[0].hi == math.inf


def test_never_test():
    never = [o("15x15", [None, None]), o("20x20", [None, None])]
    works = o("30x30", [None, 80])
    j = report.never_test(never, [works])
    assert j.verdict == HOLDS
    assert [m.value for m in j.measures] == [0, 1]
    assert report.never_test([o("25x25", [None, 70])], [works]).verdict == FAILS
    j = report.never_test(never, [o("30x30", [None, None])])
    assert j.verdict == INCONCLUSIVE and "budget" in j.note
    assert report.never_test(never).verdict == HOLDS


def test_robust_test_fractions_of_settings():
    def family(pattern):  # per condition: True = every run reached, False = none did
        return [o(f"s{i}", [10, 12, 14] if ok else [None] * 3) for i, ok in enumerate(pattern)]

    fams = {"eligibility": family([1, 1, 1, 0]), "residual-gradient": family([1, 0, 0, 0]),
            "td0": family([1, 1, 0, 0])}
    assert report.reach_fraction(fams) == {"eligibility": 0.75, "residual-gradient": 0.25,
                                           "td0": 0.5}
    j = report.robust_test(fams, **FAST)
    assert j.verdict == HOLDS and j.measures[0].value == 0.25
    assert "3 of 4 settings" in j.note
    tie = dict(fams, td0=family([1, 1, 1, 0]))
    assert report.robust_test(tie, **FAST).verdict == INCONCLUSIVE
    assert report.robust_test(dict(fams, td0=family([1, 1, 1, 1])), **FAST).verdict == FAILS
    assert report.robust_test(dict(fams, td0=[]), **FAST).verdict == INCONCLUSIVE


def test_a_condition_without_runs_is_inconclusive():
    j = report.ratio_test(o("a", []), o("b", [1, 2]), 1, 2, **FAST)
    assert j.verdict == INCONCLUSIVE and "no finished runs of a" in j.note


# --- claims of a spec ------------------------------------------------------------------


def test_judge_dispatches_on_the_kind_and_names_bad_claims():
    table = {"ac": o("ac", [50, 60, 70]), "vg": o("vg", [10, 12, 14])}
    claim = {"id": "x", "test": {"kind": "ratio", "numerator": "ac", "denominator": "vg",
                                 "low": 1.5, "high": 10}}
    assert report.judge(claim, table, **FAST).verdict == HOLDS
    order = {"id": "y", "test": {"kind": "order", "conditions": ["vg", "ac"]}}
    assert report.judge(order, table, **FAST).verdict == HOLDS
    with pytest.raises(report.ReportError, match="no condition 'nope'"):
        report.judge({"id": "z", "test": {"kind": "never", "conditions": ["nope"]}}, table)
    with pytest.raises(report.ReportError, match="unknown test kind"):
        report.judge({"id": "z", "test": {"kind": "better"}}, table)
    with pytest.raises(report.ReportError, match="malformed"):
        report.judge({"id": "z", "test": {"kind": "ratio", "numerator": "ac"}}, table)
    robust = {"id": "r", "test": {"kind": "robust", "source": "fig6-eta",
                                  "prefix": ["a", "b"]}}
    j = report.judge(robust, table, {}, **FAST)
    assert j.verdict == INCONCLUSIVE and "fig6-eta" in j.note
    for kind in report.KINDS:
        assert report.describe_test({"kind": kind, "numerator": "a", "denominator": "b",
                                     "conditions": ["a", "b"], "reference": ["c"],
                                     "low": 1, "high": 2, "source": "s",
                                     "prefix": ["a", "b"]})


# --- the report from a results folder --------------------------------------------------

SPEC = """
version: 1
name: mini
description: A hand-made results folder.
seeds: 3
root_seed: 1
defaults:
  task: {name: pendulum}
  stop: {successes: 10, max_trials: 100}
conditions:
  discrete-ac: {policy: {method: discrete-ac}}
  actor-critic: {policy: {method: actor-critic}}
  vg-exact: {policy: {method: value-gradient, gain: exact}}
plots: [fig5, fig4]
claims:
  - id: five-times
    figure: Fig. 5
    text: "The discrete actor-critic took about five times more trials."
    test: {kind: ratio, numerator: discrete-ac, denominator: actor-critic, low: 2.5, high: 10}
  - id: ac-slowest
    figure: Fig. 5
    text: "The actor-critic was the slowest."
    test: {kind: order, conditions: [vg-exact, actor-critic]}
"""


def write_results(root: Path, ttc: dict[str, list[int | None]]) -> Path:
    spec = spec_mod.loads(SPEC, "mini.yaml")
    exp = root / spec.name
    exp.mkdir(parents=True)
    (exp / results.SPEC_FILE).write_text(spec.resolved_yaml(), encoding="utf-8")
    rows = []
    for cond, values in ttc.items():
        for seed, t in enumerate(values):
            rows.append({"condition": cond, "seed": seed, "trials": t or 100,
                         "trials_to_criterion": t, "reached": t is not None,
                         "diverged": False, "total_steps": 1, "wall_s": 0.0})
    (exp / results.RUNS_FILE).write_text(results.csv_text(results.RUNS_COLUMNS, rows),
                                         encoding="utf-8")
    return exp


def test_read_outcomes_from_runs_csv(tmp_path):
    exp = write_results(tmp_path, {"discrete-ac": [None, 90, None], "actor-critic": [20]})
    table = report.read_outcomes(exp)
    assert list(table) == ["discrete-ac", "actor-critic", "vg-exact"]
    np.testing.assert_array_equal(table["discrete-ac"].trials, [100, 90, 100])
    assert table["discrete-ac"].n_censored == 2 and table["vg-exact"].n == 0
    assert table["discrete-ac"].seeds == (0, 1, 2)


def test_write_report(tmp_path):
    exp = write_results(tmp_path / "results", {"discrete-ac": [None, None, 95],
                                               "actor-critic": [20, 25, 30],
                                               "vg-exact": [40, 45, 50]})
    plot = report.plot_path(exp, "fig5")
    plot.parent.mkdir()
    plot.write_bytes(b"png")
    out = report.write_report([exp], tmp_path, samples=1000)
    assert out == tmp_path / report.REPORT_FILE
    text = out.read_text(encoding="utf-8")
    assert "## How claims are judged" in text and "seed 0" in text
    assert "> The discrete actor-critic took about five times more trials." in text
    assert "![mini: fig5](results/mini/plots/fig5.png)" in text  # relative to the report
    assert "Not drawn yet: fig4" in text
    assert "**2 censored** at 100" in text
    # discrete/ac >= 95/25 = 3.8 (lower end: 95/30 ~ 3.2) but open above: inconclusive
    assert "### five-times (Fig. 5): inconclusive" in text
    # the actor-critic was faster here than the value gradient: reported as not holding
    assert "### ac-slowest (Fig. 5): does not hold" in text
    assert "| ac-slowest | Fig. 5 | mini | median(actor-critic) - median(vg-exact) = -20" in text
    assert "0 holds, 1 does not hold, 1 inconclusive of 2 claims." in text
    again = report.write_report([exp], tmp_path / "other.md", samples=1000)
    assert again.name == "other.md"
    assert again.read_text(encoding="utf-8") == text  # deterministic, fixed seed


def test_write_report_needs_results(tmp_path):
    with pytest.raises(report.ReportError):
        report.write_report([], tmp_path)
    with pytest.raises(report.ReportError, match="not an hjbrl results folder"):
        report.write_report([tmp_path], tmp_path)


def test_find_results_orders_the_paper_figures_first(tmp_path):
    for name in ("advantage", "fig10", "fig5-grids", "fig5", "fig7a", "fig6-eta", "notes"):
        (tmp_path / name).mkdir()
        if name != "notes":
            (tmp_path / name / results.SPEC_FILE).write_text("{}", encoding="utf-8")
    assert [p.name for p in report.find_results(tmp_path)] == [
        "fig5", "fig5-grids", "fig6-eta", "fig7a", "fig10", "advantage"]
