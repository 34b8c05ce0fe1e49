"""The claim-by-claim reproduction report, ``REPRODUCTION.md``.

Every spec lists the paper's claims (``claims:`` in ``experiments/*.yaml``), each with a
``test`` whose ``kind`` names one of the small pure functions below. A test measures
trials to criterion (runs that never reached the criterion count as censored at
``stop.max_trials``), bootstraps a 95% percentile interval by resampling runs within each
condition with a fixed seed, and judges the interval against what the claim says
(:data:`RULE`):

- ``ratio``: median(numerator) / median(denominator); holds if the CI is in [low, high].
- ``comparable``: median(conditions[0]) / median(conditions[1]); the same.
- ``range``: median(c) of every condition c; holds if each CI is in [low, high].
- ``order``: median(c[i+1]) - median(c[i]) of consecutive conditions; holds if every CI > 0.
- ``worse``: median(c) / median(r) of every (condition, reference) pair; every CI > 1.
- ``spread``: IQR(c) - IQR(r) of every (condition, reference) pair; every CI > 0.
- ``never``: runs of the conditions that reached the criterion; holds if none did (and at
  least one run of every reference did).
- ``robust``: in a tuning sweep, the fraction of each method prefix's conditions
  (settings x eta) in which most runs reached the criterion; holds if the CI of the first
  prefix's fraction minus the best other fraction is > 0.

Nothing here runs a learner: the report reads ``spec.yaml``, ``runs.csv`` and
``manifest.json`` of each results folder and links the plots ``hjbrl plot`` drew there.
"""

from __future__ import annotations

import itertools
import math
import os
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from hjbrl import results

REPORT_FILE = "REPRODUCTION.md"
PLOTS_DIR = "plots"  # where ``hjbrl plot`` writes: <results_dir>/plots/<name>.<ext>
ANIMATIONS = ("gif-pendulum", "gif-cartpole")  # plots written as .gif whatever the format

HOLDS, FAILS, INCONCLUSIVE = "holds", "does not hold", "inconclusive"
VERDICTS = (HOLDS, FAILS, INCONCLUSIVE)

RULE = (
    "Every claim is turned into numbers measured on *trials to criterion*: the trial at "
    "which a run reached its spec's criterion. A run that did not reach it within "
    "`stop.max_trials` trials is **censored**: it is only known to need more than "
    "`max_trials`. Each number therefore comes as the range it can take whatever the "
    "censored runs would have needed (computed with them at `max_trials` and at infinity; "
    "a single value when no run is censored), with a 95% percentile bootstrap interval "
    "that covers that range ({samples} resamples of the runs within each condition, seed "
    "{seed}; the lower end with censored runs at `max_trials`, the upper end with them at "
    "infinity). A comparison **holds** if the whole interval lies where the claim puts it, "
    "**does not hold** if the whole interval lies outside, and is **inconclusive** if the "
    "interval straddles the boundary or there are no runs to measure. A claim with several "
    "comparisons holds if every one holds and does not hold if any does not. *never* claims "
    "count runs instead: they hold if no run of the conditions reached the criterion (and, "
    "if a reference is named, at least one run of every reference did), do not hold if any "
    "run reached it, and are inconclusive if a reference never reached it either. "
    "Conclusions are relative to the budget tried (runs and max trials, given with every "
    "claim).")


class ReportError(ValueError):
    """A results folder or a claim cannot be read (bad input)."""


# ---------------------------------------------------------------------------------------
# trials to criterion of one condition
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Outcomes:
    """Trials to criterion of the runs of one condition; censored runs at ``max_trials``."""

    condition: str
    trials: np.ndarray  # (n,) float
    censored: np.ndarray  # (n,) bool: never reached the criterion
    max_trials: int
    seeds: tuple[int, ...] = ()
    diverged: np.ndarray | None = None  # (n,) bool: stopped by divergence (also censored)

    @property
    def n(self) -> int:
        return int(self.trials.size)

    @property
    def n_censored(self) -> int:
        return int(self.censored.sum())

    @property
    def n_reached(self) -> int:
        return self.n - self.n_censored

    @property
    def n_diverged(self) -> int:
        return 0 if self.diverged is None else int(self.diverged.sum())

    @property
    def median_is_bound(self) -> bool:
        """The median involves a censored run, so it is only a lower bound (censored runs
        sort last: the median is exact only if more than half of the runs reached)."""
        return self.n > 0 and self.n_reached <= self.n // 2

    @property
    def median(self) -> float:
        return float(np.median(self.trials)) if self.n else math.nan

    @property
    def iqr(self) -> float:
        return _iqr(self.trials[None])[0] if self.n else math.nan


