"""The paper's figures (Doya 2000, Figs. 3-10) and animations, drawn from result files.

Each entry of :data:`FIGURES` is ``fn(results_dir, out_dir, fmt) -> [written files]``.
The functions read only what ``hjbrl run`` wrote (``spec.yaml``, ``runs.csv``,
``trials.csv``, ``runs/<condition>/seed_<k>/params.npz``); they never learn. The value
landscapes, gains and trajectories are evaluated from the saved parameters with the
core's networks and its greedy, noise-free :func:`hjbrl.core.loop.rollout`, which is cheap.

Every method has one colour in every figure (:data:`METHOD_COLOURS`, colour-blind safe
Okabe-Ito). Trials-to-criterion panels show every run as a dot, runs that never reached
the criterion as open triangles at their ``max_trials`` (censored), and the median with
its 95% percentile bootstrap interval (:func:`hjbrl.results.bootstrap_ci`, fixed seed).

A figure whose condition is missing from the results raises :class:`FigureError`
(a ``ValueError``) naming what it needs. matplotlib is used through its object-oriented
API only (no pyplot state).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hjbrl import results
from hjbrl.core import config as core_config
from hjbrl.core import loop, ngnet
from hjbrl.core.tasks import make as make_task
from hjbrl.core.tasks import wrap_angle
from hjbrl.report import Outcomes, read_outcomes, read_spec

FORMATS = ("png", "svg", "pdf")
DPI = 150

# One colour per method, shared by every figure (Okabe-Ito palette).
METHOD_COLOURS: dict[str, str] = {
    "discrete-ac": "#CC79A7",
    "actor-critic": "#E69F00",
    "vg-exact": "#0072B2",
    "vg-learned": "#56B4E9",
    "advantage": "#009E73",
}
METHOD_LABELS: dict[str, str] = {
    "discrete-ac": "discrete actor-critic",
    "actor-critic": "continuous actor-critic",
    "vg-exact": "value gradient, exact gain",
    "vg-learned": "value gradient, learned gain",
    "advantage": "advantage updating",
}
OTHER_COLOUR = "#555555"

# Fig. 8: start states (x, v, theta, omega) of the cart-pole strips, as in the paper's
# caption: (A) hanging down, (B) upright with a small push omega > 0, (C) a larger push.
FIG8_STARTS: tuple[tuple[str, tuple[float, float, float, float]], ...] = (
    ("A  from the bottom, x(0) = (0, 0, π, 0)", (0.0, 0.0, math.pi, 0.0)),
    ("B  upright, small push ω(0) = 1 rad/s", (0.0, 0.0, 0.0, 1.0)),
    ("C  upright, larger push ω(0) = 3 rad/s", (0.0, 0.0, 0.0, 3.0)),
)
FIG8_FRAME_S = 0.5  # a stick figure every 0.5 s
FIG8_STRIP_S = 6.0  # of the first 6 s (the swing-up); the traces below show the whole trial
GIF_FPS = 15
GIF_SECONDS = 12.0
GIF_DPI = 80
BOTTOM = {"pendulum": (math.pi, 0.0), "cartpole": (0.0, 0.0, math.pi, 0.0)}


class FigureError(ValueError):
    """The results lack what a figure needs (bad input): the message names it."""


# ---------------------------------------------------------------------------------------
# reading results
# ---------------------------------------------------------------------------------------


def method_of(cfg: Mapping[str, Any]) -> str:
    """The method key of a resolved condition (a key of :data:`METHOD_COLOURS`)."""
    p = cfg.get("policy", {})
    method = p.get("method", "value-gradient")
    if method == "value-gradient":
        return "vg-learned" if p.get("gain") == "learned" else "vg-exact"
    return str(method)


def colour_of(cfg: Mapping[str, Any]) -> str:
    return METHOD_COLOURS.get(method_of(cfg), OTHER_COLOUR)


@dataclass(frozen=True)
class _Run:
    condition: str
    seed: int
    cfg: core_config.RunConfig
    params: dict[str, Any]
    trials: int
    reached: bool
    source: str = ""  # the params file and its modification time, for the rollout cache


def _finished(results_dir: Path, condition: str, cfg: Mapping[str, Any]) -> list[_Run]:
    records = results.finished_runs(results_dir, [condition])
    out = []
    for (c, seed), rec in records.items():
        d = results.run_dir(results_dir, c, seed)
        f = d / results.PARAMS_FILE
        if f.is_file():
            out.append(_Run(c, seed, core_config.from_dict(cfg), results.load_params(d),
                            rec.trials, rec.reached, f"{f.resolve()}@{f.stat().st_mtime_ns}"))
    return out


def _condition(results_dir: Path, spec: Mapping[str, Any], figure: str,
               names: Sequence[str]) -> str:
    """The first of ``names`` that the results have, else a FigureError."""
    for name in names:
        if name in spec["conditions"]:
            return name
    raise FigureError(f"{figure} needs a condition named {' or '.join(names)} in "
                      f"{results_dir} (it has {', '.join(spec['conditions']) or 'none'})")


def _runs_of(results_dir: Path, spec: Mapping[str, Any], figure: str,
             names: Sequence[str], needs: Sequence[str] = ("value",)) -> list[_Run]:
    condition = _condition(results_dir, spec, figure, names)
    runs = _finished(results_dir, condition, spec["conditions"][condition])
    if not runs:
        raise FigureError(f"{figure} needs finished runs of {condition} in {results_dir} "
                          "(run the spec first)")
    for key in needs:
        if key not in runs[0].params:
            raise FigureError(f"{figure}: the runs of {condition} in {results_dir} have no "
                              f"{key!r} network in {results.PARAMS_FILE}")
    return runs


_ROLLOUTS: dict[tuple, dict[str, np.ndarray]] = {}  # figures of one folder share rollouts


def _rollout(run: _Run, x0: Sequence[float], duration: float | None = None
             ) -> dict[str, np.ndarray]:
    """The greedy, noise-free trial of a saved run from ``x0`` (cached per params file)."""
    key = (run.source, tuple(float(v) for v in x0), duration)
    if not run.source or key not in _ROLLOUTS:
        traj = loop.rollout(run.cfg, run.params, np.asarray(x0, dtype=float), duration)
        if not run.source:
            return traj
        if len(_ROLLOUTS) > 256:
            _ROLLOUTS.clear()
        _ROLLOUTS[key] = traj
    return _ROLLOUTS[key]


def _best(runs: Sequence[_Run], x0: Sequence[float]) -> tuple[_Run, dict[str, np.ndarray]]:
    """The run whose greedy trial from ``x0`` keeps the pole up longest (ties: the run
    that reached the criterion, then the lowest seed), with that trajectory."""
    best = None
    for run in runs:
        traj = _rollout(run, x0)
        task = make_task(run.cfg.task.name, **run.cfg.task.params)
        t_up = float(task.up(traj["x"][1:]).sum()) * run.cfg.trial.dt
        key = (t_up, run.reached, -run.seed)
        if best is None or key > best[0]:
            best = (key, run, traj)
    assert best is not None
    return best[1], best[2]


# ---------------------------------------------------------------------------------------
# drawing helpers
# ---------------------------------------------------------------------------------------


def _check_fmt(fmt: str) -> None:
    if fmt not in FORMATS:
        raise FigureError(f"unknown format {fmt!r}; choose one of {', '.join(FORMATS)}")


def _figure(width: float, height: float) -> Any:
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), layout="constrained")


def _save(fig: Any, out_dir: Path, name: str, fmt: str) -> Path:
    path = Path(out_dir) / f"{name}.{fmt}"
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    metadata = {"Software": None} if fmt in ("png", "pdf") else {"Date": None}
    fig.savefig(tmp, format=fmt, dpi=DPI, bbox_inches="tight", metadata=metadata)
    tmp.replace(path)
    return path


def _pi_ticks(ax: Any, axis: str = "x") -> None:
    ticks = [-math.pi, -math.pi / 2, 0.0, math.pi / 2, math.pi]
    labels = ["−π", "−π/2", "0", "π/2", "π"]
    if axis == "x":
        ax.set_xticks(ticks, labels)
    else:
        ax.set_yticks(ticks, labels)


def _break_wraps(theta: np.ndarray, *others: np.ndarray) -> list[np.ndarray]:
    """Wrap theta into [-pi, pi) and insert NaN where it wraps, so a line breaks there."""
    w = wrap_angle(np.asarray(theta, dtype=float))
    cut = np.nonzero(np.abs(np.diff(w)) > math.pi)[0] + 1
    return [np.insert(np.asarray(a, dtype=float), cut, np.nan) for a in (w, *others)]


def _value_grid(run: _Run, axes: Sequence[np.ndarray], grid: ngnet.Grid | None = None
                ) -> np.ndarray:
    """V of a run's value network on the full grid of points ``axes[0] x axes[1] x ...``
    (one 1-D array per state dimension), shape ``(len(axes[0]), len(axes[1]), ...)``.

    The network's basis is the outer product of its 1-D factors (:func:`ngnet.features`),
    so V on a product grid is the weight tensor contracted with each dimension's factor
    matrix: the same numbers as ``ngnet.value`` point by point, at a fraction of the cost.
    """
    grid = grid or loop.setup(run.cfg).value_grid
    V = np.asarray(run.params["value"], dtype=float).reshape(grid.n)
    for d, a in enumerate(axes):
        pts = np.zeros((len(a), grid.D))
        pts[:, d] = a
        idx, b, _ = ngnet.factors(grid, pts, d, deriv=False)
        B = np.zeros((len(a), grid.n[d]))
        np.put_along_axis(B, idx, b, axis=1)
        V = np.moveaxis(np.tensordot(B, V, axes=([1], [d])), 0, d)
    return V


def _image(ax: Any, data: np.ndarray, x: np.ndarray, y: np.ndarray, **kw: Any) -> Any:
    """``data`` (len(y), len(x)) sampled on the grid x, y as a smooth image."""
    dx, dy = (x[1] - x[0]) / 2, (y[1] - y[0]) / 2
    return ax.imshow(data, origin="lower", aspect="auto", interpolation="bilinear",
                     extent=(x[0] - dx, x[-1] + dx, y[0] - dy, y[-1] + dy), **kw)


def _method_handles(methods: Sequence[str]) -> list[Any]:
    from matplotlib.lines import Line2D

    return [Line2D([], [], color=METHOD_COLOURS.get(m, OTHER_COLOUR), lw=6,
                   label=METHOD_LABELS.get(m, m)) for m in methods]


# ---------------------------------------------------------------------------------------
# trials to criterion (Figs. 5, 6, 7, 10)
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Item:
    label: str
    outcomes: Outcomes
    colour: str


def _ttc_panel(ax: Any, items: Sequence[_Item], log: bool, gaps: Sequence[int] = ()) -> None:
    """Per condition: every run a dot (left), runs that never reached the criterion open
    triangles at max_trials, and the median with its 95% bootstrap CI (right, labelled)."""
    xs = []
    x = 0.0
    for i in range(len(items)):
        if i in gaps:
            x += 0.6
        xs.append(x)
        x += 1.0
    for xi, it in zip(xs, items, strict=True):
        o = it.outcomes
        n = o.n
        dots = xi - 0.17 + (np.zeros(n) if n <= 1 else np.linspace(-0.17, 0.17, n))
        ax.hlines(o.max_trials, xi - 0.42, xi + 0.42, colors="0.55", linestyles=":", lw=1.0,
                  zorder=1)
        reached = ~o.censored
        ax.plot(dots[reached], o.trials[reached], "o", color=it.colour, ms=5, alpha=0.85,
                mec="white", mew=0.4, zorder=3)
        div = o.diverged if o.diverged is not None else np.zeros(n, bool)
        ax.plot(dots[o.censored & ~div], o.trials[o.censored & ~div], "^", mfc="white",
                mec=it.colour, mew=1.4, ms=7, zorder=3)
        ax.plot(dots[div], o.trials[div], "X", color=it.colour, mec="k", mew=0.5, ms=7,
                zorder=3)
        if n:
            med = float(np.median(o.trials))
            lo, hi = results.bootstrap_ci(o.trials, "median")
            xm = xi + 0.2
            ax.vlines(xm, lo, hi, colors="k", lw=1.4, zorder=4)
            ax.hlines([lo, hi], xm - 0.05, xm + 0.05, colors="k", lw=1.2, zorder=4)
            ax.hlines(med, xm - 0.11, xm + 0.11, colors="k", lw=3.0, zorder=4)
            text = f"{'≥' if o.median_is_bound else ''}{med:g}"
            ax.annotate(text, (xm + 0.12, med), xytext=(2, 0), textcoords="offset points",
                        fontsize=7, va="center", ha="left", zorder=5)
    ax.set_xticks(xs, [f"{it.label}\n({it.outcomes.n_reached}/{it.outcomes.n} reached)"
                       for it in items], fontsize=8)
    ax.set_xlim(xs[0] - 0.55 if xs else -0.6, (xs[-1] if xs else 0) + 0.6)
    top = max([it.outcomes.max_trials for it in items] or [1])
    if log:
        ax.set_yscale("log")
        ax.set_ylim(top=top * 1.4)
    else:
        ax.set_ylim(0, top * 1.07)
    ax.grid(axis="y", alpha=0.3, which="both" if log else "major")


def _use_log(items: Sequence[_Item]) -> bool:
    vals = np.concatenate([it.outcomes.trials for it in items] or [np.zeros(0)])
    vals = vals[vals > 0]
    return bool(vals.size and vals.max() / vals.min() > 25)


def _ttc_legend(fig: Any) -> None:
    from matplotlib.lines import Line2D

    handles = [
        Line2D([], [], ls="none", marker="o", color="0.35", ms=5, label="run"),
        Line2D([], [], ls="none", marker="^", mfc="white", mec="0.35", ms=7,
               label="run never reached (censored at max trials)"),
        Line2D([], [], ls="none", marker="X", color="0.35", mec="k", mew=0.5, ms=7,
               label="run diverged (censored)"),
        Line2D([], [], color="k", lw=3.0, label="median (≥: a lower bound)"),
        Line2D([], [], color="k", lw=1.4, marker="_", ms=8, label="95% bootstrap CI"),
        Line2D([], [], color="0.55", ls=":", label="max trials"),
    ]
    fig.legend(handles=handles, fontsize=7.5, loc="outside lower center", ncols=6,
               frameon=False, handlelength=1.6, columnspacing=1.2)


def _ttc_figure(results_dir: Path, out_dir: Path, fmt: str, name: str,
                panels: Sequence[tuple[str, Sequence[_Item], str, Sequence[int]]],
                title: str, width: float | None = None) -> list[Path]:
    all_items = [it for _, items, _, _ in panels for it in items]
    log = _use_log(all_items)
    n_cols = len(panels)
    widths = [max(2.2, 1.05 * len(items) + 0.8) for _, items, _, _ in panels]
    fig = _figure(width or max(7.5, sum(widths) + 1.2), 4.6)
    axes = fig.subplots(1, n_cols, sharey=True, squeeze=False,
                        gridspec_kw={"width_ratios": widths})[0]
    for ax, (ptitle, items, xlabel, gaps) in zip(axes, panels, strict=True):
        if items:
            _ttc_panel(ax, items, log, gaps)
        else:
            ax.text(0.5, 0.5, "no runs in these results", ha="center", va="center",
                    transform=ax.transAxes, color="0.4")
            ax.set_xticks([])
        ax.set_title(ptitle, fontsize=9, loc="left")
        ax.set_xlabel(xlabel, fontsize=9)
    axes[0].set_ylabel("trials to criterion" + (" (log scale)" if log else ""))
    fig.suptitle(title, fontsize=10)
    _ttc_legend(fig)
    return [_save(fig, out_dir, name, fmt)]


def _items(spec: Mapping[str, Any], table: Mapping[str, Outcomes], names: Sequence[str],
           label: Callable[[str, Mapping[str, Any]], str]) -> list[_Item]:
    return [_Item(label(n, spec["conditions"][n]), table[n], colour_of(spec["conditions"][n]))
            for n in names]


def _method_label(name: str, cfg: Mapping[str, Any]) -> str:
    m = method_of(cfg)
    text = METHOD_LABELS.get(m, name)
    if m == "discrete-ac":
        boxes = cfg.get("discrete", {}).get("boxes")
        if boxes:
            text += "\n(" + "×".join(str(b) for b in boxes) + " boxes)"
    return text.replace(", ", ",\n")


def _criterion(spec: Mapping[str, Any], names: Sequence[str]) -> str:
    if not names:
        return ""
    cfg = spec["conditions"][names[0]]
    return (f"trials needed for {cfg['stop']['successes']} successful trials "
            f"(t_up > {cfg['trial']['success_time']:g} s)")


def _methods_figure(results_dir: Path, out_dir: Path, fmt: str, name: str, figure: str,
                    what: str) -> list[Path]:
    _check_fmt(fmt)
    spec = read_spec(results_dir)
    table = read_outcomes(results_dir)
    names = [n for n in spec["conditions"] if table[n].n]
    if not names:
        raise FigureError(f"{name} needs finished runs in {results_dir} (it has none)")
    items = _items(spec, table, names, _method_label)
    return _ttc_figure(results_dir, out_dir, fmt, name, [("", items, "", ())],
                       f"{figure}: {what}: {_criterion(spec, names)}, {spec['name']}")


def fig5(results_dir: Path, out_dir: Path, fmt: str = "png") -> list[Path]:
    """Fig. 5: trials to criterion of the four pendulum learners."""
    return _methods_figure(results_dir, out_dir, fmt, "fig5", "Fig. 5", "pendulum swing-up")


def fig10(results_dir: Path, out_dir: Path, fmt: str = "png") -> list[Path]:
    """Fig. 10: trials to criterion on the cart-pole swing-up."""
    return _methods_figure(results_dir, out_dir, fmt, "fig10", "Fig. 10",
                           "cart-pole swing-up")


def _setting(cfg: Mapping[str, Any]) -> tuple[str, float]:
    v = cfg["value"]
    if v["rule"] in ("residual-gradient", "td0"):
        return v["rule"], float(v.get("euler_dt") or cfg["trial"]["dt"])
    if v["rule"] == "eligibility":
        return v["rule"], float(v["kappa"])
    return v["rule"], math.nan


def fig6(results_dir: Path, out_dir: Path, fmt: str = "png") -> list[Path]:
    """Fig. 6: value update rules. (A) residual gradient and (B) TD(0) over the Euler step
    Delta-t, (C) exponential eligibility over kappa, plus the symmetric rule (Eq. 12)."""
    _check_fmt(fmt)
    spec = read_spec(results_dir)
    table = read_outcomes(results_dir)
    conds = spec["conditions"]
    rules = {cfg["value"]["rule"] for cfg in conds.values()}
    needed = ("residual-gradient", "td0", "eligibility")
    if not set(needed) <= rules:
        raise FigureError(f"fig6 needs conditions with value.rule {', '.join(needed)} (a "
                          f"sweep of value update rules like experiments/fig6.yaml) in "
                          f"{results_dir}; it has {', '.join(sorted(rules))}")
    by_rule: dict[str, list[tuple[float, float, str]]] = {}
    for n, cfg in conds.items():
        if table[n].n:
            rule, x = _setting(cfg)
            by_rule.setdefault(rule, []).append((x, float(cfg["value"]["eta"]), n))

    def items(rule: str, unit: str, symbol: str) -> list[_Item]:
        rows = sorted(by_rule.get(rule, []))
        etas = {e for _, e, _ in rows}
        return [_Item(f"{symbol} = {x:g} {unit}" + (f"\nη = {e:g}" if len(etas) > 1 else ""),
                      table[n], colour_of(conds[n])) for x, e, n in rows]

    c_items = items("eligibility", "s", "κ")
    gaps: tuple[int, ...] = ()
    sym = sorted(by_rule.get("symmetric", []), key=lambda r: r[1])
    if sym:
        gaps = (len(c_items),) if c_items else ()
        c_items += [_Item("symmetric\n(Eq. 12)" + (f", η = {e:g}" if len(sym) > 1 else ""),
                          table[n], colour_of(conds[n])) for _, e, n in sym]
    panels = [
        ("A  residual gradient (Eq. 14)", items("residual-gradient", "s", "Δt"),
         "Euler step Δt of the TD error (Eq. 13)", ()),
        ("B  single-step trace, TD(0) (Eq. 15)", items("td0", "s", "Δt"),
         "Euler step Δt of the TD error (Eq. 13)", ()),
        ("C  exponential eligibility (Eq. 17)", c_items,
         "time constant κ of the trace" + (" | symmetric rule" if sym else ""), gaps),
    ]
    names = [n for r in by_rule.values() for _, _, n in r]
    return _ttc_figure(results_dir, out_dir, fmt, "fig6", panels,
                       f"Fig. 6: value update rules, value gradient with exact gain: "
                       f"{_criterion(spec, names)}, {spec['name']}")


def fig7a(results_dir: Path, out_dir: Path, fmt: str = "png") -> list[Path]:
    """Fig. 7A: the action cost c (c = 0: bang-bang control, Eq. 25)."""
    _check_fmt(fmt)
    spec = read_spec(results_dir)
    table = read_outcomes(results_dir)
    conds = spec["conditions"]
    names = sorted((n for n in conds if table[n].n), key=lambda n: conds[n]["policy"]["c"])
    if not names:
        raise FigureError(f"fig7a needs finished runs in {results_dir} (it has none)")

    def label(n: str, cfg: Mapping[str, Any]) -> str:
        c = float(cfg["policy"]["c"])
        return f"c = {c:g}" + ("\n(bang-bang)" if c == 0 else "")

    return _ttc_figure(results_dir, out_dir, fmt, "fig7a",
                       [("", _items(spec, table, names, label), "action cost c (Eq. 23)", ())],
                       f"Fig. 7A: action cost: {_criterion(spec, names)}, {spec['name']}")


REWARD_LABELS = {"cos": "cos θ", "binary": "binary\n(1 if up)",
                 "negative-binary": "negative binary\n(0 if up, else −1)"}


def fig7b(results_dir: Path, out_dir: Path, fmt: str = "png") -> list[Path]:
    """Fig. 7B: reward function R(x) with random initial states and noise, and from the
    fixed initial state (pi, 0) without noise."""
    _check_fmt(fmt)
    spec = read_spec(results_dir)
    table = read_outcomes(results_dir)
    conds = spec["conditions"]
    groups: dict[tuple, list[str]] = {}
    for n, cfg in conds.items():
        if table[n].n:
            x0 = cfg["trial"].get("x0")
            key = (x0 is not None, tuple(x0 or ()), float(cfg["policy"]["sigma0"]))
            groups.setdefault(key, []).append(n)
    if not groups:
        raise FigureError(f"fig7b needs finished runs in {results_dir} (it has none)")
    order = list(REWARD_LABELS)
    panels = []
    for i, (key, names) in enumerate(sorted(groups.items())):
        fixed, x0, sigma0 = key
        start = ("x(0) = (" + ", ".join("π" if abs(v - math.pi) < 1e-9 else f"{v:g}"
                                        for v in x0) + ")") if fixed else "random x(0)"
        names.sort(key=lambda n: order.index(conds[n]["task"].get("reward") or "cos")
                   if (conds[n]["task"].get("reward") or "cos") in order else 99)
        items = _items(spec, table, names, lambda n, cfg: REWARD_LABELS.get(
            cfg["task"].get("reward") or "cos", cfg["task"].get("reward") or n))
        panels.append((f"{'AB'[i] if i < 2 else i}  {start}, σ0 = {sigma0:g}", items,
                       "reward R(x)", ()))
    names = [n for ns in groups.values() for n in ns]
    return _ttc_figure(results_dir, out_dir, fmt, "fig7b", panels,
                       f"Fig. 7B: reward and exploration: {_criterion(spec, names)}, "
                       f"{spec['name']}")


# ---------------------------------------------------------------------------------------
# Fig. 4: learning curves per method
# ---------------------------------------------------------------------------------------


def fig4(results_dir: Path, out_dir: Path, fmt: str = "png") -> list[Path]:
    """Fig. 4: t_up per trial, one panel per condition, every seed thin, the median bold
    (over the runs still learning at that trial, drawn while at least half of them are)."""
    import pandas as pd

    _check_fmt(fmt)
    results_dir = Path(results_dir)
    spec = read_spec(results_dir)
    path = results_dir / results.TRIALS_FILE
    if not path.is_file():
        raise FigureError(f"fig4 needs {results.TRIALS_FILE} in {results_dir} (run the spec)")
    trials = pd.read_csv(path)
    conds = [n for n in spec["conditions"] if (trials["condition"] == n).any()]
    if not conds:
        raise FigureError(f"fig4 needs finished runs in {results_dir} (it has none)")
    ncols = min(4, len(conds))
    nrows = math.ceil(len(conds) / ncols)
    fig = _figure(3.3 * ncols, 2.9 * nrows + 0.5)
    axes = fig.subplots(nrows, ncols, sharey=True, squeeze=False)
    letters = "ABCDEFGHIJKLMNOPQRSTUVWXYZ"
    for i, (ax, n) in enumerate(zip(axes.flat, conds, strict=False)):
        cfg = spec["conditions"][n]
        colour = colour_of(cfg)
        rows = trials[trials["condition"] == n]
        seeds = rows["seed"].nunique()
        for _, run in rows.groupby("seed"):
            ax.plot(run["trial"], run["t_up"], lw=0.7, alpha=0.45, color=colour)
        wide = rows.pivot(index="trial", columns="seed", values="t_up")
        med = wide.median(axis=1)[wide.count(axis=1) >= math.ceil(seeds / 2)]
        ax.plot(med.index, med.values, lw=2.3, color=colour, path_effects=_outline())
        ax.axhline(cfg["trial"]["success_time"], ls="--", lw=0.9, color="0.35")
        ax.set_ylim(0, cfg["trial"]["duration"] * 1.02)
        ax.set_xlim(1, max(2, int(rows["trial"].max())))
        label = METHOD_LABELS.get(method_of(cfg), n) if n in METHOD_COLOURS else n
        ax.set_title(f"{letters[i % 26]}  {label} ({seeds} runs)", fontsize=9, loc="left")
        ax.grid(alpha=0.3)
        ax.set_xlabel("trial")
    for ax in axes.flat[len(conds):]:
        ax.set_visible(False)
    for ax in axes[:, 0]:
        ax.set_ylabel("t_up: time pole up in trial (s)")
    from matplotlib.lines import Line2D

    fig.legend(handles=[Line2D([], [], color="0.4", lw=0.7, alpha=0.6, label="one run (seed)"),
                        Line2D([], [], color="0.4", lw=2.3, label="median of runs still "
                               "learning"),
                        Line2D([], [], color="0.35", ls="--", lw=0.9,
                               label="success: t_up > success time")],
               loc="outside lower center", ncols=3, fontsize=8, frameon=False)
    fig.suptitle(f"Fig. 4: time course of learning (note the different trial scales), "
                 f"{spec['name']}", fontsize=10)
    return [_save(fig, out_dir, "fig4", fmt)]


def _outline(width: float = 3.2, colour: str = "white") -> list[Any]:
    from matplotlib import patheffects

    return [patheffects.Stroke(linewidth=width, foreground=colour), patheffects.Normal()]


# ---------------------------------------------------------------------------------------
# Fig. 3: the pendulum's value landscape and a swing-up
# ---------------------------------------------------------------------------------------


def fig3(results_dir: Path, out_dir: Path, fmt: str = "png") -> list[Path]:
    """Fig. 3: V(theta, omega) of a vg-exact run over the cylinder with its greedy swing-up
    from (pi, 0) (the run whose swing-up stays up longest)."""
    _check_fmt(fmt)
    results_dir = Path(results_dir)
    spec = read_spec(results_dir)
    runs = _runs_of(results_dir, spec, "fig3", ["vg-exact"])
    if runs[0].cfg.task.name != "pendulum":
        raise FigureError(f"fig3 needs a pendulum run; vg-exact in {results_dir} is "
                          f"{runs[0].cfg.task.name}")
    run, traj = _best(runs, BOTTOM["pendulum"])
    grid = loop.setup(run.cfg).value_grid
    th = np.linspace(-math.pi, math.pi, 241)
    om = np.linspace(grid.low[1], grid.high[1], 241)
    T, O = np.meshgrid(th, om)
    V = _value_grid(run, [th, om]).T  # (omega, theta) for drawing

    fig = _figure(7.2, 5.6)
    ax = fig.subplots()
    mesh = _image(ax, V, th, om, cmap="viridis")
    ax.contour(T, O, V, levels=12, colors="k", linewidths=0.4, alpha=0.45)
    x = traj["x"]
    tw, ow = _break_wraps(x[:, 0], x[:, 1])
    ax.plot(tw, ow, color="white", lw=1.8, path_effects=_outline(3.4, "black"),
            label="greedy swing-up (arrowheads: 1 s apart)")
    step = max(1, round(1.0 / run.cfg.trial.dt))  # an arrowhead every second
    w = wrap_angle(x[:, 0])
    for k in range(step, len(x) - 1, step):
        if abs(w[k + 1] - w[k]) < 1.0:
            ax.annotate("", xy=(w[k + 1], x[k + 1, 1]), xytext=(w[k], x[k, 1]),
                        arrowprops={"arrowstyle": "-|>", "color": "black", "lw": 0,
                                    "mutation_scale": 13})
    ax.plot(w[:1], x[:1, 1], "o", ms=9, mfc="white", mec="k", clip_on=False, zorder=5,
            label="start (π, 0): hanging down")
    ax.plot(w[-1:], x[-1:, 1], "*", ms=14, mfc="white", mec="k", clip_on=False, zorder=5,
            label=f"end, t = {traj['t'][-1]:g} s")
    _pi_ticks(ax)
    ax.set_xlim(-math.pi, math.pi)
    ax.set_ylim(grid.low[1], grid.high[1])
    ax.set_xlabel("θ: pendulum angle from upright (rad; ±π joined, a cylinder)")
    ax.set_ylabel("ω: angular velocity (rad/s)")
    cb = fig.colorbar(mesh, ax=ax, pad=0.02)
    cb.set_label("V(θ, ω): learned value (discounted reward, s)")
    ax.legend(loc="upper right", fontsize=8, framealpha=0.85)
    ax.set_title(f"Fig. 3: value landscape, {METHOD_LABELS['vg-exact']} (seed {run.seed}, "
                 f"after {run.trials} trials; {grid.n[0]}×{grid.n[1]} basis functions)",
                 fontsize=9)
    return [_save(fig, out_dir, "fig3", fmt)]


# ---------------------------------------------------------------------------------------
# Fig. 8: cart-pole swing-ups as stick figures
# ---------------------------------------------------------------------------------------


def _cart_pole_artists(ax: Any, task: Any, x: float, theta: float, colour: Any, lw: float,
                       alpha: float = 1.0, zorder: float = 2) -> None:
    from matplotlib.patches import Rectangle

    w, h = 0.36, 0.18
    ax.add_patch(Rectangle((x - w / 2, -h / 2), w, h, fc=colour, ec="k", lw=0.4 * lw,
                           alpha=alpha, zorder=zorder))
    L = 2.0 * task.params.l
    ax.plot([x, x + L * math.sin(theta)], [0.0, L * math.cos(theta)], color=colour, lw=lw,
            alpha=alpha, solid_capstyle="round", zorder=zorder + 0.5)


def _ending(task: Any, X: np.ndarray, steps: int) -> str:
    if len(X) - 1 >= steps:
        return "the whole trial"
    if abs(X[-1, 0]) > task.params.x_max:
        return "then the cart hit the track end"
    return "then the pole over-rotated"


def fig8(results_dir: Path, out_dir: Path, fmt: str = "png") -> list[Path]:
    """Fig. 8: greedy cart-pole trajectories after learning, as stick-figure strips (a
    frame every 0.5 s of the first seconds, time in colour) beside x(t) and theta(t)."""
    from matplotlib import colormaps
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize

    _check_fmt(fmt)
    results_dir = Path(results_dir)
    spec = read_spec(results_dir)
    runs = _runs_of(results_dir, spec, "fig8", ["vg-learned", "vg-exact"])
    if runs[0].cfg.task.name != "cartpole":
        raise FigureError(f"fig8 needs cart-pole runs; {runs[0].condition} in {results_dir} "
                          f"is {runs[0].cfg.task.name}")
    run, _ = _best(runs, BOTTOM["cartpole"])
    task = make_task(run.cfg.task.name, **run.cfg.task.params)
    dt, duration = run.cfg.trial.dt, run.cfg.trial.duration
    steps = round(duration / dt)
    x_max, L = task.params.x_max, 2.0 * task.params.l
    cmap = colormaps["plasma"]
    strip_s = min(FIG8_STRIP_S, duration)
    norm = Normalize(0.0, strip_s)
    fig = _figure(13.0, 10.5)
    axes = fig.subplots(len(FIG8_STARTS), 2, width_ratios=[2.1, 1])
    for (ax, ax2), (title, x0) in zip(axes, FIG8_STARTS, strict=True):
        traj = _rollout(run, x0)
        t, X = traj["t"], traj["x"]
        ax.axhline(-0.09, color="0.3", lw=1.0, zorder=0)
        for end in (-x_max, x_max):
            ax.plot([end, end], [-0.25, 0.2], color="k", lw=3, zorder=0)
        step = max(1, round(FIG8_FRAME_S / dt))
        frames = [k for k in range(0, len(t), step) if t[k] <= strip_s + 1e-9]
        for k in frames[1:]:
            _cart_pole_artists(ax, task, X[k, 0], X[k, 2], cmap(norm(t[k])), 1.6, 0.8)
        _cart_pole_artists(ax, task, X[0, 0], X[0, 2], "k", 2.8, 1.0, zorder=3)
        tip = (X[0, 0] + L * math.sin(X[0, 2]), L * math.cos(X[0, 2]))
        if x0[3]:
            ax.annotate("", xy=(tip[0] + 0.5 * np.sign(x0[3]), tip[1]), xytext=tip,
                        arrowprops={"arrowstyle": "-|>", "lw": 1.5, "color": "k"})
        ax.set_xlim(-x_max - 0.25, x_max + 0.25)
        ax.set_ylim(-L - 0.15, L + 0.2)
        ax.set_aspect("equal")
        ax.set_yticks([])
        ax.set_xlabel("cart position x (m); the track ends at ±2.4 m", fontsize=8)
        up = float(task.up(X[1:]).sum()) * dt
        ax.set_title(f"{title}: pole up {up:.1f} s in {t[-1]:.1f} s, "
                     f"{_ending(task, X, steps)}", fontsize=9, loc="left")
        th, tt = _break_wraps(X[:, 2], t)
        ax2.axvspan(0, strip_s, color="0.92", zorder=0)
        ax2.plot(tt, th, color="#0072B2", lw=1.4)
        ax2.set_ylim(-math.pi * 1.05, math.pi * 1.05)
        _pi_ticks(ax2, "y")
        ax2.set_ylabel("pole angle θ (rad, 0 = up)", fontsize=8, color="#0072B2")
        ax3 = ax2.twinx()
        ax3.plot(t, X[:, 0], color="#D55E00", lw=1.4)
        ax3.set_ylim(-x_max * 1.05, x_max * 1.05)
        ax3.set_ylabel("cart position x (m)", fontsize=8, color="#D55E00")
        ax2.set_xlim(0, duration)
        ax2.set_xlabel(f"time (s); shaded: the first {strip_s:g} s drawn on the left",
                       fontsize=8)
        ax2.grid(alpha=0.3)
    fig.colorbar(ScalarMappable(norm, cmap), ax=axes[:, 0], label="time of the frame (s)",
                 location="bottom", shrink=0.5, aspect=40)
    fig.suptitle(f"Fig. 8: cart-pole trajectories of the greedy policy, "
                 f"{METHOD_LABELS[method_of(spec['conditions'][run.condition])]} "
                 f"(seed {run.seed}, after {run.trials} trials). Black: the start (arrow: "
                 f"initial push); a frame every {FIG8_FRAME_S:g} s", fontsize=10)
    return [_save(fig, out_dir, "fig8", fmt)]


# ---------------------------------------------------------------------------------------
# Fig. 9: the cart-pole's value function and learned gain
# ---------------------------------------------------------------------------------------


def _signed(x: float) -> str:
    return f"{x:+.2g}" if x else "0"


def _slice_points(theta: np.ndarray, omega: np.ndarray, x: float, v: float) -> np.ndarray:
    T, O = np.meshgrid(theta, omega)
    return np.column_stack([np.full(T.size, x), np.full(T.size, v), T.ravel(), O.ravel()])


def fig9(results_dir: Path, out_dir: Path, fmt: str = "png") -> list[Path]:
    """Fig. 9: (A) V over (theta, omega) at 3 x 3 cart states (x, v), (B) the learned gain
    d omega_dot / du at x = v = 0 (Eq. 37) beside the exact one."""
    from matplotlib.colors import TwoSlopeNorm

    _check_fmt(fmt)
    results_dir = Path(results_dir)
    spec = read_spec(results_dir)
    runs = _runs_of(results_dir, spec, "fig9", ["vg-learned"], needs=("value", "model"))
    if runs[0].cfg.task.name != "cartpole":
        raise FigureError(f"fig9 needs cart-pole runs; vg-learned in {results_dir} is "
                          f"{runs[0].cfg.task.name}")
    run, _ = _best(runs, BOTTOM["cartpole"])
    su = loop.setup(run.cfg)
    grid, task = su.value_grid, su.task
    th = np.linspace(-math.pi, math.pi, 121)
    om = np.linspace(grid.low[3], grid.high[3], 121)
    idx = [1, grid.n[0] // 2, grid.n[0] - 2] if grid.n[0] >= 5 else list(range(grid.n[0]))
    jdx = [1, grid.n[1] // 2, grid.n[1] - 2] if grid.n[1] >= 5 else list(range(grid.n[1]))
    xs = [float(grid.centres[0][i]) for i in idx]
    vs = [float(grid.centres[1][j]) for j in jdx][::-1]  # +v on top
    V = {(x, v): _value_grid(run, [np.array([x]), np.array([v]), th, om], grid)[0, 0].T
         for x in xs for v in vs}
    vmin = min(a.min() for a in V.values())
    vmax = max(a.max() for a in V.values())

    fig = _figure(15.0, 7.2)
    left, right = fig.subfigures(1, 2, width_ratios=[1.25, 1])
    axes = left.subplots(len(vs), len(xs), sharex=True, sharey=True, squeeze=False)
    mesh = None
    for r, v in enumerate(vs):
        for c, x in enumerate(xs):
            ax = axes[r, c]
            mesh = _image(ax, V[(x, v)], th, om, cmap="viridis", vmin=vmin, vmax=vmax)
            ax.set_title(f"x = {_signed(x)} m, v = {_signed(v)} m/s", fontsize=8)
            _pi_ticks(ax)
            ax.tick_params(labelsize=7)
            if r == len(vs) - 1:
                ax.set_xlabel("θ (rad)", fontsize=8)
            if c == 0:
                ax.set_ylabel("ω (rad/s)", fontsize=8)
    left.colorbar(mesh, ax=axes, label="V(x, v, θ, ω): learned value", shrink=0.7,
                  aspect=30)
    left.suptitle("A  value function over (θ, ω) at 3×3 cart states (x, v) "
                  "(grid centres)", fontsize=9, x=0.02, ha="left")

    th2 = np.linspace(-math.pi, math.pi, 121)
    om2 = np.linspace(grid.low[3], grid.high[3], 81)
    pts = _slice_points(th2, om2, 0.0, 0.0)
    w_model = np.broadcast_to(run.params["model"], (pts.shape[0], *run.params["model"].shape))
    learned = loop._learned_gain(su, np.ascontiguousarray(w_model), pts)[:, 3, 0]
    exact = task.gain(pts)[:, 3, 0]
    learned, exact = learned.reshape(om2.size, th2.size), exact.reshape(om2.size, th2.size)
    lim = float(max(np.abs(exact).max(), np.abs(learned).max()))
    norm = TwoSlopeNorm(0.0, -lim, lim)
    gs = right.add_gridspec(2, 2, height_ratios=[1.15, 1])
    a1, a2 = right.add_subplot(gs[0, 0]), right.add_subplot(gs[0, 1])
    a3 = right.add_subplot(gs[1, :])
    for ax, data, name in ((a1, learned, "learned (Eq. 37)"), (a2, exact, "exact")):
        m = _image(ax, data, th2, om2, cmap="RdBu_r", norm=norm)
        for s in (-math.pi / 2, math.pi / 2):
            ax.axvline(s, color="k", ls=":", lw=0.8)
        ax.set_title(f"∂ω̇/∂u, {name}", fontsize=9)
        _pi_ticks(ax)
        ax.tick_params(labelsize=7)
        ax.set_xlabel("θ (rad)", fontsize=8)
    a1.set_ylabel("ω (rad/s)", fontsize=8)
    a2.set_yticklabels([])
    right.colorbar(m, ax=[a1, a2], label="∂ω̇/∂u (rad s⁻² N⁻¹)", shrink=0.85)
    k0 = int(np.argmin(np.abs(om2)))
    a3.plot(th2, exact[k0], color="k", lw=1.6, label="exact")
    a3.plot(th2, learned[k0], color=METHOD_COLOURS["vg-learned"], lw=2.0, ls="--",
            label="learned model")
    a3.axhline(0, color="0.5", lw=0.7)
    for s in (-math.pi / 2, math.pi / 2):
        a3.axvline(s, color="k", ls=":", lw=0.8)
    _pi_ticks(a3)
    a3.set_xlim(-math.pi, math.pi)
    a3.set_xlabel("θ (rad); dotted: |θ| = π/2, where the gain changes sign")
    a3.set_ylabel("∂ω̇/∂u at ω = 0")
    a3.legend(fontsize=8)
    a3.grid(alpha=0.3)
    right.suptitle("B  input gain ∂ω̇/∂u at x = v = 0", fontsize=9, x=0.02, ha="left")
    fig.suptitle(f"Fig. 9: cart-pole, {METHOD_LABELS['vg-learned']} (seed {run.seed}, after "
                 f"{run.trials} trials)", fontsize=10)
    return [_save(fig, out_dir, "fig9", fmt)]


# ---------------------------------------------------------------------------------------
# animations
# ---------------------------------------------------------------------------------------


def _frames(traj: Mapping[str, np.ndarray], dt: float) -> np.ndarray:
    """Step indices at GIF_FPS of the first GIF_SECONDS; the last frame held for 1 s."""
    t_end = min(float(traj["t"][-1]), GIF_SECONDS)
    times = np.arange(0.0, t_end + 1e-9, 1.0 / GIF_FPS)
    idx = np.minimum(np.round(times / dt).astype(int), len(traj["t"]) - 1)
    last = len(traj["t"]) - 1 if traj["t"][-1] <= GIF_SECONDS else idx[-1]
    return np.concatenate([idx, np.full(GIF_FPS, last)])


def _write_gif(fig: Any, path: Path, frames: np.ndarray, update: Callable[[int], None]
               ) -> Path:
    from matplotlib.animation import PillowWriter

    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp.gif")
    writer = PillowWriter(fps=GIF_FPS)
    with writer.saving(fig, str(tmp), GIF_DPI):
        for k in frames:
            update(int(k))
            writer.grab_frame()
    tmp.replace(path)
    return path


def _gif_run(results_dir: Path, name: str, task: str, prefer: list[str]) -> tuple:
    """(spec, run, greedy trajectory from the bottom) of the best run of the first condition
    in ``prefer`` that the results have, for an animation of ``task``."""
    spec = read_spec(results_dir)
    runs = _runs_of(results_dir, spec, name, prefer)
    if runs[0].cfg.task.name != task:
        raise FigureError(f"{name} needs {task} runs; {runs[0].condition} in "
                          f"{results_dir} is {runs[0].cfg.task.name}")
    run, traj = _best(runs, BOTTOM[task])
    return spec, run, traj


def gif_pendulum(results_dir: Path, out_dir: Path, fmt: str = "png") -> list[Path]:
    """An animated GIF of a greedy pendulum swing-up from (pi, 0) (vg-exact, else
    vg-learned). ``fmt`` is ignored: animations are GIFs."""
    results_dir = Path(results_dir)
    spec, run, traj = _gif_run(results_dir, "gif-pendulum", "pendulum",
                               ["vg-exact", "vg-learned"])
    X, U, t = traj["x"], traj["u"], traj["t"]
    u_max = float(make_task("pendulum", **run.cfg.task.params).u_max[0])
    fig = _figure(3.6, 4.0)
    ax = fig.subplots()
    ax.set_xlim(-1.3, 1.3)
    ax.set_ylim(-1.45, 1.3)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.add_patch(_circle(0.0, 0.0, 1.0, fill=False, ls=":", color="0.7"))
    (rod,) = ax.plot([], [], color="0.15", lw=4, solid_capstyle="round")
    (bob,) = ax.plot([], [], "o", ms=14, color=METHOD_COLOURS[method_of(
        spec["conditions"][run.condition])], mec="k")
    ax.plot([0], [0], "o", ms=5, color="k")
    bar = ax.barh([-1.3], [0.0], height=0.1, color="#D55E00")[0]
    ax.plot([0, 0], [-1.37, -1.23], color="k", lw=0.8)
    ax.text(-1.25, -1.18, "torque u", fontsize=7)
    text = ax.text(-1.25, 1.15, "", fontsize=8)
    ax.set_title(f"{spec['name']}, {run.condition} (seed {run.seed}): greedy swing-up",
                 fontsize=8)

    def update(k: int) -> None:
        th = X[k, 0]
        rod.set_data([0, math.sin(th)], [0, math.cos(th)])
        bob.set_data([math.sin(th)], [math.cos(th)])
        u = float(U[min(k, len(U) - 1), 0]) if len(U) else 0.0
        bar.set_width(1.2 * u / u_max)
        text.set_text(f"t = {t[k]:4.1f} s" + (end if k == len(t) - 1 else ""))

    end = "" if len(U) >= round(run.cfg.trial.duration / run.cfg.trial.dt) else \
        ": over-rotated, trial over"
    path = Path(out_dir) / "gif-pendulum.gif"
    return [_write_gif(fig, path, _frames(traj, run.cfg.trial.dt), update)]


def _circle(x: float, y: float, r: float, **kw: Any) -> Any:
    from matplotlib.patches import Circle

    return Circle((x, y), r, **kw)


def gif_cartpole(results_dir: Path, out_dir: Path, fmt: str = "png") -> list[Path]:
    """An animated GIF of a greedy cart-pole swing-up from the bottom (vg-learned, else
    vg-exact). ``fmt`` is ignored: animations are GIFs."""
    from matplotlib.patches import Rectangle

    results_dir = Path(results_dir)
    spec, run, traj = _gif_run(results_dir, "gif-cartpole", "cartpole",
                               ["vg-learned", "vg-exact"])
    task = make_task("cartpole", **run.cfg.task.params)
    X, U, t = traj["x"], traj["u"], traj["t"]
    x_max, L, u_max = task.params.x_max, 2.0 * task.params.l, float(task.u_max[0])
    fig = _figure(5.6, 2.9)
    ax = fig.subplots()
    ax.set_xlim(-x_max - 0.3, x_max + 0.3)
    ax.set_ylim(-1.35, 1.2)
    ax.set_aspect("equal")
    ax.set_yticks([])
    ax.set_xlabel("x (m)", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.axhline(-0.09, color="0.3", lw=1.0)
    for end in (-x_max, x_max):
        ax.plot([end, end], [-0.2, 0.15], color="k", lw=3)
    cart = ax.add_patch(Rectangle((0, -0.09), 0.36, 0.18, fc=METHOD_COLOURS[method_of(
        spec["conditions"][run.condition])], ec="k"))
    (pole,) = ax.plot([], [], color="0.15", lw=3.5, solid_capstyle="round")
    bar = ax.barh([-1.15], [0.0], height=0.1, color="#D55E00")[0]
    ax.plot([0, 0], [-1.22, -1.08], color="k", lw=0.8)
    ax.text(-x_max, -1.2, "force u", fontsize=7)
    text = ax.text(-x_max, 1.0, "", fontsize=8)
    ax.set_title(f"{spec['name']}, {run.condition} (seed {run.seed}): greedy swing-up",
                 fontsize=8)

    def update(k: int) -> None:
        x, th = X[k, 0], X[k, 2]
        cart.set_x(x - 0.18)
        pole.set_data([x, x + L * math.sin(th)], [0, L * math.cos(th)])
        u = float(U[min(k, len(U) - 1), 0]) if len(U) else 0.0
        bar.set_width(1.5 * u / u_max)
        text.set_text(f"t = {t[k]:4.1f} s" + (end if k == len(t) - 1 else ""))

    ending = _ending(task, X, round(run.cfg.trial.duration / run.cfg.trial.dt))
    end = "" if ending == "the whole trial" else ": " + ending.replace("then the ", "") + \
        ", trial over"
    path = Path(out_dir) / "gif-cartpole.gif"
    return [_write_gif(fig, path, _frames(traj, run.cfg.trial.dt), update)]


FIGURES: dict[str, Callable[[Path, Path, str], list[Path]]] = {
    "fig3": fig3,
    "fig4": fig4,
    "fig5": fig5,
    "fig6": fig6,
    "fig7a": fig7a,
    "fig7b": fig7b,
    "fig8": fig8,
    "fig9": fig9,
    "fig10": fig10,
    "gif-pendulum": gif_pendulum,
    "gif-cartpole": gif_cartpole,
}
