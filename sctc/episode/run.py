"""``run_episode``: an :class:`~sctc.episode.episode.Episode` stepped to its end, with
MuJoCo's interactive viewer and the keyboard as an option."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from sctc.episode.episode import (
    CONTROLS,
    Episode,
    EpisodeError,
    EpisodeResult,
    load_skill,
    resolve_task,
)
from sctc.episode.manual import ManualConfig
from sctc.episode.observation import Command, Observation, User
from sctc.episode.tasks import TaskSpec
from sctc.sim import Simulation

__all__ = ["CONTROLS", "EpisodeError", "EpisodeResult", "load_skill", "resolve_task",
           "run_episode"]  # fmt: skip


class _ViewerUser:
    """The keyboard in MuJoCo's viewer as the user (the viewer is opened on the episode's
    simulation once it exists)."""

    def __init__(self) -> None:
        self.view = None
        self.n_channels = 3

    def reset(self, seed: int, task: str, control: str) -> None:
        pass

    def act(self, obs: Observation) -> Command:
        if self.view is None:
            return Command((0.0,) * self.n_channels)
        return self.view.command(self.n_channels)


def run_episode(
    task: TaskSpec | str,
    user: User,
    control: str = "shared",
    seed: int = 0,
    out_dir: str | Path | None = None,
    max_time_s: float | None = None,
    viewer: bool = False,
    video: bool | str | Path = False,
    progress: Callable[[dict], None] | None = None,
    *,
    world: str | None = None,
    pose_error: tuple[float, float] = (0.0, 0.0),
    manual: ManualConfig | None = None,
    user_rate_hz: float = 100.0,
    perception_rate_hz: float = 100.0,
    settle_s: float = 1.0,
    hook: Callable[[float, Simulation], None] | None = None,
    vary_seed: int | None = None,
    rerun: str | Path | None = None,
) -> EpisodeResult:
    """Run ``task`` with ``user`` until success, abort, a safety trip or the timeout.

    ``control``: ``"shared"`` (the task's skill) or ``"manual"`` (mode switching).
    ``world``: a world file overriding the task's. ``pose_error``: constant perception error
    per object, (position [m], angle [rad]), drawn from ``seed``. ``max_time_s`` [s]: overrides
    the task's timeout. ``progress`` is called about twice per simulated second with a dict
    (``time``, ``phase``, ``progress``, ``realtime``). ``settle_s`` [s]: after the skill's
    success phase (or the liquid reaching the mug) the episode runs on this long so the
    outcome is measured at rest. ``hook(t, sim)`` is called at the log rate (100 Hz), for
    tests and instrumentation. ``vary_seed``: move the task's objects within its ``vary``
    ranges, drawn from this seed (``sctc.episode.vary``; the offsets are in the metrics).
    ``viewer``: MuJoCo's viewer, the keyboard replacing ``user``.
    With ``out_dir``, writes ``log.npz``, ``events.json`` and ``metrics.json`` (and
    ``video.mp4`` with ``video``, or the MP4 at the path ``video`` names). ``rerun``: a
    rerun recording written there (``sctc.episode.rerun_log``).
    """
    vuser = _ViewerUser() if viewer else None
    ep = Episode(task, vuser or user, control, seed, out_dir, max_time_s, video, progress,
                 world=world, pose_error=pose_error, manual=manual, user_rate_hz=user_rate_hz,
                 perception_rate_hz=perception_rate_hz, settle_s=settle_s,
                 hook=hook, vary_seed=vary_seed, rerun=rerun)  # fmt: skip
    if vuser is None:
        while ep.advance():
            pass
        return ep.finish()
    from sctc.episode.viewer import KeyboardViewer

    vuser.n_channels = ep.n_channels
    vuser.view = view = KeyboardViewer(ep.sim)
    try:
        while ep.step():
            view.sync()
            if not view.running:
                ep.stop("closed")
    finally:
        view.close()
    return ep.finish()
