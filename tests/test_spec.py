"""Specs: the pydantic mirror of the core config, loading, --set, sweeps, names, errors."""

from __future__ import annotations

import dataclasses
import re

import pytest

from hjbrl import spec
from hjbrl.core import config
from hjbrl.spec import SpecError

BASE = """\
version: 1
name: t
root_seed: 1
defaults:
  task: {name: pendulum}
"""


def test_models_mirror_the_core_dataclasses_field_by_field():
    for model, dc in spec.MIRRORS.items():
        assert spec.field_names(model) == spec.field_names(dc), model.__name__
    # every dataclass of core/config.py has a mirror, and every RunConfig section is one
    dcs = {obj for obj in vars(config).values()
           if isinstance(obj, type) and dataclasses.is_dataclass(obj)}
    assert dcs == set(spec.MIRRORS.values())
    assert spec.field_names(config.RunConfig) == list(spec.SECTIONS)


def test_defaults_of_the_models_equal_the_dataclasses():
    for model, dc in spec.MIRRORS.items():
        if dc is config.GridSpec:
            continue
        built = config.to_dict(dc()) if dc is not config.RunConfig else \
            config.to_dict(config.RunConfig())
        assert model().model_dump() == built, model.__name__


def test_defaults_apply_on_top_of_paper_defaults():
    s = spec.loads(BASE.replace("pendulum", "cartpole") + "conditions:\n  a: {}\n"
                   "  b: {value: {kappa: 0.2}}\n")
    a, b = (c.config for c in s.conditions)
    assert a.value.kappa == 0.5 and a.policy.c == 0.01 and a.stop.successes == 100  # Fig. 8
    assert b.value.kappa == 0.2 and b.value.eta == 5.0


def test_an_empty_condition_is_no_overrides():
    s = spec.loads(BASE + "conditions:\n  plain:\n")
    assert s.conditions[0].config == config.from_dict(config.paper_defaults("pendulum"))


FIG6 = BASE + """\
  policy: {method: value-gradient, gain: exact}
conditions:
  residual-gradient:
    value: {rule: residual-gradient}
    sweep: {value.euler_dt: [0.02, 0.1, 0.5, 1.0]}
  td0:
    value: {rule: td0}
    sweep: {value.euler_dt: [0.02, 0.1, 0.5, 1.0]}
  eligibility:
    sweep: {value.kappa: [0.02, 0.1, 0.5, 1.0]}
"""

FIG7A = BASE + """\
sweep:
  policy.c: [0.0, 0.01, 0.1, 1.0]
"""


def test_fig6_method_by_delta_t_grid_is_one_short_file():
    assert len(FIG6.splitlines()) <= 20
    s = spec.loads(FIG6)
    names = [c.name for c in s.conditions]
    assert names[:4] == ["residual-gradient_euler_dt=0.02", "residual-gradient_euler_dt=0.1",
                         "residual-gradient_euler_dt=0.5", "residual-gradient_euler_dt=1.0"]
    assert names[-1] == "eligibility_kappa=1.0" and len(names) == 12
    c = s.condition("td0_euler_dt=0.5").config
    assert c.value.rule == "td0" and c.value.euler_dt == 0.5
    assert s.condition("eligibility_kappa=0.02").config.value.kappa == 0.02
    assert all(re.fullmatch(r"[A-Za-z0-9_.=+-]+", n) for n in names)


def test_fig7a_c_values_are_one_short_file():
    assert len(FIG7A.splitlines()) <= 8
    s = spec.loads(FIG7A)
    assert [c.name for c in s.conditions] == ["c=0.0", "c=0.01", "c=0.1", "c=1.0"]
    assert [c.config.policy.c for c in s.conditions] == [0.0, 0.01, 0.1, 1.0]


def test_top_level_sweep_crosses_every_condition_and_wins():
    s = spec.loads(BASE + "conditions:\n  a: {value: {kappa: 0.9}}\n  b:\n"
                   "sweep: {value.kappa: [0.1, 0.2], trial.x0: [[3.0, 0.0]]}\n")
    assert [c.name for c in s.conditions] == [
        "a_kappa=0.1_x0=3.0x0.0", "a_kappa=0.2_x0=3.0x0.0",
        "b_kappa=0.1_x0=3.0x0.0", "b_kappa=0.2_x0=3.0x0.0"]
    assert s.conditions[0].config.value.kappa == 0.1
    assert s.conditions[0].config.trial.x0 == (3.0, 0.0)


def test_same_last_key_in_a_sweep_uses_the_full_key():
    s = spec.loads(BASE + "sweep: {networks.value.width: [1.0], networks.actor.width: [2.0]}\n"
                   "conditions:\n  a:\n    networks: {value: {n: [5, 5]}, actor: {n: [5, 5]}}\n")
    assert s.conditions[0].name == "a_networks.value.width=1.0_networks.actor.width=2.0"


