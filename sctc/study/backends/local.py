"""Trials in local worker processes (``workers <= 1``: in this process). Workers are
spawned, not forked: a trial starts from a fresh interpreter, whatever the parent process
holds in its caches, as a Ray worker does."""

from __future__ import annotations

import multiprocessing
from concurrent.futures import ProcessPoolExecutor, as_completed

from sctc.study.trials import run_trial


def run(trials, workers: int, on_done, **_options) -> None:
    if workers <= 1:
        for t in trials:
            on_done(run_trial(t))
        return
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as ex:
        futs = [ex.submit(run_trial, t) for t in trials]
        for f in as_completed(futs):
            on_done(f.result())
