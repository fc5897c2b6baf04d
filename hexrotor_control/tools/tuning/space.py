"""hexrotor-tune's search space: the space file, its checks against each law's ParamSpecs, and the parameter trees it overlays.

What is tuned, and within which bounds, is data (``hexrotor_control/config/tuning_space.yaml``):
per law, the parameters with ``[lo, hi]`` and log or linear scale, each range checked against
the parameter's declared :class:`~hexrotor_control.laws.params.ParamSpec` range, so a law that
declares a new parameter is tuned by naming it there (``docs/tuning.md``).
"""

from __future__ import annotations

import ast
import copy
import operator
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

NODES = {"position_node": "position", "attitude_node": "attitude"}


# ----------------------------------------------------------------------------- search space
@dataclass(frozen=True)
class Dim:
    """One tuned dimension: a scalar parameter, or one axis group of a 3-vector (``xy`` and ``z``, or all three)."""

    node: str  # position_node | attitude_node
    group: str  # ta_smrc, ga_stsmc, smc, pid, command_filter, ...
    param: str
    lo: float
    hi: float
    log: bool
    integer: bool
    axes: tuple[int, ...] | None  # components of a vector parameter set by this dimension; None for a scalar
    suffix: str = ""

    @property
    def name(self) -> str:
        """The Optuna parameter name, e.g. ``attitude.smc.K`` or ``position.ta_smrc.c1_xy``."""
        return f"{NODES[self.node]}.{self.group}.{self.param}{self.suffix}"


AXES = {"xy_z": (("_xy", (0, 1)), ("_z", (2,))), "xyz": (("_x", (0,)), ("_y", (1,)), ("_z", (2,))), "all": (("", (0, 1, 2)),)}


@dataclass
class Space:
    """What is tuned for one pair: dimensions, fixed values, constraints, and the preset it is layered on."""

    pair: tuple[str, str]
    preset: str
    campaign: str
    dims: list[Dim]
    fixed: dict[str, dict[str, dict[str, Any]]]  # node -> group -> name -> value
    constraints: list[tuple[str, str, str]]  # (node, group, expression)
    source: Path | None = None
    choices: dict[str, tuple[str, str, str, tuple]] = field(default_factory=dict)  # categorical: name -> (node, group, param, values)

    def groups(self) -> list[tuple[str, str]]:
        """The (node, group) pairs this space touches."""
        out = [(d.node, d.group) for d in self.dims] + [(n, g) for n, gs in self.fixed.items() for g in gs]
        out += [(n, g) for n, g, _, _ in self.choices.values()]
        return list(dict.fromkeys(out))


class SpaceError(ValueError):
    """The search space file is invalid (names the entry)."""


def space_path() -> Path:
    """The shipped search space, ``hexrotor_control/config/tuning_space.yaml``."""
    from hexrotor_control.laws.params import config_dir

    return config_dir() / "tuning_space.yaml"


def _specs() -> dict[str, dict[str, dict[str, Any]]]:
    from hexrotor_control.laws.loops import attitude_groups, position_groups

    return {
        "position_node": {g: {s.name: s for s in specs} for g, specs in position_groups().items()},
        "attitude_node": {g: {s.name: s for s in specs} for g, specs in attitude_groups().items()},
    }


def _applies(node: str, group: str, pair: tuple[str, str]) -> bool:
    """A law's group is tuned for the pairs that fly that law; a group that is not a law's (``command_filter``) for every pair."""
    from hexrotor_control.laws import registry

    laws = registry.names(registry.POSITION if node == "position_node" else registry.ATTITUDE)
    own = pair[0] if node == "position_node" else pair[1]
    return group not in laws or group == own


