"""Running a spec: seeds, batches, executors (process, dask), progress and resume.

Determinism. Every (condition, seed) run gets its own ``numpy.random.SeedSequence`` made
from the spec's root seed, a stable hash of the condition's name (sha256 of its UTF-8
bytes) and the seed index (:func:`seed_sequence`); never from a worker or a batch. Runs of
one condition are grouped into batches for the core's lockstep loop
(:func:`hjbrl.core.loop.run_batch`), whose results depend only on the config and the seed
sequence. The parent process writes every file, in a fixed order, so the results are the
same bytes for any number of workers, any executor and any batch grouping.

Workers are spawned processes (never ``fork``) with BLAS/OpenMP threads set to 1 through
the environment before numpy loads; or Dask workers (``--executor dask``), the optional
``dask`` extra imported only when asked for.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import datetime as dt
import hashlib
import importlib
import math
import multiprocessing
import multiprocessing.connection
import os
import shutil
import signal
import tempfile
import threading
import time
import traceback
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from hjbrl import results
from hjbrl.core.config import RunConfig
from hjbrl.spec import Spec

DEFAULT_CORE = "hjbrl.core.loop"  # the module with run_batch / evaluate (tests swap it)
THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
               "BLIS_NUM_THREADS", "VECLIB_MAXIMUM_THREADS", "NUMEXPR_NUM_THREADS",
               "NUMBA_NUM_THREADS")
EXECUTORS = ("process", "dask")
EVAL_TAG = 0x6576616C  # "eval": evaluation start states never share a stream with training


class RunnerError(Exception):
    """Bad input found while preparing a run (exit code 2): a one-line message."""


# ---------------------------------------------------------------------------------------
# Seeds and the plan
# ---------------------------------------------------------------------------------------


def name_words(name: str) -> tuple[int, ...]:
    """A stable 128-bit hash of a condition's name as four 32-bit words."""
    digest = hashlib.sha256(name.encode("utf-8")).digest()
    return tuple(int.from_bytes(digest[i:i + 4], "little") for i in range(0, 16, 4))


def seed_entropy(root_seed: int, condition: str, seed: int) -> tuple[int, ...]:
    return (root_seed, *name_words(condition), seed)


def seed_sequence(root_seed: int, condition: str, seed: int) -> np.random.SeedSequence:
    """The SeedSequence of run (condition, seed): a function of these three values only."""
    return np.random.SeedSequence(list(seed_entropy(root_seed, condition, seed)))


def eval_generator(root_seed: int, seed: int) -> np.random.Generator:
    """Start states for ``hjbrl evaluate``: the same for every condition at a given seed
    (paired comparisons), and a stream separate from every training run."""
    return np.random.default_rng(np.random.SeedSequence([root_seed, seed, EVAL_TAG]))


@dataclass(frozen=True)
class Run:
    condition: str
    seed: int
    config: RunConfig


def plan(spec: Spec, *, seeds: int | None = None, first_seed: int = 0,
         only: Sequence[str] = ()) -> list[Run]:
    """Every (condition, seed) the command asks for, in spec order then seed order."""
    n = spec.seeds if seeds is None else seeds
    if n < 1:
        raise RunnerError(f"--seeds: must be >= 1, got {n}")
    if first_seed < 0:
        raise RunnerError(f"--first-seed: must be >= 0, got {first_seed}")
    conditions = spec.select(only)
    return [Run(c.name, k, c.config) for c in conditions
            for k in range(first_seed, first_seed + n)]


@dataclass(frozen=True)
class Batch:
    """Runs of one condition learned together in the core's lockstep loop."""

    index: int
    condition: str
    config: RunConfig
    seeds: tuple[int, ...]
    entropy: tuple[tuple[int, ...], ...]
    core: str = DEFAULT_CORE
    spec: str = ""  # the name of its spec (set by execute_all)


