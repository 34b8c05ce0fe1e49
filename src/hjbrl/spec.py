"""Experiment specs: strict, versioned YAML files that name a set of learning conditions.

A spec is read in four steps, each of which can fail with a one-line :class:`SpecError`
naming the file, the dotted key and (when the YAML says) the line and column:

1. :func:`find_spec` resolves a reference: an existing file path, or the name of a
   built-in spec (with or without ``.yaml``) shipped in ``hjbrl/experiments``.
2. The YAML is parsed and ``--set dotted.key=value`` overrides are applied to the raw
   mapping (:func:`apply_sets`); the values are parsed as YAML.
3. The mapping is validated by pydantic models (:class:`SpecModel`) whose run sections
   mirror the dataclasses of :mod:`hjbrl.core.config` field by field, with
   ``extra="forbid"`` (a typo is an error that suggests the closest valid key).
4. Conditions are expanded (:func:`expand`): ``sweep`` grids become conditions with
   deterministic, filesystem-safe names, and every condition's final configuration is
   ``paper_defaults(task) <- defaults <- condition <- condition sweep <- top sweep``,
   checked by :func:`hjbrl.core.config.from_dict`, :func:`hjbrl.core.tasks.make` and
   :func:`hjbrl.core.loop.setup` (so a bad combination is bad input, not a failed run).

No I/O beyond reading the spec file; nothing here runs a learner.
"""

from __future__ import annotations

import copy
import dataclasses
import difflib
import fnmatch
import hashlib
import itertools
import json
import re
import types
import typing
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Union

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, create_model

from hjbrl.core import config as core_config
from hjbrl.core.config import ConfigError, RunConfig

SPEC_VERSION = 1
SECTIONS = ("task", "value", "policy", "discrete", "advantage", "networks", "trial", "stop")
# Names of experiments and conditions (they become folder names), expanded ones too.
_NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.=+-]*$")
_UNSAFE = re.compile(r"[^A-Za-z0-9_.=+-]")


class SpecError(ValueError):
    """Bad input: a one-line message naming the file, the dotted key and the problem."""

    def __init__(self, source: str | None, key: str | None, message: str,
                 line: int | None = None, column: int | None = None):
        self.source, self.key, self.message = source, key, message
        self.line, self.column = line, column
        super().__init__(str(self))

    def __str__(self) -> str:
        where = self.source or ""
        if where and self.line is not None:
            where += f":{self.line}" + (f":{self.column}" if self.column is not None else "")
        parts = [p for p in (where, self.key) if p]
        return ": ".join([*parts, self.message])


# ---------------------------------------------------------------------------------------
# Pydantic mirrors of hjbrl.core.config (field names are pinned by a test)
# ---------------------------------------------------------------------------------------


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True)


def _mirror_type(tp: Any) -> Any:
    """The YAML-side type of a dataclass field's type: tuples are lists, nested
    dataclasses are their mirror models, everything else as is."""
    origin = typing.get_origin(tp)
    if isinstance(tp, type) and tp in _MIRROR_OF:
        return _MIRROR_OF[tp]
    if origin in (Union, types.UnionType):
        return Union[tuple(_mirror_type(a) for a in typing.get_args(tp))]  # noqa: UP007
    if origin is tuple:
        args = typing.get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return list[_mirror_type(args[0])]
        return list[Any]
    if origin is dict:
        key, value = typing.get_args(tp)
        return dict[key, value]
    if tp in (str, int, float, bool, Any, type(None)):
        return tp
    raise TypeError(f"hjbrl.spec cannot mirror a config field of type {tp!r}")


def _plain(v: Any) -> Any:
    return [_plain(x) for x in v] if isinstance(v, tuple) else v


