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
