"""The scenario expressions' disk cache: the same bits as sympy's functions, no sympy in a warm process, a bad entry is a miss."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from hexrotor_sim.scenarios import expression_cache, expressions
from hexrotor_sim.scenarios import schema as sc

T = np.linspace(0.0, 10.0, 41)

# the values a process prints: every level of the helix's reference and its disturbances, scalar and vectorised, as hex
PROBE = """
import sys
from hexrotor_sim.scenarios import schema
import numpy as np
c = schema.load(sys.argv[1]).compile()
t = np.linspace(0.0, 10.0, 41)
out = []
for fn in (c.position, c.yaw, c.acceleration, c.angular_acceleration, c.wind):
    for order in range(fn.orders):
        out += [float(v).hex() for v in fn.sample(t, order).ravel()]
        out += [float(v).hex() for x in t[::7] for v in fn(float(x), order)]
print(" ".join(out))
print("sympy" in sys.modules)
"""


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """A cache folder of the test's own, in this process and in the processes it starts."""
    monkeypatch.setenv(expression_cache.CACHE_ENV, str(tmp_path))

    def clear():
        expression_cache.folder.cache_clear()
        expressions._vector.cache_clear()
        expressions._unfolded.cache_clear()

    clear()
    yield tmp_path / "expressions"
    monkeypatch.undo()
    clear()


def probe(scenario: str = "helix") -> tuple[list[str], bool]:
    p = subprocess.run([sys.executable, "-c", PROBE, scenario], capture_output=True, text=True, env=dict(os.environ), check=True)
    values, imported = p.stdout.strip().splitlines()
    return values.split(), imported == "True"


def test_a_warm_process_gets_sympys_bits_without_sympy(cache):
    cold, cold_sympy = probe()  # compiles with sympy, writes the entries
    assert cold_sympy and len(list(cache.glob("*.json"))) == 5  # reference position and yaw, d_v, d_w, wind
    warm, warm_sympy = probe()
    assert not warm_sympy, "a warm process imported sympy"
    assert warm == cold


def test_an_entry_that_cannot_be_used_is_a_miss(cache):
    first = sc.load("helix").compile().position
    expected = first.sample(T, 2)
    for f in cache.glob("*.json"):
        entry = json.loads(f.read_text())
        if entry["size"] == 3 and entry["orders"] == 3:  # the reference position: name an object no process can find
            entry["scalar"][0]["names"]["sin"] = ["attr", "os", "system"]
            f.write_text(json.dumps(entry))
        else:
            f.write_text("{not json")
    expressions._vector.cache_clear()
    expressions._unfolded.cache_clear()
    expressions._SHARED.clear()  # as in a new process
    again = sc.load("helix").compile().position
    assert again is not first and np.array_equal(again.sample(T, 2), expected)
    assert "system" not in json.dumps([json.loads(f.read_text()) for f in cache.glob("*.json")])  # written again, from sympy


def test_cached_and_fresh_functions_of_one_template_are_shared(cache):
    texts = ["0.5*sin(kw*t)", "kv*cos(t)", "0.1"]
    a = expressions.vector(texts, {"kw": 1.0, "kv": 2.0}, "d", fold=False)
    expressions._unfolded.cache_clear()  # the next one comes from the disk
    b = expressions.vector(texts, {"kw": 3.0, "kv": -1.0}, "d", fold=False)
    assert b._vector is a._vector  # a batch groups by it, sample_many needs it
    both = np.empty((2, 3, T.size))
    expressions.sample_many([a, b], T, both)
    assert np.array_equal(both[1], b.sample(T).T) and np.array_equal(both[0], a.sample(T).T)
    assert [str(e) for e in b.exprs] == [str(e) for e in a.exprs]  # parsed on demand, the same expressions


def test_no_cache_when_turned_off(tmp_path, monkeypatch):
    monkeypatch.setenv(expression_cache.CACHE_ENV, "")
    expression_cache.folder.cache_clear()
    try:
        assert expression_cache.folder() is None
        expressions._vector.cache_clear()
        assert sc.load("helix").compile().position(1.0) == pytest.approx([np.sin(0.5), 1 - np.cos(0.5), 0.2])
    finally:
        monkeypatch.undo()
        expression_cache.folder.cache_clear()
