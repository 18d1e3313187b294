"""Run a scene with the controller stack in the loop (for benchmarks, tests and demos)."""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from sctc.control.stack import ControllerStack, StackOutput
from sctc.ir import ControllerParams
from sctc.sim.simulation import Simulation
from sctc.sim.state import RobotState

TargetFn = Callable[[float, RobotState], np.ndarray]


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
) -> RunResult:
    """Step ``sim`` for ``seconds`` with ``stack`` at every physics step (1 kHz).

    ``target`` is a fixed tcp pose (4x4) or a function of (time [s], state) returning one.
    """
    steps = int(round(seconds / sim.dt))
    fixed = target if isinstance(target, np.ndarray) else None
    out = None
    for _ in range(steps):
        state = sim.state()
        H = fixed if fixed is not None else target(state.time, state)
        out = stack.step(H, params, state, phase)
        sim.apply(out)
        sim.step()
    if out is None:
        raise ValueError("seconds must cover at least one step")
    return RunResult(steps, steps * sim.dt, out)
