"""Trials as Ray tasks: on this machine (a local Ray instance of ``workers`` CPUs) or on a
cluster (``address``: ``"auto"`` inside a cluster, or ``ray://HEAD:10001``). Needs the
``ray`` extra: ``pip install 'sctc[ray]'``."""

from __future__ import annotations

from sctc.study.trials import run_trial


def run(trials, workers: int, on_done, address: str | None = None, **_options) -> None:
    try:
        import ray
    except ImportError as exc:  # pragma: no cover - the extra is missing
        raise RuntimeError(
            "the ray backend needs Ray: pip install 'sctc[ray]' (or pip install ray)"
        ) from exc
    started = not ray.is_initialized()
    if started:
        kw = {"address": address} if address else {"num_cpus": max(1, workers)}
        ray.init(include_dashboard=False, log_to_driver=False, **kw)
    try:
        task = ray.remote(num_cpus=1, max_retries=0)(run_trial)
        left = [task.remote(t) for t in trials]
        while left:
            ready, left = ray.wait(left, num_returns=1)
            for ref in ready:
                on_done(ray.get(ref))
    finally:
        if started:
            ray.shutdown()
