"""``run_episode``: an :class:`~sctc.episode.episode.Episode` stepped to its end, with
MuJoCo's interactive viewer and the keyboard as an option."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from sctc.episode.config import EpisodeConfig
from sctc.episode.episode import CONTROLS, Episode
from sctc.episode.prepare import EpisodeError, EpisodeResult, load_skill, resolve_task
from sctc.episode.tasks import TaskSpec
from sctc.users.observation import Command, Observation, User

if TYPE_CHECKING:
    from sctc.episode.viewer import KeyboardViewer

__all__ = ["CONTROLS", "EpisodeError", "EpisodeResult", "load_skill", "resolve_task", "run_episode"]


class _ViewerUser:
    """The keyboard in MuJoCo's viewer as the user (the viewer is opened on the episode's
    simulation once it exists)."""

    def __init__(self) -> None:
        self.view: KeyboardViewer | None = None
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
    config: EpisodeConfig | None = None,
    *,
    viewer: bool = False,
    **options,
) -> EpisodeResult:
    """Run a task with a user until success, abort, a safety trip or the timeout.

    Args:
        task: a bundled task's name or a ``TaskSpec`` (its skill, world, start, outcomes).
        user: who drives it: a simulated user (``sctc.users.make_user``), a replay, a device.
        control: ``"shared"`` (the task's skill) or ``"manual"`` (mode switching).
        seed: the episode's seed (the user's noise, perception errors, placements).
        out_dir: where to write ``log.npz``, ``events.json`` and ``metrics.json`` (and the
            MP4 and the rerun recording the config asks for); None writes nothing.
        config: how it runs (:class:`~sctc.episode.config.EpisodeConfig`).
        viewer: MuJoCo's viewer, the keyboard replacing ``user``.
        **options: ``EpisodeConfig`` fields overriding ``config`` (``max_time_s=5.0``,
            ``pose_error=(0.02, 0.09)``).

    Returns:
        An ``EpisodeResult``: success, the metrics (times, effort, switches, trips, the
        real-time factor), the log's path, the output folder, the reason it ended.

    Raises:
        EpisodeError: the task cannot run (its skill does not compile for its world, the
            world does not load); the message says what to fix.
    """
    vuser = _ViewerUser() if viewer else None
    ep = Episode(task, vuser or user, control, seed, out_dir, config, **options)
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
