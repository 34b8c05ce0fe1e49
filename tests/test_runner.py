"""The runner: seeds, batches, byte identity over workers/batches/executors, failures,
resume, progress and evaluation. Uses the real core with a tiny spec (see conftest.TINY)."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

from conftest import DIVERGE_SIGMA0, FAIL_SIGMA0, TINY, result_files
from hjbrl import results, runner, spec


def test_seed_sequences_depend_only_on_root_condition_and_seed():
    # pinned: sha256 of the UTF-8 name, never Python's (salted) hash()
    assert runner.name_words("vg-exact") == (3132322076, 281356315, 1023545868, 3475048519)
    seq = runner.seed_sequence(7, "vg-exact", 3)
    assert seq.generate_state(2).tolist() == [2580205304, 4292768614]
    assert runner.seed_sequence(7, "vg-exact", 3).entropy == seq.entropy
    others = [runner.seed_sequence(8, "vg-exact", 3), runner.seed_sequence(7, "vg-exac", 3),
              runner.seed_sequence(7, "vg-exact", 4)]
    assert all(o.generate_state(2).tolist() != [2580205304, 4292768614] for o in others)


def test_batches_group_one_condition_and_carry_each_runs_own_seed():
    s = spec.loads(TINY)
    runs = runner.plan(s, seeds=3, first_seed=2)
    assert [(r.condition, r.seed) for r in runs[:3]] == [("actor-critic", k) for k in (2, 3, 4)]
    for workers, size in ((1, 12), (2, 3), (5, 3), (12, 1), (100, 1)):
        batches = runner.make_batches(runs, s.root_seed, workers)
        assert all(len(b.seeds) <= size for b in batches)
        assert all(len({runs_by(b)}) == 1 for b in batches)
        assert sorted((b.condition, k) for b in batches for k in b.seeds) == \
            sorted((r.condition, r.seed) for r in runs)
        for b in batches:
            for k, e in zip(b.seeds, b.entropy, strict=True):
                assert e == runner.seed_entropy(s.root_seed, b.condition, k)


def runs_by(batch):
    return batch.condition


def _run(path, out, **kw):
    s = spec.load(str(path))
    only = kw.pop("only", ())
    seeds = kw.pop("seeds", None)
    return runner.execute(s, runner.plan(s, only=only, seeds=seeds), out, **kw)


def test_identical_bytes_for_1_and_2_workers_and_any_batching(tiny_spec, tmp_path):
    a = _run(tiny_spec, tmp_path / "w1", workers=1)
    b = _run(tiny_spec, tmp_path / "w2", workers=2)
    c = _run(tiny_spec, tmp_path / "b1", workers=2, batch_size=1)
    assert not a.failures
    files = result_files(a.exp_dir)
    assert "trials.csv" in files and "runs/vg-learned/seed_1/params.npz" in files
    assert len([f for f in files if f.endswith("params.npz")]) == 8
    assert files == result_files(b.exp_dir) == result_files(c.exp_dir)
    # what the results hold
    header = (a.exp_dir / "trials.csv").read_text().splitlines()[0]
    assert header == ",".join(results.TRIALS_COLUMNS)
    summary = results.read_csv(a.exp_dir / "summary.csv")
    assert [r["condition"] for r in summary] == ["actor-critic", "vg-exact", "vg-learned",
                                                 "discrete-ac"]
    manifest = json.loads((a.exp_dir / "manifest.json").read_text())
    assert manifest["spec_fingerprint"] == spec.load(str(tiny_spec)).fingerprint()
    assert manifest["root_seed"] == 7 and manifest["versions"]["numpy"] == np.__version__
    assert {r["status"] for r in manifest["runs"]} == {"done"} and len(manifest["runs"]) == 8
    assert manifest["ended"] and manifest["wall_s"] >= 0


def test_a_run_in_a_batch_equals_the_run_alone(tiny_spec):
    from hjbrl.core import loop

    s = spec.load(str(tiny_spec))
    cond = s.condition("vg-learned")
    batch = runner.make_batches(runner.plan(s, only=["vg-learned"]), s.root_seed, 1,
                                batch_size=10)[0]
    assert len(batch.seeds) == 2
    together = runner.run_job(batch)
    alone = loop.run_batch(cond.config, [runner.seed_sequence(s.root_seed, cond.name, 1)])[0]
    for k in results.TRIAL_COLUMNS:
        np.testing.assert_array_equal(together[1].trials[k], alone.trials[k])


@pytest.mark.skipif(importlib.util.find_spec("distributed") is None,
                    reason="dask[distributed] is not installed (pip install 'hjbrl[dask]')")
def test_dask_local_cluster_gives_the_same_bytes(tiny_spec, tmp_path):
    a = _run(tiny_spec, tmp_path / "process", workers=2, only=["vg-exact", "discrete-ac"])
    b = _run(tiny_spec, tmp_path / "dask", workers=2, executor="dask",
             only=["vg-exact", "discrete-ac"])
    assert not b.failures
    assert result_files(a.exp_dir) == result_files(b.exp_dir)


def test_dask_missing_is_a_one_line_error(monkeypatch, tiny_spec, tmp_path):
    import builtins

    real = builtins.__import__

    def fake(name, *args, **kwargs):
        if name.startswith("distributed"):
            raise ImportError(name)
        return real(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", fake)
    with pytest.raises(runner.RunnerError, match=r"pip install 'hjbrl\[dask\]'"):
        _run(tiny_spec, tmp_path, executor="dask")
    assert not (tmp_path / "tiny").exists()


FAULTY = TINY.replace("conditions:\n", f"""conditions:
  fails-seed-1:
    policy: {{method: value-gradient, sigma0: {FAIL_SIGMA0}}}
  diverges:
    policy: {{method: value-gradient, sigma0: {DIVERGE_SIGMA0}}}
