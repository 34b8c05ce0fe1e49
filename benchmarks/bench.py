"""Speed benchmark: run-steps per second of the straightforward baseline, the numpy reference
and the numba fast path, measured side by side in one process; the step cost against the
number of bases; peak resident memory of a worker.

    python -m benchmarks.bench [--task pendulum|cartpole] [--method METHOD]

or ``benchmarks.bench.run(task=None, method=None) -> str`` (the printed table). Rates are
run-steps (physics steps of all runs) per second of CPU time of the measuring process, a
fresh interpreter with BLAS on one thread: a per-core figure, less sensitive than wall time
to other jobs on a shared machine. The ratios compare rates measured in the same process
run; compare those, not absolute numbers, across machines.

Workloads: the paper's parameters (Fig. 2 / Fig. 8 captions), seeds 0..4. The reference runs
5 runs in lockstep for their first trials; the fast path learns the same 5 runs for more
trials (one run after the other, as in use: its per-call set-up is then negligible); the
baseline learns the first steps of seed 0 (it learns one run at a time). Rates count the
physics steps; the steps of the frozen terminal period after a failure are not counted,
though every learner spends time on them.

A second table compares the numpy reference and the fast path on the pendulum's other value
rules (Fig. 6: TD(0) and the residual gradient with Delta-t = 0.1, the symmetric rule) and
the discrete actor-critic (Fig. 5), value-gradient policy with the exact gain; the baseline
implements the eligibility rule only. Runs that diverge stop early (the symmetric rule's
often do, as in the sweeps), so those rows measure fewer steps.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import multiprocessing as mp
import resource
import time
from typing import Any

TASKS = ("pendulum", "cartpole")
METHODS = {"vg-exact": ("value-gradient", "exact"), "vg-learned": ("value-gradient", "learned"),
           "actor-critic": ("actor-critic", "exact")}
# the other value rules and the discrete actor-critic, pendulum: (policy.method, value)
RULES = {"td0": ("value-gradient", {"rule": "td0"}),
         "residual-gradient": ("value-gradient", {"rule": "residual-gradient", "euler_dt": 0.1}),
         "symmetric": ("value-gradient", {"rule": "symmetric"}),
         "discrete-ac": ("discrete-ac", {})}
TARGETS = {"pendulum": 50.0, "cartpole": 100_000.0}  # fast/baseline ratio; run-steps/s
RSS_LIMIT_MB = 500.0
# workloads (each measured REPS times, the best rate kept): trials of the 5 runs of the
# reference and the fast path, steps of the baseline's run
TRIALS = {"pendulum": 2, "cartpole": 6}
FAST_TRIALS = {"pendulum": 60, "cartpole": 80}
BASELINE_STEPS = {"pendulum": 3000, "cartpole": 400}
REPS = 3
GRIDS = ((3, 3, 5, 5), (7, 7, 15, 15), (9, 9, 21, 21), (15, 15, 15, 15))  # cart-pole


def _cfg(task: str, method: str, gain: str, max_trials: int, grid: tuple | None = None,
         value: dict | None = None):
    from hjbrl.core import config

    d = config.paper_defaults(task)
    d["policy"] = {**d.get("policy", {}), "method": method, "gain": gain}
    d["stop"] = {"successes": 10**6, "max_trials": max_trials}
    if grid is not None:
        d["networks"] = {"value": {"n": list(grid)}}
    if value:
        d["value"] = {**d.get("value", {}), **value}
    return config.from_dict(d)


def _seeds(count: int) -> list:
    import numpy as np

    return [np.random.SeedSequence(i) for i in range(count)]


def _best_rate(learn, reps: int = REPS) -> float:
    """The best of ``reps`` rates of ``learn() -> list of RunResult``: run-steps per CPU s."""
    best = 0.0
    for _ in range(reps):
        t0 = time.process_time()
        runs = learn()
        cpu = time.process_time() - t0
        best = max(best, sum(r.total_steps for r in runs) / cpu)
    return best


def _throughput(task: str, method: str, gain: str) -> dict[str, float]:
    from benchmarks import baseline
    from hjbrl.core import fast, loop

    cfg = _cfg(task, method, gain, TRIALS[task])
    long = _cfg(task, method, gain, FAST_TRIALS[task])
    seeds = _seeds(5)
    fast.run_batch(_cfg(task, method, gain, 1), seeds[:1])  # compile or load the kernels
    return {
        "baseline": _best_rate(lambda: [baseline.run(cfg, seeds[0],
                                                     max_steps=BASELINE_STEPS[task])[0]]),
        "numpy": _best_rate(lambda: loop.run_batch(cfg, seeds, backend="numpy"), reps=2),
        "fast": _best_rate(lambda: fast.run_batch(long, seeds)),
    }


def _rule_throughput(key: str) -> dict[str, float]:
    """numpy and fast rates of one of RULES on the pendulum (the workloads of _throughput)."""
    from hjbrl.core import fast, loop

    method, value = RULES[key]
    cfg = _cfg("pendulum", method, "exact", TRIALS["pendulum"], value=value)
    long = _cfg("pendulum", method, "exact", FAST_TRIALS["pendulum"], value=value)
    seeds = _seeds(5)
    fast.run_batch(_cfg("pendulum", method, "exact", 1, value=value), seeds[:1])  # compile
    return {"numpy": _best_rate(lambda: loop.run_batch(cfg, seeds, backend="numpy"), reps=2),
            "fast": _best_rate(lambda: fast.run_batch(long, seeds))}


def _basis_scaling() -> list[dict[str, float]]:
    import numpy as np

    from benchmarks import baseline
    from hjbrl.core import fast, loop

    rows = []
    for grid in GRIDS:
        cfg = _cfg("cartpole", "value-gradient", "exact", 20, grid)
        vg = loop.setup(cfg).value_grid
        fast_rate = _best_rate(lambda c=cfg: fast.run_batch(c, _seeds(5)))
        steps = max(50, min(300, int(3e6 / vg.K)))
        base_rate = _best_rate(lambda c=cfg, s=steps: [baseline.run(
            c, np.random.SeedSequence(0), max_steps=s)[0]], reps=2)
        rows.append({"grid": "x".join(map(str, grid)), "K": vg.K, "L": vg.L,
                     "fast_us": 1e6 / fast_rate, "base_us": 1e6 / base_rate})
    return rows


def _measure(task: str | None, method: str | None, scaling: bool) -> dict[str, Any]:
    """All throughput measurements, in this (fresh, spawned) process."""
    out: dict[str, Any] = {"rows": [], "scaling": [], "rules": []}
    for t in TASKS:
        if task not in (None, t):
            continue
        for key, (m, g) in METHODS.items():
            if method not in (None, key, m):
                continue
            out["rows"].append({"task": t, "method": m, "gain": g, **_throughput(t, m, g)})
    if task in (None, "pendulum"):
        for key in RULES:
            if method in (None, key):
                out["rules"].append({"task": "pendulum", "rule": key, **_rule_throughput(key)})
    if scaling:
        out["scaling"] = _basis_scaling()
    out["rss_mb"] = _peak_rss_mb()
    return out


def _peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # kB on Linux


def _worker_rss(grid: tuple | None) -> dict[str, float]:
    """A worker's life: import, load (or compile) the kernels, learn 5 cart-pole runs."""
    t0 = time.perf_counter()
    from hjbrl.core import fast

    t1 = time.perf_counter()
    fast.run_batch(_cfg("cartpole", "value-gradient", "exact", 1, grid), _seeds(1))
    t2 = time.perf_counter()
    runs = fast.run_batch(_cfg("cartpole", "value-gradient", "exact", 40, grid), _seeds(5))
    return {"import_s": t1 - t0, "first_call_s": t2 - t1, "rss_mb": _peak_rss_mb(),
            "steps": float(sum(r.total_steps for r in runs))}


