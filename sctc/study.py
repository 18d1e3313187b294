"""The pilot study in simulation (the paper's Sec. V, Table I): every task with shared and
with manual control, across user profiles and seeds, trials in parallel worker processes.

Each trial is ``run_episode(task, make_user(profile, seed), control, seed)``; it depends on
nothing but its (task, control, profile, seed), so any trial reruns alone with the same
result. Times are simulated seconds.
"""

from __future__ import annotations

import math
import tempfile
import traceback
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import NamedTuple

CONTROLS = ("shared", "manual")
DEFAULT_TASKS = ("pour_water", "open_drawer", "open_door")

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


class Trial(NamedTuple):
    """One episode of the study; ``seed`` seeds both the user and the episode."""

    task: str
    control: str
    profile: str
    seed: int
    max_time_s: float | None = None
    out_dir: str | None = None
    pose_error: tuple[float, float] = (0.0, 0.0)  # perception error: [m], [rad]
    vary: bool = False  # objects moved within the task's ranges, drawn from the seed


def plan(
    tasks: Sequence[str] = DEFAULT_TASKS,
    trials: int = 3,
    profiles: Sequence[str] = ("spacemouse",),
    controls: Sequence[str] = CONTROLS,
    seed: int = 0,
    max_time_s: float | None = None,
    out_dir: str | Path | None = None,
    pose_error: tuple[float, float] = (0.0, 0.0),
    vary: bool = False,
) -> list[Trial]:
    """The study's trials: seeds ``seed .. seed + trials - 1`` for every (task, control,
    profile), the same seeds across conditions so that they pair up."""
    if trials < 1:
        raise ValueError("trials must be >= 1")
    bad = [c for c in controls if c not in CONTROLS]
    if bad:
        raise ValueError(f"unknown control(s) {bad}: use {CONTROLS}")
    from sctc.users import PROFILES
    from sctc.users.experience import EXPERIENCES

    def known(p: str) -> bool:
        base, at, level = p.partition("@")
        return base.removeprefix("generic:") in PROFILES and (not at or level in EXPERIENCES)

    bad = [p for p in profiles if not known(p)]
    if bad:
        raise ValueError(
            f"unknown profile(s) {bad}: use {sorted(PROFILES)}, or generic:<profile> for the "
            f"generic user on every task, each with an optional @level ({', '.join(EXPERIENCES)})"
        )
    out = []
    for task in tasks:
        for control in controls:
            for prof in profiles:
                for i in range(trials):
                    d = None
                    if out_dir is not None:
                        d = str(Path(out_dir) / task / control / prof / f"seed{seed + i}")
                    out.append(Trial(task, control, prof, seed + i, max_time_s, d,
                                     tuple(pose_error), vary))  # fmt: skip
    return out


def run_trial(trial: Trial) -> dict:
    """Run one trial (in whichever process); never raises: failures come back as
    ``reason="error"`` with the message."""
    from sctc.episode import run_episode
    from sctc.users import make_user

    rec = dict(trial._asdict())
    try:
        user = make_user(trial.profile, trial.seed)
        if trial.out_dir is None:
            with tempfile.TemporaryDirectory(prefix="sctc-study-") as d:
                res = run_episode(trial.task, user, trial.control, trial.seed, d,
                                  max_time_s=trial.max_time_s, pose_error=trial.pose_error,
                                  vary_seed=trial.seed if trial.vary else None)  # fmt: skip
        else:
            res = run_episode(trial.task, user, trial.control, trial.seed, trial.out_dir,
                              max_time_s=trial.max_time_s, pose_error=trial.pose_error,
                              vary_seed=trial.seed if trial.vary else None)  # fmt: skip
        m = res.metrics
        rec.update(
            success=bool(res.success),
            reason=res.reason,
            time_s=float(m.get("completion_time_s", math.nan)),
            mode_switches=int(m.get("mode_switches", 0)),
            safety_trips=int(m.get("safety_trips", 0)),
            input_effort=float(m.get("input_effort", math.nan)),
            wall_time_s=float(m.get("wall_time_s", math.nan)),
        )
        for k in ("liquid_in_target_fraction", "liquid_spilled_fraction"):
            if k in m:
                rec[k] = float(m[k])
        if "placement_offsets" in m:
            rec["placement_offsets"] = m["placement_offsets"]
    except Exception as e:  # noqa: BLE001 - one broken trial must not stop the study
        rec.update(success=False, reason="error", error=f"{type(e).__name__}: {e}",
                   traceback=traceback.format_exc(limit=5))  # fmt: skip
    return rec


def _mean(xs: list[float]) -> float | None:
    xs = [x for x in xs if x is not None and not math.isnan(x)]
    return round(sum(xs) / len(xs), 3) if xs else None


def summarize(records: list[dict]) -> dict:
    """Aggregate trial records of one condition. ``time_s_mean``: mean completion time of the
    successful trials (``None`` if none succeeded), as the paper reports completed trials."""
    ok = [r for r in records if r.get("success")]
    reasons: dict[str, int] = {}
    for r in records:
        reasons[r["reason"]] = reasons.get(r["reason"], 0) + 1
    out = {
        "trials": len(records),
        "successes": len(ok),
        "success_rate": round(len(ok) / len(records), 3) if records else 0.0,
        "time_s_mean": _mean([r["time_s"] for r in ok]),
        "time_s_mean_all": _mean([r.get("time_s") for r in records]),
        "mode_switches_mean": _mean([r.get("mode_switches") for r in records]) or 0.0,
        "safety_trips_mean": _mean([r.get("safety_trips") for r in records]) or 0.0,
        "reasons": reasons,
    }
    liq = _mean([r.get("liquid_in_target_fraction") for r in records])
    if liq is not None:
        out["liquid_in_target_mean"] = liq
    errors = [r["error"] for r in records if r.get("error")]
    if errors:
        out["errors"] = errors[:3]
    return out


