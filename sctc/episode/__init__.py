"""Episodes: a task run end to end in simulation with a user, in shared or manual control."""

from sctc.episode.config import EpisodeConfig
from sctc.episode.episode import Episode
from sctc.episode.manual import MODES, ManualConfig, ManualControl
from sctc.episode.run import CONTROLS, EpisodeError, EpisodeResult, resolve_task, run_episode
from sctc.episode.tasks import TASKS, TaskSpec, default_tasks
from sctc.users.observation import Command, Observation, User

__all__ = [
    "CONTROLS",
    "MODES",
    "TASKS",
    "Command",
    "Episode",
    "EpisodeConfig",
    "EpisodeError",
    "EpisodeResult",
    "ManualConfig",
    "ManualControl",
    "Observation",
    "TaskSpec",
    "User",
    "default_tasks",
    "resolve_task",
    "run_episode",
]