def outcomes(condition: str, trials_to_criterion: Sequence[int | None], max_trials: int,
             seeds: Sequence[int] = (), diverged: Sequence[bool] | None = None) -> Outcomes:
    """Outcomes from per-run trials to criterion, ``None`` for a run that never reached it."""
    censored = np.array([t is None for t in trials_to_criterion], dtype=bool)
    x = np.array([max_trials if t is None else t for t in trials_to_criterion], dtype=float)
    div = None if diverged is None else np.asarray(diverged, dtype=bool)
    return Outcomes(condition, x, censored, int(max_trials), tuple(int(s) for s in seeds), div)


def read_spec(results_dir: Path) -> dict[str, Any]:
    """The resolved spec of a results folder, as a mapping."""
    return results.read_spec(results_dir, ReportError)


def read_outcomes(results_dir: Path) -> dict[str, Outcomes]:
    """Every condition of the spec (in spec order) with its finished runs from runs.csv."""
    results_dir = Path(results_dir)
    spec = read_spec(results_dir)
    path = results_dir / results.RUNS_FILE
    rows = results.read_csv(path) if path.is_file() else []
    out: dict[str, Outcomes] = {}
    for name, cfg in spec["conditions"].items():
        mine = [r for r in rows if r["condition"] == name]
        ttc = [int(r["trials_to_criterion"]) if r["reached"] == "true"
               and r["trials_to_criterion"] else None for r in mine]
        out[name] = outcomes(name, ttc, int(cfg["stop"]["max_trials"]),
                             [int(r["seed"]) for r in mine],
                             [r["diverged"] == "true" for r in mine])
    return out


# ---------------------------------------------------------------------------------------
# the bootstrap
# ---------------------------------------------------------------------------------------


def _iqr(x: np.ndarray) -> np.ndarray:
    q75, q25 = np.percentile(x, [75, 25], axis=-1)
    return q75 - q25


def _median(x: np.ndarray) -> np.ndarray:
    return np.median(x, axis=-1)


# A censored run needed *more* than max_trials trials, how many more is unknown. Every
# statistic is computed twice: with censored runs at max_trials (its smallest possible
# value) and with censored runs "at infinity", here distinct huge numbers (so that order
# statistics among censored runs stay apart); results beyond UNBOUNDED are infinite.
CENSORED_HIGH = 1e15
UNBOUNDED = 1e12


def extremes(o: Outcomes) -> tuple[np.ndarray, np.ndarray]:
    """The runs' trials to criterion with censored runs at max_trials, and at infinity."""
    high = o.trials.copy()
    k = np.flatnonzero(o.censored)
    high[k] = CENSORED_HIGH * (1.0 + np.arange(k.size))
    return o.trials, high


def _clean(x: float) -> float:
    if math.isnan(x):
        return x
    if x >= UNBOUNDED:
        return math.inf
    if x <= -UNBOUNDED:
        return -math.inf
    return 0.0 if abs(x) < 1.0 / UNBOUNDED else float(x)


def resample(groups: Sequence[np.ndarray], *, samples: int = results.BOOTSTRAP_SAMPLES,
             seed: int = results.BOOTSTRAP_SEED) -> list[np.ndarray]:
    """Bootstrap indices (samples, n_g) into each group, drawn within the group, group by
    group from one generator seeded with ``seed`` (the same sizes give the same draws)."""
    rng = np.random.default_rng(seed)
    return [rng.integers(0, len(g), size=(samples, len(g))) for g in groups]


def percentile_ci(boot: np.ndarray, level: float = results.CI_LEVEL) -> tuple[float, float]:
    """Percentile interval of bootstrap replicates (NaN replicates dropped)."""
    boot = np.asarray(boot, dtype=float)
    boot = boot[~np.isnan(boot)]
    if boot.size == 0:
        return (math.nan, math.nan)
    alpha = (1.0 - level) / 2.0
    lo, hi = np.quantile(boot, [alpha, 1.0 - alpha])
    return float(lo), float(hi)


@dataclass(frozen=True)
class Estimate:
    """A statistic of trials to criterion: its value, or with censored runs the range
    [value_lo, value_hi] it can take whatever they would have needed, and the 95% CI
    [lo, hi] that covers that range (lo: censored at max_trials, hi: at infinity)."""

    value_lo: float
    value_hi: float
    lo: float
    hi: float


