"""The law registry: each compiled law's code dispatches to its own kernel; what lists laws reads the registry."""

import numpy as np
import pytest

from hexrotor_control.laws import registry
from hexrotor_control.laws.attitude_kernel import attitude_law, attitude_law_arrays
from hexrotor_control.laws.loops import ATTITUDE_CONTROLLERS, POSITION_CONTROLLERS, LoopConfig, attitude_groups, position_groups
from hexrotor_control.laws.params import ParameterError
from hexrotor_control.laws.position_kernel import position_law, position_law_arrays
from hexrotor_control.laws.types import PositionReference
from hexrotor_control.runner import campaign_spec

RNG = np.random.default_rng(25)
N = 4


def _compiled(loop):
    return [law for law in registry.laws(loop).values() if law.compiled]


@pytest.mark.parametrize("law", _compiled(registry.POSITION), ids=lambda law: law.name)
def test_each_compiled_position_law_code_runs_its_own_class(law):
    kernel, own = law.law_class(batch=N), law.law_class(batch=N)
    code, pf, state, frozen, gains = position_law_arrays(kernel, N)
    assert code == law.code
    for _ in range(20):
        p, v, rp, rv, ra = RNG.normal(size=(5, N, 3))
        u, _ = position_law(code, 0.02, p, v, rp, rv, ra, pf, state, frozen, gains)
        np.testing.assert_array_equal(u, own.update(0.02, p, v, PositionReference(rp, rv, ra)))


@pytest.mark.parametrize("law", _compiled(registry.ATTITUDE), ids=lambda law: law.name)
def test_each_compiled_attitude_law_code_runs_its_own_class(law):
    kernel, own = law.law_class(batch=N), law.law_class(batch=N)
    code, af, inertia, k1, k2, integral, noise, frozen, gains = attitude_law_arrays(kernel, N)
    assert code == law.code
    for _ in range(20):
        eta, w, ed, edd, eddd = RNG.normal(scale=0.3, size=(5, N, 3))
        tau, _ = attitude_law(code, 0.004, eta, w, ed, edd, eddd, af, inertia, k1, k2, integral, noise, frozen, gains)
        np.testing.assert_array_equal(tau, own.update(0.004, eta, w, ed, edd, eddd))


@pytest.mark.parametrize("loop", registry.LOOPS)
def test_capabilities_match_the_classes(loop):
    for law in registry.laws(loop).values():
        inst = law.law_class()
        debug = inst.debug()
        assert hasattr(inst, "sliding_surface") == law.sliding_surface, law.name
        assert law.adaptive == any(k in debug for k in ("disturbance_estimate", "k1")), law.name
        assert law.anti_windup == (law.adaptive or "integral" in debug), law.name
        assert law.description and law.citation and law.params is law.law_class.PARAMS


def test_what_lists_laws_reads_the_registry():
    for loop, classes, groups in ((registry.POSITION, POSITION_CONTROLLERS, position_groups()), (registry.ATTITUDE, ATTITUDE_CONTROLLERS, attitude_groups())):
        names = registry.names(loop)
        assert tuple(classes) == names and all(classes[n] is registry.get(loop, n).law_class for n in names)
        assert set(names) <= set(groups)
        assert campaign_spec.laws()[loop] == names
        assert all(n in registry.help_text(loop) for n in names)
    with pytest.raises(ParameterError, match="unknown position law 'pid2'; known: ta_smrc, smc, pid"):
        registry.get(registry.POSITION, "pid2")
    with pytest.raises(ParameterError, match="must be one of"):
        LoopConfig.from_trees({"controller": "pid2"}, None)
    with pytest.raises(ValueError, match="taken"):
        registry.register(registry.Law("other", registry.POSITION, object, code=registry.code(registry.POSITION, "smc")))
    assert "other" not in registry.names(registry.POSITION)


TOY_YAML = """\
/**/position_node:
  ros__parameters:
    controller: toy_pd
    toy_pd: {kp: [4.0, 4.0, 6.0], kd: [4.0, 4.0, 5.0]}
/**/attitude_node:
  ros__parameters:
    controller: toy_pd
    toy_pd: {kp: [25.0, 25.0, 49.0], kd: [10.0, 10.0, 14.0]}
"""


