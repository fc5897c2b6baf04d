"""The import direction of docs/architecture.md, read from the source with ``ast``.

Layers, bottom to top: ``hexrotor_sim`` (``_jit`` <- ``scenarios`` <- ``plant``; ``metrics``
alone) <- ``hexrotor_control.laws`` <- ``runner`` | ``graph`` (siblings: neither imports the
other) <- ``tools``. Inside ``tools`` each command family is a package of its own (``analysis``,
``tuning`` <- ``bringup`` <- ``bench``, ``reproduce``) and ``tools/cli`` holds the front ends, one per
console script, which no module imports. A module may import its own layer and the layers listed
for it in ``ALLOWED``, nothing else; ROS (rclpy and the message packages) only in ``graph`` and
``tools``. Every import counts, at any depth (inside functions too), relative ones resolved.
"""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("hexrotor_sim", "hexrotor_control")

#: (module or package prefix, layer); the first match wins, so exact modules come first.
LAYERS = (
    ("hexrotor_sim._jit", "jit"),
    ("hexrotor_sim.metrics", "metrics"),
    ("hexrotor_sim.paper_statistics", "metrics"),
    ("hexrotor_sim.scenarios", "scenarios"),
    ("hexrotor_sim.plant", "plant"),
    ("hexrotor_control.laws", "laws"),
    ("hexrotor_control.runner", "runner"),
    ("hexrotor_control.graph", "graph"),
    ("hexrotor_control.tools.cli", "tools.cli"),
    ("hexrotor_control.tools.bringup", "tools.bringup"),
    ("hexrotor_control.tools.bench", "tools.bench"),
    ("hexrotor_control.tools.reproduce", "tools.reproduce"),
    ("hexrotor_control.tools.tuning", "tools.tuning"),
    ("hexrotor_control.tools.margins", "tools.margins"),
    ("hexrotor_control.tools.analysis", "tools.analysis"),
    ("hexrotor_control.tools.attack", "tools.attack"),
    ("hexrotor_control.tools", "tools"),
)
#: The two top-level packages' own ``__init__`` (a docstring each).
ROOTS = {"hexrotor_sim", "hexrotor_control"}

_SIM = {"jit", "scenarios", "plant", "metrics"}
_BELOW_TOOLS = _SIM | {"laws", "runner", "graph"}
#: What each layer may import besides itself.
ALLOWED = {
    "root": set(),
    "jit": set(),
    "metrics": set(),  # numpy only
    "scenarios": {"jit"},
    "plant": {"jit", "scenarios"},
    "laws": _SIM,
    "runner": _SIM | {"laws"},
    "graph": _SIM | {"laws"},
    "tools": _BELOW_TOOLS,  # tools/*.py: what every command family shares
    "tools.analysis": _BELOW_TOOLS | {"tools"},
    "tools.tuning": _BELOW_TOOLS | {"tools"},
    "tools.margins": _BELOW_TOOLS | {"tools"},
    "tools.bringup": _BELOW_TOOLS | {"tools", "tools.analysis"},  # the figure workers draw analysis's figures
    "tools.bench": _BELOW_TOOLS | {"tools", "tools.bringup"},
    "tools.reproduce": _BELOW_TOOLS | {"tools", "tools.bringup", "tools.analysis"},
    "tools.attack": _BELOW_TOOLS | {"tools"},
    "tools.cli": _BELOW_TOOLS | {"tools", "tools.analysis", "tools.tuning", "tools.margins", "tools.bringup", "tools.bench", "tools.reproduce", "tools.attack"},
}
#: The front ends: a console script's module is never imported, not even by another front end.
CLI = "hexrotor_control.tools.cli"
#: Layers that may import ROS.
ROS_LAYERS = {"graph"} | {layer for layer in ALLOWED if layer.startswith("tools")}
ROS_PACKAGES = {"rclpy", "rcl_interfaces", "builtin_interfaces", "rosgraph_msgs"}


def is_ros(module: str) -> bool:
    top = module.split(".")[0]
    return top in ROS_PACKAGES or top.endswith("_msgs")


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def modules() -> dict[str, Path]:
    """Every module of both packages by dotted name."""
    return {module_name(p): p for pkg in PACKAGES for p in sorted((ROOT / pkg).rglob("*.py"))}


def layer_of(module: str) -> str | None:
    if module in ROOTS:
        return "root"
    for prefix, layer in LAYERS:
        if module == prefix or module.startswith(prefix + "."):
            return layer
    return None