def _mirror(dc: type, name: str, doc: str, optional: Sequence[str] = ()) -> type[BaseModel]:
    """A strict pydantic model with the fields, types and defaults of dataclass ``dc``.
    Fields in ``optional`` default to None (a partial value filled in later)."""
    hints = typing.get_type_hints(dc)
    fields: dict[str, Any] = {}
    for f in dataclasses.fields(dc):
        tp = _mirror_type(hints[f.name])
        if f.name in optional:
            fields[f.name] = (tp | None, None)
        elif f.default_factory is not dataclasses.MISSING:
            factory = f.default_factory
            if isinstance(factory, type) and factory in _MIRROR_OF:
                fields[f.name] = (tp, Field(default_factory=_MIRROR_OF[factory]))
            else:
                fields[f.name] = (tp, Field(default_factory=lambda fac=factory:
                                            _plain(fac())))
        elif f.default is not dataclasses.MISSING:
            fields[f.name] = (tp, _plain(f.default))
        else:
            fields[f.name] = (tp, ...)
    model = create_model(name, __base__=_Strict, __doc__=doc, **fields)
    _MIRROR_OF[dc] = model
    return model


# The run settings mirror hjbrl.core.config field by field, generated from the dataclasses
# (the single source of truth), so a setting added to the core is a valid spec key at once;
# tests/test_spec.py pins names and defaults. A grid's ``n`` may be left out: the task's
# default grid then gives it (see _fill_grids).
_MIRROR_OF: dict[type, type[BaseModel]] = {}
GridModel = _mirror(core_config.GridSpec, "GridModel", "hjbrl.core.config.GridSpec",
                    optional=("n",))
TaskModel = _mirror(core_config.TaskConfig, "TaskModel", "hjbrl.core.config.TaskConfig")
ValueModel = _mirror(core_config.ValueConfig, "ValueModel", "hjbrl.core.config.ValueConfig")
PolicyModel = _mirror(core_config.PolicyConfig, "PolicyModel",
                      "hjbrl.core.config.PolicyConfig")
DiscreteModel = _mirror(core_config.DiscreteACConfig, "DiscreteModel",
                        "hjbrl.core.config.DiscreteACConfig")
AdvantageModel = _mirror(core_config.AdvantageConfig, "AdvantageModel",
                         "hjbrl.core.config.AdvantageConfig")
NetworksModel = _mirror(core_config.NetworksConfig, "NetworksModel",
                        "hjbrl.core.config.NetworksConfig")
TrialModel = _mirror(core_config.TrialConfig, "TrialModel", "hjbrl.core.config.TrialConfig")
StopModel = _mirror(core_config.StopConfig, "StopModel", "hjbrl.core.config.StopConfig")
RunModel = _mirror(core_config.RunConfig, "RunModel", "A partial hjbrl.core.config."
                   "RunConfig: only the keys a spec gives are overrides.")


Sweep = dict[str, list[Any]]


class ConditionModel(RunModel):
    """A condition: run-setting overrides plus an optional sweep expanding it."""

    sweep: Sweep | None = None


class SpecModel(_Strict):
    """The top level of a spec file (version 1)."""

    version: int
    name: str
    description: str = ""
    seeds: int = Field(10, ge=1)
    root_seed: int = Field(ge=0)
    defaults: RunModel = Field(default_factory=RunModel)
    conditions: dict[str, ConditionModel] = Field(default_factory=dict)
    sweep: Sweep | None = None
    plots: list[str] = Field(default_factory=list)
    claims: list[dict[str, Any]] = Field(default_factory=list)


# Which pydantic model mirrors which dataclass (the drift test walks this).
MIRRORS: dict[type[BaseModel], type] = {m: dc for dc, m in _MIRROR_OF.items()}


# ---------------------------------------------------------------------------------------
# The result of reading a spec
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Condition:
    """One expanded condition: its final configuration and where it came from."""

    name: str  # expanded, filesystem-safe
    base: str  # the condition's name in the file ("" if made by a top-level sweep only)
    config: RunConfig
    overrides: dict[str, Any]  # the merged partial dict (without paper defaults)


