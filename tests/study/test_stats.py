"""The study's statistics: Wilson intervals, times with failures counted, bootstrap ratios."""

from __future__ import annotations

import numpy as np
import pytest

from sctc.stats import censored_times, kaplan_meier, median_iqr, ratio_interval, wilson


def test_wilson_matches_known_values():
    # 0/20 and 20/20: the normal approximation gives a point, Wilson does not
    lo, hi = wilson(0, 20)
    assert lo == 0.0 and hi == pytest.approx(0.1611, abs=1e-4)
    lo, hi = wilson(20, 20)
    assert lo == pytest.approx(0.8389, abs=1e-4) and hi == 1.0
    lo, hi = wilson(10, 20)
    assert lo == pytest.approx(0.2993, abs=1e-4) and hi == pytest.approx(0.7007, abs=1e-4)


def test_wilson_covers_the_rate_at_its_level():
    """Over many binomial draws, the 95 % interval holds the true rate about 95 % of the time
    (Wilson's coverage at n = 20, p = 0.8 is 0.93-0.97)."""
    rng = np.random.default_rng(1)
    k = rng.binomial(20, 0.8, size=4000)
    cover = np.mean([lo <= 0.8 <= hi for lo, hi in (wilson(int(x), 20) for x in k)])
    assert 0.92 <= cover <= 0.98


def test_failures_count_at_their_timeout():
    recs = [
        {"success": True, "time_s": 30.0, "timeout_s": 90.0},
        {"success": False, "time_s": 12.0, "timeout_s": 90.0},  # tripped at 12 s
        {"success": False, "time_s": None, "max_time_s": 60.0},
    ]
    assert censored_times(recs).tolist() == [30.0, 90.0, 60.0]
    assert median_iqr([30.0, None, float("nan"), 50.0]) == (40.0, 35.0, 45.0)


def test_ratio_interval_holds_the_estimate_and_is_seeded():
    a = np.random.default_rng(0).normal(80, 10, 20)
    b = np.random.default_rng(1).normal(40, 5, 20)
    r = ratio_interval(a, b, seed=3)
    assert r is not None and r[1] < r[0] < r[2]
    assert r[0] == pytest.approx(np.median(a) / np.median(b))
    assert ratio_interval(a, b, seed=3) == r  # reproducible
    assert ratio_interval([], b) is None


def test_kaplan_meier_censors_failures():
    recs = [
        {"success": True, "time_s": 10.0},
        {"success": False, "timeout_s": 20.0},
        {"success": True, "time_s": 30.0, "timeout_s": 40.0},
    ]
    km = kaplan_meier(recs)
    # 3 at risk at 10 s: 2/3 left; the failure leaves at 20 s; 1 at risk at 30 s: 0 left
    assert km == [(0.0, 1.0), (10.0, pytest.approx(2 / 3)), (30.0, 0.0)]