def make_batches(runs: Sequence[Run], root_seed: int, workers: int,
                 batch_size: int | None = None, core: str | None = None) -> list[Batch]:
    """Group runs by condition into batches of at most ``batch_size`` runs, in the order
    the workers should take them.

    The default size depends on the backend (:func:`hjbrl.core.loop.backend_for`): the
    numpy reference gains from learning many runs in lockstep, so its batches are as large
    as possible while still giving every worker a batch; the compiled fast path learns run
    after run anyway, so each of its batches is one run. The batches are ordered by their
    longest possible work first (max_trials x steps per trial x runs; stable, so a spec's
    condition order breaks ties): with one-run batches the workers then stay busy to the
    end, the last runs to start being the short ones. Results do not depend on the
    grouping or the order.
    """
    from hjbrl.core import loop

    workers = max(1, workers)
    by_condition: dict[str, list[Run]] = {}
    for run in runs:
        by_condition.setdefault(run.condition, []).append(run)
    chunks: list[tuple[str, list[Run]]] = []
    for condition, group in by_condition.items():
        size = batch_size
        if size is None:
            if loop.backend_for(group[0].config) == "fast":
                size = 1
            else:
                size = max(1, math.ceil(len(runs) / workers))
        chunks.extend((condition, group[i:i + size]) for i in range(0, len(group), size))
    batches = [Batch(index=0, condition=condition, config=chunk[0].config,
                     seeds=tuple(r.seed for r in chunk),
                     entropy=tuple(seed_entropy(root_seed, condition, r.seed) for r in chunk),
                     core=core or DEFAULT_CORE)
               for condition, chunk in chunks]
    batches.sort(key=_most_work_first)
    return [replace(b, index=i) for i, b in enumerate(batches)]


def _work_bound(cfg: Any) -> float:
    """The most control steps a run of ``cfg`` can take: max_trials x duration / dt."""
    return cfg.stop.max_trials * cfg.trial.duration / cfg.trial.dt


def _most_work_first(batch: Batch) -> float:
    """Sort key: the batch's most possible control steps, largest first."""
    return -_work_bound(batch.config) * len(batch.seeds)


# ---------------------------------------------------------------------------------------
# The worker side
# ---------------------------------------------------------------------------------------


@dataclass
class Outcome:
    """One run's result as it travels back from a worker."""

    condition: str
    seed: int
    status: str  # done | diverged | failed
    wall_s: float
    trials: dict[str, np.ndarray] | None = None
    params: dict[str, Any] | None = None
    trials_to_criterion: int | None = None
    reached: bool = False
    diverged: bool = False
    total_steps: int = 0
    error: str | None = None
    traceback: str | None = None

    def record(self) -> results.RunRecord:
        n = 0 if self.trials is None else len(self.trials["trial"])
        return results.RunRecord(
            condition=self.condition, seed=self.seed, status=self.status, trials=n,
            trials_to_criterion=self.trials_to_criterion, reached=self.reached,
            diverged=self.diverged, total_steps=self.total_steps,
            wall_s=round(self.wall_s, 3), error=self.error)


_QUEUE: Any = None  # a worker's progress queue (set by _init_worker)
PROGRESS_EVERY_S = 0.2  # a run's progress reaches the parent at most this often


def _init_worker(queue: Any) -> None:
    """A worker process: its progress queue; it ignores Ctrl-C (the parent ends the
    workers itself) and exits when the parent dies (SIGKILL leaves no orphans)."""
    global _QUEUE
    _QUEUE = queue
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parent = multiprocessing.parent_process()
    if parent is not None:
        threading.Thread(target=_exit_with, args=(parent.sentinel,), daemon=True,
                         name="hjbrl-parent-watch").start()


def _exit_with(sentinel: int) -> None:
    multiprocessing.connection.wait([sentinel])  # ready when the parent process is gone
    os._exit(1)


def run_job(batch: Batch) -> list[Outcome]:
    """Learn one batch (in a worker). A run that raises fails alone: on an exception the
    batch's runs are retried one by one, which gives the same bits (the core's contract)."""
    queue = _QUEUE
    core = importlib.import_module(batch.core)
    seqs = [np.random.SeedSequence(list(e)) for e in batch.entropy]
    start = time.perf_counter()
    last = [start] * len(seqs)
    sent = [-math.inf] * len(seqs)

    stop = batch.config.stop

    def progress(i: int, trials: int, successes: int, offset: int = 0) -> None:
        # a run's first and last trials, in between at most one message per
        # PROGRESS_EVERY_S: a message per trial would cost the parent (and so the other
        # workers' core) real CPU time
        now = last[offset + i] = time.perf_counter()
        final = successes >= stop.successes or trials >= stop.max_trials
        if queue is not None and (final or now - sent[offset + i] >= PROGRESS_EVERY_S):
            sent[offset + i] = now
            queue.put((batch.index, offset + i, trials, successes))

    try:
        out = core.run_batch(batch.config, seqs, progress=progress)
        return [_outcome(batch, i, r, last[i] - start) for i, r in enumerate(out)]
    except Exception as exc:
        if len(seqs) == 1:
            return [_failure(batch, 0, exc, time.perf_counter() - start)]
    outcomes = []
    for i, seq in enumerate(seqs):
        t0 = time.perf_counter()
        try:
            (r,) = core.run_batch(batch.config, [seq], progress=lambda j, t, s, i=i:
                                  progress(j, t, s, offset=i))
            outcomes.append(_outcome(batch, i, r, time.perf_counter() - t0))
        except Exception as exc:
            outcomes.append(_failure(batch, i, exc, time.perf_counter() - t0))
    return outcomes