@dataclass(frozen=True)
class Spec:
    """A validated, expanded spec."""

    name: str
    description: str
    seeds: int
    root_seed: int
    conditions: tuple[Condition, ...]
    plots: tuple[str, ...]
    claims: tuple[dict[str, Any], ...]
    source: str  # the file it was read from, as given

    def condition(self, name: str) -> Condition:
        for c in self.conditions:
            if c.name == name:
                return c
        raise KeyError(name)

    def resolved(self) -> dict[str, Any]:
        """The spec with every condition's full configuration, itself a valid spec."""
        return {
            "version": SPEC_VERSION,
            "name": self.name,
            "description": self.description,
            "seeds": self.seeds,
            "root_seed": self.root_seed,
            "conditions": {c.name: core_config.to_dict(c.config) for c in self.conditions},
            "plots": list(self.plots),
            "claims": [copy.deepcopy(c) for c in self.claims],
        }

    def resolved_yaml(self) -> str:
        return dump_yaml(self.resolved())

    def fingerprint(self) -> str:
        """sha256 over what determines the results: name, root seed, conditions in order.

        Not ``seeds`` (more seeds extend a results directory), nor ``description``,
        ``plots`` or ``claims``.
        """
        payload = {
            "version": SPEC_VERSION,
            "name": self.name,
            "root_seed": self.root_seed,
            "conditions": [[c.name, core_config.to_dict(c.config)] for c in self.conditions],
        }
        text = json.dumps(payload, sort_keys=True, separators=(",", ":"), allow_nan=True)
        return hashlib.sha256(text.encode("utf-8")).hexdigest()

    def select(self, only: Sequence[str] = ()) -> tuple[Condition, ...]:
        """The conditions matching any of ``only`` (expanded name, name in the file, or a
        glob); all of them if ``only`` is empty. An unmatched pattern is a SpecError."""
        if not only:
            return self.conditions
        chosen: list[Condition] = []
        for pattern in only:
            hits = [c for c in self.conditions if c.name == pattern or c.base == pattern
                    or fnmatch.fnmatchcase(c.name, pattern)]
            if not hits:
                names = [c.name for c in self.conditions]
                bases = list(dict.fromkeys(c.base for c in self.conditions if c.base))
                raise SpecError(self.source, "--only",
                                f"no condition {pattern!r}{suggest(pattern, bases + names)}; "
                                f"conditions: {', '.join(names)}")
            chosen.extend(c for c in hits if c not in chosen)
        return tuple(c for c in self.conditions if c in chosen)


class _Dumper(yaml.SafeDumper):
    """Block mappings; lists of scalars in flow style (``n: [15, 15]``)."""


def _represent_list(dumper: yaml.SafeDumper, data: list) -> yaml.Node:
    flow = all(not isinstance(v, dict | list | tuple) for v in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


_Dumper.add_representer(list, _represent_list)
_Dumper.add_representer(tuple, _represent_list)


def dump_yaml(data: Any) -> str:
    """Deterministic YAML (keys in insertion order), readable back by :func:`loads`."""
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, default_flow_style=False,
                     width=100, allow_unicode=True)


# ---------------------------------------------------------------------------------------
# Finding specs
# ---------------------------------------------------------------------------------------


def builtin_dirs() -> list[Path]:
    """Where built-in specs live: ``hjbrl/experiments`` in a wheel; the checkout's
    ``experiments/`` in an editable install."""
    dirs: list[Path] = []
    packaged = resources.files("hjbrl").joinpath("experiments")
    if packaged.is_dir():
        dirs.append(Path(str(packaged)))
    repo = Path(__file__).resolve().parents[2] / "experiments"
    if repo.is_dir() and (repo.parent / "pyproject.toml").is_file() and repo not in dirs:
        dirs.append(repo)
    return dirs


def builtin_specs() -> dict[str, Path]:
    """Built-in spec name -> file, searching every built-in folder and its subfolders."""
    found: dict[str, Path] = {}
    for d in builtin_dirs():
        for path in sorted(d.rglob("*.yaml"), key=lambda p: (len(p.relative_to(d).parts), p)):
            found.setdefault(path.stem, path)
    return dict(sorted(found.items()))


def find_spec(ref: str) -> Path:
    """An existing file path, else a built-in name with or without ``.yaml``."""
    path = Path(ref)
    if path.is_file():
        return path
    if path.is_dir():
        raise SpecError(ref, None, "is a directory, not a spec file")
    builtins = builtin_specs()
    name = ref[:-5] if ref.endswith(".yaml") else ref
    if name in builtins:
        return builtins[name]
    hint = suggest(name, list(builtins))
    listing = ", ".join(builtins) or "none installed"
    raise SpecError(ref, None, f"no such file or built-in spec{hint} (built-ins: {listing})")


