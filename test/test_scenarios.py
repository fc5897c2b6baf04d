import pytest

from hexrotor_sim.scenarios import schema as sc

BASE = {"name": "t", "duration": 1.0, "reference": {"kind": "position", "position": ["t", 0, 0]}}


def test_shipped_scenarios_load():
    assert {"position", "attitude", "helix"} <= set(sc.available())
    h = sc.load("helix").compile()
    assert h.position(0.0, 1) == pytest.approx([0.5, 0.0, 0.2])  # exact symbolic derivative


@pytest.mark.parametrize(
    "patch, field",
    [
        ({"bogus": 1}, "bogus"),
        ({"duration": "long"}, "duration"),
        ({"duration": -1}, "duration"),
        ({"faults": [{"rotor": 7, "time": 1}]}, "faults.0.rotor"),
        ({"vehicle": {"mass_scale": 0}}, "vehicle.mass_scale"),
        ({"disturbance": {"acceleration": ["sin(t)", "foo*t", 0]}}, "disturbance.acceleration[1]"),
        ({"disturbance": {"acceleration": [0, 0]}}, "disturbance.acceleration"),
        ({"initial_state": {"positon": [0, 0, 0]}}, "initial_state.positon"),
    ],
)
def test_bad_scenarios_name_the_field(patch, field):
    with pytest.raises(sc.ScenarioError) as ei:
        sc.from_dict({**BASE, **patch})
    assert field in str(ei.value)


def test_missing_scenario_is_clear(tmp_path):
    with pytest.raises(sc.ScenarioError, match="no scenario named"):
        sc.load("nope")
    bad = tmp_path / "x.yaml"
    bad.write_text("name: [unclosed")
    with pytest.raises(sc.ScenarioError, match="not valid YAML"):
        sc.load(bad)