def _outcome(batch: Batch, i: int, r: Any, wall: float) -> Outcome:
    return Outcome(condition=batch.condition, seed=batch.seeds[i],
                   status="diverged" if r.diverged else "done", wall_s=wall,
                   trials={k: np.asarray(v) for k, v in r.trials.items()},
                   params=dict(r.params),
                   trials_to_criterion=(None if r.trials_to_criterion is None
                                        else int(r.trials_to_criterion)),
                   reached=bool(r.reached), diverged=bool(r.diverged),
                   total_steps=int(r.total_steps))


def _failure(batch: Batch, i: int, exc: BaseException, wall: float) -> Outcome:
    return Outcome(condition=batch.condition, seed=batch.seeds[i], status="failed",
                   wall_s=wall, error=f"{type(exc).__name__}: {exc}".splitlines()[0],
                   traceback="".join(traceback.format_exception(exc)))


# ---------------------------------------------------------------------------------------
# Executors
# ---------------------------------------------------------------------------------------


@contextlib.contextmanager
def single_threaded_env() -> Iterator[None]:
    """BLAS/OpenMP threads = 1 in every process started inside (restored afterwards)."""
    saved = {k: os.environ.get(k) for k in THREAD_VARS}
    os.environ.update({k: "1" for k in THREAD_VARS})
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _start_method() -> str:
    """Spawn: a fresh interpreter per worker that inherits the environment at its start
    (a forkserver keeps the environment of whenever it was first started)."""
    return "spawn"


@contextlib.contextmanager
def process_executor(workers: int, queue: Any) -> Iterator[cf.Executor]:
    ctx = multiprocessing.get_context(_start_method())
    with single_threaded_env(), cf.ProcessPoolExecutor(
            max_workers=workers, mp_context=ctx, initializer=_init_worker,
            initargs=(queue,)) as pool:
        try:
            yield pool
        except BaseException:
            # Ctrl-C or an error: stop now. A worker survives its own KeyboardInterrupt
            # (concurrent.futures sends it back as a result) and would go on with queued
            # batches, so end the processes; finished runs are already on disk.
            procs = list((getattr(pool, "_processes", None) or {}).values())
            pool.shutdown(wait=False, cancel_futures=True)  # (forgets its processes)
            for proc in procs:
                proc.terminate()
            raise


@contextlib.contextmanager
def dask_executor(workers: int, address: str | None) -> Iterator[cf.Executor]:
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise RunnerError("--executor dask needs Dask: pip install 'hjbrl[dask]'") from None
    with contextlib.ExitStack() as stack:
        stack.enter_context(single_threaded_env())
        if address:
            try:
                client = stack.enter_context(Client(address, timeout="10s"))
            except OSError as exc:
                raise RunnerError(f"--address {address}: cannot connect: {exc}") from None
        else:
            cluster = stack.enter_context(LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=True,
                dashboard_address=None))
            client = stack.enter_context(Client(cluster))
        executor = client.get_executor(pure=False)
        try:
            yield executor
        finally:
            executor.shutdown(wait=False)


def import_dask() -> None:
    """Fail early (exit 2) when ``--executor dask`` is asked for without Dask installed."""
    try:
        from distributed import Client, LocalCluster  # noqa: F401
    except ImportError:
        raise RunnerError("--executor dask needs Dask: pip install 'hjbrl[dask]'") from None


# ---------------------------------------------------------------------------------------
# Progress
# ---------------------------------------------------------------------------------------


