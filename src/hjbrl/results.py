"""Results on disk: declared CSV columns, atomic writes, the manifest, and aggregation.

Layout of ``<out>/<experiment>/``::

    spec.yaml        the resolved spec (every condition's full configuration)
    manifest.json    provenance (command, versions, git commit, seed, fingerprint, times)
                     and the status of every run
    trials.csv       one row per trial of every finished run        (TRIALS_COLUMNS)
    runs.csv         one row per finished run                        (RUNS_COLUMNS)
    summary.csv      one row per condition: trials to criterion      (SUMMARY_COLUMNS)
    runs/<condition>/seed_<k>/
        trials.csv   this run's rows of trials.csv
        params.npz   the final network parameters
        run.json     the run's outcome; written last, it marks the run as finished
    eval.csv         written by ``hjbrl evaluate``                    (eval_columns)
    plots/           written by ``hjbrl plot``

The combined CSVs are rebuilt from the run folders, in spec order of conditions and then
seed, so they are the same bytes however the runs were batched, spread over workers or
resumed. ``wall_s`` (in ``runs.csv`` and ``run.json``) is the only value allowed to differ
between otherwise identical runs; ``manifest.json`` records times and is not compared.

No learning happens here: this module only formats, writes, reads and aggregates.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import os
import tempfile
import zipfile
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

# --- CSV columns, declared once -------------------------------------------------------
# The per-trial columns of hjbrl.core.loop.TRIAL_COLUMNS (a test pins them equal).
TRIAL_COLUMNS = ("trial", "t_up", "return", "discounted_return", "duration", "steps",
                 "terminated", "success")
TRIALS_COLUMNS = ("condition", "seed", *TRIAL_COLUMNS)
RUNS_COLUMNS = ("condition", "seed", "trials", "trials_to_criterion", "reached", "diverged",
                "total_steps", "wall_s")
STAT_NAMES = ("mean", "median", "iqm")
SUMMARY_COLUMNS = ("condition", "n_runs", "n_reached", "n_censored", "max_trials",
                   *(f"{s}{suffix}" for s in STAT_NAMES for suffix in ("", "_lo", "_hi")),
                   "censored")
EVAL_RESULT_COLUMNS = ("return", "discounted_return", "t_up", "success")
NONDETERMINISTIC_COLUMNS = ("wall_s",)  # everything else is byte-identical across reruns

SPEC_FILE, MANIFEST_FILE = "spec.yaml", "manifest.json"
TRIALS_FILE, RUNS_FILE, SUMMARY_FILE, EVAL_FILE = (
    "trials.csv", "runs.csv", "summary.csv", "eval.csv")
RUN_FILE, PARAMS_FILE = "run.json", "params.npz"
FINISHED = ("done", "diverged")  # statuses of a run whose results are on disk

BOOTSTRAP_SAMPLES = 10_000
BOOTSTRAP_SEED = 0
CI_LEVEL = 0.95


def eval_columns(n: int) -> tuple[str, ...]:
    """Columns of eval.csv for a task with ``n`` state variables."""
    return ("condition", "seed", "episode", *(f"x0_{i}" for i in range(n)),
            *EVAL_RESULT_COLUMNS)


# --- atomic files ---------------------------------------------------------------------


def write_atomic(path: Path, data: bytes | str) -> None:
    """Write via a temp file in the same folder, fsync, then ``os.replace``: a reader (or
    a killed writer) never sees a partial file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if isinstance(data, str):
        data = data.encode("utf-8")
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    _fsync_dir(path.parent)


def _fsync_dir(path: Path) -> None:
    if os.name != "posix":
        return
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def remove_stale_temps(folder: Path) -> None:
    """Delete temp files a killed writer left behind (``.<name>.<random>.tmp``)."""
    for tmp in Path(folder).rglob(".*.tmp"):
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()


# --- CSV ------------------------------------------------------------------------------


def format_value(v: Any) -> str:
    """One cell: shortest round-trip floats, ``true``/``false``, empty for None/NaN-less."""
    if v is None:
        return ""
    if isinstance(v, bool | np.bool_):
        return "true" if v else "false"
    if isinstance(v, int | np.integer):
        return str(int(v))
    if isinstance(v, float | np.floating):
        return repr(float(v))
    return str(v)


