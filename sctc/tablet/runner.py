"""The tablet's tasks run one after another: a start request picked up between cycles, the
task's episode built and stepped, its end reported, and EDAN idle (holding its pose) in
between.

:class:`TaskRunner` holds that part of :class:`~sctc.tablet.session.Tablet` (a mixin on its
state); :class:`IdleRobot` is EDAN between tasks.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from sctc.episode import Command, Episode, EpisodeError
from sctc.episode.override import BaseOverride
from sctc.episode.perception import pose_matrix
from sctc.episode.start import start_at_home
from sctc.tablet.state import TabletState
from sctc.tablet.tasks import TaskEntry
from sctc.tablet.words import phase_words, subject
from sctc.verify import check_file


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


class TaskRunner(TabletState):
    """The tablet's task lifecycle (a mixin of ``Tablet``, run by its control loop)."""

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


def _short(label: str, n: int = 34) -> str:
    """A guard short enough for the tablet: call arguments elided (``distance(…) < 20 cm``)."""
    if len(label) > n:
        label = re.sub(r"\(([^()]*)\)", "(…)", label)
    return label if len(label) <= n else label[: n - 1] + "…"


def _skill_path(entry: TaskEntry) -> Path:
    from sctc.paths import skills_dir

    p = Path(str(entry.spec.skill))
    return p if p.exists() else skills_dir() / p