class Reporter(Protocol):
    def start(self, spec: Spec, batches: Sequence[Batch], skipped: int, workers: int,
              executor: str, exp_dir: Path) -> None: ...
    def trial(self, batch: int, run: int, trials: int, successes: int) -> None: ...
    def batch_done(self, batch: Batch, outcomes: Sequence[Outcome]) -> None: ...
    def finish(self) -> None: ...


class QuietReporter:
    def start(self, *args: Any) -> None:
        pass

    def trial(self, batch: int, run: int, trials: int, successes: int) -> None:
        pass

    def batch_done(self, batch: Batch, outcomes: Sequence[Outcome]) -> None:
        pass

    def finish(self) -> None:
        pass


class PlainReporter(QuietReporter):
    """A few plain lines (stdout is not a terminal): each spec's plan, each batch."""

    def __init__(self, write: Callable[[str], None]):
        self.write = write
        self.total: dict[str, int] = {}
        self.done: dict[str, int] = {}
        self.t0 = time.perf_counter()

    def start(self, spec: Spec, batches: Sequence[Batch], skipped: int, workers: int,
              executor: str, exp_dir: Path) -> None:
        self.total[spec.name] = sum(len(b.seeds) for b in batches)
        self.done[spec.name] = 0
        if not batches:
            self.write(f"{spec.name}: nothing to run, all {skipped} runs already finished "
                       f"-> {exp_dir}")
            return
        resumed = f", {skipped} already finished" if skipped else ""
        self.write(f"{spec.name}: {self.total[spec.name]} runs in {len(batches)} batches on "
                   f"{workers} {executor} workers{resumed} -> {exp_dir}")

    def batch_done(self, batch: Batch, outcomes: Sequence[Outcome]) -> None:
        self.done[batch.spec] = self.done.get(batch.spec, 0) + len(outcomes)
        trials = sum(0 if o.trials is None else len(o.trials["trial"]) for o in outcomes)
        bad = [f"seed {o.seed} {o.status}" for o in outcomes if o.status != "done"]
        seeds = seed_range(batch.seeds)
        note = f" ({', '.join(bad)})" if bad else ""
        self.write(f"  {batch.spec} {self.done[batch.spec]}/{self.total.get(batch.spec, 0)} "
                   f"runs  {batch.condition} seeds {seeds}: {trials} trials{note}  "
                   f"[{time.perf_counter() - self.t0:.1f} s]")


def seed_range(seeds: Sequence[int]) -> str:
    if len(seeds) > 1 and list(seeds) == list(range(seeds[0], seeds[-1] + 1)):
        return f"{seeds[0]}-{seeds[-1]}"
    return ",".join(map(str, seeds))


class RichReporter(QuietReporter):
    """A bar per spec (runs, trials) and a line per active run (condition, seed, trials,
    successes)."""

    def __init__(self, console: Any):
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
        )

        self.console = console
        self.progress = Progress(TextColumn("{task.description}"), BarColumn(),
                                 MofNCompleteColumn(), TextColumn("{task.fields[info]}"),
                                 TimeElapsedColumn(), console=console, transient=False)
        self.lock = threading.Lock()
        self.batches: dict[int, Batch] = {}
        self.tasks: dict[tuple[int, int], Any] = {}
        self.trials: dict[tuple[int, int], int] = {}
        self.overall: dict[str, Any] = {}  # a bar per spec
        self.done: set[tuple[int, int]] = set()  # (batch, run) with results
        self.started = False

    def start(self, spec: Spec, batches: Sequence[Batch], skipped: int, workers: int,
              executor: str, exp_dir: Path) -> None:
        self.batches.update({b.index: b for b in batches})
        total = sum(len(b.seeds) for b in batches)
        if not batches:
            self.console.print(f"[bold]{spec.name}[/]: nothing to run, all {skipped} runs "
                               f"already finished -> {exp_dir}")
            return
        resumed = f", {skipped} already finished" if skipped else ""
        self.console.print(f"[bold]{spec.name}[/]: {total} runs in {len(batches)} batches on "
                           f"{workers} {executor} workers{resumed} -> {exp_dir}")
        self.overall[spec.name] = self.progress.add_task(f"{spec.name} runs", total=total,
                                                         info="0 trials")
        if not self.started:
            self.started = True
            self.progress.start()

    def _spec_trials(self, name: str) -> int:
        return sum(n for (b, _), n in self.trials.items() if self.batches[b].spec == name)

    def trial(self, batch: int, run: int, trials: int, successes: int) -> None:
        with self.lock:
            b = self.batches[batch]
            key = (batch, run)
            if key in self.done:  # a message that arrived after its batch's results
                return
            stop = b.config.stop
            if key not in self.tasks:
                self.tasks[key] = self.progress.add_task(
                    f"  {b.condition} seed {b.seeds[run]}", total=stop.max_trials, info="")
            self.trials[key] = trials
            self.progress.update(self.tasks[key], completed=trials,
                                 info=f"{successes}/{stop.successes} successes")
            if successes >= stop.successes or trials >= stop.max_trials:
                self._drop(key)
            if b.spec in self.overall:
                self.progress.update(self.overall[b.spec],
                                     info=f"{self._spec_trials(b.spec)} trials")

    def _drop(self, key: tuple[int, int]) -> None:
        task = self.tasks.pop(key, None)
        if task is not None:
            self.progress.remove_task(task)

    def batch_done(self, batch: Batch, outcomes: Sequence[Outcome]) -> None:
        with self.lock:
            for i, o in enumerate(outcomes):
                self._drop((batch.index, i))
                self.done.add((batch.index, i))
                self.trials[(batch.index, i)] = (0 if o.trials is None
                                                 else len(o.trials["trial"]))
            if batch.spec in self.overall:
                self.progress.update(self.overall[batch.spec], advance=len(outcomes),
                                     info=f"{self._spec_trials(batch.spec)} trials")

    def finish(self) -> None:
        if self.started:
            self.started = False
            self.progress.stop()


