"""Parameter specifications: one declaration per controller parameter.

Each control law lists its parameters as :class:`ParamSpec` entries (name, default, range,
unit, description). The same list drives

* validation in the ROS-free runner (:func:`resolve`), and
* the ROS parameter declarations with descriptors and ranges in the nodes,

so a gain has one definition, one range and one unit everywhere. Values come from ROS
parameter YAML files (``/**: ros__parameters: ...``), see :func:`load_ros_params`.
"""

from __future__ import annotations

import copy
import functools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import yaml


class ParameterError(ValueError):
    """A parameter is missing, of the wrong type or out of its declared range."""


@dataclass(frozen=True)
class ParamSpec:
    """Declaration of one parameter.

    Parameters
    ----------
    name : str
        Name inside its group (e.g. ``c1``); the ROS name is ``<group>.<name>``.
    default : float, int, bool, str or tuple of float
        Default value; a tuple means a fixed-length float array.
    lo, hi : float
        Inclusive range for every element (ignored for bool and str).
    unit : str
        SI unit, shown in descriptors and docs.
    description : str
        One line: what it is, with the paper's equation where there is one.
    choices : tuple of str, optional
        Allowed values of a string parameter.
    """

    name: str
    default: Any
    lo: float = -math.inf
    hi: float = math.inf
    unit: str = ""
    description: str = ""
    choices: tuple[str, ...] = ()

    def check(self, value: Any, where: str) -> Any:
        """Return ``value`` converted to the declared type, or raise :class:`ParameterError`."""
        d = self.default
        full = f"{where}.{self.name}" if where else self.name
        if isinstance(d, bool):
            if not isinstance(value, bool):
                raise ParameterError(f"parameter '{full}' must be a bool, got {value!r}")
            return value
        if isinstance(d, str):
            if not isinstance(value, str) or (self.choices and value not in self.choices):
                raise ParameterError(f"parameter '{full}' must be one of {self.choices}, got {value!r}")
            return value
        if isinstance(d, tuple):
            if isinstance(value, (str, bytes)) or not isinstance(value, Sequence) or len(value) != len(d):
                raise ParameterError(f"parameter '{full}' must be a list of {len(d)} numbers, got {value!r}")
            return tuple(self._number(v, full) for v in value)
        if isinstance(d, int):
            if isinstance(value, bool) or not isinstance(value, int):
                raise ParameterError(f"parameter '{full}' must be an integer, got {value!r}")
            self._number(value, full)
            return int(value)
        return self._number(value, full)

    def _number(self, v: Any, full: str) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ParameterError(f"parameter '{full}' must be a number, got {v!r}")
        v = float(v)
        if not math.isfinite(v) or not (self.lo <= v <= self.hi):
            raise ParameterError(f"parameter '{full}' = {v} is outside its range [{self.lo}, {self.hi}]")
        return v


def resolve(specs: Sequence[ParamSpec], values: Mapping[str, Any] | None, where: str) -> dict[str, Any]:
    """Defaults overlaid with ``values``, each checked; unknown names are refused."""
    values = dict(values or {})
    known = {s.name for s in specs}
    unknown = sorted(set(values) - known)
    if unknown:
        raise ParameterError(f"unknown parameter(s) {', '.join(f'{where}.{u}' for u in unknown)}; known: {sorted(known)}")
    return {s.name: s.check(values.get(s.name, s.default), where) for s in specs}


#: Shipped parameter sets: a name -> the files layered in order (later files win, as with
#: several ``--params-file`` arguments to a ROS node). ``{position}`` and ``{attitude}`` in a
#: file name make the preset depend on the law pair: ``tuned`` is the preset the pairs were
#: tuned on (:data:`TUNED_BASE`) with each pair's own overlay from ``hexrotor-tune``
#: (``config/tuned/<position>_<attitude>.yaml``).
PRESETS: dict[str, tuple[str, ...]] = {
    "paper": ("paper",),
    "bounded": ("paper", "bounded"),
    "settling": ("paper", "bounded", "shtessel", "governor"),
}
#: The preset ``hexrotor-tune`` layers its overlays on (its search space's ``preset`` must be this one).
TUNED_BASE = "settling"
PRESETS["tuned"] = (*PRESETS[TUNED_BASE], "tuned/{position}_{attitude}")
#: The preset of every command when none is given.
DEFAULT_PRESET = "bounded"


def preset_paths(name_or_path: str, position: str | None = None, attitude: str | None = None) -> list[Path]:
    """Files of a shipped preset name for a law pair, or ``[path]`` for a path to a parameter YAML.

    ``a+b+...`` layers several, left to right: each part a preset, the name of a file in
    ``hexrotor_control/config`` (an overlay such as ``governor``) or a path
    (``bounded+governor`` = the ``bounded`` preset with the governor overlay on top).
    A preset that depends on the pair (``tuned``) takes the laws not given from its fixed
    layers (the ``controller`` entries of ``paper.yaml``), and refuses a pair it has no
    overlay for, naming the file and the pairs it has.
    """
    if "+" in name_or_path and not Path(name_or_path).exists():
        return [p for part in name_or_path.split("+") for p in preset_paths(part, position, attitude)]
    if name_or_path in PRESETS:
        layers = PRESETS[name_or_path]
        fixed = [config_path(n) for n in layers if "{" not in n]
        if len(fixed) == len(layers):
            return fixed
        position = position or load_ros_params(fixed, "position_node").get("controller")
        attitude = attitude or load_ros_params(fixed, "attitude_node").get("controller")
        out = []
        for n in layers:
            name = n.format(position=position, attitude=attitude)
            try:
                out.append(config_path(name))
            except FileNotFoundError:
                have = sorted(str(q.relative_to(config_dir()).with_suffix("")) for q in config_dir().glob(n.format(position="*", attitude="*") + ".yaml"))
                raise FileNotFoundError(
                    f"preset {name_or_path!r} has no overlay for the pair {position} + {attitude}: {config_dir() / name}.yaml does not exist"
                    f" (it has: {', '.join(have) or 'none'}); make it with hexrotor-tune --pair {position},{attitude}"
                ) from None
        return out
    p = Path(name_or_path)
    if not p.exists():
        shipped = Path(str(resources.files("hexrotor_control") / "config" / f"{name_or_path}.yaml"))
        if shipped.exists() and "/" not in name_or_path:
            return [shipped]
        raise FileNotFoundError(f"no parameter file {p}; shipped presets: {', '.join(PRESETS)}")
    return [p]