def _in_fresh_process(fn, *args):
    """Run ``fn(*args)`` in a spawned interpreter with BLAS on one thread (as the runner's
    workers)."""
    from hjbrl.runner import single_threaded_env

    with single_threaded_env(), cf.ProcessPoolExecutor(
            1, mp_context=mp.get_context("spawn")) as ex:
        return ex.submit(fn, *args).result()


def _table(res: dict[str, Any], workers: list[tuple[str, dict]]) -> str:
    lines = ["hjbrl speed benchmark: run-steps per CPU second on one core (best of "
             f"{REPS}); ratios measured in this one run", ""]
    head = (f"{'task':<9} {'method':<15} {'gain':<8} {'baseline':>9} {'numpy':>9} "
            f"{'fast':>10} {'numpy/base':>10} {'fast/base':>9} {'fast/numpy':>10}")
    lines += [head, "-" * len(head)]
    for r in res["rows"]:
        lines.append(f"{r['task']:<9} {r['method']:<15} {r['gain']:<8} {r['baseline']:>9,.0f} "
                     f"{r['numpy']:>9,.0f} {r['fast']:>10,.0f} "
                     f"{r['numpy'] / r['baseline']:>10.1f} {r['fast'] / r['baseline']:>9.1f} "
                     f"{r['fast'] / r['numpy']:>10.1f}")
    lines.append("baseline: benchmarks/baseline.py, one run, dense networks; numpy: "
                 "hjbrl.core.loop (5 runs in lockstep); fast: hjbrl.core.fast (numba)")
    lines.append("")
    if res.get("rules"):
        lines.append("other value rules (Fig. 6; residual-gradient with euler_dt = 0.1) and the "
                     "discrete actor-critic (Fig. 5), value-gradient exact gain")
        head = f"{'task':<9} {'rule / method':<18} {'numpy':>9} {'fast':>10} {'fast/numpy':>10}"
        lines += [head, "-" * len(head)]
        for r in res["rules"]:
            lines.append(f"{r['task']:<9} {r['rule']:<18} {r['numpy']:>9,.0f} "
                         f"{r['fast']:>10,.0f} {r['fast'] / r['numpy']:>10.1f}")
        lines.append("")
    if res["scaling"]:
        lines.append("cart-pole value-gradient (exact gain): step cost against the number of "
                     "bases K (L = bases in the local window)")
        head = (f"{'grid':<12} {'K':>7} {'L':>6} {'fast us/step':>13} {'baseline us/step':>17} "
                f"{'base/fast':>9}")
        lines += [head, "-" * len(head)]
        for s in res["scaling"]:
            lines.append(f"{s['grid']:<12} {s['K']:>7,} {s['L']:>6,} {s['fast_us']:>13.2f} "
                         f"{s['base_us']:>17.1f} {s['base_us'] / s['fast_us']:>9.0f}")
        lines.append("")
    for name, w in workers:
        lines.append(f"worker ({name}): peak RSS {w['rss_mb']:.0f} MB, import "
                     f"{w['import_s']:.2f} s, first call (kernel compile or cache load) "
                     f"{w['first_call_s']:.2f} s")
    lines.append(f"measuring process (all of the above): peak RSS {res['rss_mb']:.0f} MB")
    lines.append("")
    lines += _verdicts(res, workers)
    return "\n".join(lines)


