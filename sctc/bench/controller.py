"""Benchmark: one control step (interpolator + impedance + whole-body law, and the hand)."""

from __future__ import annotations

import time

import numpy as np

from sctc.control.stack import ControllerStack
from sctc.ir import ControllerParams, WholeBodyBounds
from sctc.sim.scene import load_scene
from sctc.sim.simulation import Simulation


def controller_bench(n: int = 20000) -> dict[str, dict[str, float]]:
    """Percentiles [us] of ``ControllerStack.control`` over ``n`` cycles.

    Includes Pinocchio kinematics and gravity, the compiled law (interpolator, impedance,
    whole-body, hand) and the data marshalling; excludes the observer and the simulator.
    The target moves every cycle and the whole-body box is active.
    """
    if n < 10:
        raise ValueError("n must be >= 10")
    sim = Simulation(load_scene("edan"))
    stack = ControllerStack()
    state = sim.state()
    H0 = stack.reset(state)
    params = ControllerParams(
        whole_body=WholeBodyBounds(lo=(0.3, -0.6, 0.3), hi=(0.8, 0.0, 1.2), enabled=True)
    )
    targets = []
    for k in range(64):
        H = H0.copy()
        H[:3, 3] += 0.05 * np.array([np.sin(0.1 * k), np.cos(0.1 * k), 0.0])
        targets.append(H)
    for k in range(200):  # warm-up
        stack.control(targets[k % 64], params, state)
    times = np.empty(n)
    clock = time.perf_counter
    for k in range(n):
        t = clock()
        stack.control(targets[k % 64], params, state)
        times[k] = clock() - t
    us = times * 1e6
    return {
        "step_us": {
            "p50": float(np.percentile(us, 50)),
            "p99": float(np.percentile(us, 99)),
            "mean": float(us.mean()),
        }
    }


def controller_section(quick: bool = False) -> dict | None:
    return controller_bench(2000 if quick else 20000)
