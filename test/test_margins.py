"""Margins: the search's arithmetic on known outcomes, the axes' campaigns, and a small seeded run with its report."""

from pathlib import Path

import numpy as np
import pytest

from hexrotor_control.runner.campaign_spec import load_campaign
from hexrotor_control.tools.cli.margins import main
from hexrotor_control.tools.margins.axes import AXES, campaign_file
from hexrotor_control.tools.margins.search import PAIRS, SUCCESS, Margin, search


def _margin(passed):
    passed = np.array(passed, dtype=bool)
    return Margin("mass", "tuned", ("a", "b"), passed, tuple(float(i) for i in range(passed.shape[0])))


def test_breaking_level_and_margin_on_known_outcomes():
    # 20 samples, 4 levels: all pass level 0 and 1; one sample fails at level 2, then passes at 3 (still broken at 2)
    passed = np.ones((4, 20), dtype=bool)
    passed[2, 0] = False
    passed[3, :3] = False
    m = _margin(passed)
    assert list(m.breaking[:4]) == [1, 2, 2, 3]
    assert m.index() == 2  # 19/20 = 95 % reach level 2; 17/20 reach level 3
    lo, hi = m.interval()
    assert lo <= 2 <= hi and 0 <= lo and hi <= 3
    assert _margin(np.zeros((3, 10))).index() == -1
    assert _margin(np.ones((3, 10))).interval() == (2, 2)


def test_an_axis_campaign_shares_its_draws_across_levels(tmp_path):
    path = campaign_file(AXES["mass"], 4, 3, PAIRS, SUCCESS, tmp_path)
    camp = load_campaign(path)
    assert camp.spec.samples == 4 * len(AXES["mass"].levels)
    a, b = camp.sample_dict(1), camp.sample_dict(4 * 5 + 1)  # sample 1 at level 0 and at level 5
    assert a["initial_state"] == b["initial_state"]
    assert b["vehicle"]["mass_scale"] == pytest.approx(1.0 + AXES["mass"].levels[5])
    assert camp.sample_dict(4 * 5 + 2)["vehicle"]["mass_scale"] == pytest.approx(1.0 - AXES["mass"].levels[5])  # the lighter half
    rot = load_campaign(campaign_file(AXES["rotor_loss"], 4, 3, PAIRS, SUCCESS, tmp_path))
    rotors = {rot.scenario(i).faults[0].rotor for i in range(4)}
    assert rotors <= set(range(1, 7)) and rot.scenario(4 * 7).faults[0].efficiency == pytest.approx(0.2)


def test_a_small_seeded_margin_search_is_reproducible(tmp_path):
    pairs = [["ta_smrc", "ga_stsmc"]]
    first, _ = search(["tuned"], ["gust"], 4, tmp_path / "a", workers=1, pairs=pairs)
    again, _ = search(["tuned"], ["gust"], 4, tmp_path / "b", workers=1, pairs=pairs)
    (m,), (n,) = first, again
    np.testing.assert_array_equal(m.passed, n.passed)
    assert m.rates[0] == 1.0 and m.rates[-1] < 1.0  # the tuned pair holds the helix, and a 3 m/s^2 gust breaks it
    assert 0 <= m.index() < len(m.levels) - 1


def test_the_margins_command_writes_its_report(tmp_path):
    report = tmp_path / "margins.md"
    argv = ["--params", "tuned", "--axes", "noise", "--samples", "4", "--workers", "1", "--report", str(report), "--no-progress"]
    assert main(argv) == 0
    text = report.read_text()
    assert "| tuned | ta_smrc + ga_stsmc |" in text and "noise" in text
    assert Path(tmp_path / "margins" / "success.png").stat().st_size > 10_000
    assert (tmp_path / "margins" / "campaigns" / "margins_noise.yaml").exists()


@pytest.mark.slow
def test_a_margin_search_on_a_local_dask_cluster_equals_the_process_pool(tmp_path):
    pytest.importorskip("distributed")
    pairs = [["pid", "pid"]]
    pool, _ = search(["tuned"], ["mass"], 4, tmp_path / "a", workers=2, pairs=pairs)
    dask, _ = search(["tuned"], ["mass"], 4, tmp_path / "b", workers=2, backend="dask", pairs=pairs)
    np.testing.assert_array_equal(pool[0].passed, dask[0].passed)
