"""Run compiled skills: projection, FSM and the step API."""

from sctc.runtime.projection import ProjectionConfig, ProjectionResult, Projector
from sctc.runtime.step import (
    BindError,
    BoundSkill,
    Event,
    MeasuredState,
    RuntimeConfig,
    StepResult,
    UserInput,
    World,
    bind,
)

Runtime = BoundSkill  # the name used in the design notes

__all__ = [
    "Runtime",
    "BindError",
    "BoundSkill",
    "Event",
    "MeasuredState",
    "ProjectionConfig",
    "ProjectionResult",
    "Projector",
    "RuntimeConfig",
    "StepResult",
    "UserInput",
    "World",
    "bind",
]