@pytest.fixture
def toy_pd(tmp_path):
    """The toy pair registered (a line per law) and its YAML: the parameter preset that flies it."""
    from test.toy_law import ToyPdAttitude, ToyPdPosition

    registry.register(registry.Law("toy_pd", registry.POSITION, ToyPdPosition, description="toy PD", citation="test_registry"))
    registry.register(registry.Law("toy_pd", registry.ATTITUDE, ToyPdAttitude, description="toy PD", citation="test_registry"))
    path = tmp_path / "toy_pd.yaml"
    path.write_text(TOY_YAML, encoding="utf-8")
    try:
        yield f"bounded+{path}"
    finally:
        for loop in registry.LOOPS:
            registry.unregister(loop, "toy_pd")


def _tracked(res):
    """The helix tracked about as well as the PID pair does (0.16 m, 1.5 deg at most after the transient)."""
    assert res.ok, res.status
    assert res.metrics["pos_max_norm"] < 0.25, res.metrics
    assert res.metrics["att_max_deg"] < 2.0, res.metrics


def test_a_toy_law_added_by_a_module_a_line_and_its_yaml_flies_in_the_runner(toy_pd):
    from hexrotor_control.runner.compiled import supported
    from hexrotor_control.runner.run import simulate
    from hexrotor_sim.scenarios.schema import load

    cfg = LoopConfig.from_file(toy_pd)
    assert (cfg.position["controller"], cfg.attitude["controller"]) == ("toy_pd", "toy_pd")
    assert "toy_pd" in registry.help_text(registry.POSITION) and "toy_pd" in campaign_spec.laws()["attitude"]
    sc = load("helix")
    assert "no kernel" in supported([sc], cfg)  # the Python loop flies it, through the ticks' two phases
    _tracked(simulate(sc, cfg))


@pytest.mark.slow
def test_a_toy_law_flies_through_the_graph_as_in_the_runner(toy_pd, ros_context):
    pytest.importorskip("rclpy")
    from hexrotor_control.runner.run import simulate
    from hexrotor_control.tools.bringup.spec import GraphSpec
    from hexrotor_sim.scenarios.schema import load
    from test.test_graph import fly

    _, _, (res,) = fly(ros_context, [GraphSpec("helix", params=toy_pd)])
    assert (res.position_controller, res.attitude_controller) == ("toy_pd", "toy_pd")
    _tracked(res)
    runner = simulate(load("helix"), LoopConfig.from_file(toy_pd))
    np.testing.assert_allclose(res.series["position"], runner.series["position"], atol=1e-9)


@pytest.mark.parametrize("pair", [("ta_smrc", "ga_stsmc"), ("smc", "smc"), ("pid", "pid")])
def test_a_law_flown_between_the_ticks_phases_equals_its_compiled_kernel(pair):
    """The same class registered without a kernel code (as a Python law) flies the same bits as through the one-call tick."""
    from dataclasses import replace

    from hexrotor_control.runner.run import simulate
    from hexrotor_sim.scenarios.schema import load

    aliases = [registry.register(replace(registry.get(loop, name), name=f"{name}_py", code=None)) for loop, name in zip(registry.LOOPS, pair)]
    try:
        runs = [
            simulate(load("helix"), LoopConfig.from_trees({"controller": p}, {"controller": a}), duration=3.0, compiled=False)
            for p, a in (pair, [law.name for law in aliases])
        ]
    finally:
        for law in aliases:
            registry.unregister(law.loop, law.name)
    kernel, python = (r.series for r in runs)
    assert kernel.keys() == python.keys()
    for k in kernel:
        np.testing.assert_array_equal(python[k], kernel[k], err_msg=k)
    assert runs[0].metrics["rotor_saturated_frac"] > 0.0 or pair[0] != "ta_smrc"  # Table 3's pair saturates: the anti-windup is in it