def aggregate(records: list[dict]) -> dict:
    """``{"tasks": {task: {control: summary + {"profiles": {profile: summary}}}}}``."""
    tasks: dict[str, dict] = {}
    for r in records:
        tasks.setdefault(r["task"], {}).setdefault(r["control"], []).append(r)
    out: dict[str, dict] = {}
    for task, by_control in tasks.items():
        out[task] = {}
        for control, recs in by_control.items():
            s = summarize(recs)
            profs: dict[str, list] = {}
            for r in recs:
                profs.setdefault(r["profile"], []).append(r)
            s["profiles"] = {p: summarize(v) for p, v in sorted(profs.items())}
            out[task][control] = s
    return {"tasks": out}


ProgressFn = Callable[[int, int, dict], None]


def run_study(
    tasks: Sequence[str] = DEFAULT_TASKS,
    trials: int = 3,
    profiles: Sequence[str] = ("spacemouse",),
    workers: int = 2,
    seed: int = 0,
    controls: Sequence[str] = CONTROLS,
    progress: ProgressFn | None = None,
    max_time_s: float | None = None,
    out_dir: str | Path | None = None,
    pose_error: tuple[float, float] = (0.0, 0.0),
    vary: bool = False,
) -> dict:
    """Run the study; returns :func:`aggregate`'s dict plus ``"trials"`` (every record),
    ``"config"`` and ``"paper"``. ``progress(done, total, record)`` is called after each trial.
    ``workers``: local processes (``1``: in this process). ``max_time_s`` [s] caps each
    episode (default: the task's timeout). ``out_dir``: keep each episode's files there.
    ``pose_error``: perception error on every object, (position [m], angle [rad]). ``vary``:
    each trial moves the task's objects within its ``vary`` ranges, drawn from its seed."""
    todo = plan(tasks, trials, profiles, controls, seed, max_time_s, out_dir, pose_error, vary)
    records: list[dict] = []
    if workers <= 1:
        for t in todo:
            records.append(run_trial(t))
            if progress is not None:
                progress(len(records), len(todo), records[-1])
    else:
        with ProcessPoolExecutor(max_workers=workers) as ex:
            futs = [ex.submit(run_trial, t) for t in todo]
            for f in as_completed(futs):
                records.append(f.result())
                if progress is not None:
                    progress(len(records), len(todo), records[-1])
    order = {t: i for i, t in enumerate(todo)}
    records.sort(key=lambda r: order[Trial(**{k: r[k] for k in Trial._fields})])
    out = aggregate(records)
    out["trials"] = records
    out["config"] = {"tasks": list(tasks), "trials": trials, "profiles": list(profiles),
                     "controls": list(controls), "seed": seed, "workers": workers,
                     "max_time_s": max_time_s, "vary": vary}  # fmt: skip
    out["paper"] = PAPER
    return out


def _paper_note(task: str, control: str) -> str:
    p = PAPER.get(task, {}).get(control, {})
    if "time_s_users" in p:
        s = f"{p['time_s_users']:.0f} s users / {p['time_s_expert']:.0f} s expert"
        if "mode_switches_expert" in p:
            s += f", {p['mode_switches_expert']} switches (expert)"
        return s
    return p.get("note", "")


def format_table(result: dict) -> str:
    """A table like the paper's Table I: completion time per condition (successful trials),
    success rate and mode switches, with the paper's findings alongside."""
    head = ("task", "control", "success", "time [s]", "switches", "trips", "paper")
    rows = [head]
    for task, by_control in result["tasks"].items():
        for control in CONTROLS:
            s = by_control.get(control)
            if s is None:
                continue
            t = s["time_s_mean"]
            rows.append((
                task, control, f"{s['successes']}/{s['trials']}",
                "-" if t is None else f"{t:.1f}", f"{s['mode_switches_mean']:.1f}",
                f"{s['safety_trips_mean']:.1f}", _paper_note(task, control),
            ))  # fmt: skip
    w = [max(len(r[i]) for r in rows) for i in range(len(head))]
    lines = ["  ".join(c.ljust(w[i]) for i, c in enumerate(r)).rstrip() for r in rows]
    lines.insert(1, "  ".join("-" * x for x in w))
    cfg = result.get("config", {})
    if cfg:
        lines.insert(0, f"Pilot study in simulation: {cfg.get('trials')} trial(s) per "
                        f"condition and profile ({', '.join(cfg.get('profiles', []))}); "
                        "time: mean of successful trials [s, simulated]")  # fmt: skip
    for task, by_control in result["tasks"].items():
        for control, s in by_control.items():
            if s["successes"] < s["trials"]:
                why = ", ".join(f"{k} x{v}" for k, v in sorted(s["reasons"].items()))
                lines.append(f"  {task}/{control}: {why}")
    return "\n".join(lines)


def print_progress(done: int, total: int, rec: dict) -> None:
    """A ``progress`` callback printing one line per finished trial to stderr."""
    import sys

    t = rec.get("time_s")
    ts = "-" if t is None or (isinstance(t, float) and math.isnan(t)) else f"{t:.1f} s"
    print(f"[{done}/{total}] {rec['task']} {rec['control']} {rec['profile']} seed {rec['seed']}: "
          f"{rec['reason']} {ts}", file=sys.stderr, flush=True)  # fmt: skip
