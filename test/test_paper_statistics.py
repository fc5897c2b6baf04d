"""The paper's statistics (hexrotor_sim.paper_statistics), each against values computed by hand."""

import numpy as np
import pytest

from hexrotor_sim import paper_statistics as ps


def test_quartiles_follow_matlab_prctile():
    # n = 10: the p-th percentile sits at rank n p + 0.5 -> Q1 at rank 3, the median between 5 and 6, Q3 at rank 8
    assert ps.quartiles([9, 1, 8, 2, 7, 3, 6, 4, 5, 100]) == (3.0, 5.5, 8.0)
    # n = 4: ranks 1.5, 2.5, 3.5
    assert ps.quartiles([1.0, 2.0, 4.0, 8.0]) == (1.5, 3.0, 6.0)


def test_whiskers_end_at_the_last_sample_inside_one_and_a_half_iqr():
    x = np.array([1, 2, 3, 4, 5, 6, 7, 8, 9, 100, -20], dtype=float)
    # n = 11, sorted -20, 1, ..., 9, 100: Q1 at rank 3.25 -> 2.25, Q3 at rank 8.75 -> 7.75; IQR 5.5
    # fences -6 and 16: whiskers at 1 and 9, -20 and 100 are outliers
    assert ps.quartiles(x)[0] == pytest.approx(2.25) and ps.quartiles(x)[2] == pytest.approx(7.75)
    assert ps.box_whiskers(x) == (1.0, 9.0)
    st = ps.box_stats(x)
    assert (st["whislo"], st["whishi"], st["med"]) == (1.0, 9.0, 5.0)
    assert sorted(st["fliers"]) == [-20.0, 100.0]
    assert ps.box_whiskers(np.array([0.0, 1.0, 2.0, 3.0])) == (0.0, 3.0)  # no outliers: the extremes


def test_kurtosis_is_pearsons_with_the_biased_moments():
    assert ps.kurtosis([-1.0, 1.0]) == pytest.approx(1.0)  # m2 = m4 = 1
    assert ps.kurtosis([-1.0, 1.0], excess=True) == pytest.approx(-2.0)
    assert ps.kurtosis([0, 0, 0, 0, 1, -1]) == pytest.approx(3.0)  # m2 = m4 = 1/3
    assert ps.kurtosis([0.0, 0.0, 0.0, 3.0]) == pytest.approx((0.75**4 * 3 + 2.25**4) / 4 / ((0.75**2 * 3 + 2.25**2) / 4) ** 2)


def test_tracking_delay_is_the_lag_of_the_cross_correlation_peak():
    t = np.arange(0.0, 8.0, 0.004)
    ref = np.sin(2 * t) + 0.3 * np.cos(0.7 * t)
    late = np.sin(2 * (t - 0.02)) + 0.3 * np.cos(0.7 * (t - 0.02))  # exactly 5 samples late
    assert ps.tracking_delay(t, ref, late) == pytest.approx(0.02, abs=1e-4)
    off = np.sin(2 * (t - 0.33)) + 0.3 * np.cos(0.7 * (t - 0.33))  # between samples: the parabola refines it
    assert ps.tracking_delay(t, ref, off) == pytest.approx(0.33, abs=1e-3)
    assert ps.tracking_delay(t, ref, np.sin(2 * (t + 0.1)) + 0.3 * np.cos(0.7 * (t + 0.1))) == pytest.approx(-0.1, abs=1e-3)  # ahead
    assert ps.tracking_delay(t, ref, 2.0 * ref + 5.0) == pytest.approx(0.0, abs=1e-9)  # gain and offset do not move it


def test_narrower_pct():
    # the paper's pitch whiskers: GA-STSMC -1.03..0.1 (1.13 wide) against SMC -1.7..1.02 (2.72 wide)
    assert ps.narrower_pct((-1.03, 0.1), (-1.7, 1.02)) == pytest.approx((1 - 1.13 / 2.72) * 100)
    assert ps.narrower_pct((0.0, 1.0), (0.0, 4.0)) == pytest.approx(75.0)


def test_paper_statistics_of_a_run():
    t = np.arange(0.0, 4.0, 0.004)
    n = len(t)
    ref = np.stack([np.sin(t), np.cos(t), 0.5 * np.sin(2 * t)], axis=1)
    pos = np.stack([np.sin(t - 0.1), np.cos(t - 0.1), 0.5 * np.sin(2 * (t - 0.1))], axis=1)
    att = np.radians(np.tile([1.0, -2.0, 0.5], (n, 1)))
    att[0] = np.radians([30.0, 30.0, 30.0])  # one transient sample: an outlier
    s = ps.paper_statistics({"t": t, "pos_error": pos - ref, "ref_position": ref, "position": pos, "att_error": att}, attitude_only=False)
    for a in ("x", "y", "z"):
        assert s[f"pos_delay_{a}_s"] == pytest.approx(0.1, abs=1e-3)
        e = (pos - ref)[:, "xyz".index(a)]
        assert s[f"pos_median_{a}"] == pytest.approx(float(np.percentile(e, 50, method="hazen")))
        assert (s[f"pos_whisker_lo_{a}"], s[f"pos_whisker_hi_{a}"]) == ps.box_whiskers(e)
    assert s["att_whisker_hi_roll_deg"] == pytest.approx(1.0) and s["att_whisker_lo_pitch_deg"] == pytest.approx(-2.0)
    assert s["att_max_abs_all_roll_deg"] == pytest.approx(30.0)
    q = 1.0 / n  # one sample of n off a constant: a two-point distribution, kurtosis (1 - 3 q (1 - q)) / (q (1 - q))
    assert s["att_kurtosis_roll"] == pytest.approx((1 - 3 * q * (1 - q)) / (q * (1 - q)), rel=1e-9)
    only = ps.paper_statistics({"t": t, "att_error": att}, attitude_only=True)
    assert not any(k.startswith("pos_") for k in only)


def test_statistics_of_degenerate_signals_are_nan_not_warnings():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.isnan(ps.kurtosis(np.zeros(10)))
        t = np.arange(0.0, 2.0, 0.004)
        assert np.isnan(ps.tracking_delay(t, np.sin(3 * t), np.zeros_like(t)))  # a constant response: nothing to correlate
