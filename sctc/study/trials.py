"""The study's trials: which episodes it runs (:func:`plan`), a shard of them, and one
trial run in whichever process (:func:`run_trial`)."""

from __future__ import annotations

import math
import traceback
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

CONTROLS = ("shared", "manual")
DEFAULT_TASKS = ("pour_water", "open_drawer", "open_door")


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

    @property
    def key(self) -> tuple:
        """What identifies the trial's result (its files' place does not)."""
        return (
            self.task,
            self.control,
            self.profile,
            self.seed,
            self.max_time_s,
            tuple(self.pose_error),
            self.vary,
        )


def key_of(rec: dict) -> tuple:
    """:attr:`Trial.key` of a trial's record."""
    return (
        rec["task"],
        rec["control"],
        rec["profile"],
        rec["seed"],
        rec.get("max_time_s"),
        tuple(rec.get("pose_error") or (0.0, 0.0)),
        bool(rec.get("vary")),
    )


def _known_profile(p: str) -> bool:
    from sctc.users import PROFILES
    from sctc.users.experience import EXPERIENCES

    base, at, level = p.partition("@")
    return base.removeprefix("generic:") in PROFILES and (not at or level in EXPERIENCES)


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
    bad = [p for p in profiles if not _known_profile(p)]
    if bad:
        from sctc.users import PROFILES
        from sctc.users.experience import EXPERIENCES

        raise ValueError(
            f"unknown profile(s) {bad}: use {sorted(PROFILES)}, each with an optional "
            f"@level ({', '.join(EXPERIENCES)})"
        )
    pe = (pose_error[0], pose_error[1])
    out = []
    for task in tasks:
        for control in controls:
            for prof in profiles:
                for i in range(trials):
                    d = None
                    if out_dir is not None:
                        d = str(Path(out_dir) / task / control / prof / f"seed{seed + i}")
                    out.append(Trial(task, control, prof, seed + i, max_time_s, d, pe, vary))
    return out


def longest_first(todo: Sequence[Trial]) -> list[Trial]:
    """``todo`` in the order a pool of workers finishes soonest: the trials expected to run
    longest first (the episode's time limit, doubled under manual control, which takes the
    longer), so that no worker starts a long trial while the others run out of work."""
    costs = expected_costs(todo)
    return sorted(todo, key=lambda t: costs[t.key], reverse=True)


def expected_costs(todo: Sequence[Trial]) -> dict[tuple, float]:
    """Each trial's expected cost (its :attr:`Trial.key` -> a relative weight): the
    episode's time limit [s], doubled under manual control."""
    limits: dict[str, float] = {}
    out = {}
    for t in todo:
        if t.task not in limits:
            limits[t.task] = _timeout(t.task)
        limit = t.max_time_s if t.max_time_s is not None else limits[t.task]
        out[t.key] = limit * (2.0 if t.control == "manual" else 1.0)
    return out


def _timeout(task: str) -> float:
    """A task's time limit [s]; 0 where it does not resolve (its trials say why)."""
    from sctc.episode.prepare import resolve_task

    try:
        return float(resolve_task(task).timeout_s)
    except Exception:  # noqa: BLE001 - the trial itself reports the task's error
        return 0.0


def parse_shard(text: str) -> tuple[int, int]:
    """``"K/N"`` (1 <= K <= N) as (K, N); ``ValueError`` says the form."""
    k, sep, n = text.partition("/")
    try:
        kk, nn = int(k), int(n)
    except ValueError:
        kk = nn = 0
    if not sep or nn < 1 or not 1 <= kk <= nn:
        raise ValueError(f"--shard {text!r}: use K/N with 1 <= K <= N, as in 2/4")
    return kk, nn


def shard(todo: list[Trial], k: int, n: int) -> list[Trial]:
    """The ``k``-th of ``n`` interleaved shards (1-based): every cell spread over all."""
    return [t for i, t in enumerate(todo) if i % n == k - 1]


def run_trial(trial: Trial) -> dict:
    """Run one trial (in whichever process); never raises: failures come back as
    ``reason="error"`` with the message."""
    from sctc.episode import run_episode
    from sctc.episode.config import EpisodeConfig
    from sctc.users import make_user

    rec = dict(trial._asdict())
    rec["pose_error"] = list(trial.pose_error)
    try:
        user = make_user(trial.profile, trial.seed)
        cfg = EpisodeConfig(
            max_time_s=trial.max_time_s,
            pose_error=trial.pose_error,
            vary_seed=trial.seed if trial.vary else None,
            log=trial.out_dir is not None,  # a trial without files keeps no log rows
        )
        res = run_episode(trial.task, user, trial.control, trial.seed, trial.out_dir, cfg)
        m = res.metrics
        rec.update(
            success=bool(res.success),
            reason=res.reason,
            time_s=float(m.get("completion_time_s", math.nan)),
            timeout_s=float(m.get("timeout_s", math.nan)),
            final_phase=m.get("final_phase"),
            plan_phase=m.get("plan_phase"),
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
        rec.update(
            success=False,
            reason="error",
            error=f"{type(e).__name__}: {e}",
            traceback=traceback.format_exc(limit=5),
        )
    return rec
