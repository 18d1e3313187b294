"""The paper's Table I and the study's own, side by side."""

from __future__ import annotations

from sctc.study.trials import CONTROLS

# What the paper reports (Table I and Sec. V-B), keyed like the study's result.
PAPER: dict[str, dict[str, dict]] = {
    "pour_water": {
        "shared": {"time_s_users": 37.0, "time_s_expert": 30.0},
        "manual": {"time_s_users": 95.0, "time_s_expert": 67.0, "mode_switches_expert": 6.7},
    },
    "open_drawer": {
        "shared": {"note": "succeeded (spacemouse: all users)"},
        "manual": {"note": "failed: crossed the torque safety threshold"},
    },
    "open_door": {
        "shared": {"note": "succeeded (spacemouse: all users)"},
        "manual": {"note": "too complex to solve in reasonable time"},
    },
}


def paper_note(task: str, control: str) -> str:
    p = PAPER.get(task, {}).get(control, {})
    if "time_s_users" in p:
        s = f"{p['time_s_users']:.0f} s users / {p['time_s_expert']:.0f} s expert"
        if "mode_switches_expert" in p:
            s += f", {p['mode_switches_expert']} switches (expert)"
        return s
    return p.get("note", "")


def _pct(ci) -> str:
    return f"[{100 * ci[0]:.0f}-{100 * ci[1]:.0f} %]"


def _t(s: dict) -> str:
    m, q = s.get("time_s_median"), s.get("time_s_iqr")
    if m is None:
        return "-"
    return f"{m:.1f} ({q[0]:.1f}-{q[1]:.1f})" if q else f"{m:.1f}"


def rows(result: dict, by_profile: bool = True) -> list[tuple[str, ...]]:
    """The table's rows: one per task, control and (``by_profile``) profile."""
    out: list[tuple[str, ...]] = []
    for task, by_control in result["tasks"].items():
        for control in CONTROLS:
            s = by_control.get(control)
            if s is None:
                continue
            cells = s.get("profiles", {}).items() if by_profile else [("all", s)]
            for prof, c in cells:
                ma = c.get("time_s_median_all")
                out.append(
                    (
                        task,
                        control,
                        prof,
                        f"{c['successes']}/{c['trials']} {_pct(c.get('success_ci95', (0, 1)))}",
                        _t(c),
                        "-" if ma is None else f"{ma:.1f}",
                        f"{c['mode_switches_mean']:.1f}",
                        f"{c['safety_trips_mean']:.1f}",
                        paper_note(task, control),
                    )
                )
    return out


HEAD = (
    "task",
    "control",
    "user",
    "success [95 % CI]",
    "time [s] median (IQR)",
    "all [s]",
    "switches",
    "trips",
    "paper (Table I)",
)


def format_table(result: dict) -> str:
    """A table like the paper's Table I, every trial counted: success with its Wilson
    interval, the median time (IQR) of successes, the median with failures at the timeout
    (``all``), mode switches and trips per trial, the paper's finding alongside; then the
    manual / shared time ratios and the failures by phase."""
    table = [HEAD, *rows(result)]
    w = [max(len(r[i]) for r in table) for i in range(len(HEAD))]
    lines = ["  ".join(c.ljust(w[i]) for i, c in enumerate(r)).rstrip() for r in table]
    lines.insert(1, "  ".join("-" * x for x in w))
    cfg = result.get("config", {})
    if cfg:
        lines.insert(
            0,
            f"Pilot study in simulation: {cfg.get('trials')} trial(s) per cell "
            f"({', '.join(cfg.get('profiles', []))}); times in simulated "
            "seconds",
        )
    for task, by_prof in result.get("comparisons", {}).items():
        for prof, c in by_prof.items():
            r = c.get("time_ratio_all")
            if r:
                lines.append(
                    f"  {task} {prof}: manual/shared time {r[0]:.2f}x [{r[1]:.2f}-"
                    f"{r[2]:.2f}] (every trial, failures at the timeout)"
                )
    for task, by_control in result["tasks"].items():
        for control, s in by_control.items():
            if s["successes"] < s["trials"]:
                why = ", ".join(f"{k} x{v}" for k, v in sorted(s["failures_by_phase"].items()))
                lines.append(f"  {task}/{control} failures: {why}")
    return "\n".join(lines)