def imports(source: str, module: str, is_package: bool, known: set[str]) -> list[tuple[int, str]]:
    """``(line, imported module)`` of every import in ``source``, relative ones resolved against ``module``.

    ``from a.b import c`` imports ``a.b.c`` when that is a module, else ``a.b``.
    """
    package = module if is_package else module.rpartition(".")[0]
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module
            for a in node.names:
                sub = f"{target}.{a.name}"
                out.append((node.lineno, sub if sub in known else target))
    return out


def violations(source: str, module: str, is_package: bool, known: set[str]) -> list[str]:
    """Why ``module`` (with ``source``) breaks the layering; empty when it does not."""
    mine = layer_of(module)
    if mine is None:
        return [f"{module}: no layer (add it to LAYERS in test/test_layers.py and to docs/architecture.md)"]
    bad = []
    for line, target in imports(source, module, is_package, known):
        if is_ros(target) and mine not in ROS_LAYERS:
            bad.append(f"{module}:{line} imports {target} (ROS outside graph/ and tools/)")
        if target.split(".")[0] not in PACKAGES:
            continue
        if target not in known:
            bad.append(f"{module}:{line} imports {target}, which is not a module of the packages")
            continue
        if target.startswith(CLI + ".") and target != module:
            bad.append(f"{module}:{line} imports {target} (a front end: move what it shares into a package of tools)")
        theirs = layer_of(target)
        if theirs is not None and theirs != mine and theirs not in ALLOWED[mine] and theirs != "root":
            bad.append(f"{module}:{line} ({mine}) imports {target} ({theirs})")
    return bad


def test_every_module_imports_only_the_layers_below_it():
    found = modules()
    known = set(found)
    bad = [v for name, path in found.items() for v in violations(path.read_text(encoding="utf-8"), name, path.name == "__init__.py", known)]
    assert not bad, "\n".join(bad)


def test_every_layer_has_modules():
    layers = {layer_of(m) for m in modules()}
    assert {layer for _, layer in LAYERS} <= layers


@pytest.mark.parametrize(
    ("module", "source", "why"),
    [
        ("hexrotor_sim.plant.vehicle", "from hexrotor_control.laws.mixer import Mixer", "(plant) imports hexrotor_control.laws.mixer (laws)"),
        ("hexrotor_control.laws.loops", "def f():\n    from ..tools import bringup", "(laws) imports hexrotor_control.tools.bringup (tools.bringup)"),
        ("hexrotor_control.laws.loops", "import rclpy", "ROS outside"),
        ("hexrotor_control.runner.run", "from geometry_msgs.msg import Vector3", "ROS outside"),
        ("hexrotor_control.runner.run", "from hexrotor_control.graph import cdr", "(runner) imports hexrotor_control.graph.cdr (graph)"),
        ("hexrotor_control.graph.nodes.sim_node", "from ...runner.run import simulate", "(graph) imports hexrotor_control.runner.run (runner)"),
        ("hexrotor_control.graph.nodes.sim_node", "from hexrotor_control.tools.bringup import spec", "(graph) imports hexrotor_control.tools.bringup.spec"),
        ("hexrotor_control.tools.bench.graph_sections", "from ..cli.bringup import main", "imports hexrotor_control.tools.cli.bringup (a front end"),
        ("hexrotor_control.tools.cli.run", "from . import bringup", "imports hexrotor_control.tools.cli.bringup (a front end"),
        ("hexrotor_control.tools.analysis.figures", "from ..bringup.spec import GraphSpec", "(tools.analysis) imports hexrotor_control.tools.bringup.spec"),
        ("hexrotor_control.tools.bringup.spec", "from ..reproduce import jobs", "(tools.bringup) imports hexrotor_control.tools.reproduce.jobs"),
        ("hexrotor_sim.scenarios.schema", "from ..plant import airframe", "(scenarios) imports hexrotor_sim.plant.airframe (plant)"),
        ("hexrotor_sim.metrics", "from hexrotor_sim._jit import njit", "(metrics) imports hexrotor_sim._jit (jit)"),
        ("hexrotor_control.laws.loops", "from hexrotor_control.safety import Link", "not a module of the packages"),
        ("hexrotor_sim.newthing", "", "no layer"),
    ],
)
def test_the_check_refuses(module, source, why):
    """The checker itself: each of these imports is refused, with the reason."""
    bad = violations(source, module, False, set(modules()))
    assert any(why in b for b in bad), bad