# ---------------------------------------------------------------------------------------
# Reading
# ---------------------------------------------------------------------------------------


def load(ref: str, sets: Sequence[str] = (), *, max_trials: int | None = None) -> Spec:
    """Find, parse, override, validate and expand a spec; raises :class:`SpecError`."""
    path = find_spec(ref)
    source = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise SpecError(source, None, f"cannot read: {exc}") from None
    return loads(text, source, sets, max_trials=max_trials)


def loads(text: str, source: str = "<spec>", sets: Sequence[str] = (), *,
          max_trials: int | None = None) -> Spec:
    """:func:`load` from YAML text; ``source`` names it in errors."""
    raw, marks = _parse_yaml(text, source)
    set_keys = apply_sets(raw, sets, source)
    where = _Locator(source, marks, set_keys)
    model = _validate(raw, where)
    if max_trials is not None and max_trials < 1:
        raise SpecError(source, "--max-trials", f"must be >= 1, got {max_trials}")
    return expand(model, raw, where, max_trials=max_trials)


def _parse_yaml(text: str, source: str) -> tuple[dict[str, Any], dict[tuple, tuple[int, int]]]:
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
        raw = yaml.safe_load(text)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        problem = exc.problem or exc.context or "invalid YAML"
        line, col = (mark.line + 1, mark.column + 1) if mark is not None else (None, None)
        raise SpecError(source, None, f"YAML syntax error: {problem}", line, col) from None
    except yaml.YAMLError as exc:
        raise SpecError(source, None, f"YAML error: {exc}") from None
    if raw is None:
        raise SpecError(source, None, "the spec is empty")
    if not isinstance(raw, dict):
        raise SpecError(source, None, f"the top level must be a mapping, got "
                        f"{type(raw).__name__}", 1, 1)
    marks: dict[tuple, tuple[int, int]] = {}
    _collect_marks(node, (), marks)
    return raw, marks


def _collect_marks(node: Any, path: tuple, out: dict[tuple, tuple[int, int]]) -> None:
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else str(key_node)
            out[(*path, key)] = (key_node.start_mark.line + 1, key_node.start_mark.column + 1)
            _collect_marks(value_node, (*path, key), out)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            out[(*path, i)] = (item.start_mark.line + 1, item.start_mark.column + 1)
            _collect_marks(item, (*path, i), out)


@dataclass
class _Locator:
    """Turns a key path into a SpecError with the file, line and column when known."""

    source: str
    marks: dict[tuple, tuple[int, int]]
    set_keys: list[tuple]

    def error(self, path: Sequence[Any], message: str, context: str = "") -> SpecError:
        path = tuple(path)
        key = _dotted(path)
        for k in self.set_keys:
            if path[: len(k)] == k or k[: len(path)] == path:
                return SpecError(self.source, f"{key} (from --set)", message + context)
        for n in range(len(path), 0, -1):
            if path[:n] in self.marks:
                line, col = self.marks[path[:n]]
                return SpecError(self.source, key, message + context, line, col)
        return SpecError(self.source, key or None, message + context)


def _dotted(path: Sequence[Any]) -> str:
    out = ""
    for p in path:
        if isinstance(p, int):
            out += f"[{p}]"
        else:
            out += ("." if out else "") + str(p)
    return out


# ---------------------------------------------------------------------------------------
# --set overrides
# ---------------------------------------------------------------------------------------


def parse_set(item: str, source: str | None = None) -> tuple[str, Any]:
    """``"defaults.value.kappa=0.5"`` -> ``("defaults.value.kappa", 0.5)`` (value as YAML)."""
    key, sep, value = item.partition("=")
    key = key.strip()
    if not sep or not key or any(not part for part in key.split(".")):
        raise SpecError(source, "--set", f"malformed {item!r}: expected dotted.key=value, "
                        "e.g. --set defaults.value.kappa=0.5")
    try:
        parsed = yaml.safe_load(value) if value.strip() else None
    except yaml.YAMLError as exc:
        problem = getattr(exc, "problem", None) or "invalid YAML"
        raise SpecError(source, f"--set {key}", f"value {value!r} is not valid YAML: "
                        f"{problem}") from None
    return key, parsed