def bootstrap(groups: Sequence[Outcomes], statistic: Callable[..., np.ndarray],
              signs: Sequence[int], *, samples: int = results.BOOTSTRAP_SAMPLES,
              seed: int = results.BOOTSTRAP_SEED) -> Estimate:
    """``statistic(*per-group arrays (samples, n_g))`` with a censoring-aware 95% CI.

    ``signs[g]`` is +1 if the statistic grows with the trials of group g and -1 if it
    falls (a ratio's denominator, a difference's subtrahend). The lower end takes the
    growing groups' censored runs at max_trials and the falling ones' at infinity, the
    upper end the reverse, both on the same resamples (runs drawn within each group).
    Without censored runs both ends are the ordinary percentile bootstrap."""
    ext = [extremes(g) for g in groups]
    lower = [e[0] if s > 0 else e[1] for e, s in zip(ext, signs, strict=True)]
    upper = [e[1] if s > 0 else e[0] for e, s in zip(ext, signs, strict=True)]
    idx = resample([g.trials for g in groups], samples=samples, seed=seed)
    with np.errstate(divide="ignore", invalid="ignore"):
        v_lo = float(np.asarray(statistic(*(d[None] for d in lower)))[0])
        v_hi = float(np.asarray(statistic(*(d[None] for d in upper)))[0])
        lo = percentile_ci(statistic(*(d[i] for d, i in zip(lower, idx, strict=True))))[0]
        hi = percentile_ci(statistic(*(d[i] for d, i in zip(upper, idx, strict=True))))[1]
    return Estimate(_clean(v_lo), _clean(v_hi), _clean(lo), _clean(hi))


# ---------------------------------------------------------------------------------------
# verdicts
# ---------------------------------------------------------------------------------------


def interval_verdict(lo: float, hi: float, low: float, high: float) -> str:
    """A claimed closed range [low, high]: holds if the CI [lo, hi] lies inside it, does
    not hold if the CI lies wholly outside, inconclusive if it straddles an end (or is NaN)."""
    if math.isnan(lo) or math.isnan(hi):
        return INCONCLUSIVE
    if low <= lo and hi <= high:
        return HOLDS
    if hi < low or lo > high:
        return FAILS
    return INCONCLUSIVE


def above_verdict(lo: float, hi: float, threshold: float) -> str:
    """A claimed strict inequality x > threshold: holds if the CI lies above it, does not
    hold if the CI lies below it, inconclusive if the CI contains it (or is NaN)."""
    if math.isnan(lo) or math.isnan(hi):
        return INCONCLUSIVE
    if lo > threshold:
        return HOLDS
    if hi < threshold:
        return FAILS
    return INCONCLUSIVE


def combine(verdicts: Sequence[str]) -> str:
    """All comparisons hold -> holds; any does not -> does not hold; else inconclusive."""
    if not verdicts:
        return INCONCLUSIVE
    if any(v == FAILS for v in verdicts):
        return FAILS
    if all(v == HOLDS for v in verdicts):
        return HOLDS
    return INCONCLUSIVE


@dataclass(frozen=True)
class Measure:
    """One measured comparison: ``what`` (a formula), its value (a range [value,
    value_hi] when censored runs leave it open), its 95% CI, the claimed target."""

    what: str
    value: float
    value_hi: float
    lo: float
    hi: float
    target: str
    verdict: str

    @property
    def exact(self) -> bool:
        """A count or another number without sampling error (no CI)."""
        return self.value == self.value_hi == self.lo == self.hi


def _measure(what: str, e: Estimate, target: str, verdict: str) -> Measure:
    return Measure(what, e.value_lo, e.value_hi, e.lo, e.hi, target, verdict)


@dataclass(frozen=True)
class Judgement:
    """The verdict on a claim, the comparisons behind it and the conditions measured."""

    verdict: str
    measures: tuple[Measure, ...] = ()
    groups: tuple[Outcomes, ...] = ()
    note: str = ""


def _listing(names: Sequence[str], limit: int = 4) -> str:
    shown = ", ".join(names[:limit])
    return shown + (f" and {len(names) - limit} more" if len(names) > limit else "")


def _unique(groups: Sequence[Outcomes]) -> tuple[Outcomes, ...]:
    seen: dict[str, Outcomes] = {}
    for g in groups:
        seen.setdefault(g.condition, g)
    return tuple(seen.values())


def _empty(groups: Sequence[Outcomes]) -> Judgement | None:
    missing = [g.condition for g in groups if g.n == 0]
    if missing:
        return Judgement(INCONCLUSIVE, (), tuple(g for g in groups if g.n),
                         f"not measured: no finished runs of {_listing(missing)}")
    return None


def _range_text(low: float, high: float) -> str:
    return f"in [{_num(low)}, {_num(high)}]"


# ---------------------------------------------------------------------------------------
# the claim kinds: small pure functions of Outcomes
# ---------------------------------------------------------------------------------------


