"""Benchmark: a scene simulated with the controller stack in the loop."""

from __future__ import annotations

import time

import numpy as np

from sctc.control.stack import ControllerStack
from sctc.ir import ControllerParams
from sctc.sim.runner import run_closed_loop
from sctc.sim.scene import load_scene
from sctc.sim.simulation import Simulation


def scene_bench(name: str, seconds: float = 10.0, warmup: float = 0.3) -> dict[str, float]:
    """Real-time factor of scene ``name`` over ``seconds`` of simulated time.

    The arm holds a slowly moving target near its home pose (so the controller and the
    observer work every cycle) while the scene's objects (the kitchen's liquid, ...) are
    simulated. Setup (compilation, model loading) and the first ``warmup`` seconds of
    simulated time (caches, resting objects falling asleep) are not timed.
    """
    sim = Simulation(load_scene(name))
    stack = ControllerStack()
    H0 = stack.reset(sim.state())
    params = ControllerParams()

    def target(t: float, _state) -> np.ndarray:
        H = H0.copy()
        H[:3, 3] += 0.03 * np.array([np.sin(0.5 * t), 0.0, np.sin(0.3 * t)])
        return H

    if warmup > 0.0:
        run_closed_loop(sim, stack, warmup, params, target)
    t0 = time.perf_counter()
    res = run_closed_loop(sim, stack, seconds, params, target)
    wall = time.perf_counter() - t0
    return {
        "realtime_factor": res.sim_time / wall,
        "sim_seconds": res.sim_time,
        "wall_seconds": wall,
        "us_per_step": wall / res.steps * 1e6,
    }