def reporter_for(quiet: bool, console: Any = None) -> Reporter:
    """Nothing with ``quiet``; rich bars on a terminal; a few plain lines otherwise."""
    if quiet:
        return QuietReporter()
    if console is not None and console.is_terminal:
        return RichReporter(console)
    return PlainReporter(lambda line: print(line, flush=True))


# ---------------------------------------------------------------------------------------
# A results directory
# ---------------------------------------------------------------------------------------


def experiment_dir(out: Path, spec: Spec) -> Path:
    return Path(out) / spec.name


def check_out(out: Path, spec: Spec, force: bool) -> Path:
    """Can this spec write into ``out``? Raises RunnerError (exit 2) before anything is
    written: an unwritable folder, or results of a different spec without --force."""
    exp = experiment_dir(out, spec)
    probe = Path(out)
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    if not probe.is_dir():
        raise RunnerError(f"--out {out}: {probe} is not a folder")
    if exp.exists() and not exp.is_dir():
        raise RunnerError(f"--out {out}: {exp} is not a folder")
    if exp.is_dir():  # the spec's own folder too: every spec is checked before any is written
        probe = exp
    try:  # os.access is no proof (root, read-only mounts, /proc): try a temp file
        fd, tmp = tempfile.mkstemp(dir=probe, prefix=".hjbrl-probe-")
        os.close(fd)
        os.unlink(tmp)
    except OSError as exc:
        raise RunnerError(f"--out {out}: cannot write in {probe}: "
                          f"{exc.strerror or exc}") from None
    if exp.exists() and not force:
        manifest = results.read_manifest(exp)
        if manifest is None:
            if exp.is_dir() and any(exp.iterdir()):
                raise RunnerError(f"{exp}: exists and is not an hjbrl results folder; use "
                                  "another --out")
        elif manifest.get("spec_fingerprint") != spec.fingerprint():
            raise RunnerError(
                f"{exp}: holds results of a different version of spec {spec.name!r} "
                f"(fingerprint {str(manifest.get('spec_fingerprint'))[:12]}, this spec "
                f"{spec.fingerprint()[:12]}); use --force to start over or another --out")
    if exp.exists() and force and exp.is_dir() and any(exp.iterdir()) \
            and results.read_manifest(exp) is None and not (exp / "runs").is_dir():
        raise RunnerError(f"{exp}: exists and is not an hjbrl results folder; --force "
                          "only replaces hjbrl results, use another --out")
    return exp


def _now() -> str:
    return dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds")


@dataclass
class Report:
    """What :func:`execute` did for one spec."""

    exp_dir: Path
    outcomes: list[Outcome] = field(default_factory=list)
    skipped: int = 0
    summary: list[dict[str, str]] = field(default_factory=list)
    wall_s: float = 0.0
    name: str = ""  # the spec's

    @property
    def failures(self) -> list[Outcome]:
        return [o for o in self.outcomes if o.status != "done"]