def ratio_test(numerator: Outcomes, denominator: Outcomes, low: float, high: float, *,
               samples: int = results.BOOTSTRAP_SAMPLES,
               seed: int = results.BOOTSTRAP_SEED) -> Judgement:
    """median(numerator) / median(denominator) in [low, high]."""
    groups = (numerator, denominator)
    if (j := _empty(groups)) is not None:
        return j
    e = bootstrap(groups, lambda a, b: _median(a) / _median(b), (1, -1), samples=samples,
                  seed=seed)
    verdict = interval_verdict(e.lo, e.hi, low, high)
    m = _measure(f"median({numerator.condition}) / median({denominator.condition})", e,
                 _range_text(low, high), verdict)
    return Judgement(verdict, (m,), groups)


def comparable_test(a: Outcomes, b: Outcomes, low: float, high: float, **kw: Any) -> Judgement:
    """median(a) / median(b) in [low, high] (the same measurement as :func:`ratio_test`)."""
    return ratio_test(a, b, low, high, **kw)


def range_test(groups: Sequence[Outcomes], low: float, high: float, *,
               samples: int = results.BOOTSTRAP_SAMPLES,
               seed: int = results.BOOTSTRAP_SEED) -> Judgement:
    """median(c) in [low, high] for every condition c."""
    if (j := _empty(groups)) is not None:
        return j
    measures = []
    for g in groups:
        e = bootstrap((g,), _median, (1,), samples=samples, seed=seed)
        measures.append(_measure(f"median({g.condition})", e, _range_text(low, high),
                                 interval_verdict(e.lo, e.hi, low, high)))
    return Judgement(combine([m.verdict for m in measures]), tuple(measures), tuple(groups))


def order_test(groups: Sequence[Outcomes], *, samples: int = results.BOOTSTRAP_SAMPLES,
               seed: int = results.BOOTSTRAP_SEED) -> Judgement:
    """Medians strictly increasing along ``groups``: every consecutive difference
    median(c[i+1]) - median(c[i]) > 0, each with its own bootstrap CI."""
    if len(groups) < 2:
        raise ReportError("an order test needs at least two conditions")
    if (j := _empty(groups)) is not None:
        return j
    measures = []
    for a, b in itertools.pairwise(groups):
        e = bootstrap((a, b), lambda x, y: _median(y) - _median(x), (-1, 1),
                      samples=samples, seed=seed)
        measures.append(_measure(f"median({b.condition}) - median({a.condition})", e, "> 0",
                                 above_verdict(e.lo, e.hi, 0.0)))
    return Judgement(combine([m.verdict for m in measures]), tuple(measures), tuple(groups))


def pairs(conditions: Sequence[Outcomes], reference: Sequence[Outcomes]
          ) -> list[tuple[Outcomes, Outcomes]]:
    """(condition, reference) pairs: position by position when the lists are as long,
    one side broadcast when it has a single entry, every combination otherwise."""
    if len(conditions) == len(reference):
        return list(zip(conditions, reference, strict=True))
    if len(reference) == 1:
        return [(c, reference[0]) for c in conditions]
    if len(conditions) == 1:
        return [(conditions[0], r) for r in reference]
    return list(itertools.product(conditions, reference))


def worse_test(conditions: Sequence[Outcomes], reference: Sequence[Outcomes], *,
               samples: int = results.BOOTSTRAP_SAMPLES,
               seed: int = results.BOOTSTRAP_SEED) -> Judgement:
    """The conditions need more trials than the reference: median(c) / median(r) > 1 for
    every pair (:func:`pairs`)."""
    if not conditions or not reference:
        raise ReportError("a worse test needs conditions and a reference")
    groups = _unique((*conditions, *reference))
    if (j := _empty(groups)) is not None:
        return j
    measures = []
    for c, r in pairs(conditions, reference):
        e = bootstrap((c, r), lambda x, y: _median(x) / _median(y), (1, -1),
                      samples=samples, seed=seed)
        measures.append(_measure(f"median({c.condition}) / median({r.condition})", e, "> 1",
                                 above_verdict(e.lo, e.hi, 1.0)))
    return Judgement(combine([m.verdict for m in measures]), tuple(measures), groups)


def spread_test(conditions: Sequence[Outcomes], reference: Sequence[Outcomes], *,
                samples: int = results.BOOTSTRAP_SAMPLES,
                seed: int = results.BOOTSTRAP_SEED) -> Judgement:
    """The conditions are less consistent than the reference: IQR(c) - IQR(r) > 0 (in
    trials) for every pair (:func:`pairs`). The IQR grows with the censored runs' values
    (they sort last), so the censoring-aware bounds of :func:`bootstrap` apply."""
    if not conditions or not reference:
        raise ReportError("a spread test needs conditions and a reference")
    groups = _unique((*conditions, *reference))
    if (j := _empty(groups)) is not None:
        return j
    measures = []
    for c, r in pairs(conditions, reference):
        e = bootstrap((c, r), lambda x, y: _iqr(x) - _iqr(y), (1, -1), samples=samples,
                      seed=seed)
        measures.append(_measure(f"IQR({c.condition}) - IQR({r.condition})", e, "> 0",
                                 above_verdict(e.lo, e.hi, 0.0)))
    return Judgement(combine([m.verdict for m in measures]), tuple(measures), groups)