def csv_text(columns: Sequence[str], rows: Iterable[Mapping[str, Any]], header: bool = True
             ) -> str:
    """CSV text with exactly ``columns``; a row with a missing or unknown key is an error."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    if header:
        writer.writerow(columns)
    cols = set(columns)
    for row in rows:
        if set(row) != cols:
            extra, missing = sorted(set(row) - cols), sorted(cols - set(row))
            raise ValueError(f"row does not match the declared columns: unknown {extra}, "
                             f"missing {missing}")
        writer.writerow([format_value(row[c]) for c in columns])
    return buf.getvalue()


def read_csv(path: Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


# --- parameters -----------------------------------------------------------------------


def flatten_params(params: Mapping[str, Any], prefix: str = "") -> dict[str, np.ndarray]:
    out: dict[str, np.ndarray] = {}
    for k, v in params.items():
        key = f"{prefix}{k}"
        if isinstance(v, Mapping):
            out.update(flatten_params(v, key + "/"))
        else:
            out[key] = np.asarray(v)
    return out


def unflatten_params(flat: Mapping[str, np.ndarray]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, v in flat.items():
        node = out
        *parents, leaf = key.split("/")
        for p in parents:
            node = node.setdefault(p, {})
        node[leaf] = v
    return out


def npz_bytes(params: Mapping[str, Any]) -> bytes:
    """A ``.npz`` readable by ``numpy.load`` with fixed zip timestamps (np.savez stamps the
    current time, which would make identical runs differ)."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_STORED) as zf:
        for name, arr in sorted(flatten_params(params).items()):
            info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.create_system = 3
            info.external_attr = 0o644 << 16
            body = io.BytesIO()
            np.lib.format.write_array(body, np.ascontiguousarray(arr), allow_pickle=False)
            zf.writestr(info, body.getvalue())
    return buf.getvalue()


def load_params(run_dir: Path) -> dict[str, Any]:
    with np.load(Path(run_dir) / PARAMS_FILE, allow_pickle=False) as data:
        return unflatten_params({k: data[k] for k in data.files})


# --- one run --------------------------------------------------------------------------


def run_dir(exp_dir: Path, condition: str, seed: int) -> Path:
    return Path(exp_dir) / "runs" / condition / f"seed_{seed}"


@dataclass(frozen=True)
class RunRecord:
    """What a finished (or failed) run left in its ``run.json``."""

    condition: str
    seed: int
    status: str  # done | diverged | failed
    trials: int = 0
    trials_to_criterion: int | None = None
    reached: bool = False
    diverged: bool = False
    total_steps: int = 0
    wall_s: float = 0.0
    error: str | None = None

    def row(self) -> dict[str, Any]:
        return {c: getattr(self, c) for c in RUNS_COLUMNS}


def trial_rows(condition: str, seed: int, trials: Mapping[str, Any]) -> list[dict[str, Any]]:
    """Rows of trials.csv from a RunResult's per-trial arrays."""
    missing = [c for c in TRIAL_COLUMNS if c not in trials]
    if missing:
        raise ValueError(f"the run's trials lack columns {missing}")
    cols = {c: np.asarray(trials[c]) for c in TRIAL_COLUMNS}
    n = len(cols["trial"])
    out = []
    for i in range(n):
        row: dict[str, Any] = {"condition": condition, "seed": seed}
        for c in TRIAL_COLUMNS:
            row[c] = cols[c][i].item()
        out.append(row)
    return out


def trials_csv(condition: str, seed: int, trials: Mapping[str, Any]) -> str:
    """``csv_text(TRIALS_COLUMNS, trial_rows(condition, seed, trials))``, the same text,
    formatted column by column (a run has thousands of trials: the parent writes every
    run, so this is its main work while the workers learn)."""
    missing = [c for c in TRIAL_COLUMNS if c not in trials]
    if missing:
        raise ValueError(f"the run's trials lack columns {missing}")
    prefix = csv_text(("condition", "seed"), [{"condition": condition, "seed": seed}],
                      header=False)[:-1]
    cells = []
    for c in TRIAL_COLUMNS:
        arr = np.asarray(trials[c])
        values = arr.tolist()  # Python bool / int / float, as .item()
        cells.append(list(map(repr, values)) if arr.dtype.kind == "f"  # as format_value
                     else [format_value(v) for v in values])
    lines = [",".join((prefix, *row)) for row in zip(*cells, strict=True)]  # equal lengths
    return ",".join(TRIALS_COLUMNS) + "\n" + "".join(line + "\n" for line in lines)


def write_run(exp_dir: Path, record: RunRecord, trials: Mapping[str, Any] | None = None,
              params: Mapping[str, Any] | None = None) -> None:
    """Write a run's folder; ``run.json`` last, so its presence means the rest is there."""
    d = run_dir(exp_dir, record.condition, record.seed)
    if trials is not None:
        write_atomic(d / TRIALS_FILE, trials_csv(record.condition, record.seed, trials))
    if params is not None:
        write_atomic(d / PARAMS_FILE, npz_bytes(params))
    write_atomic(d / RUN_FILE, json.dumps(record.__dict__, indent=1, allow_nan=True) + "\n")


