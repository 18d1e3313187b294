"""The tablet's state: the world and its tasks, the device the 3-D input drives, who controls,
and the robot (a running :class:`~sctc.episode.Episode`, or EDAN idle, holding its pose).

Threads: the control loop (:mod:`sctc.tablet.loop`) owns the robot and calls :meth:`Tablet.cycle`;
the server's event loop calls :meth:`Tablet.connect`, :meth:`Tablet.disconnect` and
:meth:`Tablet.handle`, which only set small fields under a lock. Nothing a client sends runs
in the control loop directly: a start request is queued and picked up between cycles.

:class:`Tablet` is the state and the world's tasks; its clients and input routing are
:class:`~sctc.tablet.router.Router`, its task lifecycle :class:`~sctc.tablet.runner.TaskRunner`,
its page snapshots :mod:`sctc.tablet.snapshot`.
"""

from __future__ import annotations

import math
import threading
from collections import deque
from pathlib import Path

from sctc.episode import Command, Episode
from sctc.objects.db import load_db
from sctc.objects.world import World, load_world, resolve_world_path
from sctc.tablet.router import DRIVE_SPEED as DRIVE_SPEED
from sctc.tablet.router import Router
from sctc.tablet.runner import IdleRobot as IdleRobot
from sctc.tablet.runner import TaskRunner
from sctc.tablet.snapshot import SceneView, snapshot
from sctc.tablet.tasks import TaskEntry, task_entries
from sctc.users.observation import Observation


class LiveUser:
    """The episode's user: the controlling tab, a simulated user, or a device, routed through
    the tablet's device switch (only the arm device reaches the skill)."""

    def __init__(self, tablet: Tablet) -> None:
        self.tablet = tablet

    def reset(self, seed: int, task: str, control: str) -> None:
        if self.tablet.sim_user is not None:
            self.tablet.sim_user.reset(seed, task, control)

    def act(self, obs: Observation | None) -> Command:
        return self.tablet.route(obs)


class Tablet(Router, TaskRunner):
    """Everything the page shows and everything it may change. ``user``: ``"page"`` (the
    controlling tab drives the arm), a simulated user profile or ``device:...``."""

    def __init__(
        self,
        world: str = "kitchen",
        user: str = "page",
        seed: int = 0,
        out_dir: str | Path | None = None,
    ) -> None:
        self.db = load_db()
        self.world_path = resolve_world_path(world)
        self.seed = seed
        self.out_dir = Path(out_dir) if out_dir else None
        self.lock = threading.Lock()
        self.world: World | None = None
        self.world_error = ""
        self.tasks: list[TaskEntry] = []
        self.tasks_version = 0
        self._mtime = -1.0
        self.device = "arm"
        self.selection = 0
        self.controller: str | None = None
        self.clients: set[str] = set()
        self.hold = False
        self._page_cmd = Command((0.0, 0.0, 0.0))
        self._page_time = -math.inf
        self._page_switch = False
        self._prev_switch = False
        self._prev_trigger = False
        self._prev_x1 = 0.0
        self.sim_user = None
        self.device_user = None
        if user != "page":
            from sctc.users import make_user

            u = make_user(user, seed)
            if user.startswith("device:"):
                self.device_user = u
            else:
                self.sim_user = u
        self.user_spec = user
        self.user = LiveUser(self)
        self.pending: TaskEntry | None = None
        self.stop_requested = False
        self.reload_requested = False
        self.reset_requested = False
        self.status = "idle"
        self.message = ""
        self.task: TaskEntry | None = None
        self.task_info: dict | None = None
        self.task_seq = 0
        self.result: dict | None = None
        self.robot: Episode | IdleRobot | None = None
        self.rejected = 0
        self.last_input: tuple[tuple[float, ...], bool] = ((0.0, 0.0, 0.0), False)
        self.log: deque[str] = deque(maxlen=8)
        self.scene = SceneView()  # the 3D view: geometry once per model, poses each time
        self.reload_world()

    # ------------------------------------------------------------------ world and tasks
    def reload_world(self) -> bool:
        """Re-read the world file if it changed; True when the task list was rebuilt."""
        try:
            mtime = self.world_path.stat().st_mtime
        except OSError:
            mtime = -2.0
        if mtime == self._mtime:
            return False
        self._mtime = mtime
        world, diags = load_world(str(self.world_path), self.db)
        errors = [d for d in diags if getattr(d, "severity", "") == "error"]
        if world is None or errors:
            self.world_error = "; ".join(str(getattr(d, "message", d)) for d in diags[:3])
            tasks: list[TaskEntry] = []
        else:
            self.world_error = ""
            tasks = task_entries(world, world.db or self.db)
        with self.lock:
            self.world = world if not errors else None
            self.tasks = tasks
            self.tasks_version += 1
            self.selection = min(self.selection, max(0, len(tasks) - 1))
            self.reload_requested = True
        return True

    def tasks_message(self) -> dict:
        return {
            "type": "tasks",
            "version": self.tasks_version,
            "world": str(self.world_path),
            "error": self.world_error,
            "tasks": [t.as_json() for t in self.tasks],
        }

    def snapshot(self) -> dict:
        """The live state (about 3 kB of JSON): :func:`sctc.tablet.snapshot.snapshot`."""
        return snapshot(self)

    @property
    def scene_json(self) -> bytes:
        """The 3D view's geometry (GET /api/scene), for the robot now."""
        return self.scene.json
