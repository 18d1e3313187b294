"""The tablet's fields, declared once for the parts that share them (``Router``,
``TaskRunner``); :class:`~sctc.tablet.session.Tablet` sets them."""

from __future__ import annotations

import threading
from collections import deque
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from sctc.episode import Command, Episode
    from sctc.objects.db import ObjectDB
    from sctc.objects.world import World
    from sctc.tablet.runner import IdleRobot
    from sctc.tablet.snapshot import SceneView
    from sctc.tablet.tasks import TaskEntry


class TabletState:
    """The world and its tasks, the clients and the input, the robot and its task."""

    db: ObjectDB
    world_path: Path
    seed: int
    out_dir: Path | None
    lock: threading.Lock
    world: World | None
    world_error: str
    tasks: list[TaskEntry]
    tasks_version: int
    device: str  # where the 3-D input goes: "arm", "drive" or "tablet"
    selection: int  # the task list's highlighted row
    controller: str | None  # the tab that drives the robot
    clients: set[str]
    hold: bool
    _page_cmd: Command
    _page_time: float  # [s] monotonic time of the page's last input
    _page_switch: bool
    _prev_switch: bool
    _prev_trigger: bool
    _prev_x1: float
    sim_user: Any  # a simulated user driving instead of the page, or None
    device_user: Any  # an input device driving instead of the page, or None
    user: Any  # the LiveUser the episodes see
    pending: TaskEntry | None
    stop_requested: bool
    reload_requested: bool
    reset_requested: bool
    status: str
    message: str
    task: TaskEntry | None
    task_info: dict | None
    task_seq: int
    result: dict | None
    robot: Episode | IdleRobot | None
    rejected: int
    last_input: tuple[tuple[float, ...], bool]
    log: deque[str]
    scene: SceneView
