"""Statistics a study reports, every trial counted: success rates with Wilson intervals,
completion times over successes and with failures counted at the timeout, and ratios
between conditions with bootstrap intervals (seeded: a study's report is reproducible)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

Z95 = 1.959963984540054  # the standard normal's 97.5 % quantile


def wilson(successes: int, trials: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a success rate (95 % by default): sound at 0/n and n/n,
    where the normal approximation collapses to a point."""
    if trials <= 0:
        return (0.0, 1.0)
    p = successes / trials
    d = 1.0 + z * z / trials
    c = (p + z * z / (2 * trials)) / d
    h = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def _finite(xs: Sequence[float | None] | np.ndarray) -> np.ndarray:
    a = np.array([x for x in xs if x is not None], dtype=float)
    return a[np.isfinite(a)]


def median_iqr(xs: Sequence[float | None]) -> tuple[float, float, float] | None:
    """(median, first quartile, third quartile) of the finite values, or None if none."""
    a = _finite(xs)
    if a.size == 0:
        return None
    q1, med, q3 = np.percentile(a, [25, 50, 75])
    return (float(med), float(q1), float(q3))


def trial_timeout(rec: dict, default: float = math.nan) -> float:
    """A trial's time cap [s]: its episode's timeout, else its study's cap, else
    ``default``."""
    for k in ("timeout_s", "max_time_s"):
        t = rec.get(k)
        if t is not None and not (isinstance(t, float) and math.isnan(t)):
            return float(t)
    return default


def censored_times(records: Sequence[dict], default: float = math.nan) -> np.ndarray:
    """Each trial's completion time [s], a failure's counted at its timeout
    (:func:`trial_timeout`: a failed trial took at least that long not to succeed)."""
    out = []
    for r in records:
        t = r.get("time_s")
        if r.get("success") and t is not None and math.isfinite(t):
            out.append(float(t))
        else:
            out.append(trial_timeout(r, default))
    return np.array(out, dtype=float)


def ratio_interval(
    a: Sequence[float] | np.ndarray,
    b: Sequence[float] | np.ndarray,
    stat: str = "median",
    n_boot: int = 2000,
    seed: int = 0,
    level: float = 0.95,
) -> tuple[float, float, float] | None:
    """The ratio stat(a) / stat(b) and its percentile bootstrap interval (trials resampled
    within each condition). None when either side is empty or stat(b) is 0."""
    x, y = _finite(a), _finite(b)
    if x.size == 0 or y.size == 0:
        return None
    f = np.median if stat == "median" else np.mean
    fb = float(f(y))
    if fb == 0.0:
        return None
    est = float(f(x)) / fb
    rng = np.random.default_rng(seed)
    xi = rng.integers(0, x.size, size=(n_boot, x.size))
    yi = rng.integers(0, y.size, size=(n_boot, y.size))
    num, den = f(x[xi], axis=1), f(y[yi], axis=1)
    ok = den != 0
    r = num[ok] / den[ok]
    lo, hi = np.percentile(r, [100 * (1 - level) / 2, 100 * (1 + level) / 2])
    return (est, float(lo), float(hi))


def kaplan_meier(records: Sequence[dict]) -> list[tuple[float, float]]:
    """The share of trials not yet done over time: ``[(t [s], share)]`` at each success,
    failures censored at their timeout (the completion-time curve that counts them)."""
    times = censored_times(records)
    done = np.array([bool(r.get("success")) for r in records])
    order = np.argsort(times, kind="stable")
    at_risk, s, out = len(times), 1.0, [(0.0, 1.0)]
    for i in order:
        if done[i]:
            s *= 1.0 - 1.0 / at_risk
            out.append((float(times[i]), s))
        at_risk -= 1
    return out
