"""The command line: CliRunner tests, the bad-input table, and real subprocess runs of the
installed ``hjbrl`` (including a SIGKILL mid-sweep and a resume)."""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

import hjbrl
from conftest import FAIL_SIGMA0, TINY, result_files
from hjbrl import results, runner, spec
from hjbrl.cli import app

cli = CliRunner()
HJBRL = shutil.which("hjbrl", path=str(Path(sys.executable).parent))
needs_script = pytest.mark.skipif(HJBRL is None, reason="the hjbrl console script is not "
                                  "installed next to this Python (pip install .)")


def invoke(*args: str):
    return cli.invoke(app, [str(a) for a in args])


def test_version():
    r = invoke("--version")
    assert r.exit_code == 0 and r.stdout.strip() == f"hjbrl {hjbrl.__version__}"


@pytest.mark.parametrize("command", ["", "run", "validate", "list", "show", "plot",
                                     "evaluate"])
def test_every_help_shows_an_example(command):
    r = invoke(*([command] if command else []), "--help")
    assert r.exit_code == 0
    assert "Examples:" in r.stdout and "hjbrl " in r.stdout.split("Examples:")[1]


def test_list_validate_show():
    r = invoke("list")
    assert r.exit_code == 0 and "smoke-pendulum" in r.stdout and "smoke-cartpole" in r.stdout
    r = invoke("validate", "smoke-pendulum", "smoke-cartpole.yaml")
    assert r.exit_code == 0 and r.stdout.count("ok: ") == 2
    r = invoke("show", "smoke-cartpole", "--set", "defaults.stop.max_trials=5")
    assert r.exit_code == 0
    assert "max_trials: 5" in r.stdout and "vg-learned" in r.stdout
    assert spec.loads(r.stdout.split("\n", 1)[1].split("smoke-cartpole: ")[0]).name == \
        "smoke-cartpole"  # the printed resolved spec is itself a valid spec


def test_dry_run_prints_and_writes_nothing(tiny_spec, tmp_path):
    out = tmp_path / "out"
    r = invoke("run", tiny_spec, "--out", out, "--dry-run", "--only", "vg-*", "--seeds", "3")
    assert r.exit_code == 0, r.output
    assert "fingerprint" in r.stdout and "root_seed: 7" in r.stdout
    assert "vg-exact" in r.stdout and "0-2" in r.stdout and "actor-critic  " not in r.stdout
    assert not out.exists()


def test_run_plot_evaluate_and_resume(tiny_spec, tmp_path):
    out = tmp_path / "out"
    r = invoke("run", tiny_spec, "--out", out, "--workers", "2")
    assert r.exit_code == 0, r.output
    exp = out / "tiny"
    for name in ("spec.yaml", "manifest.json", "trials.csv", "runs.csv", "summary.csv"):
        assert (exp / name).is_file()
    assert "trials to criterion" in r.stdout and "8 runs in" in r.stdout
    before = result_files(exp)
    r = invoke("run", tiny_spec, "--out", out, "--workers", "2", "--quiet")
    assert r.exit_code == 0 and r.stdout == ""
    assert result_files(exp) == before
    r = invoke("run", tiny_spec, "--out", out, "--workers", "1")
    assert "8 already finished" in r.stdout
    for fmt in ("png", "svg"):
        r = invoke("plot", exp, "--format", fmt)
        assert r.exit_code == 0, r.output
        assert (exp / "plots" / f"learning-curves.{fmt}").stat().st_size > 1000
        assert (exp / "plots" / f"trials-to-criterion.{fmt}").is_file()
    r = invoke("evaluate", exp, "--episodes", "2")
    assert r.exit_code == 0 and len(results.read_csv(exp / "eval.csv")) == 16


def test_failed_runs_exit_1_and_are_listed(write_spec, tmp_path, monkeypatch):
    monkeypatch.setattr(runner, "DEFAULT_CORE", "conftest")
    path = write_spec(TINY.replace("conditions:\n", "conditions:\n  bad:\n    policy: "
                                   f"{{sigma0: {FAIL_SIGMA0}}}\n"))
    r = invoke("run", path, "--out", tmp_path / "out", "--workers", "2")
    assert r.exit_code == 1
    assert "1 run(s) failed or diverged" in r.stderr
    assert "tiny bad seed 1: failed: RuntimeError: injected failure for seed 1" in r.stderr
    assert len(results.read_csv(tmp_path / "out/tiny/runs.csv")) == 9


