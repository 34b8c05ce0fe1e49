"""Plots of a results folder: a registry name -> function; every function reads only result
files (spec.yaml, trials.csv, runs.csv, summary.csv) and never runs a learner.

Add a figure plot with ``@register("fig5")`` on a function ``(exp_dir, fmt) -> [paths]``;
a spec asks for it by name in its ``plots:`` list. matplotlib is imported only when a plot
is drawn, and only its object-oriented API (no pyplot state).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from hjbrl import results

PlotFn = Callable[[Path, str], list[Path]]
PLOTS: dict[str, PlotFn] = {}
DEFAULT_PLOTS = ("learning-curves", "trials-to-criterion")
FORMATS = ("png", "svg", "pdf")


class PlotError(Exception):
    """A results folder cannot be plotted (bad input: exit code 2)."""


def register(name: str) -> Callable[[PlotFn], PlotFn]:
    def deco(fn: PlotFn) -> PlotFn:
        PLOTS[name] = fn
        return fn

    return deco


def registry() -> dict[str, PlotFn]:
    """:data:`PLOTS` plus the paper's figures of :mod:`hjbrl.figures` when it is there
    (its ``FIGURES`` entries are ``fn(results_dir, out_dir, fmt)``; they draw into
    ``plots/`` here). Names in :data:`PLOTS` win."""
    out = dict(PLOTS)
    figures = _figures_module()
    for name, fn in getattr(figures, "FIGURES", {}).items():
        out.setdefault(name, lambda d, fmt, fn=fn: fn(Path(d), Path(d) / "plots", fmt))
    return out


def _figures_module() -> Any:
    try:
        from hjbrl import figures
    except ImportError:
        return None
    return figures


def read_spec(exp_dir: Path) -> dict[str, Any]:
    return results.read_spec(exp_dir, PlotError)


def requested(exp_dir: Path) -> tuple[list[str], list[str]]:
    """The plots the spec asks for (its ``plots:`` list, else :data:`DEFAULT_PLOTS`), split
    into (registered, unknown) names; a figure spec may name plots not written yet."""
    spec = read_spec(exp_dir)
    names = list(spec.get("plots") or DEFAULT_PLOTS)
    known = registry()
    return [n for n in names if n in known], [n for n in names if n not in known]


def plot(exp_dir: Path, names: Sequence[str] | None = None, fmt: str = "png") -> list[Path]:
    """Draw ``names`` (default: :func:`requested`) into ``exp_dir/plots/``."""
    if fmt not in FORMATS:
        raise PlotError(f"--format: unknown {fmt!r}; choose one of {', '.join(FORMATS)}")
    exp_dir = Path(exp_dir)
    names = requested(exp_dir)[0] if names is None else list(names)
    known = registry()
    unknown = [n for n in names if n not in known]
    if unknown:
        raise PlotError(f"unknown plot {unknown[0]!r}; registered plots: {', '.join(known)}")
    for f in (results.TRIALS_FILE, results.RUNS_FILE, results.SUMMARY_FILE):
        if not (exp_dir / f).is_file():
            raise PlotError(f"{exp_dir}: no {f}; run the spec first")
    figure_error = getattr(_figures_module(), "FigureError", ())
    out: list[Path] = []
    for name in names:
        try:
            out.extend(known[name](exp_dir, fmt))
        except figure_error as exc:  # e.g. the figure needs a condition these lack
            raise PlotError(f"{exp_dir}: plot {name!r}: {exc}") from None
    return out


def _save(fig: Any, exp_dir: Path, name: str, fmt: str) -> Path:
    path = Path(exp_dir) / "plots" / f"{name}.{fmt}"
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    metadata = {"Software": None} if fmt in ("png", "pdf") else {"Date": None}
    fig.savefig(tmp, format=fmt, dpi=150, bbox_inches="tight", metadata=metadata)
    tmp.replace(path)
    return path


def _figure(width: float, height: float) -> Any:
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), layout="constrained")


@register("learning-curves")
def learning_curves(exp_dir: Path, fmt: str = "png") -> list[Path]:
    """t_up per trial per condition: every seed a thin line, the median bold (over the runs
    still learning at that trial, drawn while at least half of them are)."""
    import pandas as pd

    exp_dir = Path(exp_dir)
    spec = read_spec(exp_dir)
    trials = pd.read_csv(exp_dir / results.TRIALS_FILE)
    conditions = list(spec["conditions"])
    ncols = min(4, max(1, len(conditions)))
    nrows = math.ceil(len(conditions) / ncols)
    fig = _figure(3.2 * ncols, 2.6 * nrows)
    axes = fig.subplots(nrows, ncols, sharex=True, sharey=True, squeeze=False)
    for ax, condition in zip(axes.flat, conditions, strict=False):
        cfg = spec["conditions"][condition]
        rows = trials[trials["condition"] == condition]
        n_runs = rows["seed"].nunique()
        for _, run in rows.groupby("seed"):
            ax.plot(run["trial"], run["t_up"], lw=0.6, alpha=0.45, color="C0")
        if n_runs:
            wide = rows.pivot(index="trial", columns="seed", values="t_up")
            med = wide.median(axis=1)[wide.count(axis=1) >= math.ceil(n_runs / 2)]
            ax.plot(med.index, med.values, lw=2.2, color="C3", label="median")
        ax.axhline(cfg["trial"]["success_time"], ls="--", lw=0.8, color="0.4")
        ax.set_title(f"{condition} ({n_runs} runs)", fontsize=9)
        ax.grid(alpha=0.3)
    for ax in axes.flat[len(conditions):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("trial")
    for ax in axes[:, 0]:
        ax.set_ylabel("t_up (s)")
    fig.suptitle(f"{spec['name']}: time up per trial (thin: seeds, bold: median; dashed: "
                 "success)", fontsize=10)
    return [_save(fig, exp_dir, "learning-curves", fmt)]


@register("trials-to-criterion")
def trials_to_criterion(exp_dir: Path, fmt: str = "png") -> list[Path]:
    """Trials to criterion per condition: the median with its 95% bootstrap CI, every run a
    dot; runs that never reached the criterion are open triangles at max trials."""
    import pandas as pd

    exp_dir = Path(exp_dir)
    spec = read_spec(exp_dir)
    runs = pd.read_csv(exp_dir / results.RUNS_FILE)
    summary = pd.read_csv(exp_dir / results.SUMMARY_FILE).set_index("condition")
    conditions = list(spec["conditions"])
    fig = _figure(max(4.0, 0.9 * len(conditions) + 1.5), 3.6)
    ax = fig.subplots()
    labelled = set()
    for i, condition in enumerate(conditions):
        rows = runs[runs["condition"] == condition]
        max_trials = spec["conditions"][condition]["stop"]["max_trials"]
        n = len(rows)
        offsets = [0.0] if n <= 1 else [-0.18 + 0.36 * k / (n - 1) for k in range(n)]
        for off, (_, run) in zip(offsets, rows.iterrows(), strict=True):
            if bool(run["reached"]):
                kw = {"marker": "o", "color": "C0", "ms": 4, "alpha": 0.7}
                label, y = "run", run["trials_to_criterion"]
            else:
                kw = {"marker": "^", "mfc": "none", "color": "C1", "ms": 5}
                label, y = "censored at max trials", max_trials
            ax.plot(i + off, y, ls="none", label=None if label in labelled else label, **kw)
            labelled.add(label)
        if condition in summary.index and summary.loc[condition, "n_runs"] > 0:
            s = summary.loc[condition]
            ax.errorbar(i, s["median"], yerr=[[s["median"] - s["median_lo"]],
                                               [s["median_hi"] - s["median"]]],
                        fmt="_", ms=18, mew=2.5, color="k", capsize=4, lw=1.5,
                        label=None if "median" in labelled else "median, 95% CI")
            labelled.add("median")
    ax.set_xticks(range(len(conditions)), conditions, rotation=30 if len(conditions) > 4
                  else 0, ha="right" if len(conditions) > 4 else "center", fontsize=8)
    ax.set_xlim(-0.6, len(conditions) - 0.4)
    ax.set_ylim(bottom=0)
    ax.set_ylabel("trials to criterion")
    ax.set_title(f"{spec['name']}: trials to criterion", fontsize=10)
    ax.grid(axis="y", alpha=0.3)
    if labelled:
        ax.legend(fontsize=7, loc="best")
    return [_save(fig, exp_dir, "trials-to-criterion", fmt)]
