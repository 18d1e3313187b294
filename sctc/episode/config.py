"""The options of one episode, in one place: :class:`EpisodeConfig`.

``Episode`` and ``run_episode`` take an ``EpisodeConfig`` (``config=``) or its fields as
keyword arguments (``max_time_s=5.0``), which override the config's.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from sctc.errors import SctcError

if TYPE_CHECKING:
    from sctc.episode.manual import ManualConfig


@dataclass(frozen=True)
class EpisodeConfig:
    """How an episode runs, beyond its task, user, control, seed and output folder.

    ``max_time_s`` [s]: overrides the task's timeout. ``video``: an H.264 MP4 (True: in the
    output folder; a path: there). ``progress``: called about twice per simulated second
    with ``time``, ``phase``, ``progress``, ``realtime`` and ``timeout``. ``world``: a world
    file in the task's place. ``pose_error``: a constant perception error per object,
    (position [m], angle [rad]), drawn from the seed. ``manual``: manual control's modes and
    rates (default: the skill's hand presets and threshold). ``user_rate_hz``,
    ``perception_rate_hz``, ``in_hand_rate_hz`` [Hz]: how often the user acts, the objects
    are perceived and the held object's pose is estimated. ``settle_s`` [s]: how long the
    episode runs on after success, so the outcome is measured at rest. ``hook(t, sim)``:
    called at the log rate (100 Hz), for tests and instrumentation. ``vary_seed``: move the
    task's objects within its ``vary`` ranges, drawn from this seed. ``native``: the
    compiled cycle where it can be built. ``rerun``: a rerun recording written there.
    ``log``: keep the 100 Hz log's rows (``Episode.rec``); False keeps none unless an output
    folder asks for ``log.npz`` (a study's trial: about 20 us of each 10 ms tick).
    """

    max_time_s: float | None = None
    video: bool | str | Path = False
    progress: Callable[[dict], None] | None = None
    world: str | None = None
    pose_error: tuple[float, float] = (0.0, 0.0)
    manual: ManualConfig | None = None
    user_rate_hz: float = 100.0
    perception_rate_hz: float = 100.0
    in_hand_rate_hz: float = 10.0
    settle_s: float = 1.0
    hook: Callable[[float, Any], None] | None = None
    vary_seed: int | None = None
    native: bool = True
    rerun: str | Path | None = None
    log: bool = True


FIELDS = frozenset(f.name for f in dataclasses.fields(EpisodeConfig))


class EpisodeConfigError(SctcError, TypeError):
    """An option ``EpisodeConfig`` does not have; the message lists the ones it has."""


def episode_config(config: EpisodeConfig | None = None, **options: Any) -> EpisodeConfig:
    """``config`` (default: the defaults) with ``options`` in place of its fields."""
    unknown = sorted(set(options) - FIELDS)
    if unknown:
        raise EpisodeConfigError(
            f"unknown episode options {unknown}; EpisodeConfig has {', '.join(sorted(FIELDS))}"
        )
    return dataclasses.replace(config or EpisodeConfig(), **options)