def _verdicts(res: dict[str, Any], workers: list[tuple[str, dict]]) -> list[str]:
    out = ["targets:"]
    for r in res["rows"]:
        if (r["method"], r["gain"]) != ("value-gradient", "exact"):
            continue
        if r["task"] == "pendulum":
            ratio = r["fast"] / r["baseline"]
            ok = ratio >= TARGETS["pendulum"]
            out.append(f"  pendulum fast/baseline >= {TARGETS['pendulum']:.0f}x: {ratio:.0f}x "
                       f"{'MET' if ok else 'NOT MET'}")
        else:
            ok = r["fast"] >= TARGETS["cartpole"]
            out.append(f"  cart-pole >= {TARGETS['cartpole']:,.0f} run-steps/s: "
                       f"{r['fast']:,.0f} {'MET' if ok else 'NOT MET'}")
    for name, w in workers:
        ok = w["rss_mb"] < RSS_LIMIT_MB
        out.append(f"  worker peak RSS < {RSS_LIMIT_MB:.0f} MB ({name}): {w['rss_mb']:.0f} MB "
                   f"{'MET' if ok else 'NOT MET'}")
    return out


def run(task: str | None = None, method: str | None = None) -> str:
    """Measure and return the table (see the module docstring).

    ``task`` (pendulum, cartpole) and ``method`` (vg-exact, vg-learned, actor-critic, or
    value-gradient for both gains; td0, residual-gradient, symmetric, discrete-ac for the
    pendulum's numpy-vs-fast rows) restrict the throughput rows; the basis-count table is
    measured with cart-pole vg-exact rows. Raises ValueError on an unknown task or method,
    ImportError without numba.
    """
    if task not in (None, *TASKS):
        raise ValueError(f"unknown task {task!r}; choose one of {', '.join(TASKS)}")
    if method not in (None, "value-gradient", *METHODS, *RULES):
        raise ValueError(f"unknown method {method!r}; choose one of "
                         f"{', '.join((*METHODS, *RULES))} (or value-gradient)")
    from hjbrl.core import fast

    if not fast.available():
        raise ImportError("the fast path needs numba: pip install 'hjbrl[fast]'")
    scaling = task in (None, "cartpole") and method in (None, "value-gradient", "vg-exact")
    res = _in_fresh_process(_measure, task, method, scaling)
    workers = [("cart-pole 7x7x15x15, 5 runs", _in_fresh_process(_worker_rss, None))]
    if scaling:
        workers.append((f"cart-pole {'x'.join(map(str, GRIDS[-1]))}, 5 runs",
                        _in_fresh_process(_worker_rss, GRIDS[-1])))
    return _table(res, workers)