def _count(what: str, k: int, target: str, verdict: str) -> Measure:
    return Measure(what, k, k, k, k, target, verdict)


def never_test(conditions: Sequence[Outcomes], reference: Sequence[Outcomes] = ()
               ) -> Judgement:
    """No run of the conditions reached the criterion; every reference did in >= 1 run."""
    groups = _unique((*conditions, *reference))
    if (j := _empty(groups)) is not None:
        return j
    reached = sum(c.n_reached for c in conditions)
    runs = sum(c.n for c in conditions)
    measures = [_count("runs of " + ", ".join(c.condition for c in conditions)
                       + " that reached the criterion", reached, f"0 of {runs}",
                       HOLDS if reached == 0 else FAILS)]
    for r in reference:
        measures.append(_count(f"runs of {r.condition} that reached the criterion",
                               r.n_reached, f">= 1 of {r.n}",
                               HOLDS if r.n_reached >= 1 else INCONCLUSIVE))
    note = ""
    if reached == 0 and any(r.n_reached == 0 for r in reference):
        note = "the reference never reached the criterion either: the budget may be too low"
    return Judgement(combine([m.verdict for m in measures]), tuple(measures), groups, note)


def _majority(censored: np.ndarray) -> np.ndarray:
    """(..., n) censored flags -> (...,) at least half of the runs reached."""
    n = censored.shape[-1]
    return (n - censored.sum(axis=-1)) * 2 >= n


def reach_fraction(families: Mapping[str, Sequence[Outcomes]]) -> dict[str, float]:
    """Per family (method prefix): the fraction of its conditions (settings x eta) in
    which at least half of the runs reached the criterion (conditions without runs are
    left out)."""
    out = {}
    for k, v in families.items():
        ran = [g for g in v if g.n]
        out[k] = float(np.mean([_majority(g.censored) for g in ran])) if ran else math.nan
    return out


def robust_test(families: Mapping[str, Sequence[Outcomes]], *,
                samples: int = results.BOOTSTRAP_SAMPLES,
                seed: int = results.BOOTSTRAP_SEED) -> Judgement:
    """The first family (method prefix) reached the criterion in the largest fraction of
    its sweep's settings: frac(first) - max(frac(others)) > 0 (:func:`reach_fraction`),
    with runs resampled within each condition for the CI."""
    names = list(families)
    if len(names) < 2:
        raise ReportError("a robust test needs at least two method prefixes")
    ran = {k: [g for g in v if g.n] for k, v in families.items()}
    empty = [k for k, v in ran.items() if not v]
    if empty:
        return Judgement(INCONCLUSIVE, note=f"not measured: no finished runs of conditions "
                         f"starting with {', '.join(empty)}")
    flat = [g for k in names for g in ran[k]]
    idx = resample([g.censored for g in flat], samples=samples, seed=seed)
    boot: dict[str, np.ndarray] = {}
    i = 0
    for k in names:
        boot[k] = np.mean([_majority(g.censored[ix]) for g, ix in
                           zip(ran[k], idx[i:i + len(ran[k])], strict=True)], axis=0)
        i += len(ran[k])
    point = reach_fraction(ran)
    first, others = names[0], names[1:]
    diff = boot[first] - np.max([boot[k] for k in others], axis=0)
    value = point[first] - max(point[k] for k in others)
    lo, hi = percentile_ci(diff)
    verdict = above_verdict(lo, hi, 0.0)
    m = Measure(f"frac({first}) - max(frac({', '.join(others)}))", value, value, lo, hi,
                "> 0", verdict)
    parts = []
    for k in names:
        good = sum(bool(_majority(g.censored)) for g in ran[k])
        runs = sum(g.n for g in ran[k])
        reached = sum(g.n_reached for g in ran[k])
        parts.append(f"`{k}` {good} of {len(ran[k])} settings ({reached} of {runs} runs "
                     f"reached)")
    budget = sorted({g.max_trials for g in flat})
    return Judgement(verdict, (m,), (), "settings where at least half of the runs reached "
                     f"the criterion within {'/'.join(map(str, budget))} trials: "
                     + "; ".join(parts))


