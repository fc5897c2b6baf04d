"""No import circles in either package: every import counts, at any depth (inside functions too).

The module import graph is read from the source with ``ast`` (test_layers' reader: relative
imports resolved, ``from pkg import module`` counted as importing the module). A circle is a
strongly connected component of that graph; each is listed with one cycle through it.
"""

from __future__ import annotations

from collections.abc import Mapping

from test.test_layers import imports, modules


def import_graph(sources: Mapping[str, tuple[str, bool]]) -> dict[str, set[str]]:
    """The modules each module of ``sources`` (name -> (source, is package)) imports, among ``sources``."""
    known = set(sources)
    graph: dict[str, set[str]] = {}
    for name, (source, is_package) in sources.items():
        graph[name] = {t for _, t in imports(source, name, is_package, known) if t in known and t != name}
    return graph


def tree_sources() -> dict[str, tuple[str, bool]]:
    """Both packages' modules: name -> (source, is package)."""
    return {name: (path.read_text(encoding="utf-8"), path.name == "__init__.py") for name, path in modules().items()}


def _components(graph: Mapping[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan, iterative), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph[child]))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                comp = []
                while True:
                    m = stack.pop()
                    on_stack.discard(m)
                    comp.append(m)
                    if m == node:
                        break
                if len(comp) > 1:
                    out.append(sorted(comp))
    return sorted(out)


def _cycle_through(graph: Mapping[str, set[str]], start: str, within: set[str]) -> list[str]:
    """A shortest import chain from ``start`` back to itself inside ``within`` (breadth first)."""
    parent: dict[str, str] = {}
    frontier = [start]
    while frontier:
        nxt = []
        for node in frontier:
            for child in sorted(graph[node] & within):
                if child == start:
                    chain = [node]
                    while chain[-1] != start:
                        chain.append(parent[chain[-1]])
                    return [start, *reversed(chain[:-1]), start]
                if child not in parent:
                    parent[child] = node
                    nxt.append(child)
        frontier = nxt
    return []


def cycles(graph: Mapping[str, set[str]]) -> list[str]:
    """Every import circle of ``graph``: its modules and one cycle through them, one line each."""
    return [f"{', '.join(comp)}: {' -> '.join(_cycle_through(graph, comp[0], set(comp)))}" for comp in _components(graph)]


def _found(in_tools: bool) -> list[str]:
    """The tree's circles through ``hexrotor_control.tools`` (``in_tools``) or through the other layers."""
    return [line for line in cycles(import_graph(tree_sources())) if ("hexrotor_control.tools." in line) == in_tools]


def test_no_import_cycles():
    found = _found(False)
    assert not found, "import circles:\n" + "\n".join(found)


def test_no_import_cycles_in_tools():
    found = _found(True)
    assert not found, "import circles:\n" + "\n".join(found)


def test_the_check_finds_a_planted_cycle():
    """The checker itself: a circle through an import inside a function, and a relative one, are found."""
    sources = tree_sources()
    sources["hexrotor_sim.plant.rotation"] = (sources["hexrotor_sim.plant.rotation"][0] + "\n\ndef f():\n    from . import vehicle\n", False)
    found = cycles(import_graph(sources))
    assert any(line.startswith("hexrotor_sim.plant.rotation, ") or ", hexrotor_sim.plant.rotation" in line for line in found), found
    toy = {
        "p": ("", True),
        "p.a": ("from p import b\n", False),
        "p.b": ("def f():\n    from .c import x\n", False),
        "p.c": ("import p.a\n", False),
        "p.d": ("from . import a\n", False),
        "p.e": ("from .e import y\n", False),
    }
    assert cycles(import_graph(toy)) == ["p.a, p.b, p.c: p.a -> p.b -> p.c -> p.a"]
