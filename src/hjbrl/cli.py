"""The ``hjbrl`` command line: parse, call the library, write. No maths here.

Exit codes: 0 every run finished; 1 some runs failed or diverged (the rest are written
and the failures listed at the end); 2 bad input (one line on stderr, nothing written).
"""

from __future__ import annotations

import contextlib
import os
import sys
from pathlib import Path
from typing import Annotated, NoReturn

import typer
from rich.console import Console
from rich.table import Table

import hjbrl
from hjbrl import figures, plots, report, results, runner, spec
from hjbrl.spec import SpecError


def _examples(*lines: str) -> str:
    """An epilog click prints as is (the \\b paragraph marker stops re-wrapping)."""
    return "Examples:\n\n\b\n" + "\n".join(f"  {line}" for line in lines)


app = typer.Typer(
    name="hjbrl",
    help="Reproduce Doya (2000), Reinforcement Learning in Continuous Time and Space, from "
         "YAML experiment specs.",
    epilog=_examples("hjbrl list", "hjbrl run smoke-pendulum",
                     "hjbrl plot results/smoke-pendulum", "hjbrl COMMAND --help"),
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    context_settings={"help_option_names": ["-h", "--help"]},
)

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
BAD_INPUT = (SpecError, runner.RunnerError, plots.PlotError, figures.FigureError,
             report.ReportError)


def _console() -> Console:
    return Console(highlight=False, soft_wrap=True)


def _fail(exc: BaseException | str) -> NoReturn:
    """Bad input: one line on stderr, exit code 2."""
    message = " ".join(str(exc).split("\n"))
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(EXIT_BAD_INPUT)


def _default_workers() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def _version(value: bool) -> None:
    if value:
        typer.echo(f"hjbrl {hjbrl.__version__}")
        raise typer.Exit()


@app.callback()
def _main(
    version: Annotated[bool, typer.Option("--version", callback=_version, is_eager=True,
                                          help="Show the version and exit.")] = False,
) -> None:
    """Reproduce Doya (2000), Reinforcement Learning in Continuous Time and Space, from YAML
    experiment specs."""


# ---------------------------------------------------------------------------------------
# run
# ---------------------------------------------------------------------------------------


def _load_all(refs: list[str], sets: list[str], max_trials: int | None = None
              ) -> list[spec.Spec]:
    loaded = []
    for ref in refs:
        try:
            loaded.append(spec.load(ref, sets, max_trials=max_trials))
        except SpecError as exc:
            _fail(exc)
    return loaded


def _select(specs: list[spec.Spec], only: list[str]) -> list[tuple[spec.Spec, tuple[str, ...]]]:
    """Each spec with the --only patterns that match it. One spec: every pattern must match
    (the error suggests a name). Several: every pattern must match in at least one of them,
    and specs that match none of the patterns are left out."""
    if not only:
        return [(s, ()) for s in specs]
    if len(specs) == 1:
        specs[0].select(only)  # raises SpecError naming the unmatched pattern
        return [(specs[0], tuple(only))]

    def matches(s: spec.Spec, pattern: str) -> bool:
        try:
            s.select([pattern])
        except SpecError:
            return False
        return True

    for pattern in only:
        if not any(matches(s, pattern) for s in specs):
            names = sorted({c.name for s in specs for c in s.conditions})
            raise SpecError(", ".join(s.source for s in specs), "--only",
                            f"no condition {pattern!r} in any of these specs"
                            f"{spec.suggest(pattern, names)}; conditions: "
                            f"{', '.join(names)}")
    chosen = [(s, tuple(p for p in only if matches(s, p))) for s in specs]
    return [(s, sel) for s, sel in chosen if sel]


def _runs_table(s: spec.Spec, runs: list[runner.Run], exp_dir: Path | None = None) -> Table:
    done = {} if exp_dir is None else results.finished_runs(exp_dir,
                                                             [c.name for c in s.conditions])
    table = Table(title=f"{s.name}: {len(runs)} runs", title_justify="left")
    for col in ("condition", "seeds", "task", "method", "settings", "status"):
        table.add_column(col, overflow="fold")
    by_condition: dict[str, list[int]] = {}
    for r in runs:
        by_condition.setdefault(r.condition, []).append(r.seed)
    for name, seeds in by_condition.items():
        c = s.condition(name)
        cfg = c.config
        method = cfg.policy.method
        if method == "value-gradient":
            method += f" ({cfg.policy.gain} gain)"
        n_done = sum((name, k) in done for k in seeds)
        status = "pending" if n_done == 0 else f"{n_done}/{len(seeds)} finished"
        table.add_row(name, runner.seed_range(seeds), cfg.task.name, method,
                      _settings(c.overrides), status)
    return table