KINDS = ("ratio", "order", "never", "worse", "spread", "robust", "comparable", "range")


# ---------------------------------------------------------------------------------------
# claims of a spec
# ---------------------------------------------------------------------------------------


def _names(value: Any) -> list[str]:
    if value is None:
        return []
    return [str(value)] if isinstance(value, str) else [str(v) for v in value]


def _pick(table: Mapping[str, Outcomes], names: Sequence[str], where: str) -> list[Outcomes]:
    missing = [n for n in names if n not in table]
    if missing:
        raise ReportError(f"{where}: no condition {', '.join(map(repr, missing))}; "
                          f"conditions: {', '.join(table)}")
    return [table[n] for n in names]


def judge(claim: Mapping[str, Any], table: Mapping[str, Outcomes],
          sources: Mapping[str, Mapping[str, Outcomes]] | None = None, *,
          samples: int = results.BOOTSTRAP_SAMPLES, seed: int = results.BOOTSTRAP_SEED
          ) -> Judgement:
    """Judge one claim of a spec on the outcomes of its conditions. ``sources`` maps other
    experiments' names to their outcomes (a robust claim reads a tuning sweep)."""
    where = f"claim {claim.get('id', '?')}"
    test = claim.get("test") or {}
    kind = test.get("kind")
    kw = {"samples": samples, "seed": seed}
    conds = _names(test.get("conditions"))
    ref = _names(test.get("reference"))
    try:
        if kind == "ratio":
            num, den = _pick(table, [test["numerator"], test["denominator"]], where)
            return ratio_test(num, den, float(test["low"]), float(test["high"]), **kw)
        if kind == "comparable":
            a, b = _pick(table, conds, where)
            return comparable_test(a, b, float(test["low"]), float(test["high"]), **kw)
        if kind == "range":
            return range_test(_pick(table, conds, where), float(test["low"]),
                              float(test["high"]), **kw)
        if kind == "order":
            return order_test(_pick(table, conds, where), **kw)
        if kind == "worse":
            return worse_test(_pick(table, conds, where), _pick(table, ref, where), **kw)
        if kind == "spread":
            return spread_test(_pick(table, conds, where), _pick(table, ref, where), **kw)
        if kind == "never":
            return never_test(_pick(table, conds, where), _pick(table, ref, where))
        if kind == "robust":
            source = test.get("source")
            src = table if source is None else (sources or {}).get(source)
            if src is None:
                return Judgement(INCONCLUSIVE, note=f"not measured: no results of the tuning "
                                 f"sweep {source!r} (run `hjbrl run {source}`)")
            prefixes = _names(test.get("prefix"))
            families = {p: [o for name, o in src.items() if name == p
                            or name.startswith(p + "_")] for p in prefixes}
            return robust_test(families, **kw)
    except (KeyError, TypeError, ValueError) as exc:
        if isinstance(exc, ReportError):
            raise
        raise ReportError(f"{where}: malformed test {dict(test)!r}: {exc}") from None
    raise ReportError(f"{where}: unknown test kind {kind!r}; valid kinds: {', '.join(KINDS)}")


def describe_test(test: Mapping[str, Any]) -> str:
    """The test in words, for the report."""
    kind = test.get("kind")
    conds = ", ".join(f"`{c}`" for c in _names(test.get("conditions")))
    ref = ", ".join(f"`{c}`" for c in _names(test.get("reference")))
    if kind == "ratio":
        return (f"median(`{test['numerator']}`) / median(`{test['denominator']}`) in "
                f"[{_num(test['low'])}, {_num(test['high'])}]")
    if kind == "comparable":
        a, b = _names(test.get("conditions"))[:2]
        return (f"comparable: median(`{a}`) / median(`{b}`) in [{_num(test['low'])}, "
                f"{_num(test['high'])}]")
    if kind == "range":
        return f"median of {conds} in [{_num(test['low'])}, {_num(test['high'])}]"
    if kind == "order":
        return "medians increase strictly along " + " < ".join(
            f"`{c}`" for c in _names(test.get("conditions")))
    if kind == "worse":
        return f"{conds} need more trials than {ref} (ratio of medians > 1)"
    if kind == "spread":
        return f"{conds} spread wider than {ref} (difference of IQRs > 0)"
    if kind == "never":
        extra = f"; {ref} did" if ref else ""
        return f"no run of {conds} reached the criterion{extra}"
    if kind == "robust":
        p = _names(test.get("prefix"))
        return (f"in the tuning sweep `{test.get('source')}`, `{p[0]}` reaches the criterion "
                f"in the largest fraction of its settings (vs {', '.join(map(repr, p[1:]))})")
    return str(dict(test))