def test_the_check_accepts_imports_downwards():
    known = set(modules())
    assert not violations("from ..laws.loops import LoopConfig\nimport rclpy", "hexrotor_control.graph.node", False, known)
    assert not violations("from hexrotor_control.runner.run import simulate\nfrom ...graph import cdr", "hexrotor_control.tools.cli.run", False, known)
    assert not violations("from ...tools.bringup.spec import GraphSpec\nfrom ..analysis import figures", "hexrotor_control.tools.reproduce.jobs", False, known)
    assert not violations("from . import dynamics\nfrom .._jit import njit", "hexrotor_sim.plant.vehicle", False, known)


#: No module over about 400 lines (a module that grows past it is split by what it does).
MAX_LINES = 420


def test_no_module_is_over_about_400_lines():
    sizes = {name: len(path.read_text().splitlines()) for name, path in modules().items()}
    big = {name: n for name, n in sizes.items() if n > MAX_LINES}
    assert not big, f"modules over {MAX_LINES} lines (split them): {big}"


#: No folder of the packages holds more than this many modules (a folder that grows past it is split by concept).
MAX_MODULES_PER_FOLDER = 15


def test_no_folder_holds_more_than_15_modules():
    per_folder: dict[str, int] = {}
    for path in modules().values():
        folder = str(path.parent.relative_to(ROOT))
        per_folder[folder] = per_folder.get(folder, 0) + 1
    big = {folder: n for folder, n in per_folder.items() if n > MAX_MODULES_PER_FOLDER}
    assert not big, f"folders over {MAX_MODULES_PER_FOLDER} modules (split them by concept): {big}"


def _architecture_table() -> set[Path]:
    """Every file and folder the module table of ``docs/architecture.md`` names, braces expanded.

    The first name of a row is a path from the repository's root; the names after it in the
    same cell (for a folder, the ``.py`` names of the row) are files in that folder.
    """
    import re

    text = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    named: set[Path] = set()
    for line in text.split("## Modules", 1)[1].splitlines():
        if not line.startswith("| `hexrotor"):
            continue
        cells = line.split("|")
        first, *rest = re.findall(r"`([^`]+)`", cells[1])
        if first.endswith("/"):  # a folder's row: its modules are the .py names of the row
            rest += [r for r in re.findall(r"`([^`]+)`", cells[2]) if r.endswith(".py")]
        folder = Path(first) if first.endswith("/") else Path(first).parent
        for name in [first, *(str(folder / r) for r in rest if not r.startswith("hexrotor"))]:
            m = re.fullmatch(r"(.*)\{([^}]*)\}(.*)", name)
            for expanded in [m[1] + part + m[3] for part in m[2].split(",")] if m else [name]:
                named.add(ROOT / expanded)
    return named


def test_the_architecture_table_names_modules_that_exist():
    missing = sorted(str(p.relative_to(ROOT)) for p in _architecture_table() if not p.exists())
    assert not missing, f"docs/architecture.md names modules that do not exist: {missing}"


def test_the_architecture_table_names_every_module_of_tools():
    named = _architecture_table()
    tools = ROOT / "hexrotor_control" / "tools"
    unnamed = sorted(
        str(p.relative_to(ROOT)) for p in tools.rglob("*.py") if p.name != "__init__.py" and p not in named and p.parent.name != "cli"
    )
    cli = [p.stem for p in (tools / "cli").glob("*.py") if p.name != "__init__.py"]
    unnamed += [f"cli/{c}.py" for c in cli if tools / "cli" / f"{c}.py" not in named]
    assert not unnamed, f"modules of tools/ missing from docs/architecture.md's table: {unnamed}"


#: What loads a parameter preset by its name; only the edge (tools/) calls it, and the laws that define it.
BY_NAME = {"from_file", "preset_paths"}
PRESET_OWNERS = {"hexrotor_control.laws.params", "hexrotor_control.laws.loops"}


def test_nothing_below_tools_resolves_a_preset_by_name():
    """A run's configuration is resolved once, at the edge (``tools/run_config.py``); the layers below take the result."""
    bad = []
    for name, path in modules().items():
        if (layer_of(name) or "").startswith("tools") or name in PRESET_OWNERS:
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Call):
                f = node.func
                called = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", None)
                if called in BY_NAME:
                    bad.append(f"{name}:{node.lineno} calls {called}")
    assert not bad, "\n".join(bad)
