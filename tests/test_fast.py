"""The numba fast path (hjbrl.core.fast) against the numpy reference (hjbrl.core.loop).

Tolerances (docs/DEVIATIONS.md, "Speed"):
- same configuration and seeds: over the first trials the fast path gives the same steps,
  t_up and failures, returns within 1e-9 and final weights within 1e-8 of max |w| (the two
  differ only in the order of floating-point operations);
- the truncated learner (networks.tol) against the dense one (the window = the whole grid)
  over a full trial: weights within ``tol`` of max |w|, returns within ``tol`` x duration;
- the same seed gives the same bits in any batch size and grouping.
"""

from __future__ import annotations

import numpy as np
import pytest

from hjbrl.core import config, fast, loop, ngnet
from hjbrl.core.integrate import rk4_step
from hjbrl.core.tasks import make

pytestmark = pytest.mark.skipif(not fast.available(), reason="numba is not installed")

DENSE = 1e-300  # networks.tol must be > 0; this small a tolerance gives the whole grid


def _cfg(name: str, method: str = "value-gradient", gain: str = "exact", **sections):
    d = config.paper_defaults(name)
    d["policy"] = {**d.get("policy", {}), "method": method, "gain": gain,
                   **sections.pop("policy", {})}
    d["stop"] = {"successes": 100, "max_trials": 3, **sections.pop("stop", {})}
    d.update(sections)
    return config.from_dict(d)


def _seeds(*ids):
    return [np.random.SeedSequence(i) for i in ids]


# ---------------------------------------------------------------------------------------
# the compiled task functions against tasks.py
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("name, params", [("pendulum", {}), ("pendulum", {"mu": 0.2, "m": 2}),
                                          ("cartpole", {}), ("cartpole", {"mu_c": 0.3})])