def test_names_are_filesystem_safe_and_collisions_are_errors():
    s = spec.loads(BASE + "conditions:\n  a:\n    sweep: {task.reward: [cos, binary]}\n")
    assert [c.name for c in s.conditions] == ["a_reward=cos", "a_reward=binary"]
    assert spec._label("a/b c") == "a-b-c"
    with pytest.raises(SpecError, match="twice"):
        spec.loads(BASE + "conditions:\n  a:\n    sweep: {task.params.mu: [0.1, 0.1]}\n")


def test_resolved_spec_round_trips_with_the_same_fingerprint():
    s = spec.loads(FIG6)
    again = spec.loads(s.resolved_yaml(), "resolved.yaml")
    assert [c.name for c in again.conditions] == [c.name for c in s.conditions]
    assert [c.config for c in again.conditions] == [c.config for c in s.conditions]
    assert again.fingerprint() == s.fingerprint()


def test_fingerprint_covers_results_not_presentation():
    s = spec.loads(FIG7A)
    assert spec.loads(FIG7A.replace("name: t", "name: t\ndescription: x\nseeds: 3\n"
                                    "plots: [a]")).fingerprint() == s.fingerprint()
    assert spec.loads(FIG7A, sets=["defaults.value.kappa=0.5"]).fingerprint() != \
        s.fingerprint()
    assert spec.loads(FIG7A, max_trials=9).fingerprint() != s.fingerprint()
    assert spec.loads(FIG7A.replace("root_seed: 1", "root_seed: 2")).fingerprint() != \
        s.fingerprint()


def test_set_overrides_are_yaml_and_revalidated():
    text = BASE + "conditions:\n  vg-exact: {}\n  other: {}\n"
    s = spec.loads(text, sets=["defaults.value.kappa=0.5", "conditions.vg-exact.policy.c=0",
                               "seeds=3", "defaults.trial.x0=[1.0, 0]"])
    assert s.seeds == 3
    assert s.condition("vg-exact").config.policy.c == 0.0
    assert s.condition("other").config.policy.c == 0.1
    assert all(c.config.value.kappa == 0.5 for c in s.conditions)
    assert s.conditions[0].config.trial.x0 == (1.0, 0.0)
    s = spec.loads(text, sets=["sweep.value.kappa=[0.1, 0.3]"])
    assert [c.name for c in s.conditions][:2] == ["vg-exact_kappa=0.1", "vg-exact_kappa=0.3"]
    with pytest.raises(SpecError, match=r"defaults\.value\.kappa \(from --set\): must be > 0"):
        spec.loads(text, sets=["defaults.value.kappa=-1"])


@pytest.mark.parametrize(("item", "match"), [
    ("defaults.value.kappa", "malformed"),
    ("=3", "malformed"),
    ("defaults..kappa=3", "malformed"),
    ("defaults.value.kappa=[1,", "not valid YAML"),
    ("conditions.nope.policy.c=0", "no condition 'nope'"),
    ("root_seed.x=1", "root_seed is not a mapping"),
])
def test_malformed_set(item, match):
    with pytest.raises(SpecError, match=match):
        spec.loads(BASE + "conditions:\n  a: {}\n", sets=[item])


def test_select_by_name_base_and_glob():
    s = spec.loads(FIG6)
    assert s.select(["td0"])[0].name == "td0_euler_dt=0.02"
    assert len(s.select(["td0", "eligibility_kappa=0.1"])) == 5
    assert len(s.select(["*_euler_dt=1.0"])) == 2
    with pytest.raises(SpecError, match=r"--only: no condition 'td1' \(did you mean 'td0'\?\)"):
        s.select(["td1"])


def test_errors_give_file_line_column_and_key():
    text = BASE + "conditions:\n  a:\n    value: {kappa: 0}\n"
    with pytest.raises(SpecError) as info:
        spec.loads(text, "x.yaml")
    assert str(info.value).startswith("x.yaml:8:13: conditions.a.value.kappa: must be > 0")
    with pytest.raises(SpecError) as info:
        spec.loads(BASE + "conditions:\n  a:\n    polcy: {}\n", "x.yaml")
    assert str(info.value).startswith("x.yaml:8:5: conditions.a.polcy: unknown key (did you "
                                      "mean 'policy'?)")


def test_builtin_specs_are_found_in_subfolders(tmp_path, monkeypatch):
    builtins = spec.builtin_specs()
    assert {"smoke-pendulum", "smoke-cartpole"} <= set(builtins)
    assert builtins["smoke-pendulum"].parent.name == "smoke"
    assert spec.find_spec("smoke-pendulum") == spec.find_spec("smoke-pendulum.yaml")
    # an existing file path comes first
    monkeypatch.chdir(tmp_path)
    (tmp_path / "smoke-pendulum.yaml").write_text(FIG7A)
    assert spec.find_spec("smoke-pendulum.yaml").resolve() == tmp_path / "smoke-pendulum.yaml"
    assert spec.find_spec("smoke-pendulum") == builtins["smoke-pendulum"]
    with pytest.raises(SpecError, match="did you mean 'smoke-pendulum'"):
        spec.find_spec("smoke-pendulm")


@pytest.mark.parametrize("name", sorted(spec.builtin_specs()))
def test_every_builtin_spec_validates(name):
    s = spec.load(name)
    assert s.conditions and s.name
