"""A disk cache of the scenario expressions' compiled functions, so that a warm process needs no sympy.

Parsing an expression, differentiating it and compiling it with sympy costs a process about
0.4 s of CPU, most of it importing sympy (500 modules), and every process that loads a
scenario pays it: ``hexrotor-bringup``'s own, its recorder, its figure workers, each node
process, ``hexrotor-run``. As numba's ``cache=True`` keeps the machine code of a kernel, this
keeps what sympy produced for a vector of expressions: the numbers of its template
(:func:`hexrotor_sim.scenarios.expressions.template`) and the Python source of each function
``lambdify`` generated, with the names that source uses (``sin`` is ``math.sin`` or
``numpy.sin``). A later process compiles the same source with the same names bound to the
same objects: the same code, so the same bits (``test_scenarios`` compares them).

An entry is a JSON file named by a hash of what the functions depend on: the texts, the
constants they name (their exact doubles), the derivatives, the fold, and the versions of
Python, numpy and sympy and the source of the two modules that make the functions. A file
that cannot be read, or names an object it cannot find again, is a miss: sympy then
compiles the functions as before, and the entry is written again. The folder is
``$HEXROTOR_CACHE_DIR/expressions`` when that is set (empty: no cache), else ``__pycache__/expressions``
next to this module when it can be written (as numba's), else
``$XDG_CACHE_HOME/hexrotor/expressions`` (``~/.cache``).
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import linecache
import os
import sys
import types
from collections.abc import Callable
from functools import lru_cache
from pathlib import Path

#: Version of the entries' layout (a new layout never reads an old file)
FORMAT = 1
#: Environment variable naming the cache's parent folder ("" turns the cache off)
CACHE_ENV = "HEXROTOR_CACHE_DIR"
#: Entries one process writes at most: a campaign that varies folded constants would otherwise write one per sample
MAX_WRITES = 64
#: Modules whose objects a generated function may name (lambdify's ``math`` and ``numpy`` namespaces)
_MODULES = ("math", "numpy", "builtins")

_writes = 0


@lru_cache(maxsize=1)
def folder() -> Path | None:
    """Where the entries are kept (see the module docstring); None when the cache is off."""
    env = os.environ.get(CACHE_ENV)
    if env is not None:
        return Path(env) / "expressions" if env else None
    here = Path(__file__).parent / "__pycache__"
    if os.access(here if here.exists() else here.parent, os.W_OK):
        return here / "expressions"
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "hexrotor" / "expressions"


@lru_cache(maxsize=1)
def fingerprint() -> str | None:
    """What every entry depends on besides its own key (versions, the modules' source); None without sympy."""
    import numpy as np

    spec = importlib.util.find_spec("sympy")  # found, not imported
    if spec is None or not spec.submodule_search_locations:
        return None
    h = hashlib.sha256(f"{FORMAT} {sys.version} {np.__version__}".encode())
    for f in (Path(spec.submodule_search_locations[0]) / "release.py", Path(__file__), Path(__file__).with_name("expressions.py")):
        h.update(f.read_bytes())
    return h.hexdigest()


def _path(key: tuple) -> Path | None:
    base, fp = folder(), fingerprint()
    if base is None or fp is None:
        return None
    return base / f"{hashlib.sha256(f'{fp} {key!r}'.encode()).hexdigest()[:32]}.json"


def _ref(name: str, value: object) -> list | None:
    """How to find ``value`` (bound to ``name`` in a generated function's globals) again in another process; None if not."""
    if isinstance(value, types.ModuleType):
        return ["module", value.__name__] if sys.modules.get(value.__name__) is value else None
    for modname in _MODULES:
        mod = sys.modules.get(modname)
        for attr in (name, getattr(value, "__name__", None)):
            if mod is not None and isinstance(attr, str) and getattr(mod, attr, None) is value:
                return ["attr", modname, attr]
    if type(value) is float:
        return ["float", value.hex()]
    if type(value) is int:
        return ["int", value]
    return None


def _resolve(ref: list) -> object:
    if ref[0] == "module":
        return importlib.import_module(ref[1])
    if ref[0] == "attr":
        if ref[1] not in _MODULES:
            raise KeyError(ref[1])
        return getattr(importlib.import_module(ref[1]), ref[2])
    if ref[0] == "float":
        return float.fromhex(ref[1])
    if ref[0] == "int":
        return int(ref[1])
    raise KeyError(ref[0])


def _names(code: types.CodeType) -> set[str]:
    out = set(code.co_names)
    for c in code.co_consts:
        if isinstance(c, types.CodeType):
            out |= _names(c)
    return out


def describe(fn: Callable) -> dict | None:
    """A lambdify-generated function as an entry's part: its source and the objects its names are bound to; None when that cannot be kept."""
    lines = linecache.cache.get(fn.__code__.co_filename)
    if not lines or not lines[2]:
        return None
    names = {}
    for name in sorted(_names(fn.__code__)):
        if name in fn.__globals__:
            ref = _ref(name, fn.__globals__[name])
            if ref is None:
                return None
            names[name] = ref
    return {"name": fn.__name__, "source": "".join(lines[2]), "names": names}


def function(part: dict) -> Callable:
    """The function of an entry's part (:func:`describe`): its source compiled with its names bound again."""
    namespace = {name: _resolve(ref) for name, ref in part["names"].items()}
    exec(compile(part["source"], "<hexrotor-expression-cache>", "exec", dont_inherit=True), namespace)  # noqa: S102 - our own cache of our own generated code
    fn = namespace[part["name"]]
    if not isinstance(fn, types.FunctionType):
        raise TypeError(part["name"])
    return fn


def load(key: tuple) -> dict | None:
    """The entry of ``key``, None on a miss (no file, or one that cannot be used)."""
    path = _path(key)
    if path is None:
        return None
    try:
        entry = json.loads(path.read_text(encoding="utf-8"))
        if entry.get("format") != FORMAT:
            return None
        entry["values"] = [float.fromhex(v) for v in entry["values"]]
        return entry
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None


def store(key: tuple, size: int, orders: int, values: tuple[float, ...], params: int, scalar: list[Callable], vector: list[Callable]) -> None:
    """Write the entry of ``key`` (best effort: a folder that cannot be written, or a function that cannot be kept, leaves no entry)."""
    global _writes
    path = _path(key)
    if path is None or _writes >= MAX_WRITES:
        return
    parts = [describe(f) for f in (*scalar, *vector)]
    if any(p is None for p in parts):
        return
    entry = {
        "format": FORMAT,
        "size": size,
        "orders": orders,
        "values": [float(v).hex() for v in values[: len(values) - params]],
        "params": params,
        "scalar": parts[: len(scalar)],
        "vector": parts[len(scalar) :],
    }
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(json.dumps(entry), encoding="utf-8")
        os.replace(tmp, path)
        _writes += 1
    except OSError:
        pass
