"""Dryden turbulence: the generated spectra against the analytic PSDs, and the scenario path."""

import math

import numpy as np
import pytest
import yaml
from scipy.signal import welch

from hexrotor_sim.plant.turbulence import W20, DrydenTurbulence, low_altitude, psd
from hexrotor_sim.plant.vehicle import SimulatedVehicle
from hexrotor_sim.scenarios.schema import ScenarioError, from_dict, scenario_file

SIGMA, LENGTH, V = (1.0, 1.5, 0.8), (20.0, 20.0, 5.0), 10.0


def _band_errors(x, h, sigma, length, component):
    """Relative error of Welch's estimate against the analytic PSD, averaged in 8 log bands of 0.1-5 Hz."""
    f, s = welch(x, fs=1.0 / h, nperseg=4096)
    keep = (f >= 0.1) & (f <= 5.0)
    f, s = f[keep], s[keep]
    model = 2 * math.pi * psd(2 * math.pi * f, sigma, length, V, component)  # per rad/s -> per Hz
    edges = np.geomspace(0.1, 5.0, 9)
    band = np.digitize(f, edges)
    return np.array([s[band == k].mean() / model[band == k].mean() - 1.0 for k in range(1, 9)])


@pytest.fixture(scope="module")
def series():
    h = 0.01  # the generator's grid step is a parameter: 20,000 s of turbulence at 100 Hz
    gen = DrydenTurbulence(SIGMA, LENGTH, V, 0.0, 7, h)
    return h, np.concatenate([gen.values(j, 50_000) for j in range(0, 2_000_000, 50_000)], axis=1)


def test_generated_spectra_match_the_analytic_dryden_psds(series):
    h, x = series
    for k, comp in enumerate("uvw"):
        err = _band_errors(x[k], h, SIGMA[k], LENGTH[k], comp)
        assert np.abs(err).max() < 0.1, (comp, err)  # about 1000 segments and 3+ bins a band: 2-3 % of estimation noise
        assert abs(x[k].std() / SIGMA[k] - 1.0) < 0.05


def test_the_spectral_check_tells_a_wrong_model_apart(series):
    h, x = series
    # the lateral shape on the longitudinal series, or a 20 % larger sigma, fail the same tolerance
    assert np.abs(_band_errors(x[0], h, SIGMA[0], LENGTH[0], "v")).max() > 0.3
    assert np.abs(_band_errors(x[2], h, 1.2 * SIGMA[2], LENGTH[2], "w")).max() > 0.3
    assert np.abs(_band_errors(x[1], h, SIGMA[1], 2 * LENGTH[1], "v")).max() > 0.3


def test_blocks_in_any_order_give_the_same_series():
    a = DrydenTurbulence(SIGMA, LENGTH, V, 0.3, 2, 5e-4, block=100)
    b = DrydenTurbulence(SIGMA, LENGTH, V, 0.3, 2, 5e-4)
    whole = b.values(0, 3000).copy()
    np.testing.assert_array_equal(a.values(0, 1001), whole[:, :1001])
    np.testing.assert_array_equal(a.values(2000, 1000), whole[:, 2000:])
    np.testing.assert_array_equal(a.values(500, 10), whole[:, 500:510])  # behind the window: regenerated from the seed


def test_low_altitude_model_values():
    # MIL-F-8785C at 10 m (32.8 ft): L_w = h, L_u = h / (0.177 + 0.000823 h)^1.2, sigma_w = 0.1 W20
    sigma, length = low_altitude(W20["moderate"], 10.0)
    h = 10.0 / 0.3048
    assert sigma[2] == pytest.approx(0.1 * 30 * 0.514444)
    assert sigma[0] == pytest.approx(sigma[2] / (0.177 + 0.000823 * h) ** 0.4)
    assert length[2] == pytest.approx(10.0)
    assert length[0] == pytest.approx(h / (0.177 + 0.000823 * h) ** 1.2 * 0.3048)


def _scenario(**dryden):
    d = yaml.safe_load(scenario_file("robustness/helix_wind_gusts").read_text())
    d["wind"]["dryden"] = dryden
    return from_dict(d)


def test_scenario_turbulence_rides_on_the_wind_and_is_seeded():
    plain = SimulatedVehicle(from_dict(yaml.safe_load(scenario_file("robustness/helix_wind_gusts").read_text())), 250.0)
    g0 = plain.plant.disturbance.grid(0, 20001)[6:9].copy()
    grids = []
    for seed in (1, 1, 2):
        v = SimulatedVehicle(_scenario(sigma=[1.0, 0.5, 0.2], length_scale=[30.0, 30.0, 10.0], airspeed=5.0, heading=math.pi / 2, seed=seed), 250.0)
        grids.append(v.plant.disturbance.grid(0, 20001)[6:9] - g0)
    np.testing.assert_array_equal(grids[0], grids[1])
    assert not np.array_equal(grids[0], grids[2])
    # heading pi/2: u along world y, v along -x
    assert grids[0][1].std() > grids[0][0].std() > grids[0][2].std() > 0


def test_dryden_needs_the_drag_and_one_intensity():
    d = yaml.safe_load(scenario_file("helix").read_text())
    d["wind"] = {"dryden": {"intensity": "light"}}
    with pytest.raises(ScenarioError, match="drag_coefficient"):
        from_dict(d)
    with pytest.raises(ScenarioError, match="exactly one of intensity"):
        _scenario(intensity="light", w20=3.0)