def read_run(exp_dir: Path, condition: str, seed: int) -> RunRecord | None:
    path = run_dir(exp_dir, condition, seed) / RUN_FILE
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (FileNotFoundError, json.JSONDecodeError):
        return None
    record = RunRecord(**data)
    if record.status in FINISHED and not (path.parent / TRIALS_FILE).is_file():
        return None
    return record


def finished_runs(exp_dir: Path, conditions: Iterable[str]) -> dict[tuple[str, int], RunRecord]:
    """Every finished run on disk for these conditions: (condition, seed) -> record."""
    out: dict[tuple[str, int], RunRecord] = {}
    for condition in conditions:
        folder = Path(exp_dir) / "runs" / condition
        if not folder.is_dir():
            continue
        seeds = sorted(int(p.name[5:]) for p in folder.glob("seed_*") if p.name[5:].isdigit())
        for seed in seeds:
            record = read_run(exp_dir, condition, seed)
            if record is not None and record.status in FINISHED:
                out[(condition, seed)] = record
    return out


# --- combined files -------------------------------------------------------------------


def write_combined(exp_dir: Path, conditions: Sequence[str],
                   max_trials: Mapping[str, int]) -> dict[tuple[str, int], RunRecord]:
    """Rebuild trials.csv, runs.csv and summary.csv from the finished run folders."""
    exp_dir = Path(exp_dir)
    records = finished_runs(exp_dir, conditions)
    header = ",".join(TRIALS_COLUMNS) + "\n"
    parts = [header]
    for (condition, seed) in records:
        text = (run_dir(exp_dir, condition, seed) / TRIALS_FILE).read_text(encoding="utf-8")
        first, _, body = text.partition("\n")
        if first + "\n" != header:
            raise ValueError(f"{run_dir(exp_dir, condition, seed) / TRIALS_FILE}: unexpected "
                             f"columns {first!r}")
        parts.append(body)
    write_atomic(exp_dir / TRIALS_FILE, "".join(parts))
    write_atomic(exp_dir / RUNS_FILE, csv_text(RUNS_COLUMNS, (r.row() for r in records.values())))
    rows = []
    for condition in conditions:
        runs = [r for (c, _), r in records.items() if c == condition]
        rows.append(summary_row(condition, runs, max_trials[condition]))
    write_atomic(exp_dir / SUMMARY_FILE, csv_text(SUMMARY_COLUMNS, rows))
    return records


def summary_row(condition: str, runs: Sequence[RunRecord], max_trials: int) -> dict[str, Any]:
    ttc = [r.trials_to_criterion if r.reached and r.trials_to_criterion is not None else None
           for r in runs]
    stats = summarize(ttc, max_trials)
    return {"condition": condition, **stats}


# --- aggregation (pure) ---------------------------------------------------------------


def iqm(x: np.ndarray, axis: int = -1) -> np.ndarray:
    """Interquartile mean: the mean of the middle 50% (25% trimmed from each end, as in
    ``scipy.stats.trim_mean(x, 0.25)``)."""
    x = np.sort(np.asarray(x, dtype=float), axis=axis)
    n = x.shape[axis]
    cut = int(0.25 * n)
    return np.take(x, np.arange(cut, n - cut), axis=axis).mean(axis=axis)


_STATS = {"mean": lambda x: np.mean(x, axis=-1), "median": lambda x: np.median(x, axis=-1),
          "iqm": iqm}


def bootstrap_ci(values: Sequence[float], stat: str, *, samples: int = BOOTSTRAP_SAMPLES,
                 seed: int = BOOTSTRAP_SEED, level: float = CI_LEVEL) -> tuple[float, float]:
    """Percentile bootstrap CI of ``stat`` ("mean", "median" or "iqm"), fixed seed."""
    x = np.asarray(values, dtype=float)
    if x.size == 0:
        return (math.nan, math.nan)
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, x.size, size=(samples, x.size))
    boot = _STATS[stat](x[idx])
    alpha = (1.0 - level) / 2.0
    lo, hi = np.quantile(boot, [alpha, 1.0 - alpha])
    return float(lo), float(hi)