def test_task_kernels_match_tasks(name, params):
    task = make(name, **params)
    tp, code = fast._task_params(task), fast.TASK_CODES[name]
    rng = np.random.default_rng(0)
    lo, hi = np.array(task.box[0]), np.array(task.box[1])
    x = rng.uniform(1.5 * lo, 1.5 * hi, (200, task.n))
    x[:20, task.theta_index] = rng.uniform(-20, 20, 20)  # beyond the over-rotation limit
    u = rng.uniform(-task.u_max, task.u_max, (200, task.m))
    f, g, x1 = np.empty(task.n), np.empty((task.n, task.m)), np.empty(task.n)
    scratch = [np.empty(task.n) for _ in range(5)]
    F, G, X1 = task.f(x, u), task.gain(x), rk4_step(task.f, x, u, 0.02)
    for i in range(len(x)):
        fast.task_f(code, tp, x[i], u[i], f)
        fast.task_gain(code, tp, x[i], g)
        fast.rk4(code, tp, x[i], u[i], 0.02, x1, *scratch)
        np.testing.assert_allclose(f, F[i], rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(g, G[i], rtol=1e-13, atol=1e-15)
        np.testing.assert_allclose(x1, X1[i], rtol=1e-13, atol=1e-13)
        assert fast.task_failed(code, tp, x[i]) == task.failed(x[i : i + 1])[0]
        assert fast.task_up(code, x[i]) == task.up(x[i : i + 1])[0]
        for reward in task.rewards:
            assert fast.task_reward(code, fast.REWARD_CODES[(name, reward)], x[i]) == \
                pytest.approx(task.reward(x[i : i + 1], reward)[0], abs=1e-15)


# ---------------------------------------------------------------------------------------
# the local network kernels against ngnet
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("tol", [DENSE, 1e-6, 1e-3])
@pytest.mark.parametrize("n, periodic", [((15, 15), (True, False)),
                                         ((7, 7, 15, 15), (False, False, True, False)),
                                         ((4, 9, 6), (False, True, True)),
                                         ((15, 15, 2), (True, False, False))])
def test_network_kernels_match_ngnet(n, periodic, tol):
    D = len(n)
    low, high = tuple(-1.0 - d for d in range(D)), tuple(2.0 + d for d in range(D))
    grid = ngnet.make_grid(n, low, high, periodic, 1.3, tol)
    gi, gf, cen = fast._grid_arrays(grid)
    rng = np.random.default_rng(1)
    x = rng.uniform(np.array(low) - 1.5, np.array(high) + 1.5, (30, D))
    W, E = rng.standard_normal(grid.K), rng.standard_normal(grid.K)
    C = 0.3
    Wv = rng.standard_normal(grid.K)
    feats = ngnet.features(grid, x)
    V_ref, dV_ref = ngnet.value_grad((W + C * E)[None].repeat(30, 0), feats)
    VE_ref, dVE_ref = ngnet.value_grad(E[None].repeat(30, 0), feats)
    Vv_ref, dVv_ref = ngnet.value_grad(Wv[None].repeat(30, 0), feats)
    F = fast.net_alloc(gi)
    grad, gradE = np.empty(D), np.empty(D)
    for i in range(len(x)):
        fast.net_features(gi, gf, cen, x[i], F, True)
        V, VE = fast.net_read_lazy(W, E, C, F, grad, gradE, True, True)
        assert abs(V - V_ref[i]) <= 1e-12
        assert abs(VE - VE_ref[i]) <= 1e-12
        np.testing.assert_allclose(grad, dV_ref[i], atol=1e-11)
        np.testing.assert_allclose(gradE, dVE_ref[i], atol=1e-11)
        Vv, dVv = fast.net_read_1d(Wv, F, True)
        assert abs(Vv - Vv_ref[i]) <= 1e-12
        assert abs(dVv - dVv_ref[i, -1]) <= 1e-11
        assert abs(fast.net_read(Wv, F, grad, True) - Vv_ref[i]) <= 1e-12
        np.testing.assert_allclose(grad, dVv_ref[i], atol=1e-11)


@pytest.mark.parametrize("n, periodic", [((15, 15), (True, False)), ((5, 4, 7, 6),
                                                                    (False, False, True, False)),
                                         ((9,), (False,))])
def test_symmetric_rate_matches_values(n, periodic):
    """w += dt coef [b / tau - (db/dx) x_dot] on the window (Eq. 12) equals
    dt values.w_dot_symmetric (coef = eta delta) scattered into the weights."""
    from hjbrl.core import values

    D = len(n)
    grid = ngnet.make_grid(n, (-1.0,) * D, (1.0,) * D, periodic, 1.2, 1e-6)
    gi, gf, cen = fast._grid_arrays(grid)
    F = fast.net_alloc(gi)
    P, BOD = np.empty(F[3].shape[0]), np.empty(F[3].shape[0])
    rng = np.random.default_rng(4)
    for _ in range(20):
        x, v = rng.uniform(-1.3, 1.3, D), rng.standard_normal(D)
        w = rng.standard_normal(grid.K)
        feats = ngnet.features(grid, x[None])
        ref = w.copy()
        rate = values.w_dot_symmetric(np.array([0.7]), feats.b, feats.db, v[None], 1.0, 0.9)
        ngnet.scatter_add(ref[None], feats, rate)
        fast.net_features(gi, gf, cen, x, F, True)
        fast.net_outer_deriv(F, v, P, BOD)
        fast.net_add_symmetric(w, F, 0.35, 2.0, 0.9, v[-1], BOD)
        np.testing.assert_allclose(w, ref, rtol=0, atol=1e-14)


def test_box_index_matches_ngnet():
    boxes = ((30, 30), (-np.pi, -2.5 * np.pi), (np.pi, 2.5 * np.pi), (True, False))
    rng = np.random.default_rng(5)
    x = rng.uniform(-12, 12, (2000, 2))
    x[:10] = [[np.pi, 0], [-np.pi, 0], [0, 2.5 * np.pi], [0, -2.5 * np.pi], [3 * np.pi, 1],
              [0, 0], [1e-17, 0], [-1e-17, 0], [np.nan, 0], [0, np.nan]]
    with np.errstate(invalid="ignore"):  # nan -> box 0 (the cast of nan, clipped)
        ref = ngnet.box_index(*boxes, x)
    args = (np.array(boxes[0]), np.array(boxes[1]), np.array(boxes[2]), np.array(boxes[3]))
    assert [fast.box_index(*args, xi) for xi in x] == ref.tolist()


def test_lazy_trace_equals_dense_trace():
    """e = D E, w = W + C E through decays, window additions, weight steps and folds equals
    the dense e <- lam e + dt b, w <- w + alpha e of Eq. 17."""
    grid = ngnet.make_grid((7, 9), (-1, -1), (1, 1), (False, True), 1.0, 1e-6)
    gi, gf, cen = fast._grid_arrays(grid)
    F = fast.net_alloc(gi)
    rng = np.random.default_rng(2)
    w = rng.standard_normal(grid.K)
    e = np.zeros(grid.K)
    W, E, D, C = w.copy(), np.zeros(grid.K), 1.0, 0.0
    lam, dt = 0.8, 0.02
    for _ in range(200):
        x = rng.uniform(-1.2, 1.2, 2)
        alpha = rng.standard_normal()
        b = ngnet.dense(grid, ngnet.features(grid, x[None], deriv=False))[0]
        e = lam * e + dt * b
        w = w + alpha * e
        if abs(D * lam) < fast.FOLD_BELOW:
            fast.fold(W, E, C, D)
            D, C = 1.0, 0.0
        D *= lam
        fast.net_features(gi, gf, cen, x, F, False)
        fast.trace_add(W, E, F, dt / D, C * dt / D)
        C += alpha * D
    np.testing.assert_allclose(D * E, e, atol=1e-14)
    np.testing.assert_allclose(W + C * E, w, atol=1e-12)
    fast.fold(W, E, C, D)
    np.testing.assert_allclose(W, w, atol=1e-12)
    np.testing.assert_allclose(E, e, atol=1e-14)


@pytest.mark.parametrize("last_periodic", [False, True])
def test_one_pass_trace_and_read_equals_two_passes(last_periodic):
    """A wrapping window; with the periodic dimension last, its rows are not contiguous."""
    periodic = (False, False, False, True) if last_periodic else (False, False, True, False)
    grid = ngnet.make_grid((7, 7, 15, 15), (-2.4, -3, -np.pi, -np.pi), (2.4, 3, np.pi, np.pi),
                           periodic, 1.0, 1e-6)
    gi, gf, cen = fast._grid_arrays(grid)
    Ft, F1 = fast.net_alloc(gi), fast.net_alloc(gi)
    rng = np.random.default_rng(3)
    x = np.array([0.1, -0.2, 3.1, 3.1])  # the periodic window wraps around
    fast.net_features(gi, gf, cen, x, Ft, True)
    fast.net_features(gi, gf, cen, x + 0.01, F1, True)
    assert fast.same_window(Ft, F1)
    assert fast._contiguous(F1) != last_periodic
    W, E = rng.standard_normal(grid.K), rng.standard_normal(grid.K)
    W2, E2 = W.copy(), E.copy()
    g1, gE1, g2, gE2 = (np.empty(4) for _ in range(4))
    C, beta = 0.7, 0.3
    V, VE = fast.trace_add_read_lazy(W, E, C, Ft, beta, F1, g1, gE1, True)
    fast.trace_add(W2, E2, Ft, beta, C * beta)
    V2, VE2 = fast.net_read_lazy(W2, E2, C, F1, g2, gE2, True, True)
    np.testing.assert_allclose([V, VE], [V2, VE2], rtol=1e-13)
    np.testing.assert_allclose(np.concatenate([g1, gE1]), np.concatenate([g2, gE2]), rtol=1e-12)
    np.testing.assert_allclose(W, W2, rtol=0, atol=1e-15)
    np.testing.assert_allclose(E, E2, rtol=0, atol=1e-15)


# ---------------------------------------------------------------------------------------
# whole runs against the reference loop
# ---------------------------------------------------------------------------------------


def _assert_same_runs(ref, got, w_rtol=1e-8, r_atol=1e-9):
    for a, b in zip(ref, got, strict=True):
        for col in ("trial", "steps", "terminated", "success"):
            np.testing.assert_array_equal(a.trials[col], b.trials[col])
        np.testing.assert_allclose(b.trials["t_up"], a.trials["t_up"], atol=1e-12)
        for col in ("return", "discounted_return", "duration"):
            np.testing.assert_allclose(b.trials[col], a.trials[col], rtol=0, atol=r_atol)
        assert (a.total_steps, a.reached, a.diverged, a.trials_to_criterion) == \
            (b.total_steps, b.reached, b.diverged, b.trials_to_criterion)
        assert a.params.keys() == b.params.keys()
        for k in a.params:
            assert b.params[k].shape == a.params[k].shape
            scale = np.abs(a.params[k]).max()
            np.testing.assert_allclose(b.params[k], a.params[k], rtol=0, atol=w_rtol * scale)


@pytest.mark.parametrize("task, method, gain, extra", [
    ("pendulum", "value-gradient", "exact", {}),
    ("pendulum", "value-gradient", "learned", {}),
    ("pendulum", "actor-critic", "exact", {}),
    ("pendulum", "value-gradient", "exact",
     {"task": {"name": "pendulum", "reward": "binary"}, "trial": {"x0": (3.0, 0.0)}}),
    ("cartpole", "value-gradient", "exact", {}),
    ("cartpole", "value-gradient", "learned", {}),
    ("cartpole", "actor-critic", "exact", {}),
    ("cartpole", "actor-critic", "exact", {"trial": {"terminal": "boundary"}}),
    ("cartpole", "value-gradient", "exact", {"trial": {"terminal": "boundary"}}),
    ("cartpole", "value-gradient", "learned",
     {"task": {"name": "cartpole", "params": {"terminal_duration": 0.0}}}),
    # other grids, widths and tolerance; the actor's grid differs from the value's
    ("pendulum", "actor-critic", "exact",
     {"networks": {"tol": 1e-3, "value": {"n": [11, 13], "width": 1.5},
                   "actor": {"n": [9, 7], "width": 0.8}}}),
    ("cartpole", "value-gradient", "learned",
     {"networks": {"value": {"n": [5, 5, 11, 9]}, "model": {"n": [3, 3, 5, 3, 2]}}}),
    # a long frozen terminal period: the lazy trace is folded inside it
    ("cartpole", "actor-critic", "exact",
     {"task": {"name": "cartpole", "params": {"terminal_duration": 4.0}}}),
])
def test_fast_path_matches_reference(task, method, gain, extra):
    stop = {"max_trials": 3 if task == "pendulum" else 6}
    cfg = _cfg(task, method, gain, stop=stop, **extra)
    assert fast.supports(cfg)
    seeds = _seeds(11, 12)
    ref = loop.run_batch(cfg, seeds, backend="numpy")
    _assert_same_runs(ref, fast.run_batch(cfg, seeds))


@pytest.mark.parametrize("task, method, gain, value, extra", [
    # Fig. 6: TD(0) (Eq. 15) and the residual gradient (Eq. 14) over Delta-t = M dt,
    # the symmetric rule (Eq. 12), Eq. 17 with kappa = dt
    ("pendulum", "value-gradient", "exact", {"rule": "td0"}, {}),
    ("pendulum", "value-gradient", "exact", {"rule": "td0", "euler_dt": 0.1}, {}),
    ("pendulum", "value-gradient", "exact", {"rule": "td0", "euler_dt": 1.0},
     {"trial": {"terminal": "boundary"}}),
    ("pendulum", "value-gradient", "exact", {"rule": "residual-gradient"}, {}),
    ("pendulum", "value-gradient", "exact", {"rule": "residual-gradient", "euler_dt": 0.1}, {}),
    ("pendulum", "value-gradient", "exact", {"rule": "residual-gradient", "euler_dt": 0.1},
     {"trial": {"terminal": "boundary"}}),
    ("pendulum", "value-gradient", "exact", {"rule": "residual-gradient", "euler_dt": 1.0}, {}),
    ("pendulum", "value-gradient", "exact", {"rule": "symmetric"}, {}),  # seed 12 diverges
    ("pendulum", "value-gradient", "exact", {"rule": "symmetric", "eta": 0.5},
     {"trial": {"terminal": "boundary"}}),  # five failures, Eq. 15 at each
    ("pendulum", "value-gradient", "exact", {"kappa": 0.02}, {}),
    # the other policies and the cart-pole run through the same kernel
    ("pendulum", "value-gradient", "learned", {"rule": "residual-gradient", "euler_dt": 0.1},
     {}),
    ("pendulum", "actor-critic", "exact", {"rule": "symmetric"}, {}),
    ("pendulum", "actor-critic", "exact", {"kappa": 0.02}, {}),
    ("cartpole", "value-gradient", "exact", {"rule": "symmetric"}, {}),
    ("cartpole", "value-gradient", "learned", {"rule": "td0", "euler_dt": 0.06}, {}),
    ("cartpole", "actor-critic", "exact", {"rule": "residual-gradient"}, {}),
    # the discrete actor-critic (Fig. 4A, 5): both terminal rules, other boxes and reward
    ("pendulum", "discrete-ac", "exact", {}, {}),
    ("pendulum", "discrete-ac", "exact", {}, {"trial": {"terminal": "boundary"}}),
    ("pendulum", "discrete-ac", "exact", {},
     {"discrete": {"boxes": [15, 20]}, "task": {"name": "pendulum", "reward": "binary"}}),
    ("cartpole", "discrete-ac", "exact", {}, {"discrete": {"boxes": [3, 3, 6, 3]}}),
])
def test_fast_path_matches_reference_other_rules(task, method, gain, value, extra):
    d = config.paper_defaults(task)
    cfg = _cfg(task, method, gain, stop={"max_trials": 3 if task == "pendulum" else 6},
               value={**d.get("value", {}), **value}, **extra)
    assert fast.supports(cfg)
    seeds = _seeds(11, 12)
    ref = loop.run_batch(cfg, seeds, backend="numpy")
    _assert_same_runs(ref, fast.run_batch(cfg, seeds))


def test_bang_bang_and_stop_criterion_match_reference():
    """c = 0 (Eq. 25) and a run that reaches its criterion (here: 1 success)."""
    cfg = _cfg("pendulum", policy={"c": 0.0}, stop={"successes": 1, "max_trials": 30},
               trial={"duration": 12.0, "success_time": 0.5})
    seeds = _seeds(3)
    ref = loop.run_batch(cfg, seeds, backend="numpy")
    got = fast.run_batch(cfg, seeds)
    assert ref[0].reached and ref[0].trials_to_criterion is not None
    _assert_same_runs(ref, got)


@pytest.mark.parametrize("name, method, extra", [
    ("pendulum", "value-gradient", {}), ("cartpole", "value-gradient", {}),
    ("pendulum", "value-gradient", {"rule": "residual-gradient", "euler_dt": 0.1}),
    ("pendulum", "discrete-ac", {})])
def test_divergence_matches_reference(name, method, extra):
    """A far too large learning rate: both stop the run at the same trial, diverged."""
    sections = ({"discrete": {"eta": 1e4}} if method == "discrete-ac"
                else {"value": {"eta": 1e4, **extra}})
    cfg = _cfg(name, method, stop={"max_trials": 5}, **sections)
    ref = loop.run_batch(cfg, _seeds(1), backend="numpy")[0]
    got = fast.run_batch(cfg, _seeds(1))[0]
    assert ref.diverged and got.diverged
    assert (ref.total_steps, len(ref.trials["trial"])) == (got.total_steps,
                                                         len(got.trials["trial"]))
    np.testing.assert_array_equal(ref.trials["steps"], got.trials["steps"])


def test_progress_calls_match_reference():
    cfg = _cfg("pendulum", trial={"duration": 2.0}, stop={"max_trials": 4})
    calls: dict[str, list] = {"ref": [], "fast": []}
    loop.run_batch(cfg, _seeds(1, 2), progress=lambda *a: calls["ref"].append(a),
                   backend="numpy")
    fast.run_batch(cfg, _seeds(1, 2), progress=lambda *a: calls["fast"].append(a))
    assert sorted(calls["ref"]) == sorted(calls["fast"])
    assert len(calls["fast"]) == 8


@pytest.mark.parametrize("method, value", [("actor-critic", {}),
                                           ("value-gradient", {"rule": "td0", "euler_dt": 0.1}),
                                           ("value-gradient", {"rule": "symmetric"}),
                                           ("discrete-ac", {})])
def test_same_bits_in_any_batch_grouping(method, value):
    cfg = _cfg("pendulum", method, trial={"duration": 3.0}, stop={"max_trials": 3},
               value=value)
    seeds = _seeds(5, 6, 7)
    together = fast.run_batch(cfg, seeds)
    alone = [fast.run_batch(cfg, [s])[0] for s in seeds]
    regrouped = fast.run_batch(cfg, seeds[2:]) + fast.run_batch(cfg, seeds[:2])
    regrouped = regrouped[1:] + regrouped[:1]
    for runs in (alone, regrouped):
        for a, b in zip(together, runs, strict=True):
            for col in loop.TRIAL_COLUMNS:
                assert np.array_equal(a.trials[col], b.trials[col])
            for k in a.params:
                assert np.array_equal(a.params[k], b.params[k])


@pytest.mark.parametrize("task, method", [("pendulum", "actor-critic"),
                                          ("pendulum", "value-gradient"),
                                          ("cartpole", "value-gradient")])
def test_truncated_learner_matches_dense_over_a_full_trial(task, method):
    """networks.tol bounds the truncation: one whole trial, same noise, tol vs the whole grid."""
    tol = 1e-6
    runs = {}
    for t in (tol, DENSE):
        cfg = _cfg(task, method, networks={"tol": t}, stop={"max_trials": 1})
        runs[t] = fast.run_batch(cfg, _seeds(0, 1))
    dense = loop.setup(cfg).value_grid
    assert dense.window == dense.n  # the dense learner's window is the whole grid
    for a, b in zip(runs[tol], runs[DENSE], strict=True):
        np.testing.assert_array_equal(a.trials["steps"], b.trials["steps"])
        np.testing.assert_allclose(a.trials["t_up"], b.trials["t_up"], atol=1e-12)
        np.testing.assert_allclose(a.trials["return"], b.trials["return"], rtol=0,
                                   atol=tol * cfg.trial.duration)
        for k in a.params:
            scale = np.abs(b.params[k]).max()
            np.testing.assert_allclose(a.params[k], b.params[k], rtol=0, atol=tol * scale)


@pytest.mark.parametrize("method, value, entry, kernel", [
    ("value-gradient", {}, "_trial_entry", "_trial"),
    ("actor-critic", {"rule": "symmetric"}, "_trial_plain_entry", "_trial_plain"),
    ("discrete-ac", {}, "_trial_discrete_entry", "_trial_discrete"),
])
def test_borrowed_kernels_give_the_same_bits(monkeypatch, method, value, entry, kernel):
    """The kernels run on borrowed arrays (fast._borrow): the same bits as on the arrays."""
    cfg = _cfg("pendulum", method, trial={"duration": 3.0}, stop={"max_trials": 3},
               value=value)
    borrowed = fast.run_batch(cfg, _seeds(3))
    compiled = getattr(fast, kernel)
    monkeypatch.setattr(fast, entry, lambda *args: compiled(*args))
    plain = fast.run_batch(cfg, _seeds(3))
    for a, b in zip(borrowed, plain, strict=True):
        for col in loop.TRIAL_COLUMNS:
            assert np.array_equal(a.trials[col], b.trials[col])
        for k in a.params:
            assert np.array_equal(a.params[k], b.params[k])


def test_borrow_is_a_view_of_the_same_data():
    import numba

    @numba.njit
    def write_through(a, pair):
        b, (c, k) = fast._borrow(a), fast._borrow(pair)
        b[0] = 5.0
        c[1, 2] = 7.0
        return b.shape[0] + c.shape[0] + k, b[1] + c[0, 0]

    a, c = np.arange(3.0), np.ones((2, 3))
    assert write_through(a, (c, 10)) == (15, 2.0)
    assert a[0] == 5.0 and c[1, 2] == 7.0


def test_supports():
    assert fast.supports(_cfg("pendulum"))
    assert fast.supports(_cfg("cartpole", "actor-critic"))
    assert fast.supports(_cfg("cartpole", gain="learned"))
    assert fast.supports(_cfg("pendulum", "discrete-ac"))
    for value in ({"rule": "td0"}, {"rule": "residual-gradient", "euler_dt": 0.5},
                  {"rule": "symmetric"}, {"kappa": 0.02}):  # kappa = dt
        assert fast.supports(config.from_dict({"value": value}))
    assert not fast.supports(_cfg("pendulum", "advantage"))
    assert not fast.supports(config.from_dict({"task": {"name": "linear"}}))
    assert not fast.supports(config.from_dict({"value": {"kappa": 0.015}}))  # kappa < dt
    assert not fast.supports(_cfg("pendulum", "actor-critic",  # the actor in the first Delta-t
                                  value={"rule": "td0", "euler_dt": 0.1}))
    assert fast.supports(_cfg("pendulum", "actor-critic", value={"rule": "td0"}))
    with pytest.raises(ValueError, match="does not support"):
        fast.run_batch(_cfg("pendulum", "advantage"), _seeds(0))
    with pytest.raises(ValueError, match="HJBRL_BACKEND=fast"):
        loop.backend_for(_cfg("pendulum", "advantage"), "fast")