def apply_sets(raw: dict[str, Any], sets: Sequence[str], source: str | None = None
               ) -> list[tuple]:
    """Apply ``--set`` items in place; returns the key paths they set.

    ``conditions.<name>`` must name an existing condition; after ``sweep`` the rest of
    the key is one dotted sweep key (``--set sweep.value.kappa=[0.1,0.5]``).
    """
    paths: list[tuple] = []
    for item in sets:
        path = _set_path(raw, item, source)
        value = parse_set(item, source)[1]
        node: Any = raw
        for i, part in enumerate(path[:-1]):
            if node.get(part) is None:
                if i == 1 and path[0] == "conditions":
                    raise SpecError(source, f"--set {_dotted(path)}", "no such condition")
                node[part] = {}
            node = node[part]
            if not isinstance(node, dict):
                raise SpecError(source, f"--set {_dotted(path)}",
                                f"{_dotted(path[: i + 1])} is not a mapping")
        node[path[-1]] = value
        paths.append(path)
    return paths


def _set_path(raw: dict[str, Any], item: str, source: str | None) -> tuple:
    if item.startswith("conditions."):
        conditions = raw.get("conditions")
        names = sorted(conditions or {}, key=len, reverse=True)
        for name in names:
            prefix = f"conditions.{name}"
            if item.startswith(prefix + ".") or item.startswith(prefix + "="):
                rest = item[len(prefix):]
                key, _ = parse_set("x" + rest if rest.startswith("=") else rest[1:], source)
                tail = () if rest.startswith("=") else _split_key(key)
                return ("conditions", name, *tail)
        key, _ = parse_set(item, source)
        cond = key.split(".")[1]
        raise SpecError(source, f"--set {key}", f"no condition {cond!r}"
                        f"{suggest(cond, list(conditions or {}))}; conditions: "
                        f"{', '.join(conditions or {}) or 'none'}")
    key, _ = parse_set(item, source)
    return _split_key(key)


def _split_key(key: str) -> tuple:
    parts = key.split(".")
    if "sweep" in parts:
        i = parts.index("sweep")
        if i + 1 < len(parts):
            return (*parts[: i + 1], ".".join(parts[i + 1:]))
    return tuple(parts)


# ---------------------------------------------------------------------------------------
# Validation
# ---------------------------------------------------------------------------------------


def _validate(raw: dict[str, Any], where: _Locator) -> SpecModel:
    if "version" not in raw:
        raise where.error(("version",), f"required; add 'version: {SPEC_VERSION}'")
    if raw["version"] != SPEC_VERSION:
        raise where.error(("version",), f"unsupported spec version {raw['version']!r}; "
                          f"this hjbrl reads version {SPEC_VERSION}")
    # An empty condition ("actor-critic:") is null in YAML: treat it as no overrides.
    for key in ("defaults",):
        if key in raw and raw[key] is None:
            raw[key] = {}
    if isinstance(raw.get("conditions"), dict):
        for name, value in raw["conditions"].items():
            if value is None:
                raw["conditions"][name] = {}
    try:
        model = SpecModel.model_validate(raw)
    except ValidationError as exc:
        raise _pydantic_error(exc, where) from None
    if not _NAME_RE.match(model.name):
        raise where.error(("name",), f"{model.name!r} is not a safe folder name (letters, "
                          "digits and _.=+- only, not starting with a symbol)")
    for name in model.conditions:
        if not _NAME_RE.match(str(name)):
            raise where.error(("conditions", name), "is not a safe folder name (letters, "
                              "digits and _.=+- only, not starting with a symbol)")
    return model