def summarize(trials_to_criterion: Sequence[int | None], max_trials: int, *,
              samples: int = BOOTSTRAP_SAMPLES, seed: int = BOOTSTRAP_SEED,
              level: float = CI_LEVEL) -> dict[str, Any]:
    """Mean, median and IQM of trials to criterion with bootstrap CIs.

    ``None`` is a run that never reached the criterion: it counts as censored at
    ``max_trials`` (so the statistics are lower bounds when ``censored`` is true).
    """
    censored = [t is None for t in trials_to_criterion]
    x = np.array([max_trials if t is None else t for t in trials_to_criterion], dtype=float)
    out: dict[str, Any] = {"n_runs": len(x), "n_reached": len(x) - sum(censored),
                           "n_censored": sum(censored), "max_trials": max_trials}
    for name in STAT_NAMES:
        if x.size:
            out[name] = float(_STATS[name](x))
            out[f"{name}_lo"], out[f"{name}_hi"] = bootstrap_ci(x, name, samples=samples,
                                                                seed=seed, level=level)
        else:
            out[name] = out[f"{name}_lo"] = out[f"{name}_hi"] = None
    out["censored"] = any(censored)
    return out


# --- manifest and spec ----------------------------------------------------------------


def read_spec(exp_dir: Path, error: type[Exception] = ValueError) -> dict[str, Any]:
    """The resolved spec of a results folder as a mapping; ``error`` (a one-line message)
    if the folder is not a results folder."""
    import yaml

    path = Path(exp_dir) / SPEC_FILE
    if not path.is_file():
        raise error(f"{exp_dir}: not an hjbrl results folder (no {SPEC_FILE})")
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    if not isinstance(data, dict) or not isinstance(data.get("conditions"), dict):
        raise error(f"{path}: not a resolved hjbrl spec")
    return data


def read_manifest(exp_dir: Path) -> dict[str, Any] | None:
    path = Path(exp_dir) / MANIFEST_FILE
    if not path.is_file():
        return None
    return json.loads(path.read_text(encoding="utf-8"))


def write_manifest(exp_dir: Path, manifest: Mapping[str, Any]) -> None:
    write_atomic(Path(exp_dir) / MANIFEST_FILE,
                 json.dumps(manifest, indent=1, allow_nan=True) + "\n")


def write_eval(exp_dir: Path, n: int, rows: Iterable[Mapping[str, Any]]) -> Path:
    path = Path(exp_dir) / EVAL_FILE
    write_atomic(path, csv_text(eval_columns(n), rows))
    return path


# --- provenance -----------------------------------------------------------------------


def git_commit() -> dict[str, Any] | None:
    """The commit (and dirty flag) of the checkout hjbrl runs from, if it runs from one."""
    import subprocess

    import hjbrl

    pkg = Path(hjbrl.__file__).resolve().parent

    def git(*args: str) -> str:
        return subprocess.run(["git", "-C", str(pkg), *args], capture_output=True, text=True,
                              check=True, timeout=10).stdout.strip()

    try:
        top = Path(git("rev-parse", "--show-toplevel"))
        if (top / "src" / "hjbrl" / "__init__.py").resolve() != pkg / "__init__.py":
            return None  # e.g. a wheel installed in a venv that sits inside some repo
        return {"commit": git("rev-parse", "HEAD"),
                "dirty": bool(git("status", "--porcelain", "--untracked-files=no"))}
    except (OSError, subprocess.SubprocessError):
        return None


def _numba_version() -> str | None:
    try:
        import numba
    except ImportError:
        return None
    return numba.__version__


def _backend(cfg: Any) -> str:
    from hjbrl.core import loop

    return loop.backend_for(cfg)


def manifest(spec: Any, *, argv: Sequence[str], started: str, workers: int, executor: str
             ) -> dict[str, Any]:
    """The provenance part of manifest.json (run statuses and end time are added later)."""
    import platform
    import sys

    import hjbrl

    return {
        "hjbrl_manifest": 1,
        "experiment": spec.name,
        "spec_fingerprint": spec.fingerprint(),
        "spec_source": spec.source,
        "root_seed": spec.root_seed,
        "command": list(argv),
        "versions": {"hjbrl": hjbrl.__version__, "numpy": np.__version__,
                     "numba": _numba_version(), "python": platform.python_version()},
        "backends": {c.name: _backend(c.config) for c in spec.conditions},
        "platform": platform.platform(),
        "environment": {k: v for k, v in sorted(os.environ.items())
                        if k.startswith("HJBRL_")},
        "executable": sys.executable,
        "git": git_commit(),
        "workers": workers,
        "executor": executor,
        "started": started,
        "ended": None,
        "wall_s": None,
    }