def test_plot_skips_unregistered_figure_plots_with_a_warning(tiny_spec, tmp_path):
    invoke("run", tiny_spec, "--out", tmp_path, "--only", "discrete-ac", "--seeds", "1",
           "--quiet")
    exp = tmp_path / "tiny"
    text = (exp / "spec.yaml").read_text().replace("plots: [learning-curves, "
                                                   "trials-to-criterion]", "plots: [fig99]")
    (exp / "spec.yaml").write_text(text)
    r = invoke("plot", exp)
    assert r.exit_code == 0 and "'fig99' is not a registered plot yet" in r.stderr


def test_plot_registry_reads_only_results_and_takes_in_the_paper_figures():
    from hjbrl import plots

    assert {"learning-curves", "trials-to-criterion"} <= set(plots.registry())
    figures = plots._figures_module()
    if figures is not None:
        assert set(figures.FIGURES) <= set(plots.registry())
    # plots never import the runner (and so never learn)
    source = Path(plots.__file__).read_text()
    assert "runner" not in source.split('"""', 2)[2]


# --- bad input: one line, names the file and the key, exit 2, nothing written ---------

GOOD = TINY


def edit(old: str, new: str) -> str:
    assert old in GOOD, old
    return GOOD.replace(old, new, 1)


BAD = [
    # (id, spec text or None for no file, extra args, substrings the line must contain)
    ("missing-file", None, [], ["missing.yaml", "no such file or built-in spec"]),
    ("yaml-syntax", edit("  task: {name: pendulum}", "  task: {name: pendulum"), [],
     ["spec.yaml:8:11", "YAML syntax error"]),
    ("unknown-key", edit("{method: actor-critic}", "{method: actor-critic, cc: 1}"), [],
     ["spec.yaml:17:36", "conditions.actor-critic.policy.cc", "did you mean 'c'"]),
    ("unknown-top-key", edit("seeds: 2", "sedes: 2"), [],
     ["spec.yaml:4:1", "sedes", "did you mean 'seeds'"]),
    ("wrong-type", edit("seeds: 2", "seeds: two"), [], ["spec.yaml:4:1", "seeds", "integer"]),
    ("wrong-type-nested", edit("duration: 1.0", "duration: long"), [],
     ["defaults.trial.duration", "valid number"]),
    ("kappa-zero", edit("  stop:", "  value: {kappa: 0}\n  stop:"), [],
     ["spec.yaml:14:", "defaults.value.kappa", "must be > 0"]),
    ("negative-seeds", edit("seeds: 2", "seeds: -1"), [], ["spec.yaml", "seeds", ">= 1"]),
    ("negative-root-seed", edit("root_seed: 7", "root_seed: -7"), [],
     ["spec.yaml", "root_seed", ">= 0"]),
    ("dt-zero", edit("duration: 1.0", "duration: 1.0, dt: 0"), [],
     ["defaults.trial.dt", "must be > 0"]),
    ("grid-zero-centres", edit("value: {n: [5, 5]}", "value: {n: [0, 5]}"), [],
     ["defaults.networks.value.n", "at least 1"]),
    ("grid-wrong-dims", edit("value: {n: [5, 5]}", "value: {n: [5, 5, 5]}"), [],
     ["defaults.networks.value.n", "2 dimensions"]),
    ("sweep-zero-points", GOOD + "sweep: {value.kappa: []}\n", [],
     ["spec.yaml:25:9", "sweep.value.kappa", "0 points"]),
    ("sweep-unknown-key", GOOD + "sweep: {value.kapa: [0.1]}\n", [],
     ["sweep.value.kapa", "did you mean 'kappa'"]),
    ("unknown-task", edit("name: pendulum}", "name: pendlum}"), [],
     ["defaults.task.name", "pendulum, cartpole, linear"]),
    ("unknown-method", edit("{method: discrete-ac}", "{method: discrete}"), [],
     ["conditions.discrete-ac.policy.method", "actor-critic, value-gradient"]),
    ("unknown-rule", edit("  stop:", "  value: {rule: eligibility-trace}\n  stop:"), [],
     ["defaults.value.rule", "eligibility, residual-gradient, td0, symmetric"]),
    ("unknown-reward", edit("name: pendulum}", "name: pendulum, reward: height}"), [],
     ["defaults.task.reward", "cos, binary, negative-binary"]),
    ("unknown-task-param", edit("name: pendulum}", "name: pendulum, params: {muu: 0}}"), [],
     ["defaults.task.params", "muu"]),
    ("no-conditions", GOOD.split("conditions:")[0], [], ["spec.yaml", "conditions",
                                                         "no conditions"]),
    ("bad-version", edit("version: 1", "version: 3"), [], ["spec.yaml:1:1", "version"]),
    ("unsafe-name", edit("  vg-exact:", "  vg/exact:"), [], ["conditions.vg/exact", "folder"]),
    ("only-unknown", GOOD, ["--only", "vg-exat"], ["spec.yaml", "--only", "'vg-exat'",
                                                   "did you mean 'vg-exact'"]),
    ("set-malformed", GOOD, ["--set", "defaults.value.kappa"], ["spec.yaml", "--set",
                                                                "expected dotted.key=value"]),
    ("set-bad-yaml", GOOD, ["--set", "defaults.value.kappa=[0.1"], ["--set", "not valid YAML"]),
    ("set-out-of-range", GOOD, ["--set", "defaults.value.kappa=-0.5"],
     ["spec.yaml", "defaults.value.kappa (from --set)", "must be > 0"]),
    ("set-unknown-key", GOOD, ["--set", "defaults.value.kapa=0.5"],
     ["defaults.value.kapa (from --set)", "did you mean 'kappa'"]),
    ("set-unknown-condition", GOOD, ["--set", "conditions.vg-exct.policy.c=0"],
     ["--set conditions.vg-exct.policy.c", "did you mean 'vg-exact'"]),
    ("out-unwritable", GOOD, ["--out", "{tmp}/a-file/out"], ["--out", "is not a folder"]),
    ("seeds-option", GOOD, ["--seeds", "0"], ["--seeds", ">= 1"]),
    ("first-seed-option", GOOD, ["--first-seed", "-1"], ["--first-seed", ">= 0"]),
    ("max-trials-option", GOOD, ["--max-trials", "0"], ["--max-trials", ">= 1"]),
    ("workers-option", GOOD, ["--workers", "0"], ["--workers", ">= 1"]),
    ("executor-option", GOOD, ["--executor", "slurm"], ["--executor", "process or dask"]),
]


