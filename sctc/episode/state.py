"""An episode's fields, declared once for the parts that share them (``CompiledCycles``,
``Exchange``, ``Watches``); :class:`~sctc.episode.episode.Episode` sets them. The methods
one part calls on another are declared too, for the type checker only."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from sctc.codegen.compile import CompiledSkill
    from sctc.control.parking import Parking
    from sctc.control.stack import ControllerStack, StackOutput
    from sctc.episode.config import EpisodeConfig
    from sctc.episode.grasp_sense import GraspSense
    from sctc.episode.manual import ManualControl
    from sctc.episode.override import BaseOverride
    from sctc.episode.perception import InHand, Perception
    from sctc.episode.record import Recorder
    from sctc.episode.tasks import TaskSpec
    from sctc.ir import ControllerParams, HandCommand
    from sctc.native.cycle import NativeCycle
    from sctc.native.skill import NativeRuntime
    from sctc.native.watch import NativeWatch
    from sctc.runtime import BoundSkill, MeasuredState
    from sctc.sim import Simulation
    from sctc.sim.limits import JointLimitWatch, SingularityWatch
    from sctc.sim.user import KeepOut
    from sctc.users.observation import Command, User


class EpisodeState:
    """The task, the robot, the runtime or manual control, the clocks and the tallies."""

    config: EpisodeConfig
    task: TaskSpec
    user: User
    control: str  # "shared" or "manual"
    seed: int
    out_dir: Path | None
    skill: CompiledSkill
    sim: Simulation
    stack: ControllerStack
    crit: Any  # the task's success criterion (sctc.episode.outcomes), bound to ``sim``
    percept: Perception
    in_hand: InHand
    grasp_sense: GraspSense
    keep_out: KeepOut | None
    _limits: JointLimitWatch
    _singular: SingularityWatch
    _nwatch: NativeWatch | None  # the watch's tests compiled (sctc.native.watch)
    rec: Recorder
    rt: BoundSkill | None  # shared control's runtime
    manual_ctl: ManualControl | None
    _nrt: NativeRuntime | None  # the compiled runtime cycle (shared control)
    _nc: NativeCycle | None  # the compiled control cycle (manual control)
    _manual_native: bool
    _base: BaseOverride
    roles: tuple[str, ...]
    inst_of: dict[str, str]  # role -> instance
    held: tuple[str, ...]
    _masses: dict[str, float]
    _held_mass: float
    _held_seen: dict[str, bool]
    _near_face: bool
    dt: float  # [s]
    k: int  # the cycle
    steps: int  # the timeout's cycles
    timeout: float  # [s]
    settle_s: float  # [s]
    finished: bool
    reason: str
    _user_every: int
    _perc_every: int
    _log_every: int
    _prog_every: int
    progress_cb: Any
    hook: Any
    renderer: Any
    rerun: Any
    frames: dict[str, np.ndarray]
    objects_seen: dict[str, np.ndarray]
    liquid: dict[str, float] | None
    cmd: Command
    channels: tuple[float, ...]
    _ch: tuple[float, ...]
    _trigger: bool
    _rejected: str
    _measured: MeasuredState
    params: ControllerParams | None
    _params_cache: dict[int, ControllerParams]
    _hand_kept: HandCommand
    _kept_cache: dict
    phase: str
    phase_index: int
    phase_names: tuple[str, ...]
    phase_time: dict[str, float]
    effort: float
    max_viol: float
    trips: int
    success_at: float | None
    _settle_until: float | None
    terminal: str | None
    wrench: np.ndarray
    H_tar: np.ndarray
    out: StackOutput | None
    drive: tuple[float, float] | None
    hold: bool
    _parking: Parking | None
    _drives: tuple[float | None, ...]
    _H_chair_prev: np.ndarray
    _H_chair_last: np.ndarray
    _stale: bool
    _synced: bool

    if TYPE_CHECKING:  # defined by Episode (time, stop, step, _control, _after) and Exchange

        @property
        def time(self) -> float: ...

        def stop(self, reason: str) -> None: ...

        def step(self) -> bool: ...

        def _control(self, params, state, ch, trigger, cmd, out=None) -> None: ...

        def _after(self, state, ch, trigger, cmd, out) -> None: ...

        def _runtime_result(self, r, t: float) -> ControllerParams | None: ...