def _pydantic_error(exc: ValidationError, where: _Locator) -> SpecError:
    err = exc.errors()[0]
    loc = tuple(err["loc"])
    kind = err["type"]
    if kind == "extra_forbidden":
        valid = _fields_at(loc[:-1])
        return where.error(loc, f"unknown key{suggest(str(loc[-1]), valid)}; valid keys: "
                           f"{', '.join(valid)}")
    if kind == "missing":
        return where.error(loc, "required")
    ctx = err.get("ctx") or {}
    bounds = {"greater_than_equal": ">=", "greater_than": ">", "less_than_equal": "<=",
              "less_than": "<"}
    if kind in bounds:
        limit = next(iter(ctx.values()), "?")
        return where.error(loc, f"must be {bounds[kind]} {limit}, got {err.get('input')!r}")
    got = err.get("input")
    shown = repr(got) if not isinstance(got, dict | list) or len(repr(got)) < 60 else \
        type(got).__name__
    return where.error(loc, f"{err['msg'].rstrip('.').lower()}, got {shown}")


def _fields_at(loc: Sequence[Any]) -> list[str]:
    """The valid keys of the model at ``loc`` (walking SpecModel's annotations)."""
    t: Any = SpecModel
    parts = list(loc)
    while parts:
        part = parts.pop(0)
        if isinstance(t, type) and issubclass(t, BaseModel):
            if part not in t.model_fields:
                return []
            t = _unwrap(t.model_fields[part].annotation)
        elif typing.get_origin(t) is dict:
            t = _unwrap(typing.get_args(t)[1])
        elif typing.get_origin(t) is list:
            t = _unwrap(typing.get_args(t)[0])
        else:
            return []
    if isinstance(t, type) and issubclass(t, BaseModel):
        return list(t.model_fields)
    return []


def _unwrap(t: Any) -> Any:
    if typing.get_origin(t) in (Union, types.UnionType):
        args = [a for a in typing.get_args(t) if a is not type(None)]
        return args[0] if len(args) == 1 else t
    return t