def _settings(overrides: dict, prefix: str = "") -> str:
    items = []
    for k, v in overrides.items():
        key = f"{prefix}{k}"
        if key == "task.name":
            continue
        if isinstance(v, dict) and v and key != "task.params":
            items.append(_settings(v, key + "."))
        else:
            items.append(f"{key}={v}")
    return "\n".join(i for i in items if i)


def _summary_table(name: str, rows: list[dict[str, str]]) -> Table:
    table = Table(title=f"{name}: trials to criterion (censored runs count as max trials)",
                  title_justify="left")
    for col in ("condition", "runs", "reached", "median [95% CI]", "IQM", "mean"):
        table.add_column(col, justify="left" if col == "condition" else "right")

    def num(v: str) -> str:
        return "-" if v == "" else f"{float(v):.1f}"

    for r in rows:
        flag = " *" if r["censored"] == "true" else ""
        table.add_row(r["condition"], r["n_runs"], r["n_reached"],
                      f"{num(r['median'])} [{num(r['median_lo'])}, {num(r['median_hi'])}]{flag}",
                      num(r["iqm"]), num(r["mean"]))
    return table


@app.command(epilog=_examples(
    "hjbrl run smoke-pendulum --workers 2 --out results",
    "hjbrl run smoke-pendulum smoke-cartpole --seeds 3 --max-trials 10",
    "hjbrl run smoke-pendulum --only vg-exact --set defaults.value.kappa=0.5 --dry-run",
    "hjbrl run smoke-pendulum --executor dask --address tcp://scheduler:8786"))
def run(
    specs: Annotated[list[str], typer.Argument(
        metavar="SPEC", show_default=False, help="Spec files or built-in spec names.")],
    out: Annotated[Path, typer.Option(
        metavar="DIR", help="Results folder; each spec writes OUT/<name>/.")] = Path("results"),
    workers: Annotated[int | None, typer.Option(
        metavar="N", show_default=False,
        help="Worker processes [default: number of cores].")] = None,
    seeds: Annotated[int | None, typer.Option(
        metavar="N", show_default=False,
        help="Seeds per condition [default: the spec's].")] = None,
    first_seed: Annotated[int, typer.Option(
        metavar="S", help="Index of the first seed.")] = 0,
    only: Annotated[list[str] | None, typer.Option(
        metavar="CONDITION", show_default=False,
        help="Run only this condition (its expanded name, its name in the file, or a "
             "glob); repeatable.")] = None,
    max_trials: Annotated[int | None, typer.Option(
        metavar="N", show_default=False,
        help="Set stop.max_trials in every condition (changes the spec).")] = None,
    set_: Annotated[list[str] | None, typer.Option(
        "--set", metavar="KEY=VALUE", show_default=False,
        help="Override a spec key (the value is parsed as YAML), e.g. "
             "defaults.value.kappa=0.5; repeatable.")] = None,
    force: Annotated[bool, typer.Option(
        "--force", help="Delete earlier results of this spec in OUT and start over.")] = False,
    dry_run: Annotated[bool, typer.Option(
        "--dry-run", help="Print the resolved spec and the runs, then exit.")] = False,
    executor: Annotated[str, typer.Option(
        metavar="process|dask",
        help="Local worker processes, or a Dask cluster.")] = "process",
    address: Annotated[str | None, typer.Option(
        metavar="URL", show_default=False,
        help="Dask scheduler, e.g. tcp://host:8786 [default: a local cluster of --workers "
             "processes].")] = None,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No progress output.")] = False,
) -> None:
    """Run experiment specs; finished runs in OUT are skipped (resume)."""
    loaded = _load_all(specs, set_ or [], max_trials)
    try:
        if executor not in runner.EXECUTORS:
            raise runner.RunnerError(f"--executor: unknown {executor!r}; choose "
                                     f"{' or '.join(runner.EXECUTORS)}")
        if address and executor != "dask":
            raise runner.RunnerError("--address: only with --executor dask")
        n_workers = _default_workers() if workers is None else workers
        if n_workers < 1:
            raise runner.RunnerError(f"--workers: must be >= 1, got {n_workers}")
        plans = [(s, runner.plan(s, seeds=seeds, first_seed=first_seed, only=sel))
                 for s, sel in _select(loaded, only or [])]
        names = [s.name for s, _ in plans]
        if len(set(names)) != len(names):
            raise runner.RunnerError(f"two specs share the name {names!r}: they would write "
                                     "the same folder; run them separately")
        for s, _ in plans:
            runner.check_out(out, s, force)
        if executor == "dask" and not dry_run:
            runner.import_dask()
    except BAD_INPUT as exc:
        _fail(exc)

    console = _console()
    if dry_run:
        for s, runs in plans:
            console.print(f"# {s.source} (fingerprint {s.fingerprint()[:12]})")
            console.print(s.resolved_yaml(), markup=False)
            exp = runner.experiment_dir(out, s)
            console.print(_runs_table(s, runs, exp if exp.is_dir() else None))
        return

    failures: list[tuple[str, runner.Outcome]] = []
    stack = contextlib.ExitStack()
    try:
        # one set of workers for every spec: spawned (or connected to) once
        pool = stack.enter_context(runner.Workers(executor, n_workers, address))
    except runner.RunnerError as exc:
        _fail(exc)
    with stack:
        # every spec's batches in one queue (longest first); each spec's table as it ends
        reports = stack.enter_context(contextlib.closing(runner.execute_all(
            plans, out, workers=n_workers, executor=executor, address=address, force=force,
            reporter=runner.reporter_for(quiet, console), argv=sys.argv, workers_pool=pool)))
        try:
            for rep in reports:
                failures.extend((rep.name, o) for o in rep.failures)
                if not quiet:
                    console.print(_summary_table(rep.name, rep.summary))
                    done = f", {rep.skipped} already finished" if rep.skipped else ""
                    console.print(f"{len(rep.outcomes)} runs in {rep.wall_s:.1f} s"
                                  f"{done}; results in {rep.exp_dir}")
        except runner.RunnerError as exc:
            _fail(exc)
    if failures:
        typer.echo(f"{len(failures)} run(s) failed or diverged:", err=True)
        for name, o in failures:
            why = o.error or "weights diverged"
            typer.echo(f"  {name} {o.condition} seed {o.seed}: {o.status}: {why}", err=True)
        raise typer.Exit(EXIT_FAILED)


