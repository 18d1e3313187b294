"""Run a scene with the controller stack in the loop (for benchmarks, tests and demos)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np

from sctc.control.stack import ControllerStack, StackOutput
from sctc.ir import ControllerParams
from sctc.sim.simulation import Simulation

TargetFn = Callable[[float], np.ndarray]  # time [s] -> tcp target pose (4x4, world)


class RunResult(NamedTuple):
    steps: int
    sim_time: float  # [s]
    last: StackOutput


def run_closed_loop(
    sim: Simulation,
    stack: ControllerStack,
    seconds: float,
    params: ControllerParams,
    target: np.ndarray | TargetFn,
    phase: str = "",
    native: bool = True,
) -> RunResult:
    """Step a scene with the controller stack at every physics step (1 kHz).

    Args:
        sim: the simulation.
        stack: the controller stack (reset on ``sim``'s state).
        seconds: how long to run [s].
        params: the controller parameters.
        target: a fixed tcp pose (4x4 world) or a function of time [s] returning one.
        phase: the phase name the safety monitor reports.
        native: run the compiled cycle (``sctc.native``, the same results) where it can be
            built; it is kept on the stack for the next call.

    Returns:
        A ``RunResult``: the steps taken, the simulated time [s] and the last output.
    """
    steps = int(round(seconds / sim.dt))
    if steps < 1:
        raise ValueError("seconds must cover at least one step")
    target_at: TargetFn
    if isinstance(target, np.ndarray):
        fixed = target

        def target_at(t: float) -> np.ndarray:  # a fixed pose
            return fixed
    else:
        target_at = target
    cycle = _cycle(sim, stack) if native else None
    if cycle is not None:
        step = cycle.step
        data = sim.data
        for _ in range(steps):
            step(target_at(data.time), params, phase)
        return RunResult(steps, steps * sim.dt, cycle.output())
    out: StackOutput | None = None
    for _ in range(steps):
        state = sim.state()
        H = target_at(state.time)
        out = stack.step(H, params, state, phase)
        sim.apply(out)
        sim.step()
    assert out is not None  # steps >= 1
    return RunResult(steps, steps * sim.dt, out)


def _cycle(sim: Simulation, stack: ControllerStack):
    from sctc.native.cycle import native_cycle

    cached: Any = stack.native  # a NativeCycle, False (cannot be built) or None (not tried)
    if cached is None or (cached is not False and cached.sim is not sim):
        cached = native_cycle(sim, stack) or False
        stack.native = cached
    return cached or None
