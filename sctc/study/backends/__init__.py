"""Where a study's trials run: one backend per module, looked up by name.

A backend is ``run(trials, workers, on_done, **options)``: it runs every trial with
:func:`sctc.study.trials.run_trial` and calls ``on_done(record)`` as each finishes (in any
order; the study sorts them). Trials depend only on their own fields, so every backend gives
the same records, trial for trial.
"""

from __future__ import annotations

from collections.abc import Callable

BACKENDS = ("local", "ray")


def get_backend(name: str) -> Callable:
    if name == "local":
        from sctc.study.backends.local import run

        return run
    if name == "ray":
        from sctc.study.backends.ray import run

        return run
    raise ValueError(f"unknown backend {name!r}: use one of {', '.join(BACKENDS)}")