# ---------------------------------------------------------------------------------------
# validate, list, show
# ---------------------------------------------------------------------------------------


@app.command(epilog=_examples("hjbrl validate experiments/smoke/*.yaml",
                             "hjbrl validate smoke-pendulum --set defaults.value.kappa=0.5"))
def validate(
    specs: Annotated[list[str], typer.Argument(metavar="SPEC", show_default=False,
                                               help="Spec files or built-in spec names.")],
    set_: Annotated[list[str] | None, typer.Option(
        "--set", metavar="KEY=VALUE", help="Override a spec key first; repeatable.",
        show_default=False)] = None,
) -> None:
    """Check specs without running them (exit 2 on the first bad one)."""
    for s in _load_all(specs, set_ or []):
        unknown = [p for p in s.plots if p not in plots.registry()]
        note = f"; warning: unknown plots {', '.join(unknown)}" if unknown else ""
        typer.echo(f"ok: {s.source}: {s.name}, {len(s.conditions)} conditions x {s.seeds} "
                   f"seeds = {len(s.conditions) * s.seeds} runs{note}")


@app.command(name="list", epilog=_examples("hjbrl list"))
def list_() -> None:
    """List the built-in specs (hjbrl run NAME runs one)."""
    table = Table(title="built-in specs", title_justify="left")
    for col in ("name", "conditions", "runs", "description"):
        table.add_column(col, overflow="fold")
    builtins = spec.builtin_specs()
    for name, path in builtins.items():
        try:
            s = spec.load(str(path))
            table.add_row(name, str(len(s.conditions)), str(len(s.conditions) * s.seeds),
                          s.description)
        except SpecError as exc:
            table.add_row(name, "-", "-", f"invalid: {exc}")
    console = _console()
    console.print(table)
    folders = ", ".join(str(d) for d in spec.builtin_dirs())
    console.print(f"{len(builtins)} specs from {folders}; hjbrl show NAME prints one")


@app.command(epilog=_examples("hjbrl show smoke-cartpole",
                             "hjbrl show smoke-pendulum --set conditions.vg-exact.policy.c=0"))
def show(
    spec_ref: Annotated[str, typer.Argument(metavar="SPEC", show_default=False,
                                            help="A spec file or built-in spec name.")],
    set_: Annotated[list[str] | None, typer.Option(
        "--set", metavar="KEY=VALUE", help="Override a spec key first; repeatable.",
        show_default=False)] = None,
) -> None:
    """Print a spec resolved (every condition's full settings) and its runs."""
    (s,) = _load_all([spec_ref], set_ or [])
    console = _console()
    console.print(f"# {s.source} (fingerprint {s.fingerprint()[:12]})")
    console.print(s.resolved_yaml(), markup=False)
    console.print(_runs_table(s, runner.plan(s)))