""")


def test_a_failing_run_does_not_stop_the_sweep(write_spec, tmp_path, monkeypatch):
    monkeypatch.setattr(runner, "DEFAULT_CORE", "conftest")
    report = _run(write_spec(FAULTY), tmp_path, workers=2)
    status = {(o.condition, o.seed): o.status for o in report.outcomes}
    assert status[("fails-seed-1", 1)] == "failed"
    assert status[("fails-seed-1", 0)] == "done"  # retried alone, unaffected
    assert status[("diverges", 0)] == status[("diverges", 1)] == "diverged"
    assert sum(s == "done" for s in status.values()) == 9
    failed = [o for o in report.failures if o.status == "failed"]
    assert failed[0].error == "RuntimeError: injected failure for seed 1"
    exp = report.exp_dir
    assert "injected failure" in (exp / "runs/fails-seed-1/seed_1/error.txt").read_text()
    runs_csv = results.read_csv(exp / "runs.csv")
    assert len(runs_csv) == 11  # the failed run has no results; diverged ones do
    assert [r["diverged"] for r in runs_csv if r["condition"] == "diverges"] == ["true"] * 2
    manifest = json.loads((exp / "manifest.json").read_text())
    entry = next(r for r in manifest["runs"] if r["condition"] == "fails-seed-1"
                 and r["seed"] == 1)
    assert entry["status"] == "failed" and "injected" in entry["error"]
    # the healthy seed 0 is the same bits as in a clean batch
    clean = _run(write_spec(FAULTY.replace(str(FAIL_SIGMA0), str(FAIL_SIGMA0)), "same.yaml"),
                 tmp_path / "again", workers=1, only=["fails-seed-1"], seeds=1)
    assert (clean.exp_dir / "runs/fails-seed-1/seed_0/trials.csv").read_bytes() == \
        (exp / "runs/fails-seed-1/seed_0/trials.csv").read_bytes()
    # a failed run is retried on resume
    again = _run(write_spec(FAULTY), tmp_path, workers=1)
    assert [(o.condition, o.seed) for o in again.outcomes] == [("fails-seed-1", 1)]


def test_resume_skips_finished_runs_and_gives_the_same_bytes(tiny_spec, tmp_path):
    whole = _run(tiny_spec, tmp_path / "whole", workers=2)
    part = tmp_path / "part"
    first = _run(tiny_spec, part, workers=2, only=["vg-exact", "discrete-ac"], seeds=1)
    assert len(first.outcomes) == 2
    # a half-written run (no run.json) and a stray temp file are redone / removed
    (results.run_dir(part / "tiny", "vg-exact", 0) / "run.json").unlink()
    (part / "tiny" / ".trials.csv.x.tmp").write_text("partial")
    rest = _run(tiny_spec, part, workers=2)
    assert rest.skipped == 1 and len(rest.outcomes) == 7
    assert result_files(whole.exp_dir) == result_files(rest.exp_dir)


def test_a_resume_with_nothing_to_run_writes_nothing(tiny_spec, tmp_path):
    """The manifest keeps the provenance (command, commit) of the run that made the results."""
    first = _run(tiny_spec, tmp_path, workers=1, only=["discrete-ac"], seeds=1)
    files = {p: (p.read_bytes(), p.stat().st_mtime_ns)
             for p in sorted(first.exp_dir.rglob("*")) if p.is_file()}
    again = _run(tiny_spec, tmp_path, workers=1, only=["discrete-ac"], seeds=1)
    assert again.skipped == 1 and not again.outcomes
    assert again.summary == first.summary and again.name == "tiny"
    assert files == {p: (p.read_bytes(), p.stat().st_mtime_ns)
                     for p in sorted(first.exp_dir.rglob("*")) if p.is_file()}
    # a folder whose runs all finished but whose combining was cut short is finished now
    (first.exp_dir / "summary.csv").unlink()
    third = _run(tiny_spec, tmp_path, workers=1, only=["discrete-ac"], seeds=1)
    assert third.summary == first.summary


def test_a_changed_spec_is_refused_unless_forced(tiny_spec, tmp_path):
    _run(tiny_spec, tmp_path, workers=1, only=["discrete-ac"], seeds=1)
    changed = spec.load(str(tiny_spec), ["defaults.value.kappa=0.5"])
    with pytest.raises(runner.RunnerError, match=r"different version.*--force.*--out"):
        runner.check_out(tmp_path, changed, force=False)
    report = runner.execute(changed, runner.plan(changed, only=["discrete-ac"], seeds=1),
                            tmp_path, force=True)
    assert len(report.outcomes) == 1
    manifest = json.loads((tmp_path / "tiny" / "manifest.json").read_text())
    assert manifest["spec_fingerprint"] == changed.fingerprint()


def test_refuses_a_folder_that_is_not_hjbrl_results(tiny_spec, tmp_path):
    (tmp_path / "tiny").mkdir()
    (tmp_path / "tiny" / "precious.txt").write_text("mine")
    s = spec.load(str(tiny_spec))
    for force in (False, True):
        with pytest.raises(runner.RunnerError, match="not an hjbrl results folder"):
            runner.check_out(tmp_path, s, force=force)
    assert (tmp_path / "tiny" / "precious.txt").exists()


class Recorder:
    def __init__(self):
        self.trials, self.batches, self.started, self.finished = [], [], 0, 0

    def start(self, *args):
        self.started += 1

    def trial(self, *item):
        self.trials.append(item)

    def batch_done(self, batch, outcomes):
        self.batches.append((batch.condition, [o.seed for o in outcomes]))

    def finish(self):
        self.finished += 1


def test_progress_reaches_the_parent_from_worker_processes(tiny_spec, tmp_path):
    rec = Recorder()
    report = _run(tiny_spec, tmp_path, workers=2, reporter=rec, batch_size=2)
    n_trials = len(results.read_csv(report.exp_dir / "trials.csv"))
    assert len({(b, r) for b, r, _, _ in rec.trials}) == 8  # every run's first trial
    assert len(rec.trials) <= n_trials  # then at most one per PROGRESS_EVERY_S
    assert rec.started == rec.finished == 1 and len(rec.batches) == 4
    assert all(trials >= 1 and 0 <= successes <= trials for _, _, trials, successes in rec.trials)


def test_plain_and_rich_reporters(tiny_spec, tmp_path):
    import io

    from rich.console import Console

    lines = []
    _run(tiny_spec, tmp_path / "plain", workers=1, only=["discrete-ac"], batch_size=2,
         reporter=runner.PlainReporter(lines.append))
    assert lines[0].startswith("tiny: 2 runs in 1 batches on 1 process workers")
    assert "discrete-ac seeds 0-1" in lines[1] and len(lines) == 2
    buf = io.StringIO()
    console = Console(file=buf, force_terminal=True, width=120)
    assert isinstance(runner.reporter_for(False, console), runner.RichReporter)
    assert isinstance(runner.reporter_for(True, console), runner.QuietReporter)
    _run(tiny_spec, tmp_path / "rich", workers=1, only=["discrete-ac"],
         reporter=runner.RichReporter(console))
    assert "tiny runs" in buf.getvalue()


def test_evaluate_writes_eval_csv_deterministically(tiny_spec, tmp_path):
    report = _run(tiny_spec, tmp_path, workers=2, only=["vg-exact", "actor-critic"])
    path = runner.evaluate_dir(report.exp_dir, episodes=3)
    rows = results.read_csv(path)
    assert list(rows[0]) == ["condition", "seed", "episode", "x0_0", "x0_1", "return",
                             "discounted_return", "t_up", "success"]
    assert len(rows) == 4 * 3
    # the same start states for every condition at a seed (paired comparison)
    x0 = {(r["condition"], r["seed"], r["episode"]): (r["x0_0"], r["x0_1"]) for r in rows}
    assert x0[("vg-exact", "1", "2")] == x0[("actor-critic", "1", "2")]
    first = path.read_bytes()
    assert runner.evaluate_dir(report.exp_dir, episodes=3).read_bytes() == first
    with pytest.raises(runner.RunnerError, match="--episodes"):
        runner.evaluate_dir(report.exp_dir, episodes=0)


def test_default_batches_follow_the_backend(tiny_spec):
    """The fast path gets one-run batches (load balance); numpy keeps lockstep batches.
    The batches with the most possible work come first."""
    from hjbrl.core import loop

    s = spec.load(str(tiny_spec))
    runs = runner.plan(s, seeds=8)
    batches = runner.make_batches(runs, s.root_seed, 2)
    for b in batches:
        fast = loop.backend_for(b.config) == "fast"
        assert len(b.seeds) == (1 if fast else 8)
    assert [b.index for b in batches] == list(range(len(batches)))
    work = [runner._work_bound(b.config) * len(b.seeds) for b in batches]
    assert work == sorted(work, reverse=True)
    longer = s.conditions[-1].name  # a condition with more trials goes first
    s2 = spec.loads(tiny_spec.read_text(), sets=[f"conditions.{longer}.stop.max_trials=99"])
    first = runner.make_batches(runner.plan(s2, seeds=2), s2.root_seed, 2)[0]
    assert first.condition == longer


@pytest.mark.parametrize("every, per_run", [(0.0, "trials"), (3600.0, "first")])
def test_progress_messages_are_throttled(tiny_spec, monkeypatch, every, per_run):
    class Sink(list):
        put = list.append

    s = spec.load(str(tiny_spec))
    (batch,) = runner.make_batches(runner.plan(s, only=["vg-exact"]), s.root_seed, 1,
                                   batch_size=2)
    sink = Sink()
    monkeypatch.setattr(runner, "_QUEUE", sink)
    monkeypatch.setattr(runner, "PROGRESS_EVERY_S", every)
    outcomes = runner.run_job(batch)
    if per_run == "trials":
        assert len(sink) == sum(len(o.trials["trial"]) for o in outcomes)
    else:  # each run's first and last trials
        last = [len(o.trials["trial"]) for o in outcomes]
        assert min(last) > 1
        assert [(run, trials) for _, run, trials, _ in sink] == [(0, 1), (0, last[0]),
                                                                 (1, 1), (1, last[1])]


def test_specs_run_together_give_the_bytes_of_specs_run_alone(tiny_spec, tmp_path):
    """execute_all queues every spec's batches at once (longest possible work first)."""
    s1 = spec.load(str(tiny_spec))
    s2 = spec.loads(tiny_spec.read_text(), sets=["name=tiny2", "root_seed=8",
                                                 "conditions.vg-exact.stop.max_trials=3"])
    plans = [(s, runner.plan(s)) for s in (s1, s2)]
    rec = Recorder()
    together = list(runner.execute_all(plans, tmp_path / "together", workers=2,
                                       reporter=rec))
    assert sorted(r.name for r in together) == ["tiny", "tiny2"]
    assert rec.started == 2 and rec.finished == 1 and len(rec.batches) == 16
    for s, runs in plans:
        alone = runner.execute(s, runs, tmp_path / "alone", workers=1)
        assert result_files(alone.exp_dir) == result_files(tmp_path / "together" / s.name)
    # one queue, longest possible work first: with one worker the batches finish in queue
    # order, tiny2's vg-exact (3 trials) first, then the rest in spec order
    class Order(Recorder):
        def batch_done(self, batch, outcomes):
            self.batches.append(batch)

    order = Order()
    list(runner.execute_all(plans, tmp_path / "order", workers=1, reporter=order))
    got = [(b.spec, b.condition) for b in order.batches]
    assert got[:2] == [("tiny2", "vg-exact")] * 2
    assert got[2:] == [(s.name, c.name) for s in (s1, s2) for c in s.conditions
                       for _ in range(2) if (s.name, c.name) != ("tiny2", "vg-exact")]
    assert sorted(b.index for b in order.batches) == list(range(16))


