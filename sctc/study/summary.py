"""A study's numbers, every trial counted: per cell (task x control x profile) the success
rate with its 95 % Wilson interval, completion times over successes (median, IQR) and with
failures counted at the timeout, mode switches, safety trips and failure reasons by phase;
per task and profile, manual against shared control as ratios with bootstrap intervals."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from sctc.stats import censored_times, median_iqr, ratio_interval, wilson


def _mean(xs) -> float | None:
    xs = [x for x in xs if x is not None and not (isinstance(x, float) and math.isnan(x))]
    return round(sum(xs) / len(xs), 3) if xs else None


def _r(x: float | None, nd: int = 3) -> float | None:
    return None if x is None else round(float(x), nd)


def summarize(records: list[dict]) -> dict:
    """One cell's numbers. ``time_s_median`` / ``time_s_iqr``: over successful trials;
    ``time_s_median_all``: every trial, a failure counted at its timeout (a lower bound of
    the time it would have taken); ``time_s_mean``: the mean over successes, as the paper
    reports completed trials."""
    ok = [r for r in records if r.get("success")]
    n, k = len(records), len(ok)
    reasons: dict[str, int] = {}
    by_phase: dict[str, int] = {}
    for r in records:
        reasons[r["reason"]] = reasons.get(r["reason"], 0) + 1
        if not r.get("success"):
            where = r.get("final_phase") or "?"
            if r.get("plan_phase"):  # manual control: the task's step, then the mode
                where = f"{r['plan_phase']} ({where})"
            key = f"{r['reason']} in {where}"
            by_phase[key] = by_phase.get(key, 0) + 1
    lo, hi = wilson(k, n)
    mi = median_iqr([r["time_s"] for r in ok])
    all_t: Sequence[float] | np.ndarray = censored_times(records) if n else []
    ma = median_iqr(list(all_t))
    out = {
        "trials": n,
        "successes": k,
        "success_rate": round(k / n, 3) if n else 0.0,
        "success_ci95": [round(lo, 3), round(hi, 3)],
        "time_s_median": _r(mi[0]) if mi else None,
        "time_s_iqr": [_r(mi[1]), _r(mi[2])] if mi else None,
        "time_s_mean": _mean([r["time_s"] for r in ok]),
        "time_s_median_all": _r(ma[0]) if ma else None,
        "time_s_mean_all": _mean(list(all_t)),
        "mode_switches_mean": _mean([r.get("mode_switches") for r in records]) or 0.0,
        "mode_switches_median": _r(
            (median_iqr([r.get("mode_switches") for r in records]) or (0.0,))[0], 1
        ),
        "safety_trips_mean": _mean([r.get("safety_trips") for r in records]) or 0.0,
        "reasons": reasons,
        "failures_by_phase": by_phase,
    }
    liq = _mean([r.get("liquid_in_target_fraction") for r in records])
    if liq is not None:
        out["liquid_in_target_mean"] = liq
    errors = [r["error"] for r in records if r.get("error")]
    if errors:
        out["errors"] = errors[:3]
    return out


def compare(manual: list[dict], shared: list[dict], seed: int = 0) -> dict:
    """Manual against shared control in one task and profile: the ratio of median times
    (every trial, failures at the timeout) and of median times over successes, with 95 %
    bootstrap intervals; the success rates' difference."""
    out: dict = {}
    r = ratio_interval(censored_times(manual), censored_times(shared), seed=seed)
    if r is not None:
        out["time_ratio_all"] = [round(x, 3) for x in r]
    r = ratio_interval(
        [x["time_s"] for x in manual if x.get("success")],
        [x["time_s"] for x in shared if x.get("success")],
        seed=seed,
    )
    if r is not None:
        out["time_ratio_successes"] = [round(x, 3) for x in r]
    sm = sum(bool(x.get("success")) for x in manual) / max(1, len(manual))
    ss = sum(bool(x.get("success")) for x in shared) / max(1, len(shared))
    out["success_rate_difference"] = round(sm - ss, 3)
    return out


def aggregate(records: list[dict]) -> dict:
    """``{"tasks": {task: {control: summary + {"profiles": {profile: summary}}}},
    "comparisons": {task: {profile: compare(manual, shared)}}}``."""
    tasks: dict[str, dict] = {}
    for r in records:
        tasks.setdefault(r["task"], {}).setdefault(r["control"], []).append(r)
    out: dict[str, dict] = {}
    comps: dict[str, dict] = {}
    for task, by_control in tasks.items():
        out[task] = {}
        for control, recs in by_control.items():
            s = summarize(recs)
            profs: dict[str, list] = {}
            for r in recs:
                profs.setdefault(r["profile"], []).append(r)
            s["profiles"] = {p: summarize(v) for p, v in sorted(profs.items())}
            out[task][control] = s
        if "manual" in by_control and "shared" in by_control:
            comps[task] = {}
            profiles = sorted(
                {r["profile"] for r in by_control["manual"]}
                & {r["profile"] for r in by_control["shared"]}
            )
            for p in profiles:
                m = [r for r in by_control["manual"] if r["profile"] == p]
                s_ = [r for r in by_control["shared"] if r["profile"] == p]
                comps[task][p] = compare(m, s_)
    return {"tasks": out, "comparisons": comps}