def suggest(word: str, choices: Iterable[str]) -> str:
    close = difflib.get_close_matches(word, list(choices), n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


# ---------------------------------------------------------------------------------------
# Expansion
# ---------------------------------------------------------------------------------------


def _run_fields(path: Sequence[str]) -> list[str]:
    return _fields_at(("defaults", *path))


def _check_sweep(sweep: Mapping[str, list[Any]], at: tuple, where: _Locator) -> None:
    if not sweep:
        raise where.error(at, "an empty sweep; give at least one dotted key and its values")
    for key, values in sweep.items():
        parts = key.split(".")
        for i, part in enumerate(parts):
            if i >= 2 and parts[:2] == ["task", "params"]:
                break  # task parameters are checked by hjbrl.core.tasks.make
            valid = _run_fields(parts[:i])
            if part not in valid:
                what = "section" if i == 0 else f"key in {'.'.join(parts[:i])}:"
                raise where.error((*at, key), f"unknown {what} {part!r}"
                                  f"{suggest(part, valid)}; valid: {', '.join(valid) or 'none'}")
        if len(values) == 0:
            raise where.error((*at, key), "a grid of 0 points; give at least one value")
        for i, value in enumerate(values):
            try:
                RunModel.model_validate(_nest(parts, value))
            except ValidationError as exc:
                err = exc.errors()[0]
                raise where.error((*at, key, i), f"{err['msg'].rstrip('.').lower()}, got "
                                  f"{value!r}") from None


def _nest(parts: Sequence[str], value: Any) -> dict[str, Any]:
    out: Any = value
    for part in reversed(parts):
        out = {part: out}
    return out


def _merge(base: dict[str, Any], over: Mapping[str, Any]) -> dict[str, Any]:
    """Deep merge: mappings merge, everything else (lists too) replaces."""
    out = copy.deepcopy(base)
    for k, v in over.items():
        if isinstance(v, Mapping) and isinstance(out.get(k), dict):
            out[k] = _merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def _points(sweep: Mapping[str, list[Any]]) -> list[tuple[str, dict[str, Any], dict[str, Any]]]:
    """(label, overrides, {dotted key: value}) for every point of the grid, in order."""
    keys = list(sweep)
    last = [k.split(".")[-1] for k in keys]
    short = [s if last.count(s) == 1 else k for s, k in zip(last, keys, strict=True)]
    out = []
    for combo in itertools.product(*(sweep[k] for k in keys)):
        over: dict[str, Any] = {}
        for k, v in zip(keys, combo, strict=True):
            over = _merge(over, _nest(k.split("."), v))
        label = "_".join(f"{s}={_label(v)}" for s, v in zip(short, combo, strict=True))
        out.append((label, over, dict(zip(keys, combo, strict=True))))
    return out


def _label(value: Any) -> str:
    if value is None:
        text = "none"
    elif isinstance(value, bool):
        text = "true" if value else "false"
    elif isinstance(value, float):
        text = repr(value)
    elif isinstance(value, list | tuple):
        text = "x".join(_label(v) for v in value)
    elif isinstance(value, dict):
        text = "-".join(f"{k}={_label(v)}" for k, v in value.items())
    else:
        text = str(value)
    return _UNSAFE.sub("-", text)


def _has(d: Mapping[str, Any], parts: Sequence[str]) -> bool:
    node: Any = d
    for p in parts:
        if not isinstance(node, Mapping) or p not in node:
            return False
        node = node[p]
    return True


def expand(model: SpecModel, raw: dict[str, Any], where: _Locator, *,
           max_trials: int | None = None) -> Spec:
    """Expand sweeps and build every condition's checked :class:`RunConfig`."""
    defaults = model.defaults.model_dump(exclude_unset=True)
    if model.sweep is not None:
        _check_sweep(model.sweep, ("sweep",), where)
    top = _points(model.sweep) if model.sweep else [("", {}, {})]
    if not model.conditions and not model.sweep:
        raise where.error(("conditions",), "the spec has no conditions; add a "
                          "'conditions:' mapping or a top-level 'sweep:'")
    bases = model.conditions.items() if model.conditions else [("", ConditionModel())]
    out: list[Condition] = []
    seen: dict[str, str] = {}
    for base, cond in bases:
        over = cond.model_dump(exclude_unset=True, exclude={"sweep"})
        if cond.sweep is not None:
            _check_sweep(cond.sweep, ("conditions", base, "sweep"), where)
        own = _points(cond.sweep) if cond.sweep else [("", {}, {})]
        for own_label, own_over, own_keys in own:
            for top_label, top_over, top_keys in top:
                name = "_".join(p for p in (base, own_label, top_label) if p)
                if name in seen:
                    raise where.error(("conditions", base) if base else ("sweep",),
                                      f"expands to {name!r} twice (also from {seen[name]!r}); "
                                      "make the sweep values distinct")
                seen[name] = base or "sweep"
                merged = _merge(_merge(_merge(defaults, over), own_over), top_over)
                if max_trials is not None:
                    merged = _merge(merged, {"stop": {"max_trials": max_trials}})
                origin = _Origin(base, over, own_keys, top_keys, defaults)
                cfg = _build(name, merged, origin, where)
                out.append(Condition(name=name, base=base, config=cfg, overrides=merged))
    return Spec(name=model.name, description=model.description, seeds=model.seeds,
                root_seed=model.root_seed, conditions=tuple(out), plots=tuple(model.plots),
                claims=tuple(model.claims), source=where.source)


@dataclass
class _Origin:
    """Where each setting of an expanded condition was written, for error messages."""

    base: str
    over: dict[str, Any]
    own_keys: dict[str, Any]
    top_keys: dict[str, Any]
    defaults: dict[str, Any]

    def path(self, key: str) -> tuple:
        parts = key.split(".")
        for keys, at in ((self.top_keys, ("sweep",)),
                         (self.own_keys, ("conditions", self.base, "sweep"))):
            for k in keys:
                if key == k or key.startswith(k + ".") or k.startswith(key + "."):
                    return (*at, k)
        if self.base and _has(self.over, parts):
            return ("conditions", self.base, *parts)
        if _has(self.defaults, parts):
            return ("defaults", *parts)
        if self.base:
            return ("conditions", self.base, *parts)
        return ("defaults", *parts)


def _build(name: str, merged: dict[str, Any], origin: _Origin, where: _Locator) -> RunConfig:
    from hjbrl.core import tasks  # the task registry; imported only when a spec is built

    context = f" (while building condition {name!r})" if name else ""
    task_name = merged.get("task", {}).get("name")
    if task_name is None:
        raise where.error(("defaults", "task", "name"), "required: name the task, one of "
                          f"{', '.join(tasks.TASKS)}", context)
    if task_name not in tasks.TASKS:
        raise where.error(origin.path("task.name"), f"unknown task {task_name!r}"
                          f"{suggest(task_name, tasks.TASKS)}; valid tasks: "
                          f"{', '.join(tasks.TASKS)}", context)
    full = _merge(core_config.paper_defaults(task_name), merged)
    try:
        task = tasks.make(task_name, **(full.get("task", {}).get("params") or {}))
    except (TypeError, ValueError) as exc:
        raise where.error(origin.path("task.params"), str(exc), context) from None
    _fill_grids(full, task)
    try:
        cfg = core_config.from_dict(full)
    except ConfigError as exc:
        raise where.error(origin.path(exc.key), exc.message, context) from None
    if cfg.task.reward is not None and cfg.task.reward not in task.rewards:
        raise where.error(origin.path("task.reward"), f"unknown reward {cfg.task.reward!r} "
                          f"for task {task_name!r}{suggest(cfg.task.reward, task.rewards)}; "
                          f"valid rewards: {', '.join(task.rewards)}", context)
    if cfg.trial.x0 is not None and len(cfg.trial.x0) != task.n:
        raise where.error(origin.path("trial.x0"), f"has {len(cfg.trial.x0)} entries; task "
                          f"{task_name!r} has {task.n} state variables "
                          f"({', '.join(task.state_names)})", context)
    if len(cfg.discrete.boxes) != task.n and cfg.policy.method == "discrete-ac":
        raise where.error(origin.path("discrete.boxes"), f"has {len(cfg.discrete.boxes)} "
                          f"entries; task {task_name!r} has {task.n} state variables", context)
    dims = {"value": task.n, "actor": task.n, "model": task.n + task.m}
    for net, n_dims in dims.items():
        grid = getattr(cfg.networks, net)
        if grid is not None and len(grid.n) != n_dims:
            raise where.error(origin.path(f"networks.{net}.n"), f"has {len(grid.n)} entries; "
                              f"the {net} network of task {task_name!r} spans {n_dims} "
                              "dimensions", context)
    from hjbrl.core import loop

    try:  # the core's own check of the combination (bounded actions, grid sizes, ...)
        loop.setup(cfg)
    except (ConfigError, ValueError) as exc:
        key = getattr(exc, "key", None)
        message = getattr(exc, "message", str(exc))
        m = re.match(r"^([A-Za-z_]+(?:\.[A-Za-z_0-9]+)+): (.*)$", message)
        if key is None and m:
            key, message = m.groups()
        raise where.error(origin.path(key) if key else ("conditions", origin.base),
                          message, context) from None
    return cfg


def _fill_grids(full: dict[str, Any], task: Any) -> None:
    """A grid given without ``n`` (e.g. only its width) takes the task's default centres:
    the value grid's for the actor, the task's model grid for the model."""
    nets = full.get("networks") or {}
    value = nets.get("value")
    value_n = list(value["n"]) if value and value.get("n") else list(task.value_grid)
    defaults = {"value": list(task.value_grid), "actor": value_n,
                "model": list(task.model_grid)}
    for net, n in defaults.items():
        grid = nets.get(net)
        if isinstance(grid, dict) and grid.get("n") is None:
            grid["n"] = n


def field_names(cls: type) -> list[str]:
    """Field names of a pydantic model or a dataclass, in declaration order."""
    if isinstance(cls, type) and issubclass(cls, BaseModel):
        return list(cls.model_fields)
    return [f.name for f in dataclasses.fields(cls)]


__all__ = [
    "MIRRORS", "SPEC_VERSION", "Condition", "ConditionModel", "RunModel", "Spec",
    "SpecError", "SpecModel", "apply_sets", "builtin_dirs", "builtin_specs", "dump_yaml", "expand",
    "field_names", "find_spec", "load", "loads", "parse_set", "suggest",
]