def config_dir() -> Path:
    """Folder of the parameter files shipped in ``hexrotor_control/config``."""
    return Path(str(resources.files("hexrotor_control") / "config"))


def config_path(name: str) -> Path:
    """Path of a parameter file shipped in ``hexrotor_control/config`` (``name`` without .yaml)."""
    p = config_dir() / f"{name}.yaml"
    if not p.exists():
        raise FileNotFoundError(f"no parameter file {p}")
    return p


def load_ros_params(paths: str | Path | Sequence[str | Path], node: str = "/**") -> dict[str, Any]:
    """Read ROS 2 parameter YAML file(s) and return the nested ``ros__parameters`` of ``node``.

    Entries under ``/**`` apply to every node and are overlaid by the node's own entry
    (``/**/<name>``, ``<name>`` or ``/<name>``);
    with several files, later files override earlier ones (as ``--params-file`` does).
    """
    if isinstance(paths, (str, Path)):
        paths = [paths]
    out: dict[str, Any] = {}
    for path in paths:
        st = Path(path).stat()
        doc = copy.deepcopy(_parsed(str(path), st.st_mtime_ns, st.st_size))  # (merged below: the cached tree stays as read)
        if not isinstance(doc, dict):
            raise ParameterError(f"{path}: not a ROS parameter file")
        name = node.rsplit("/", 1)[-1]
        for key in ("/**", f"/**/{name}", name, f"/{name}", node):
            block = doc.get(key)
            if isinstance(block, dict):
                _merge(out, block.get("ros__parameters", {}) or {})
    return out


#: libyaml's parser where PyYAML has it (the same documents, 10-50x faster than the pure-Python one)
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


@functools.lru_cache(maxsize=64)
def _parsed(path: str, mtime_ns: int, size: int) -> Any:
    """A parameter file's YAML document, read once per version of the file (a node's start reads every preset: ``matching_preset``)."""
    with open(path, encoding="utf-8") as f:
        return yaml.load(f, Loader=_YAML_LOADER) or {}


def _merge(dst: dict, src: Mapping) -> None:
    for k, v in src.items():
        if isinstance(v, Mapping) and isinstance(dst.get(k), dict):
            _merge(dst[k], v)
        else:
            dst[k] = dict(v) if isinstance(v, Mapping) else v


def flatten(tree: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """``{'a': {'b': 1}}`` -> ``{'a.b': 1}`` (ROS parameter names)."""
    out: dict[str, Any] = {}
    for k, v in tree.items():
        name = f"{prefix}{k}"
        if isinstance(v, Mapping):
            out.update(flatten(v, name + "."))
        else:
            out[name] = v
    return out


def nest(flat: dict[str, object]) -> dict[str, object]:
    """``{"a.b": 1}`` -> ``{"a": {"b": 1}}``.

    rcl's YAML parser does not treat a dotted key like the nested form: a flat
    ``ta_smrc.singularity_eps`` in a later file loses against a nested ``ta_smrc:
    singularity_eps`` of an earlier one.
    """
    out: dict[str, object] = {}
    for key, value in flat.items():
        *groups, leaf = key.split(".")
        d = out
        for g in groups:
            d = d.setdefault(g, {})  # type: ignore[assignment]
        d[leaf] = value  # type: ignore[index]
    return out


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, (list, tuple)) or isinstance(b, (list, tuple)):
        return isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)) and len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, bool) or isinstance(b, bool):
        return a is b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return float(a) == float(b)
    return a == b


def matching_preset(node: str, values: Mapping[str, Any]) -> str:
    """The shipped preset a node's parameter values are (``custom`` when none).

    ``values`` are the node's parameters by ROS name (``ta_smrc.c1``). A preset matches when
    every entry its files hold for ``node`` has that value; of several, the one with the most
    entries (``bounded`` is ``paper`` and an overlay); presets with the same entries for the
    node are all named (``paper = bounded`` for the attitude node). What a node says it flies
    (its start-up line) without knowing which files it was given.
    """
    best: list[str] = []
    size = -1
    for name in PRESETS:
        for paths in _variants(name):
            tree = flatten(load_ros_params(paths, node))
            if len(tree) >= size and all(k in values and _same(values[k], v) for k, v in tree.items()):
                best = [*best, name] if len(tree) == size else [name]
                size = len(tree)
                break
    return " = ".join(best) or "custom"


def _variants(name: str) -> list[list[Path]]:
    """The file lists of a shipped preset: one, or one per pair that has an overlay (``tuned``)."""
    layers = PRESETS[name]
    pattern = next((n for n in layers if "{" in n), None)
    if pattern is None:
        return [preset_paths(name)]
    out = []
    for f in sorted(config_dir().glob(pattern.format(position="*", attitude="*") + ".yaml")):
        out.append([config_path(n) for n in layers if "{" not in n] + [f])
    return out