# ---------------------------------------------------------------------------------------
# the report
# ---------------------------------------------------------------------------------------


@dataclass
class Experiment:
    """One results folder: its spec, outcomes, provenance and judged claims."""

    path: Path
    spec: dict[str, Any]
    table: dict[str, Outcomes]
    manifest: dict[str, Any] | None
    judgements: list[tuple[dict[str, Any], Judgement]] = field(default_factory=list)

    @property
    def name(self) -> str:
        return str(self.spec.get("name", self.path.name))


def load_experiment(results_dir: Path) -> Experiment:
    results_dir = Path(results_dir)
    return Experiment(results_dir, read_spec(results_dir), read_outcomes(results_dir),
                      results.read_manifest(results_dir))


def assess(results_dirs: Sequence[Path], *, samples: int = results.BOOTSTRAP_SAMPLES,
           seed: int = results.BOOTSTRAP_SEED) -> list[Experiment]:
    """Read every folder and judge its spec's claims. A claim that reads another
    experiment (``test.source``) finds it among ``results_dirs`` by spec name, else as a
    sibling folder of that name."""
    exps = [load_experiment(d) for d in results_dirs]
    by_name = {e.name: e.table for e in exps}
    for e in exps:
        for claim in e.spec.get("claims") or []:
            source = (claim.get("test") or {}).get("source")
            sources = dict(by_name)
            if source and source not in sources:
                sibling = e.path.parent / str(source)
                if (sibling / results.SPEC_FILE).is_file():
                    sources[source] = read_outcomes(sibling)
            e.judgements.append((claim, judge(claim, e.table, sources, samples=samples,
                                              seed=seed)))
    return exps


def find_results(root: Path) -> list[Path]:
    """The results folders (with a ``spec.yaml``) directly inside ``root``, the paper's
    figures first in figure order (fig5, fig5-grids, fig6, ..., fig10), then the others."""
    def key(p: Path) -> tuple:
        parts = re.split(r"(\d+)", p.name)
        return (not p.name.startswith("fig"),
                [int(x) if x.isdigit() else x for x in parts])

    return sorted((p for p in Path(root).iterdir() if (p / results.SPEC_FILE).is_file()),
                  key=key)


def plot_path(results_dir: Path, name: str, fmt: str = "png") -> Path:
    """Where ``hjbrl plot`` writes the plot ``name`` of a results folder."""
    ext = "gif" if name in ANIMATIONS else fmt
    return Path(results_dir) / PLOTS_DIR / f"{name}.{ext}"


def _num(x: float | int | None, digits: int = 3) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    x = float(x)
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    if x == int(x) and abs(x) < 1e6:
        return str(int(x))
    return f"{x:.{digits}g}"


def _group_line(g: Outcomes) -> str:
    med = _num(g.median)
    if g.median_is_bound:
        med = f">= {med}"
    cens = (f", **{g.n_censored} censored** at {g.max_trials}" if g.n_censored
            else f", none censored (max {g.max_trials})")
    if g.n_diverged:
        cens += f" ({g.n_diverged} diverged)"
    return (f"`{g.condition}`: median {med} trials, IQR {_num(g.iqr)}, {g.n} runs, "
            f"{g.n_reached} reached{cens}")


def _verdict_md(v: str) -> str:
    return {HOLDS: "**holds**", FAILS: "**does not hold**",
            INCONCLUSIVE: "**inconclusive**"}[v]


def _provenance(e: Experiment) -> str:
    m = e.manifest or {}
    git = m.get("git") or {}
    commit = git.get("commit", "unknown")[:12] + (" (dirty)" if git.get("dirty") else "")
    ver = (m.get("versions") or {}).get("hjbrl", "?")
    runs = sum(g.n for g in e.table.values())
    seeds = sorted({s for g in e.table.values() for s in g.seeds})
    command = " ".join(m.get("command") or [])
    return (f"{runs} runs over {len(e.table)} conditions (seeds {_seeds(seeds)}; the spec "
            f"asks for {e.spec.get('seeds', '?')}), root seed {e.spec.get('root_seed', '?')}, "
            f"hjbrl {ver}, commit {commit}" + (f", command `{command}`" if command else ""))


def _seeds(seeds: Sequence[int]) -> str:
    if not seeds:
        return "none"
    if list(seeds) == list(range(seeds[0], seeds[-1] + 1)):
        return f"{seeds[0]}-{seeds[-1]}" if len(seeds) > 1 else str(seeds[0])
    return ", ".join(map(str, seeds))


def _budget(groups: Sequence[Outcomes]) -> str:
    n = sorted({g.n for g in groups})
    mt = sorted({g.max_trials for g in groups})
    return (f"{'/'.join(map(str, n))} runs per condition, at most "
            f"{'/'.join(map(str, mt))} trials each")


