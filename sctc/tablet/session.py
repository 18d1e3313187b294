"""The tablet's state: the world and its tasks, the device the 3-D input drives, who controls,
and the robot (a running :class:`~sctc.episode.Episode`, or EDAN idle, holding its pose).

Threads: the control loop (:mod:`sctc.tablet.loop`) owns the robot and calls :meth:`Tablet.cycle`;
the server's event loop calls :meth:`Tablet.connect`, :meth:`Tablet.disconnect` and
:meth:`Tablet.handle`, which only set small fields under a lock. Nothing a client sends runs
in the control loop directly: a start request is queued and picked up between cycles.
"""

from __future__ import annotations

import math
import re
import threading
import time
from collections import deque
from pathlib import Path

import numpy as np

from sctc.episode import Command, Episode, EpisodeError
from sctc.episode.override import BaseOverride
from sctc.episode.perception import pose_matrix
from sctc.episode.start import start_at_home
from sctc.frontend import check_file
from sctc.objects.db import load_db
from sctc.objects.world import World, load_world, resolve_world_path
from sctc.tablet.protocol import DEVICES, Message
from sctc.tablet.snapshot import SceneView, snapshot
from sctc.tablet.tasks import TaskEntry, task_entries
from sctc.tablet.words import phase_words, subject
from sctc.users.observation import Observation

DRIVE_SPEED = 0.3  # [m/s] wheelchair forward speed at full x1 (drive mode)
DRIVE_YAW = 0.5  # [rad/s] yaw rate at full x2
INPUT_TIMEOUT_S = 0.5  # [s] a page input older than this counts as released
SELECT_EDGE = 0.5  # x1 beyond this moves the tablet selection by one


class IdleRobot:
    """EDAN with no task: the arm holds its pose; drive mode moves the chair."""

    def __init__(self, sim, stack, user, params=None) -> None:
        from sctc.ir import ControllerParams

        self.sim, self.stack, self.user = sim, stack, user
        self.dt = sim.dt
        self.k = 0
        self.H = stack.commanded_pose
        stack.hold_pose(self.H)
        # after a task: keep its last phase's settings (the hand keeps what it holds)
        self.params = params if params is not None else ControllerParams()
        self.drive: tuple[float, float] | None = None
        self.hold = False
        self.out = None
        self.channels: tuple[float, ...] = (0.0, 0.0, 0.0)
        self.cmd = Command((0.0, 0.0, 0.0))
        self._chair_prev = sim.state().H_chair
        self._base = BaseOverride()

    @property
    def time(self) -> float:
        return self.k * self.dt

    def reset_safety(self) -> None:
        """Clear the latched trip; the arm holds where it now is."""
        self.H = self.sim.tcp_pose()
        self.stack.hold_pose(self.H)
        self.stack.reset_safety()

    def step(self) -> bool:
        state = self.sim.state()
        if self.k % 10 == 0:
            self.cmd = self.user.act(None)
        if self.drive is not None:  # the arm rides on the chair
            self.H = state.H_chair @ np.linalg.inv(self._chair_prev) @ self.H
        self._chair_prev = state.H_chair
        out = self.stack.step(self.H, self.params, state, phase="idle")
        out = self._base.apply(
            out, self.stack, self.drive, True if self.drive is None else self.hold, self.dt
        )
        self.out = out
        self.sim.apply(out)
        self.sim.step()
        self.k += 1
        return True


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