def test_every_spec_folder_is_checked_before_any_is_written(tiny_spec, tmp_path, monkeypatch):
    s = spec.load(str(tiny_spec))
    other = spec.loads(tiny_spec.read_text(), sets=["name=tiny2"])
    _run(tiny_spec, tmp_path, workers=1, only=["discrete-ac"], seeds=1)
    mkstemp = runner.tempfile.mkstemp

    def refuse_in_tiny(*args, dir=None, **kw):  # a folder that cannot be written
        if Path(dir) == tmp_path / "tiny":
            raise PermissionError(13, "Permission denied")
        return mkstemp(*args, dir=dir, **kw)

    monkeypatch.setattr(runner.tempfile, "mkstemp", refuse_in_tiny)
    with pytest.raises(runner.RunnerError, match=r"cannot write in .*tiny: Permission"):
        list(runner.execute_all([(other, runner.plan(other)), (s, runner.plan(s))],
                                tmp_path, workers=1))
    assert not (tmp_path / "tiny2").exists()


def test_a_rerun_run_loses_the_error_of_its_earlier_attempt(tiny_spec, tmp_path):
    first = _run(tiny_spec, tmp_path, workers=1, only=["discrete-ac"], seeds=1)
    folder = results.run_dir(first.exp_dir, "discrete-ac", 0)
    (folder / "run.json").unlink()  # as if the attempt had failed without finishing
    (folder / "error.txt").write_text("BrokenProcessPool")
    again = _run(tiny_spec, tmp_path, workers=1, only=["discrete-ac"], seeds=1)
    assert len(again.outcomes) == 1 and not again.failures
    assert not (folder / "error.txt").exists()