def render(exps: Sequence[Experiment], out_dir: Path, *, samples: int, seed: int) -> str:
    """The Markdown text of the report; image links are relative to ``out_dir``."""
    lines = ["# Reproduction of Doya (2000), claim by claim", "",
             "Kenji Doya (2000), *Reinforcement Learning in Continuous Time and Space*, "
             "Neural Computation 12, 219-245. Each claim below is quoted from the paper, "
             "measured on the runs in the results folders listed, and judged by the rule "
             "stated here. Written by `hjbrl report`; the numbers change only if the runs do.",
             "", "## How claims are judged", "", RULE.format(samples=samples, seed=seed), ""]
    table_rows: list[str] = []
    for e in exps:
        rel = _rel(e.path, out_dir)
        lines += [f"## {e.name}", "", str(e.spec.get("description", "")).strip(), "",
                  f"Results: `{rel}`; {_provenance(e)}.", ""]
        figs = [(n, plot_path(e.path, n)) for n in e.spec.get("plots") or []]
        drawn = [(n, p) for n, p in figs if p.is_file()]
        missing = [n for n, p in figs if not p.is_file()]
        for n, p in drawn:
            lines += [f"![{e.name}: {n}]({_rel(p, out_dir)})", ""]
        if missing:
            lines += [f"Not drawn yet: {', '.join(missing)} (`hjbrl plot {rel}`).", ""]
        if not e.judgements:
            lines += ["This spec states no claims of the paper.", ""]
        for claim, j in e.judgements:
            cid, fig = claim.get("id", "?"), claim.get("figure", "")
            lines += [f"### {cid} ({fig}): {j.verdict}", "",
                      f"> {str(claim.get('text', '')).strip()}", "",
                      f"*Test:* {describe_test(claim.get('test') or {})}.", ""]
            for m in j.measures:
                lines.append(f"- *Measured:* {m.what} = **{_value_text(m)}**{_ci_text(m)}; "
                             f"claimed {m.target}: {m.verdict}.")
            for g in j.groups:
                lines.append(f"- {_group_line(g)}.")
            if j.groups:
                lines.append(f"- *Tried:* {_budget(j.groups)}.")
            if any(g.n_censored for g in j.groups):
                lines.append("- Censored runs needed more than their max trials: the "
                             "measured ranges and intervals allow for any number.")
            if j.note:
                lines.append(f"- Note: {j.note}.")
            lines += ["", f"Verdict: {_verdict_md(j.verdict)}.", ""]
            summary = "; ".join(f"{m.what} = {_value_text(m)}" + (
                "" if m.exact else f" [{_num(m.lo)}, {_num(m.hi)}]")
                for m in j.measures) or j.note
            table_rows.append(f"| {cid} | {fig} | {e.name} | {summary.replace('|', '/')} | "
                              f"{j.verdict} |")
    lines += ["## Verdicts", ""]
    if table_rows:
        counts = {v: sum(r.endswith(f" {v} |") for r in table_rows) for v in VERDICTS}
        lines += [", ".join(f"{counts[v]} {v}" for v in VERDICTS) + f" of {len(table_rows)}"
                  " claims.", "", "| claim | figure | experiment | measured (95% CI) | "
                  "verdict |", "|---|---|---|---|---|", *table_rows, ""]
    else:
        lines += ["No claims in these results.", ""]
    return "\n".join(lines)


def _value_text(m: Measure) -> str:
    if m.value == m.value_hi:
        return _num(m.value)
    return f"{_num(m.value)} to {_num(m.value_hi)}"


def _ci_text(m: Measure) -> str:
    return "" if m.exact else f" (95% CI {_num(m.lo)} to {_num(m.hi)})"


def _rel(path: Path, start: Path) -> str:
    return Path(os.path.relpath(Path(path).resolve(), Path(start).resolve())).as_posix()


def write_report(results_dirs: Sequence[Path], out: Path, *,
                 samples: int = results.BOOTSTRAP_SAMPLES,
                 seed: int = results.BOOTSTRAP_SEED) -> Path:
    """Judge the claims of every results folder and write ``REPRODUCTION.md``.

    ``out`` is the report file (``*.md``) or a folder to write ``REPRODUCTION.md`` into.
    Returns the path written."""
    if not results_dirs:
        raise ReportError("no results folders given")
    out = Path(out)
    path = out if out.suffix.lower() == ".md" else out / REPORT_FILE
    exps = assess([Path(d) for d in results_dirs], samples=samples, seed=seed)
    results.write_atomic(path, render(exps, path.parent, samples=samples, seed=seed))
    return path

