"""Shared fixtures for the shell tests (spec, runner, results, cli).

Also a thin "fault-injecting core": ``run_batch``/``evaluate`` that call the real
``hjbrl.core.loop`` except for marked configurations. The runner imports its core by module
name inside worker processes, so tests select it with
``monkeypatch.setattr(runner, "DEFAULT_CORE", "conftest")`` (spawned workers inherit
``sys.path``, in which pytest put this folder).
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

FAIL_SIGMA0 = 0.123  # a condition with this sigma0 raises for seed index 1
DIVERGE_SIGMA0 = 0.321  # a condition with this sigma0 reports every run as diverged

# A tiny pendulum spec: four learners, 2 seeds, 1-second trials, 2 trials, small grids.
TINY = """\
version: 1
name: tiny
description: tiny test spec
seeds: 2
root_seed: 7
defaults:
  task: {name: pendulum}
  networks:
    value: {n: [5, 5]}
    actor: {n: [5, 5]}
    model: {n: [5, 5, 2]}
  discrete: {boxes: [5, 5]}
  trial: {duration: 1.0, success_time: 0.2}
  stop: {successes: 1, max_trials: 2}
conditions:
  actor-critic:
    policy: {method: actor-critic}
  vg-exact:
    policy: {method: value-gradient, gain: exact}
  vg-learned:
    policy: {method: value-gradient, gain: learned}
  discrete-ac:
    policy: {method: discrete-ac}
plots: [learning-curves, trials-to-criterion]
"""


@pytest.fixture
def tiny_spec(tmp_path: Path) -> Path:
    path = tmp_path / "specs" / "tiny.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(TINY)
    return path


@pytest.fixture
def write_spec(tmp_path: Path) -> Callable[[str, str], Path]:
    def write(text: str, name: str = "spec.yaml") -> Path:
        path = tmp_path / "specs" / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        return path

    return write


def result_files(exp_dir: Path) -> dict[str, bytes]:
    """Every file of a results folder that must be byte-identical across reruns: all but
    manifest.json, plots, and with the wall_s column/field blanked."""
    import json

    out: dict[str, bytes] = {}
    for path in sorted(Path(exp_dir).rglob("*")):
        rel = path.relative_to(exp_dir).as_posix()
        if path.is_dir() or rel == "manifest.json" or rel.startswith("plots/"):
            continue
        data = path.read_bytes()
        if rel.endswith("runs.csv"):
            lines = data.decode().splitlines()
            col = lines[0].split(",").index("wall_s")
            data = "\n".join(",".join(c for i, c in enumerate(line.split(",")) if i != col)
                             for line in lines).encode()
        elif rel.endswith("run.json"):
            record = json.loads(data)
            record.pop("wall_s")
            data = json.dumps(record, sort_keys=True).encode()
        out[rel] = data
    return out


# --- the fault-injecting core (imported by name in worker processes) ------------------


def run_batch(cfg, seeds, *, progress=None):
    from hjbrl.core import loop

    if cfg.policy.sigma0 == FAIL_SIGMA0 and any(s.entropy[-1] == 1 for s in seeds):
        raise RuntimeError("injected failure for seed 1")
    out = loop.run_batch(cfg, seeds, progress=progress)
    if cfg.policy.sigma0 == DIVERGE_SIGMA0:
        for r in out:
            r.diverged = True
    return out


def evaluate(cfg, params, x0):
    from hjbrl.core import loop

    return loop.evaluate(cfg, params, np.asarray(x0))


@pytest.fixture(autouse=True)
def _no_stray_threads_env(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests run the CLI in-process; keep COLUMNS wide so rich does not wrap lines."""
    monkeypatch.setenv("COLUMNS", os.environ.get("COLUMNS", "200"))