def execute(spec: Spec, runs: Sequence[Run], out: Path, **options: Any) -> Report:
    """Run ``runs`` of ``spec`` into ``out/<spec.name>``, skipping finished ones: one spec of
    :func:`execute_all` (its options)."""
    (report,) = execute_all([(spec, runs)], out, **options)
    return report


class _Job:
    """One spec of an :func:`execute_all`: its folder, pending runs and batches, statuses."""

    def __init__(self, spec: Spec, runs: Sequence[Run], out: Path, force: bool):
        self.spec, self.force = spec, force
        self.exp = check_out(out, spec, force)
        self.names = [c.name for c in spec.conditions]
        done = {} if force else results.finished_runs(self.exp, self.names)
        self.pending = [r for r in runs if (r.condition, r.seed) not in done]
        self.report = Report(exp_dir=self.exp, skipped=len(runs) - len(self.pending),
                             name=spec.name)
        self.batches: list[Batch] = []
        self.remaining = 0
        self.closed = False
        self.manifest: dict[str, Any] = {}
        self.statuses: dict[tuple[str, int], str] = {}
        self.t0 = 0.0
        self.untouched = self._finished_before()

    def _finished_before(self) -> bool:
        """Nothing to run, and an earlier call finished the folder (its final manifest and
        combined files are there): then nothing is written, not even the manifest."""
        if self.pending:
            return False
        manifest = results.read_manifest(self.exp)
        return bool(manifest and manifest.get("ended")) and all(
            (self.exp / f).is_file()
            for f in (results.TRIALS_FILE, results.RUNS_FILE, results.SUMMARY_FILE))

    def open(self, argv: Sequence[str], workers: int, executor: str) -> None:
        """The folder, the resolved spec and the first manifest (every run pending)."""
        if self.force and self.exp.exists():
            shutil.rmtree(self.exp)
        self.exp.mkdir(parents=True, exist_ok=True)
        results.remove_stale_temps(self.exp)
        results.write_atomic(self.exp / results.SPEC_FILE, self.spec.resolved_yaml())
        started, self.t0 = _now(), time.perf_counter()
        self.manifest = results.manifest(self.spec, argv=argv, started=started,
                                         workers=workers, executor=executor)
        self.statuses = {(r.condition, r.seed): "pending" for r in self.pending}
        self.remaining = len(self.batches)
        results.write_manifest(self.exp, {**self.manifest,
                                          "runs": _run_statuses(self.exp, self.names,
                                                                self.statuses)})

    def record(self, outcomes: Sequence[Outcome]) -> None:
        """A finished batch: each run's folder."""
        for o in outcomes:
            results.write_run(self.exp, o.record(), o.trials, o.params)
            error = results.run_dir(self.exp, o.condition, o.seed) / "error.txt"
            if o.traceback:
                results.write_atomic(error, o.traceback)
            else:  # from an earlier attempt of this run
                error.unlink(missing_ok=True)
            self.statuses[(o.condition, o.seed)] = o.status
        self.report.outcomes.extend(outcomes)
        self.remaining -= 1

    def as_found(self) -> Report:
        """The report of an untouched folder: nothing is written, so its manifest keeps
        the provenance of the call that made the results."""
        self.closed = True
        self.report.summary = results.read_csv(self.exp / results.SUMMARY_FILE)
        return self.report

    def close(self) -> Report:
        """The combined CSVs and the final manifest (also after an interruption)."""
        self.closed = True
        max_trials = {c.name: c.config.stop.max_trials for c in self.spec.conditions}
        results.write_combined(self.exp, self.names, max_trials)
        self.report.wall_s = time.perf_counter() - self.t0
        results.write_manifest(self.exp, {**self.manifest, "ended": _now(),
                                          "wall_s": round(self.report.wall_s, 3),
                                          "runs": _run_statuses(self.exp, self.names,
                                                                self.statuses)})
        self.report.summary = results.read_csv(self.exp / results.SUMMARY_FILE)
        return self.report


