"""The paper's figures drawn from tiny results folders made by the runner: every figure
writes a non-empty file, a missing condition is a clear error, and the value landscape
equals the network's values."""

import ast
import math
from pathlib import Path

import numpy as np
import pytest

import hjbrl.figures as figures
from hjbrl import runner, spec
from hjbrl.core import loop, ngnet
from hjbrl.core.config import METHODS

SHORT = ["defaults.trial.duration=2.0", "defaults.trial.success_time=0.5",
         "defaults.stop.successes=1"]

PENDULUM = """
version: 1
name: tiny-pendulum
seeds: 2
root_seed: 5
defaults:
  task: {name: pendulum}
  trial: {duration: 2.0, success_time: 0.5}
  stop: {successes: 1, max_trials: 2}
conditions:
  discrete-ac: {policy: {method: discrete-ac}}
  actor-critic: {policy: {method: actor-critic}}
  vg-exact: {policy: {method: value-gradient, gain: exact}}
  vg-learned: {policy: {method: value-gradient, gain: learned}}
plots: [fig3, fig4, fig5, gif-pendulum]
"""

CARTPOLE = """
version: 1
name: tiny-cartpole
seeds: 1
root_seed: 6
defaults:
  task: {name: cartpole}
  networks:
    value: {n: [3, 3, 5, 5]}
    actor: {n: [3, 3, 5, 5]}
    model: {n: [2, 2, 3, 2, 2]}
  trial: {duration: 2.0, success_time: 0.5}
  stop: {successes: 1, max_trials: 2}
conditions:
  actor-critic: {policy: {method: actor-critic}}
  vg-exact: {policy: {method: value-gradient, gain: exact}}
  vg-learned: {policy: {method: value-gradient, gain: learned}}
plots: [fig8, fig9, fig10, gif-cartpole]
"""


def _execute(s: spec.Spec, out: Path, seeds: int) -> Path:
    report = runner.execute(s, runner.plan(s, seeds=seeds), out, workers=1)
    assert not [o for o in report.outcomes if o.status == "failed"]
    return report.exp_dir