def load_space(pair: tuple[str, str], path: str | Path | None = None) -> Space:
    """The search space of ``pair`` from a space file (default: the shipped one), every range checked against its ParamSpec."""
    path = Path(path) if path else space_path()
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise SpaceError(f"cannot read the search space {path}: {exc}") from None
    if not isinstance(doc, dict):
        raise SpaceError(f"{path}: top level must be a mapping")
    unknown = sorted(set(doc) - {"preset", "campaign", "position_node", "attitude_node", "constraints"})
    if unknown:
        raise SpaceError(f"{path}: unknown key(s) {unknown}; known: preset, campaign, position_node, attitude_node, constraints")
    specs = _specs()
    dims: list[Dim] = []
    fixed: dict[str, dict[str, dict[str, Any]]] = {}
    choices: dict[str, tuple[str, str, str, tuple]] = {}
    for node in NODES:
        for group, entries in (doc.get(node) or {}).items():
            if group not in specs[node]:
                raise SpaceError(f"{path}: {node}.{group}: no such parameter group; known: {sorted(specs[node])}")
            if not _applies(node, group, pair):
                continue
            for name, entry in (entries or {}).items():
                where = f"{path}: {node}.{group}.{name}"
                spec = specs[node][group].get(name)
                if spec is None:
                    raise SpaceError(f"{where}: no such parameter; {group} declares {sorted(specs[node][group])}")
                if not isinstance(entry, dict):
                    raise SpaceError(f"{where}: give {{range: [lo, hi], log: bool}}, {{choices: [...]}} or {{value: v}}")
                if "value" in entry:
                    try:
                        value = spec.check(entry["value"], group)
                    except ValueError as exc:
                        raise SpaceError(f"{where}: {exc}") from None
                    fixed.setdefault(node, {}).setdefault(group, {})[name] = list(value) if isinstance(value, tuple) else value
                    continue
                if "choices" in entry:
                    values = tuple(entry["choices"])
                    for v in values:
                        try:
                            spec.check(v, group)
                        except ValueError as exc:
                            raise SpaceError(f"{where}: {exc}") from None
                    choices[f"{NODES[node]}.{group}.{name}"] = (node, group, name, values)
                    continue
                dims += _dims(where, node, group, spec, entry)
    constraints = []
    for key, exprs in (doc.get("constraints") or {}).items():
        node, _, group = str(key).partition(".")
        if node not in NODES or group not in specs[node]:
            raise SpaceError(f"{path}: constraints.{key}: give <node>.<group>, e.g. attitude_node.ga_stsmc")
        for e in exprs:
            _check_expression(str(e), set(specs[node][group]), f"{path}: constraints.{key}")
            if _applies(node, group, pair):
                constraints.append((node, group, str(e)))
    if not dims and not choices:
        raise SpaceError(f"{path}: nothing to tune for the pair {pair[0]} + {pair[1]}")
    return Space(tuple(pair), str(doc.get("preset", "bounded")), str(doc.get("campaign", "train")), dims, fixed, constraints, path, choices)


def _dims(where: str, node: str, group: str, spec: Any, entry: dict) -> list[Dim]:  # noqa: ANN401
    extra = sorted(set(entry) - {"range", "log", "axes"})
    if extra:
        raise SpaceError(f"{where}: unknown key(s) {extra}; known: range, log, axes (or choices, value)")
    rng = entry.get("range")
    if not (isinstance(rng, (list, tuple)) and len(rng) == 2 and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in rng)):
        raise SpaceError(f"{where}: range must be [lo, hi], got {rng!r}")
    lo, hi = float(rng[0]), float(rng[1])
    log = bool(entry.get("log", False))
    d = spec.default
    if isinstance(d, (bool, str)):
        raise SpaceError(f"{where}: {spec.name} is a {type(d).__name__}: give {{choices: [...]}} or {{value: ...}}, not a range")
    if not lo < hi:
        raise SpaceError(f"{where}: range [{lo:g}, {hi:g}] needs lo < hi")
    if lo < spec.lo or hi > spec.hi:
        raise SpaceError(f"{where}: range [{lo:g}, {hi:g}] is outside the parameter's declared range [{spec.lo:g}, {spec.hi:g}]")
    if log and lo <= 0:
        raise SpaceError(f"{where}: a log range needs lo > 0, got {lo:g}")
    integer = isinstance(d, int)
    if isinstance(d, tuple):
        if len(d) != 3:
            raise SpaceError(f"{where}: only 3-vectors can be tuned by axes")
        axes = entry.get("axes", "xy_z")
        if axes not in AXES:
            raise SpaceError(f"{where}: axes must be one of {sorted(AXES)}, got {axes!r}")
        return [Dim(node, group, spec.name, lo, hi, log, False, comps, suffix) for suffix, comps in AXES[axes]]
    if "axes" in entry:
        raise SpaceError(f"{where}: axes is for a vector parameter; {spec.name} is a scalar")
    return [Dim(node, group, spec.name, lo, hi, log, integer, None)]


_OPS = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.Pow: operator.pow,
    ast.USub: operator.neg,
    ast.Lt: operator.lt,
    ast.LtE: operator.le,
    ast.Gt: operator.gt,
    ast.GtE: operator.ge,
}