@pytest.mark.parametrize(("text", "extra", "expected"), [b[1:] for b in BAD],
                         ids=[b[0] for b in BAD])
def test_bad_input_is_one_line_exit_2_and_writes_nothing(text, extra, expected, tmp_path):
    (tmp_path / "a-file").write_text("not a folder")
    if text is None:
        path = tmp_path / "missing.yaml"
    else:
        path = tmp_path / "spec.yaml"
        path.write_text(text)
    out = tmp_path / "out"
    spec_case = not extra  # the error is in the file itself
    extra = [e.replace("{tmp}", str(tmp_path)) for e in extra]
    if "--out" not in extra:
        extra += ["--out", str(out)]
    if "--workers" not in extra:
        extra += ["--workers", "1"]
    r = invoke("run", path, *extra)
    assert r.exit_code == 2, r.output
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("error: ")
    for part in expected:
        assert part in lines[0], (part, lines[0])
    assert "Traceback" not in r.output
    assert r.stdout == ""
    assert not out.exists()
    # validate reports spec errors the same way
    if spec_case:
        v = invoke("validate", path)
        assert v.exit_code == 2 and v.stderr.strip().splitlines() == lines


def test_changed_spec_in_the_same_folder_is_refused(tiny_spec, tmp_path):
    assert invoke("run", tiny_spec, "--out", tmp_path, "--only", "discrete-ac", "--seeds",
                  "1", "-q").exit_code == 0
    before = result_files(tmp_path / "tiny")
    r = invoke("run", tiny_spec, "--out", tmp_path, "--set", "defaults.value.kappa=0.5")
    assert r.exit_code == 2 and len(r.stderr.strip().splitlines()) == 1
    assert "--force" in r.stderr and "--out" in r.stderr
    assert result_files(tmp_path / "tiny") == before