@pytest.fixture(scope="module")
def dirs(tmp_path_factory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("results")
    made = {"pendulum": _execute(spec.loads(PENDULUM, "tiny-pendulum.yaml"), out, 2),
            "cartpole": _execute(spec.loads(CARTPOLE, "tiny-cartpole.yaml"), out, 1)}
    for name in ("fig6", "fig7a", "fig7b"):
        made[name] = _execute(spec.load(name, SHORT, max_trials=2), out, 1)
    return made


WHERE = {"fig3": "pendulum", "fig4": "pendulum", "fig5": "pendulum",
         "gif-pendulum": "pendulum", "fig6": "fig6", "fig7a": "fig7a", "fig7b": "fig7b",
         "fig8": "cartpole", "fig9": "cartpole", "fig10": "cartpole",
         "gif-cartpole": "cartpole"}


def test_every_figure_has_a_test_folder():
    assert set(WHERE) == set(figures.FIGURES)


@pytest.mark.parametrize("name", sorted(WHERE))
def test_figure_writes_a_nonempty_file(dirs, tmp_path, name):
    paths = figures.FIGURES[name](dirs[WHERE[name]], tmp_path / "plots", "png")
    assert len(paths) == 1
    path = paths[0]
    suffix = ".gif" if name.startswith("gif-") else ".png"
    assert path == tmp_path / "plots" / f"{name}{suffix}"
    assert path.stat().st_size > 2000
    assert path.read_bytes()[:4] in (b"\x89PNG", b"GIF8")
    if suffix == ".gif":
        assert path.stat().st_size < 1_500_000
    assert not list(path.parent.glob(".*tmp*"))  # written atomically


@pytest.mark.parametrize("fmt,magic", [("svg", b"<?xml"), ("pdf", b"%PDF")])
def test_vector_formats(dirs, tmp_path, fmt, magic):
    (path,) = figures.fig5(dirs["pendulum"], tmp_path, fmt)
    assert path.suffix == f".{fmt}" and path.read_bytes()[:5].startswith(magic)


def test_unknown_format_is_an_error(dirs, tmp_path):
    with pytest.raises(figures.FigureError, match="unknown format 'jpg'"):
        figures.fig5(dirs["pendulum"], tmp_path, "jpg")


@pytest.mark.parametrize("name,needs", [("fig3", "vg-exact"), ("fig8", "vg-learned or vg-exact"),
                                        ("fig9", "vg-learned"),
                                        ("gif-cartpole", "vg-learned or vg-exact")])
def test_missing_condition_is_a_clear_error(dirs, tmp_path, name, needs):
    with pytest.raises(figures.FigureError) as err:
        figures.FIGURES[name](dirs["fig7a"], tmp_path, "png")
    assert f"{name} needs a condition named {needs} in {dirs['fig7a']}" in str(err.value)
    assert not list(tmp_path.iterdir())


def test_wrong_task_and_unfinished_runs_are_clear_errors(dirs, tmp_path):
    with pytest.raises(figures.FigureError, match="fig8 needs cart-pole runs"):
        figures.fig8(dirs["pendulum"], tmp_path, "png")
    with pytest.raises(figures.FigureError, match="fig3 needs a pendulum run"):
        figures.fig3(dirs["cartpole"], tmp_path, "png")
    with pytest.raises(figures.FigureError, match=r"fig6 needs conditions with value\.rule "
                       r"residual-gradient, td0, eligibility"):
        figures.fig6(dirs["fig7a"], tmp_path, "png")
    with pytest.raises(ValueError, match="not an hjbrl results folder"):
        figures.fig5(tmp_path, tmp_path, "png")


def test_value_landscape_equals_the_network(dirs):
    runs = figures._runs_of(dirs["cartpole"], figures.read_spec(dirs["cartpole"]), "t",
                            ["vg-learned"])
    run = runs[0]
    axes = [np.array([-1.0, 0.3]), np.array([0.5]), np.linspace(-3.0, 3.0, 5),
            np.array([-7.0, 0.0, 2.0])]
    V = figures._value_grid(run, axes)
    assert V.shape == (2, 1, 5, 3)
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 4)
    grid = loop.setup(run.cfg).value_grid
    w = run.params["value"]
    ref = ngnet.value(np.broadcast_to(w, (len(pts), w.size)), ngnet.features(grid, pts, False))
    np.testing.assert_allclose(V.ravel(), ref, rtol=1e-12, atol=1e-15)
    assert np.abs(ref).max() > 0  # the runs learned something


def test_break_wraps_splits_the_line_where_theta_wraps():
    theta = np.array([3.0, 3.1, 3.2, 3.3])  # crosses pi between 3.1 and 3.2
    w, t = figures._break_wraps(theta, np.arange(4.0))
    assert np.isnan(w[2]) and np.isnan(t[2]) and len(w) == 5
    assert w[3] == pytest.approx(3.2 - 2 * math.pi)


def test_one_colour_per_method():
    cfgs = [{"policy": {"method": m, "gain": g}} for m in METHODS for g in ("exact", "learned")]
    keys = {figures.method_of(c) for c in cfgs}
    assert keys == set(figures.METHOD_COLOURS) == set(figures.METHOD_LABELS)
    assert len(set(figures.METHOD_COLOURS.values())) == len(figures.METHOD_COLOURS)


def test_figures_and_report_never_import_the_runner():
    for module in ("figures", "report"):
        src = Path(figures.__file__).with_name(f"{module}.py").read_text(encoding="utf-8")
        names = set()
        for node in ast.walk(ast.parse(src)):
            if isinstance(node, ast.Import):
                names |= {a.name for a in node.names}
            elif isinstance(node, ast.ImportFrom):
                names |= {f"{node.module}.{a.name}" for a in node.names} | {node.module or ""}
        assert not any("runner" in n for n in names), module
