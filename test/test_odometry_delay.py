"""A late odometry in the runners: the sample of tick k - ceil(delay / period), the same in every loop."""

import numpy as np
import pytest
import yaml

from hexrotor_control.runner.batch import simulate_batch
from hexrotor_control.runner.odometry_delay import DelayLine, delay_ticks
from hexrotor_control.runner.run import simulate
from hexrotor_control.tools.run_config import resolve
from hexrotor_sim.scenarios.schema import ScenarioError, from_dict, scenario_file


def _noisy(name, faults):
    d = yaml.safe_load(scenario_file("robustness/helix_noise").read_text())
    return from_dict({**d, "name": name, "duration": 3.0, "message_faults": faults})


def test_delay_line_hands_the_sample_of_d_ticks_ago():
    line = DelayLine([0, 2])
    seen = [line(*(np.full((2, n), float(k)) for n in (3, 3, 4, 3)))[0][:, 0] for k in range(5)]
    assert [list(x) for x in seen] == [[0, 0], [1, 0], [2, 0], [3, 1], [4, 2]]
    assert delay_ticks(_noisy("a", [{"topic": "odometry", "delay": 0.010}]), 0.004) == 3  # 10 ms: the sample of 12 ms ago
    with pytest.raises(ScenarioError, match="do not fly"):
        delay_ticks(_noisy("b", [{"topic": "odometry", "delay": 0.01, "drop": 0.1}]), 0.004)


def test_a_late_odometry_flies_the_same_in_the_compiled_and_python_loops_and_alone():
    cfg = resolve("helix", "tuned").loops
    scs = [_noisy(f"d{i}", [{"topic": "odometry", "delay": 0.008 * i}] if i else []) for i in range(3)]
    compiled, python = simulate_batch(scs, cfg), simulate_batch(scs, cfg, compiled=False)
    for sc, a, b in zip(scs, compiled, python):
        np.testing.assert_array_equal(a.series["position"], b.series["position"])
        np.testing.assert_array_equal(a.series["position"], simulate(sc, cfg).series["position"])
    # later odometry, larger error
    assert compiled[0].metrics["pos_max_x"] < compiled[2].metrics["pos_max_x"]