@pytest.mark.parametrize(("args", "expected"), [
    (["plot", "{tmp}"], "not an hjbrl results folder"),
    (["evaluate", "{tmp}"], "not an hjbrl results folder"),
    (["show", "nope"], "no such file or built-in spec"),
])
def test_other_commands_bad_input(args, expected, tmp_path):
    r = invoke(*[a.replace("{tmp}", str(tmp_path)) for a in args])
    assert r.exit_code == 2 and expected in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


# --- the installed script, in a subprocess --------------------------------------------


@needs_script
def test_installed_script_runs_a_builtin_spec_from_another_folder(tmp_path):
    env = dict(os.environ)
    r = subprocess.run([HJBRL, "list"], cwd=tmp_path, capture_output=True, text=True,
                       env=env, timeout=60)
    assert r.returncode == 0 and "smoke-pendulum" in r.stdout
    r = subprocess.run([HJBRL, "run", "smoke-pendulum", "--workers", "2", "--seeds", "1",
                        "--max-trials", "2"], cwd=tmp_path, capture_output=True, text=True,
                       env=env, timeout=120)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "results" / "smoke-pendulum" / "summary.csv").is_file()
    assert "smoke-pendulum: 4 runs in 4 batches on 2 process workers" in r.stdout
    r = subprocess.run([sys.executable, "-m", "hjbrl", "--version"], capture_output=True,
                       text=True, timeout=60)
    assert r.stdout.strip() == f"hjbrl {hjbrl.__version__}"


KILL = TINY.replace("duration: 1.0, success_time: 0.2", "duration: 4.0, success_time: 50") \
           .replace("max_trials: 2", "max_trials: 4")


def _start_until_a_run_finishes(path, out, workers):
    """``hjbrl run`` in a session of its own, once its first run folder is finished."""
    proc = subprocess.Popen([HJBRL, "run", str(path), "--out", str(out), "--workers",
                             str(workers), "--quiet"], start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    try:
        while not list(out.glob("tiny/runs/*/seed_*/run.json")):
            assert proc.poll() is None, "hjbrl exited before any run finished"
            assert time.monotonic() < deadline, "no run finished within 60 s"
            time.sleep(0.02)
    except BaseException:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        raise
    return proc


@needs_script
def test_resume_after_sigkill_gives_the_same_bytes(write_spec, tmp_path):
    path = write_spec(KILL, "kill.yaml")
    out = tmp_path / "killed"
    proc = _start_until_a_run_finishes(path, out, workers=1)
    os.killpg(proc.pid, signal.SIGKILL)  # the hjbrl process and its workers
    proc.wait()
    finished = len(list(out.glob("tiny/runs/*/seed_*/run.json")))
    assert 0 < finished < 8, "the kill did not land mid-sweep"
    r = subprocess.run([HJBRL, "run", str(path), "--out", str(out), "--workers", "2"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert f"{finished} already finished" in r.stdout
    s = spec.load(str(path))
    reference = runner.execute(s, runner.plan(s), tmp_path / "reference", workers=2)
    assert result_files(out / "tiny") == result_files(reference.exp_dir)
    assert not list((out / "tiny").rglob(".*.tmp"))


@needs_script
def test_workers_exit_when_the_parent_is_killed(write_spec, tmp_path):
    """SIGKILL of hjbrl alone (not its process group) leaves no orphan workers."""
    psutil = pytest.importorskip("psutil")
    path = write_spec(KILL, "kill.yaml")
    out = tmp_path / "killed"
    proc = _start_until_a_run_finishes(path, out, workers=2)
    try:
        children = psutil.Process(proc.pid).children(recursive=True)
        assert children
        proc.kill()
        proc.wait()
        _, alive = psutil.wait_procs(children, timeout=15)
        assert not alive, f"orphans: {[p.pid for p in alive]}"
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
