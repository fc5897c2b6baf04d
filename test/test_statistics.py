"""The campaign statistics on known values: Wilson intervals, exact McNemar, the paired bootstrap."""

import math

import numpy as np
import pytest
from scipy.stats import binomtest

from hexrotor_control.runner.statistics import compare, mcnemar, paired_bootstrap, paired_differences, rate, wilson


@pytest.mark.parametrize(
    ("k", "n", "lo", "hi"),
    # Newcombe, Statistics in Medicine 17 (1998) 857-872: the worked examples, Wilson score interval without continuity correction
    [(81, 263, 0.2553, 0.3662), (15, 148, 0.0624, 0.1605), (0, 20, 0.0, 0.1611), (1, 29, 0.0061, 0.1718)],
)
def test_wilson_against_the_textbook(k, n, lo, hi):
    a, b = wilson(k, n)
    assert a == pytest.approx(lo, abs=5e-5) and b == pytest.approx(hi, abs=5e-5)


def test_wilson_by_its_definition():
    # the bounds are the p where (k/n - p)^2 = z^2 p (1 - p) / n
    k, n, z = 298, 300, 1.959963984540054
    for p in wilson(k, n):
        assert (k / n - p) ** 2 == pytest.approx(z * z * p * (1 - p) / n, rel=1e-9)
    assert rate(298, 300) == "99.3% (97.6-99.8)"


def test_mcnemar_exact_by_hand_and_against_scipy():
    # 1 vs 6 discordant: 2 (C(7,0) + C(7,1)) / 2^7 = 16 / 128
    assert mcnemar(1, 6) == pytest.approx(16 / 128)
    assert mcnemar(6, 1) == pytest.approx(16 / 128)
    assert mcnemar(0, 0) == 1.0 and mcnemar(5, 5) == 1.0
    for a, b in [(0, 9), (3, 17), (40, 61), (73, 0), (12, 13)]:
        assert mcnemar(a, b) == pytest.approx(binomtest(a, a + b, 0.5).pvalue, rel=1e-12)


def test_paired_bootstrap_keeps_the_pairing():
    rng = np.random.default_rng(3)
    base = rng.lognormal(-3, 1.0, 400)  # large spread between samples, a small constant gap within a pair
    med, lo, hi = paired_bootstrap(base + 0.002, base)
    assert med == pytest.approx(0.002) and lo == pytest.approx(0.002) and hi == pytest.approx(0.002)
    med, lo, hi = paired_bootstrap(base + rng.normal(0.002, 0.001, 400), base)
    assert lo < 0.002 < hi and hi - lo < 0.001
    d = paired_differences([math.inf, math.inf, 1.0], [math.inf, 0.5, math.inf])
    assert list(d) == [0.0, math.inf, -math.inf]


def test_compare_counts_the_discordant_samples():
    a = [{"sample": i, "success": i % 2 == 0, "pos_max": 0.01 * i} for i in range(10)]
    b = [{"sample": i, "success": i < 3, "pos_max": 0.01 * i + 0.001} for i in reversed(range(10))]
    c = compare(a, b)
    # a passes 0 2 4 6 8, b passes 0 1 2: only a 4 6 8, only b 1
    assert (c["a_only"], c["b_only"], c["samples"]) == (3, 1, 10)
    assert c["p"] == pytest.approx(binomtest(1, 4, 0.5).pvalue)
    assert c["median"] == pytest.approx(-0.001)