def _check_expression(text: str, names: set[str], where: str) -> None:
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as exc:
        raise SpaceError(f"{where}: {text!r} is not an expression: {exc.msg}") from None
    if not isinstance(tree.body, ast.Compare):
        raise SpaceError(f"{where}: {text!r} must be a comparison, e.g. 'k2_init > k1_init**2/4'")
    for node in ast.walk(tree):
        if isinstance(node, ast.Name) and node.id not in names:
            raise SpaceError(f"{where}: {text!r} names {node.id!r}, not a parameter of the group ({sorted(names)})")
        if not isinstance(node, (ast.Expression, ast.Compare, ast.BinOp, ast.UnaryOp, ast.Name, ast.Constant, ast.Load, *_OPS)):
            raise SpaceError(f"{where}: {text!r}: only numbers, parameter names, + - * / ** and comparisons are allowed")


def holds(text: str, values: Mapping[str, Any]) -> bool:
    """Evaluate a constraint (a comparison of arithmetic on a group's scalar parameters)."""

    def ev(n: ast.AST) -> Any:  # noqa: ANN401
        if isinstance(n, ast.Expression):
            return ev(n.body)
        if isinstance(n, ast.Constant):
            return n.value
        if isinstance(n, ast.Name):
            return values[n.id]
        if isinstance(n, ast.UnaryOp):
            return _OPS[type(n.op)](ev(n.operand))
        if isinstance(n, ast.BinOp):
            return _OPS[type(n.op)](ev(n.left), ev(n.right))
        if isinstance(n, ast.Compare):
            left = ev(n.left)
            for op, right in zip(n.ops, n.comparators):
                r = ev(right)
                if not _OPS[type(op)](left, r):
                    return False
                left = r
            return True
        raise SpaceError(f"constraint {text!r}: unsupported {type(n).__name__}")

    return bool(ev(ast.parse(text, mode="eval")))


# ----------------------------------------------------------------------------- trees
def base_trees(space: Space) -> dict[str, dict]:
    """The ``ros__parameters`` trees of both nodes under the preset the pair is tuned on, with the pair's laws."""
    from hexrotor_control.laws.params import load_ros_params, preset_paths

    paths = preset_paths(space.preset, *space.pair)
    trees = {node: load_ros_params(paths, node) for node in NODES}
    trees["position_node"]["controller"], trees["attitude_node"]["controller"] = space.pair
    return trees


def overrides(space: Space, values: Mapping[str, Any], trees: Mapping[str, dict]) -> dict[str, dict[str, dict[str, Any]]]:
    """The tuned and fixed values as ``node -> group -> name -> value`` (vectors completed from the base trees)."""
    from hexrotor_control.laws.params import resolve

    specs = _specs()
    out: dict[str, dict[str, dict[str, Any]]] = {}
    for node, groups in space.fixed.items():
        for group, entries in groups.items():
            out.setdefault(node, {}).setdefault(group, {}).update(entries)
    for d in space.dims:
        if d.name not in values:
            continue
        g = out.setdefault(d.node, {}).setdefault(d.group, {})
        v = values[d.name]
        if d.axes is None:
            g[d.param] = int(v) if d.integer else float(v)
        else:
            if d.param not in g:
                base = resolve(tuple(specs[d.node][d.group].values()), (trees[d.node].get(d.group) or {}), d.group)[d.param]
                g[d.param] = [float(x) for x in base]
            for i in d.axes:
                g[d.param][i] = float(v)
    for name, (node, group, param, _) in space.choices.items():
        if name in values:
            out.setdefault(node, {}).setdefault(group, {})[param] = values[name]
    return out


def start_values(space: Space) -> dict[str, Any]:
    """The base preset's values of the tuned dimensions (an axis group of a vector takes the mean of its components), clipped into the ranges."""
    from hexrotor_control.laws.params import resolve

    trees = base_trees(space)
    specs = _specs()
    out: dict[str, Any] = {}
    for d in space.dims:
        v = resolve(tuple(specs[d.node][d.group].values()), trees[d.node].get(d.group) or {}, d.group)[d.param]
        x = float(np.mean([v[i] for i in d.axes])) if d.axes is not None else float(v)
        x = min(max(x, d.lo), d.hi)
        out[d.name] = int(round(x)) if d.integer else x
    for name, (node, group, param, values) in space.choices.items():
        v = resolve(tuple(specs[node][group].values()), trees[node].get(group) or {}, group)[param]
        out[name] = v if v in values else values[0]
    return out


def _merged(trees: Mapping[str, dict], over: Mapping[str, dict]) -> dict[str, dict]:
    from hexrotor_control.laws.params import _merge

    out = {}
    for node, tree in trees.items():
        t = copy.deepcopy(dict(tree))
        _merge(t, over.get(node, {}))
        out[node] = t
    return out
