"""The contract between an episode and its user: what the user sees, what they send back."""

from __future__ import annotations

from typing import NamedTuple, Protocol

import numpy as np

# manual control's modes, in the order the head switch cycles through them
MODES: tuple[str, ...] = ("translation", "rotation", "fingers", "wheelchair")


class Observation(NamedTuple):
    """What a user sees at one decision instant (the scene and the tablet's phase).

    ``frames``: world poses (4x4) of the objects' and the end-effector's named frames
    (``"mug.opening"``, ``"ee.tcp"``, ``"wheelchair.origin"``, ...). ``liquid``: fractions of
    the liquid ``in_target``, ``in_source`` and ``spilled`` (pour tasks), else ``None``.
    ``mapping``: 6 x n_channels, the end-effector twist (world linear [m/s], angular
    [rad/s]) per unit of each channel in the current phase; zero columns for unmapped
    channels (an automatic motion maps nothing).
    """

    time: float  # [s] since the episode started
    phase: str  # current phase (manual control: "manual:<mode>")
    phase_names: tuple[str, ...]
    terminal: str | None  # "success"/"abort" once a terminal phase is reached
    frames: dict[str, np.ndarray]
    liquid: dict[str, float] | None
    target_pose: np.ndarray  # 4x4 end-effector target [m]
    mapping: np.ndarray  # (6, n_channels)
    safety_tripped: bool
    task: str
    control: str  # "shared" or "manual"
    # the phase's exits as the tablet states them (sctc.codegen.goals), shared control only
    exits: tuple[dict, ...] = ()
    roles: dict[str, str] = {}  # noqa: RUF012 - skill role -> the world's instance
    # the task's declared outcomes as a person sees them: {"kind": "joint" | "offset" |
    # "liquid", "value", "goal", "done", ...} (joint: "type", "axis", "anchor"; offset:
    # "direction"), values in [m], [rad] or a fraction
    outcomes: tuple[dict, ...] = ()
    # what the user sees of the hand: role -> it holds that object; its fingers are closed
    held: dict[str, bool] = {}  # noqa: RUF012
    hand_closed: bool = False
    # manual control: the skill whose goal the user pursues (its plan, sctc.users.plan)
    skill: object | None = None


class Command(NamedTuple):
    """The user's input: channels in [-1, 1], the trigger, and (manual) a mode switch."""

    channels: tuple[float, ...]
    trigger: bool = False
    switch_mode: bool = False


class User(Protocol):
    """A (simulated or real) user. ``act`` is called at the episode's user rate."""

    def reset(self, seed: int, task: str, control: str) -> None: ...

    def act(self, obs: Observation) -> Command: ...