PAPER_SPECS = ("fig5", "fig5-grids", "fig6", "fig7a", "fig7b", "fig10")
PAPER_LIMIT_S = 600.0
PARALLEL_TARGET = 1.8


def paper(workers: tuple[int, ...] = (1, 2), repeats: int = 2) -> str:
    """Target 3: wall time of ``hjbrl run`` on the whole paper at the shipped seeds, with 1
    and 2 workers, each in a fresh process and a fresh results folder (several minutes).

    The worker counts alternate (1, 2, 1, 2, ...) ``repeats`` times and each keeps its best
    wall time: on a shared machine a single pair swings by 10% or more (seen here: 76 s and
    93 s for the same 2-worker run), and alternating spreads slow spells over both sides.
    Every measurement is printed."""
    import subprocess
    import sys
    import tempfile

    walls: dict[int, list[float]] = {n: [] for n in workers}
    for _ in range(repeats):
        for n in workers:
            with tempfile.TemporaryDirectory() as out:
                t0 = time.perf_counter()
                subprocess.run([sys.executable, "-m", "hjbrl", "run", *PAPER_SPECS, "--out",
                                out, "--workers", str(n), "--quiet"], check=False,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                walls[n].append(time.perf_counter() - t0)
    best = {n: min(w) for n, w in walls.items()}
    lines = [f"the whole paper: hjbrl run {' '.join(PAPER_SPECS)} (shipped seeds; best of "
             f"{repeats}, alternating)"]
    for n, w in best.items():
        ok = w <= PAPER_LIMIT_S
        every = ", ".join(f"{x:.1f}" for x in walls[n])
        lines.append(f"  {n} worker(s): {w:7.1f} s wall  (<= {PAPER_LIMIT_S:.0f} s: "
                     f"{'MET' if ok else 'NOT MET'}; each: {every} s)")
    if 1 in best and 2 in best:
        ratio = best[1] / best[2]
        pairs = ", ".join(f"{a / b:.2f}x" for a, b in zip(walls[1], walls[2], strict=True))
        lines.append(f"  parallel speed-up, 2 workers / 1: {ratio:.2f}x  (>= {PARALLEL_TARGET}: "
                     f"{'MET' if ratio >= PARALLEL_TARGET else 'NOT MET'}; each pair: {pairs})")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--task", choices=TASKS)
    ap.add_argument("--method", choices=(*METHODS, "value-gradient", *RULES))
    ap.add_argument("--paper", action="store_true",
                    help="also time the whole paper with 1 and 2 workers, twice each (~8 min)")
    args = ap.parse_args(argv)
    print(run(args.task, args.method))
    if args.paper:
        print()
        print(paper())


if __name__ == "__main__":
    main()