def execute_all(plans: Sequence[tuple[Spec, Sequence[Run]]], out: Path, *, workers: int = 1,
                executor: str = "process", address: str | None = None, force: bool = False,
                reporter: Reporter | None = None, argv: Sequence[str] = (),
                batch_size: int | None = None, core: str | None = None,
                workers_pool: Workers | None = None) -> Iterator[Report]:
    """Run each (spec, runs) of ``plans`` into ``out/<spec.name>``, skipping finished runs;
    yield each spec's :class:`Report` as its last batch finishes.

    The batches of all the specs go to the workers in one queue, ordered by their longest
    possible work first (:func:`make_batches`' order over all of them; stable, so the
    specs' order breaks ties): no worker waits at the end of one spec while another spec
    has runs to do. A spec's wall time counts from the start of the whole call.

    ``workers_pool``: workers already started (by the CLI); otherwise they are started here.
    Files, per spec: the resolved spec and the manifest first, then each run's folder as its
    batch comes back, then the combined CSVs and the final manifest (also when interrupted).
    A failing or diverging run is recorded and the sweep goes on. A generator: nothing,
    not even the checks of the arguments (RunnerError), happens before the first ``next``.
    """
    if executor not in EXECUTORS:
        raise RunnerError(f"--executor: unknown {executor!r}; choose {' or '.join(EXECUTORS)}")
    if workers < 1:
        raise RunnerError(f"--workers: must be >= 1, got {workers}")
    if executor == "dask":
        import_dask()
    jobs = [_Job(spec, runs, out, force) for spec, runs in plans]
    queue = [(job, b) for job in jobs
             for b in make_batches(job.pending, job.spec.root_seed, workers, batch_size, core)]
    queue.sort(key=lambda jb: _most_work_first(jb[1]))
    batches = [replace(b, index=i, spec=job.spec.name) for i, (job, b) in enumerate(queue)]
    owner = {b.index: job for b, (job, _) in zip(batches, queue, strict=True)}
    for b in batches:
        owner[b.index].batches.append(b)
    reporter = reporter or QuietReporter()
    # Connect to (or start) the workers first: a bad --address writes nothing.
    if workers_pool is not None:
        workers_pool.reporter = reporter
        opened: Any = contextlib.nullcontext(workers_pool.pool if batches else None)
    else:
        opened = open_executor(executor, workers, len(batches), address, reporter)
    with opened as pool:
        try:
            for job in jobs:
                if not job.untouched:
                    job.open(argv, workers, executor)
                reporter.start(job.spec, job.batches, job.report.skipped,
                               min(workers, max(1, len(job.batches))), executor, job.exp)
            for job in jobs:
                if job.untouched:
                    yield job.as_found()
                elif not job.batches:
                    yield job.close()
            for batch, outcomes in _collect(pool, batches):
                job = owner[batch.index]
                job.record(outcomes)
                reporter.batch_done(batch, outcomes)
                if job.remaining == 0:
                    yield job.close()
        finally:
            reporter.finish()
            with contextlib.ExitStack() as closing:  # every job, even if one close fails
                for job in jobs:
                    if job.manifest and not job.closed:
                        closing.callback(job.close)


def _run_statuses(exp: Path, names: Sequence[str], statuses: dict[tuple[str, int], str]
                  ) -> list[dict[str, Any]]:
    """Every run known in the folder (finished on disk, or asked for now) with its status."""
    known = dict(statuses)
    for condition in names:
        folder = exp / "runs" / condition
        if folder.is_dir():
            for p in folder.glob("seed_*"):
                if p.name[5:].isdigit():
                    rec = results.read_run(exp, condition, int(p.name[5:]))
                    if rec is not None:
                        known[(condition, rec.seed)] = rec.status
    order = {n: i for i, n in enumerate(names)}
    rows = []
    for (condition, seed), status in sorted(known.items(),
                                            key=lambda kv: (order[kv[0][0]], kv[0][1])):
        rec = results.read_run(exp, condition, seed)
        row: dict[str, Any] = {"condition": condition, "seed": seed, "status": status}
        if rec is not None and rec.status == status:
            row["wall_s"] = rec.wall_s
            if rec.error:
                row["error"] = rec.error
        rows.append(row)
    return rows


