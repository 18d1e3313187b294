"""Trials in local worker processes (``workers <= 1``: in this process). Workers are
spawned, not forked: a trial starts from a fresh interpreter, whatever the parent process
holds in its caches, as a Ray worker does."""

from __future__ import annotations

import multiprocessing
import os
from concurrent.futures import ProcessPoolExecutor, as_completed

from sctc.study.trials import run_trial

# one BLAS thread per worker: the workers fill the cores, and OpenBLAS's own threads only
# spin beside them (4 % of a 2-worker study's wall time on a 2-core machine)
ONE_THREAD = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


def run(trials, workers: int, on_done, **_options) -> None:
    if workers <= 1:
        for t in trials:
            on_done(run_trial(t))
        return
    ctx = multiprocessing.get_context("spawn")
    saved = {k: os.environ.get(k) for k in ONE_THREAD}
    os.environ.update({k: os.environ.get(k, v) for k, v in ONE_THREAD.items()})
    try:  # the workers take the environment when they are spawned
        with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as ex:
            futs = [ex.submit(run_trial, t) for t in trials]
            for f in as_completed(futs):
                on_done(f.result())
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
