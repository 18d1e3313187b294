"""Run a study: plan its trials, take a shard, skip those a results file already holds,
run the rest on a backend, stream each record as it finishes, then aggregate."""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Sequence
from pathlib import Path

from sctc.study.backends import get_backend
from sctc.study.results import ResultsFile, pending
from sctc.study.summary import aggregate
from sctc.study.table import PAPER
from sctc.study.trials import (
    CONTROLS,
    DEFAULT_TASKS,
    expected_costs,
    key_of,
    longest_first,
    plan,
    shard,
)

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
    *,
    backend: str = "local",
    address: str | None = None,
    results: str | Path | None = None,
    shard_of: tuple[int, int] | None = None,
) -> dict:
    """Run the study; returns :func:`~sctc.study.summary.aggregate`'s dict plus
    ``"trials"`` (every record, in plan order), ``"config"``, ``"paper"`` and ``"timing"``
    (this run's trials, wall time [s], CPU time [s] and the episodes' own wall time [s]).

    ``progress(done, total, record)`` after each trial; ``workers``: local processes or Ray
    CPUs (``1``: in this process); ``max_time_s`` [s] caps each episode (default: the task's
    timeout); ``out_dir``: keep each episode's files; ``pose_error``: perception error on
    every object, (position [m], angle [rad]); ``vary``: each trial moves the task's objects
    within its ranges, drawn from its seed. ``backend``: ``"local"`` or ``"ray"``
    (``address``: a Ray cluster's); ``results``: a JSON Lines file each record is appended to
    as it finishes, and from which a rerun takes the trials already done; ``shard_of``:
    ``(K, N)``, only the K-th of N interleaved shards."""
    t0, cpu0 = time.perf_counter(), _cpu_s()
    todo = plan(tasks, trials, profiles, controls, seed, max_time_s, out_dir, pose_error, vary)
    if shard_of is not None:
        todo = shard(todo, *shard_of)
    stream = ResultsFile(results) if results is not None else None
    done = stream.done() if stream is not None else {}
    keys = {t.key for t in todo}
    records = [r for k, r in done.items() if k in keys]
    left = longest_first(pending(todo, done))
    if progress is not None and hasattr(progress, "planned"):  # a weighted ETA (ProgressBar)
        progress.planned(expected_costs(left))

    def on_done(rec: dict) -> None:
        records.append(rec)
        if stream is not None:
            stream.append(rec)
        if progress is not None:
            progress(len(records), len(todo), rec)

    n_done = len(records)
    get_backend(backend)(left, workers, on_done, address=address)
    ran = records[n_done:]
    order = {t.key: i for i, t in enumerate(todo)}
    records.sort(key=lambda r: order.get(key_of(r), len(order)))
    out = aggregate(records)
    out["trials"] = records
    out["config"] = {
        "tasks": list(tasks),
        "trials": trials,
        "profiles": list(profiles),
        "controls": list(controls),
        "seed": seed,
        "workers": workers,
        "max_time_s": max_time_s,
        "vary": vary,
        "backend": backend,
        "shard": list(shard_of) if shard_of else None,
        "resumed": len(records) - len(left),
    }
    out["paper"] = PAPER
    out["timing"] = {  # this run's own cost (the trials a results file held cost nothing)
        "trials_run": len(ran),
        "wall_time_s": round(time.perf_counter() - t0, 2),
        # this process and its finished local workers (a Ray cluster's CPUs are not counted)
        "cpu_time_s": round(_cpu_s() - cpu0, 2),
        "episodes_wall_time_s": round(sum(float(r.get("wall_time_s") or 0.0) for r in ran), 2),
    }
    return out


def _cpu_s() -> float:
    """User and system CPU time [s] of this process and its waited-for children."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system