class Tablet:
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

    # ------------------------------------------------------------------ clients
    def connect(self, client: str) -> None:
        with self.lock:
            self.clients.add(client)
            if self.controller is None:
                self.controller = client

    def disconnect(self, client: str) -> None:
        with self.lock:
            self.clients.discard(client)
            if self.controller == client:
                self.controller = None
                self.hold = True  # the robot holds its pose until a tab resumes
                self._page_cmd = Command((0.0, 0.0, 0.0))
                self._page_time = -math.inf
                self.log.append("the controlling tab left: holding")

    def handle(self, client: str, msg: Message) -> str | None:
        """Apply a validated message; returns a refusal reason, or None."""
        with self.lock:
            if msg.type == "control":
                if self.controller not in (None, client):
                    return "another tab controls the robot"
                self.controller = client
                return None
            if client != self.controller:
                return "this tab only watches; take control first"
            if msg.type == "input":
                self._page_cmd = Command(msg.channels, msg.trigger)
                self._page_time = time.monotonic()
            elif msg.type == "switch":
                self._page_switch = True
            elif msg.type == "device":
                self._set_device(msg.device)
            elif msg.type == "select":
                self._move_selection(msg.delta)
            elif msg.type == "choose":
                entry = next((t for t in self.tasks if t.id == msg.task), None)
                if entry is None:
                    return f"no task {msg.task[:80]!r} in this world"
                self.pending = entry
            elif msg.type == "stop":
                self.stop_requested = True
            elif msg.type == "reset":
                self.reset_requested = True
            elif msg.type == "resume":
                self.hold = False
                self.log.append("resumed")
        return None

    def _set_device(self, device: str) -> None:
        if device in DEVICES and device != self.device:
            self.device = device
            self.log.append(f"input drives the {device}")

    def _move_selection(self, delta: int) -> None:
        if self.tasks:
            self.selection = (self.selection + delta) % len(self.tasks)

    # ------------------------------------------------------------------ input routing
    def _raw(self, obs: Observation | None) -> Command:
        """The 3-D input this cycle, from the device, the simulated user or the page."""
        if self.device_user is not None:
            return self.device_user.act(obs)
        with self.lock:
            fresh = time.monotonic() - self._page_time < INPUT_TIMEOUT_S
            page = self._page_cmd if fresh else Command((0.0, 0.0, 0.0))
            switch, self._page_switch = self._page_switch, False
        if self.sim_user is not None and self.device == "arm" and obs is not None:
            c = self.sim_user.act(obs)
            return Command(c.channels, c.trigger, switch)
        return Command(page.channels, page.trigger, switch)

    def route(self, obs: Observation | None) -> Command:
        """Called by the robot at the user rate: head switch, drive and tablet modes; returns
        the command for the skill (zero unless the input drives the arm)."""
        raw = self._raw(obs)
        ch = tuple(raw.channels) + (0.0,) * (3 - len(raw.channels))
        self.last_input = (ch[:3], bool(raw.trigger))
        with self.lock:
            if raw.switch_mode and not self._prev_switch:
                self._set_device(DEVICES[(DEVICES.index(self.device) + 1) % len(DEVICES)])
            self._prev_switch = bool(raw.switch_mode)
            robot = self.robot
            trig_edge = raw.trigger and not self._prev_trigger
            self._prev_trigger = bool(raw.trigger)
            hold = self.hold
            if robot is not None:
                robot.hold = hold
                robot.drive = (
                    (DRIVE_SPEED * ch[0], DRIVE_YAW * ch[1])
                    if self.device == "wheelchair" and not hold
                    else None
                )
            if self.device == "tablet" and not hold:
                if abs(ch[0]) >= SELECT_EDGE > abs(self._prev_x1):
                    self._move_selection(-1 if ch[0] > 0 else 1)  # forward: up the list
                if trig_edge and self.tasks:
                    self.pending = self.tasks[self.selection]
            self._prev_x1 = ch[0]
            if self.device != "arm" or hold:
                n = len(raw.channels)
                return Command((0.0,) * n)
        return Command(raw.channels, raw.trigger)

    # ------------------------------------------------------------------ the robot
    def _placements(self) -> dict[str, np.ndarray]:
        w = self.world
        out = {i.name: pose_matrix(i.pose) for i in w.instances} if w else {}
        if w:
            out["wheelchair"] = pose_matrix(w.wheelchair)
        return out

    def _idle(self, sim=None, stack=None, params=None) -> None:
        if sim is None:
            if self.world is None or not self.world.scene:
                self.robot = None
                return
            from sctc.sim.build import scene_source

            sim, stack = start_at_home(scene_source(self.world), self._placements())
        self.robot = IdleRobot(sim, stack, self.user, params)

    def _start(self, entry: TaskEntry) -> None:
        self.status, self.message = "starting", f"starting {entry.skill}…"
        self.task, self.result = entry, None
        try:
            out = None
            if self.out_dir is not None:
                self.task_seq += 1
                out = self.out_dir / f"{self.task_seq:03d}_{entry.skill}"
            ep = Episode(
                entry.spec, self.user, "shared", self.seed, out, world=str(self.world_path)
            )
            info = self._task_info(entry, ep)
        except Exception as e:  # noqa: BLE001 - shown on the page; EDAN stays idle
            kind = "" if isinstance(e, EpisodeError) else f"{type(e).__name__}: "
            self.status, self.message = "error", f"{entry.skill} cannot start: {kind}{e}"
            self.task = None
            self.log.append(self.message)
            return
        self.task_info = info
        self.scene.new_task()
        self.robot = ep
        self.status, self.message = "running", ""
        self.log.append(f"started {entry.id}")

    def _task_info(self, entry: TaskEntry, ep: Episode) -> dict:
        from sctc.viz.graph import Edge, Graph, Node, build_graph
        from sctc.viz.render import GraphvizMissing, dot_to_svg, to_dot, to_svg_builtin

        classes = {r: ep.world_file.instance(i).cls for r, i in entry.binding}
        db = ep.world_file.db or self.db
        res = check_file(_skill_path(entry), db, instance_classes=classes, run_lint=False)
        phases, svg = [], ""
        if res.skill is not None:
            what = subject(res.skill, dict(entry.binding))
            phases = [
                {"name": p.name, "terminal": p.terminal or "", "mapping": phase_words(p, what)}
                for p in res.skill.phases
            ]
            g = build_graph(res.skill)  # names only, short guards, top to bottom: tablet-sized
            nodes = tuple(Node(n.name, n.kind, (), ()) for n in g.nodes)
            edges = tuple(Edge(e.source, e.target, _short(e.label)) for e in g.edges)
            g = Graph(g.skill, nodes, edges)
            try:
                svg = dot_to_svg(to_dot(g).replace("rankdir=LR", "rankdir=TB"))
            except GraphvizMissing:
                svg = to_svg_builtin(g)
            if "<svg" in svg:
                svg = svg[svg.index("<svg") :]
        return {
            "type": "task",
            "id": entry.id,
            "skill": entry.skill,
            "phases": phases,
            "svg": svg,
            "channels": list(ep.skill.channels),
        }

    def _end(self, ep: Episode) -> None:
        res = ep.finish()
        self.result = {
            k: res.metrics.get(k)
            for k in ("success", "reason", "completion_time_s", "liquid_in_target_fraction")
        }
        self.status = "success" if res.success else "failed"
        self.message = f"{ep.task.name}: {res.reason} after {res.metrics['sim_time_s']:.1f} s"
        self.log.append(self.message)
        self._idle(ep.sim, ep.stack, ep.params)

    def prepare(self) -> None:
        """Between cycles: pick up a start, stop or world reload request."""
        with self.lock:
            entry, self.pending = self.pending, None
            stop, self.stop_requested = self.stop_requested, False
            reload, self.reload_requested = self.reload_requested, False
            reset, self.reset_requested = self.reset_requested, False
        if reset and isinstance(self.robot, IdleRobot) and self.robot.stack.safety.tripped:
            self.robot.reset_safety()
            self.log.append("safety reset")
        if stop and isinstance(self.robot, Episode):
            self.robot.stop("stopped")
            self._end(self.robot)
        if entry is not None:
            if isinstance(self.robot, Episode):
                self.robot.stop("stopped")
                self._end(self.robot)
            self._start(entry)
        elif reload and not isinstance(self.robot, Episode):
            self._idle()

    def cycle(self) -> None:
        """One 1 ms control cycle of whatever runs."""
        self.advance(1)

    def advance(self, n: int) -> int:
        """Up to ``n`` control cycles of whatever runs (an episode runs the compiled cycle
        between its 100 Hz ticks); the number of cycles done."""
        r = self.robot
        if r is None:
            return 0
        if not isinstance(r, Episode):
            r.step()
            return 1
        k0 = r.k
        alive = r.advance(n)
        if not alive:
            self._end(r)
        return max(1, r.k - k0)

    # ------------------------------------------------------------------ what the page shows
    def snapshot(self) -> dict:
        """The live state (about 3 kB of JSON): :func:`sctc.tablet.snapshot.snapshot`."""
        return snapshot(self)

    @property
    def scene_json(self) -> bytes:
        """The 3D view's geometry (GET /api/scene), for the robot now."""
        return self.scene.json


def _short(label: str, n: int = 34) -> str:
    """A guard short enough for the tablet: call arguments elided (``distance(…) < 20 cm``)."""
    if len(label) > n:
        label = re.sub(r"\(([^()]*)\)", "(…)", label)
    return label if len(label) <= n else label[: n - 1] + "…"


def _skill_path(entry: TaskEntry) -> Path:
    from sctc.paths import skills_dir

    p = Path(str(entry.spec.skill))
    return p if p.exists() else skills_dir() / p