class Workers:
    """The workers of one ``hjbrl run``, shared by all its specs (spawned once).

    For the process executor a queue carries each trial's progress from the workers to a
    thread that feeds the current spec's ``reporter.trial``. Use as a context manager.
    """

    def __init__(self, executor: str, workers: int, address: str | None = None,
                 reporter: Reporter | None = None, max_batches: int | None = None):
        self.kind, self.workers, self.address = executor, workers, address
        self.reporter: Reporter = reporter or QuietReporter()
        self.max_batches = max_batches
        self.pool: cf.Executor | None = None
        self._stack = contextlib.ExitStack()

    def __enter__(self) -> Workers:
        n = self.workers if self.max_batches is None else min(self.workers, self.max_batches)
        if n < 1:
            return self
        try:
            if self.kind == "dask":
                self.pool = self._stack.enter_context(dask_executor(n, self.address))
                return self
            ctx = multiprocessing.get_context(_start_method())
            queue = ctx.Queue()

            def drain() -> None:
                while True:
                    item = queue.get()
                    if item is None:
                        return
                    self.reporter.trial(*item)

            thread = threading.Thread(target=drain, name="hjbrl-progress", daemon=True)
            thread.start()

            def stop() -> None:
                queue.put(None)
                thread.join(timeout=5)
                queue.close()
                queue.join_thread()

            self._stack.callback(stop)
            self.pool = self._stack.enter_context(process_executor(n, queue))
        except BaseException:
            self._stack.close()
            raise
        return self

    def __exit__(self, *exc: Any) -> None:
        self._stack.__exit__(*exc)


@contextlib.contextmanager
def open_executor(executor: str, workers: int, n_batches: int, address: str | None,
                  reporter: Reporter) -> Iterator[cf.Executor | None]:
    """An executor for ``n_batches`` batches of one spec (None if there is nothing to run)."""
    if n_batches == 0:
        yield None
        return
    with Workers(executor, workers, address, reporter, max_batches=n_batches) as w:
        yield w.pool


def _collect(pool: cf.Executor | None, batches: Sequence[Batch]
             ) -> Iterator[tuple[Batch, list[Outcome]]]:
    """Yield (batch, outcomes) as batches finish."""
    if pool is None:
        return
    futures = {pool.submit(run_job, b): b for b in batches}
    try:
        for fut in cf.as_completed(futures):
            batch = futures[fut]
            try:
                outcomes = fut.result()
            except Exception as exc:  # the worker itself died (e.g. out of memory)
                outcomes = [_failure(batch, i, exc, 0.0) for i in range(len(batch.seeds))]
            yield batch, outcomes
    finally:
        for fut in futures:
            fut.cancel()


# ---------------------------------------------------------------------------------------
# Evaluating trained runs
# ---------------------------------------------------------------------------------------


def evaluate_dir(exp_dir: Path, episodes: int, *, core: str | None = None) -> Path:
    """Greedy episodes (noise off, no learning) of every finished run's final policy, from
    start states drawn from the task's distribution; writes ``eval.csv``."""
    from hjbrl import spec as spec_mod
    from hjbrl.core import tasks

    exp_dir = Path(exp_dir)
    if episodes < 1:
        raise RunnerError(f"--episodes: must be >= 1, got {episodes}")
    spec_path = exp_dir / results.SPEC_FILE
    if not spec_path.is_file():
        raise RunnerError(f"{exp_dir}: not an hjbrl results folder (no {results.SPEC_FILE})")
    try:
        spec = spec_mod.load(str(spec_path))
    except spec_mod.SpecError as exc:
        raise RunnerError(str(exc)) from None
    loop = importlib.import_module(core or DEFAULT_CORE)
    records = results.finished_runs(exp_dir, [c.name for c in spec.conditions])
    if not records:
        raise RunnerError(f"{exp_dir}: no finished runs to evaluate")
    rows: list[dict[str, Any]] = []
    n_state = None
    for (condition, seed) in records:
        cfg = spec.condition(condition).config
        task = tasks.make(cfg.task.name, **cfg.task.params)
        if n_state is not None and task.n != n_state:
            raise RunnerError(f"{exp_dir}: conditions have different state sizes; "
                              "eval.csv needs one")
        n_state = task.n
        rng = eval_generator(spec.root_seed, seed)
        x0 = np.stack([task.sample_x0(rng) for _ in range(episodes)])
        params = results.load_params(results.run_dir(exp_dir, condition, seed))
        out = loop.evaluate(cfg, params, x0)
        for e in range(episodes):
            row: dict[str, Any] = {"condition": condition, "seed": seed, "episode": e}
            row.update({f"x0_{i}": float(x0[e, i]) for i in range(task.n)})
            row.update({k: np.asarray(out[k])[e].item() for k in results.EVAL_RESULT_COLUMNS})
            rows.append(row)
    return results.write_eval(exp_dir, n_state or 0, rows)