# ---------------------------------------------------------------------------------------
# plot, evaluate
# ---------------------------------------------------------------------------------------


@app.command(epilog=_examples("hjbrl plot results/smoke-pendulum",
                             "hjbrl plot results/smoke-pendulum results/smoke-cartpole "
                             "--format svg"))
def plot(
    results_dirs: Annotated[list[Path], typer.Argument(metavar="RESULTS_DIR",
                                                       show_default=False,
                                                       help="Folders written by hjbrl run.")],
    format_: Annotated[str, typer.Option(
        "--format", metavar="png|svg|pdf", help="Image format.")] = "png",
) -> None:
    """Draw the plots a results folder's spec asks for into RESULTS_DIR/plots/."""
    try:
        if format_ not in plots.FORMATS:
            raise plots.PlotError(f"--format: unknown {format_!r}; choose one of "
                                  f"{', '.join(plots.FORMATS)}")
        todo = [(d, *plots.requested(d)) for d in results_dirs]
        for d, names, unknown in todo:
            for name in unknown:
                typer.echo(f"warning: {d / results.SPEC_FILE}: plots: {name!r} is not a "
                           f"registered plot yet, skipped (registered: "
                           f"{', '.join(plots.registry())})", err=True)
            for path in plots.plot(d, names, format_):
                typer.echo(str(path))
    except BAD_INPUT as exc:
        _fail(exc)


@app.command(epilog=_examples("hjbrl evaluate results/smoke-pendulum --episodes 20"))
def evaluate(
    results_dir: Annotated[Path, typer.Argument(metavar="RESULTS_DIR", show_default=False,
                                                help="A folder written by hjbrl run.")],
    episodes: Annotated[int, typer.Option(metavar="N", help="Greedy episodes per run.")] = 10,
) -> None:
    """Run every trained run's final policy with noise off; writes RESULTS_DIR/eval.csv."""
    try:
        path = runner.evaluate_dir(results_dir, episodes)
    except BAD_INPUT as exc:
        _fail(exc)
    typer.echo(str(path))


@app.command(name="report", epilog=_examples(
    "hjbrl report                      # every results folder under results/",
    "hjbrl report results/fig5 results/fig10 --out results/REPRODUCTION.md"))
def report_(
    results_dirs: Annotated[list[Path] | None, typer.Argument(
        metavar="[RESULTS_DIR]...", show_default=False,
        help="Folders written by hjbrl run (default: every one under --root).")] = None,
    root: Annotated[Path, typer.Option(metavar="DIR", help="Where to look for results "
                                       "folders when none are given.")] = Path("results"),
    out: Annotated[Path | None, typer.Option(metavar="FILE", help="The report "
                                             "(default: ROOT/REPRODUCTION.md).")] = None,
) -> None:
    """Write REPRODUCTION.md: each claim of the paper, what was measured, and a verdict."""
    try:
        dirs = list(results_dirs or report.find_results(root))
        if not dirs:
            raise report.ReportError(f"{root}: no results folders (run hjbrl run first)")
        path = report.write_report(dirs, out or root / "REPRODUCTION.md")
    except BAD_INPUT as exc:
        _fail(exc)
    typer.echo(str(path))


@app.command(epilog=_examples("hjbrl bench", "hjbrl bench --task cartpole --method vg-exact",
                             "hjbrl bench --paper"))
def bench(
    task: Annotated[str | None, typer.Option(metavar="TASK", help="pendulum or cartpole "
                                             "(default: both).")] = None,
    method: Annotated[str | None, typer.Option(metavar="METHOD", help="e.g. vg-exact, "
                                               "vg-learned, actor-critic (default: all).")
                      ] = None,
    paper: Annotated[bool, typer.Option("--paper", help="Also time the whole paper "
                                        "(fig5 ... fig10) with 1 and 2 workers, twice each, "
                                        "alternating: about 8 minutes."
                                        )] = False,
) -> None:
    """Measure learning throughput (run-steps per second) against the straightforward
    baseline, in one process run; prints ratios and the basis-count table."""
    from hjbrl import bench as bench_mod

    try:
        typer.echo(bench_mod.main(task, method))
        if paper:
            typer.echo("")
            typer.echo(bench_mod.paper())
    except (ValueError, ImportError) as exc:
        _fail(exc)


def main() -> None:
    """Console-script entry point."""
    app(prog_name="hjbrl")
