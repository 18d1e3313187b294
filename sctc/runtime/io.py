"""What the runtime reads and returns each cycle: the user's input, the measured state,
the world it is bound to, its events and its step result, and its configuration."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from sctc.errors import SctcError
from sctc.runtime.projection import ProjectionConfig


class UserInput(NamedTuple):
    """Interface channels in [-1, 1] (order of the skill's interface) and the trigger."""

    channels: tuple[float, ...]
    trigger: bool = False


class MeasuredState(NamedTuple):
    """What the robot and perception report this cycle; ``None`` fields keep their value.

    ``wrench``: external force [N] then torque [N*m] at the end-effector, world frame.
    ``objects``: role -> 4x4 world pose. ``grasped``: role -> held. ``grasps``: role -> 4x4
    end-effector -> object transform. ``wheelchair``: 4x4 world pose.
    """

    wrench: Sequence[float] | np.ndarray | None = None
    objects: Mapping[str, np.ndarray] | None = None
    grasped: Mapping[str, bool] | None = None
    grasps: Mapping[str, np.ndarray] | None = None
    wheelchair: np.ndarray | None = None


class Event(NamedTuple):
    """One log entry. ``kind``: phase_entered, constraint_relaxed, input_rejected,
    livelock, step_limited, world_limited, world_rejected, hard_fallback (the projection's
    result was off the hard rows; the detail names the fallback used), hold (numerical failure
    or internal error)."""

    cycle: int
    time: float  # [s] since bind
    kind: str
    phase: str
    detail: str


class StepResult(NamedTuple):
    target_pose: np.ndarray  # 4x4 end-effector target H_tar (world) [m]
    phase: str
    events: tuple[Event, ...]  # events of this cycle (also appended to BoundSkill.log)
    violation: float  # worst hard-constraint violation at target_pose [m or rad]
    relaxed: tuple[str, ...]  # constraints that gave way this cycle
    iterations: int  # QP solves this cycle
    status: str  # projection status ("bounded": step-limited, hard rows re-met), or "hold"
    progress: float  # auto-motion progress s in [0, 1] (1 when the phase has none)
    terminal: str | None  # "success"/"abort" once a terminal phase is reached
    controller: dict  # the phase's controller parameters (sctc.ir.ControllerParams fields)
    limited: bool = False  # the step bound cut this cycle's move
    # what the runtime did when the projection's result was off the hard rows: None (it was
    # not), "iterations" (more SQP iterations), "restoration" (hard-rows-only correction of
    # the result), "last_feasible" (the previous target kept), "approach" (a phase entered
    # off its hard rows: a step-bounded move that reduces their violation)
    fallback: str | None = None


@dataclass(frozen=True)
class World:
    """Object instances bound to the skill's roles (4x4 world poses, [m])."""

    objects: Mapping[str, np.ndarray]
    grasps: Mapping[str, np.ndarray] = field(default_factory=dict)
    wheelchair: np.ndarray = field(default_factory=lambda: np.eye(4))
    grasped: Mapping[str, bool] = field(default_factory=dict)


@dataclass(frozen=True)
class RuntimeConfig:
    """``max_step_m`` [m] and ``max_step_rad`` [rad]: largest target change per cycle."""

    dt: float = 0.001  # [s]
    max_step_m: float = 0.005
    max_step_rad: float = 0.05
    max_transitions: int = 8
    log_size: int = 10000
    hard_tol: float = 1e-6  # [m or rad] hard-row violation a target may have
    projection: ProjectionConfig = ProjectionConfig()


class BindError(SctcError, ValueError):
    """The world does not fit the skill; the message lists what is missing."""


def _pose16(H: np.ndarray, what: str) -> np.ndarray:
    H = np.asarray(H, dtype=float)
    if H.shape != (4, 4) or not np.isfinite(H).all():
        raise BindError(f"{what} must be a finite 4x4 pose, got shape {H.shape}")
    return H.ravel(order="F").copy()
