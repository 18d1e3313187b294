"""A steppable episode: a user, a skill (or manual control), the controller stack and MuJoCo.

Each 1 ms cycle (:meth:`Episode.step`): the user's command (at ``user_rate_hz``, held in
between) -> runtime step (shared) or manual mapping -> ``ControllerStack.step`` -> simulation
step. Perception (object poses, grasp state) updates at ``perception_rate_hz``; the log is
written at 100 Hz. ``run_episode`` loops over it; the tablet steps it from its own thread.
"""

from __future__ import annotations

import copy
import dataclasses
import logging
import math
import time as _time
from pathlib import Path
from typing import NamedTuple

import numpy as np

from sctc import artifact
from sctc.analyze import units as U
from sctc.codegen import compile_skill
from sctc.codegen.compile import CompiledSkill
from sctc.control.parking import Parking
from sctc.control.stack import _HAND_IDX
from sctc.control.whole_body import BaseCommand
from sctc.diagnostics import has_errors, read_sources, render_text, sort_key
from sctc.episode.config import EpisodeConfig, episode_config
from sctc.episode.grasp_sense import GraspSense
from sctc.episode.manual import MODES, ManualControl, from_skill
from sctc.episode.mapping import phase_mapping
from sctc.episode.observation import Command, Observation, User
from sctc.episode.outcomes import seen_outcomes
from sctc.episode.params import controller_params
from sctc.episode.perception import InHand, Perception, pose_errors, pose_matrix
from sctc.episode.record import Recorder
from sctc.episode.start import POWER_GRASP, start_at_home, start_before, start_in_hand
from sctc.episode.tasks import TaskSpec, default_tasks
from sctc.episode.vary import Offset, draw
from sctc.episode.vary import apply as apply_offsets
from sctc.errors import SctcError
from sctc.frontend import check_file
from sctc.ir import ControllerParams, HandCommand
from sctc.native.build import NativeUnavailable
from sctc.native.cycle import native_cycle
from sctc.native.skill import (
    ALL_DONE,
    CONTROL,
    NOT_BEGUN,
    S_VIOLMAX,
    WARNING,
    NativeRuntime,
)
from sctc.objects.db import ObjectDB, load_db
from sctc.objects.world import World as WorldFile
from sctc.objects.world import load_world
from sctc.paths import skills_dir
from sctc.runtime import MeasuredState, RuntimeConfig, UserInput, World, bind
from sctc.sim import SimulationWarning, is_held
from sctc.sim.build import scene_source
from sctc.sim.limits import SINGULAR, JointLimitWatch, SingularityWatch
from sctc.sim.user import KeepOut

_LOG = logging.getLogger("sctc.episode")
CONTROLS = ("shared", "manual")
DRIVE_ACCEL = (0.6, 1.5)  # [m/s^2], [rad/s^2]: a directly driven chair ramps at most this fast


class BaseOverride:
    """The chair driven from outside the skill: ``drive`` (forward [m/s], yaw rate [rad/s]),
    or stopped while ``hold``; ramped within :data:`DRIVE_ACCEL` from whatever the
    whole-body law was doing, and zero on a safety trip.

    Its state is one array, which the compiled cycle ramps in place (``cycle.cpp``):
    [active, now forward, now yaw rate, kept (a drive or a hold), want forward, want yaw
    rate, applied (the last cycle's base command was this one's)].
    """

    def __init__(self) -> None:
        self.state = np.zeros(7)

    @property
    def active(self) -> bool:
        return bool(self.state[0] != 0.0)

    @property
    def now(self) -> tuple[float, float]:
        return float(self.state[1]), float(self.state[2])

    def apply(self, out, stack, drive, hold: bool, dt: float):
        s = self.state
        keep = drive is not None or hold
        want = drive if (drive is not None and not hold) else (0.0, 0.0)
        s[3] = 1.0 if keep else 0.0
        s[4], s[5] = want
        if not keep and s[0] == 0.0:
            s[6] = 0.0
            return out
        if s[0] == 0.0:
            s[1], s[2] = out.base.forward, out.base.yaw_rate
            s[0] = 1.0
        v0, w0 = float(s[1]), float(s[2])
        now = (
            v0 + max(-DRIVE_ACCEL[0] * dt, min(DRIVE_ACCEL[0] * dt, want[0] - v0)),
            w0 + max(-DRIVE_ACCEL[1] * dt, min(DRIVE_ACCEL[1] * dt, want[1] - w0)),
        )
        if out.tripped:
            now = (0.0, 0.0)
        s[1], s[2] = now
        if not keep and now == (0.0, 0.0):
            s[0] = 0.0  # back to the whole-body law
        s[6] = 1.0
        stack.drive_base(*now)
        return out._replace(base=BaseCommand(*now))


class EpisodeResult(NamedTuple):
    success: bool
    metrics: dict
    log_path: Path | None  # log.npz (None without out_dir)
    out_dir: Path | None
    reason: str  # "success", "timeout", "abort", "safety", "simulation", "stopped", ...
    video_path: Path | None = None


class EpisodeError(SctcError, ValueError):
    """The task cannot run (skill does not compile, world does not fit); says what to fix."""


def resolve_task(task: TaskSpec | str) -> TaskSpec:
    if isinstance(task, TaskSpec):
        return task
    tasks = default_tasks()
    if task not in tasks:
        raise EpisodeError(_missing_task(task, sorted(tasks)))
    return tasks[task]


def _missing_task(name: str, known: list[str]) -> str:
    """Why task ``name`` is not there: its file does not load (its diagnostics), or it is
    unknown."""
    from sctc.episode.tasks import broken_tasks

    diags = broken_tasks().get(name)
    if diags:
        text = render_text(sorted(diags, key=sort_key), read_sources(diags)).rstrip()
        return f"task `{name}` does not load:\n{text}"
    return f"unknown task {name!r}: use one of {known}"


def load_skill(task: TaskSpec, world: WorldFile, db: ObjectDB) -> CompiledSkill:
    """The task's skill, compiled (a ``CompiledSkill`` is used as is)."""
    if isinstance(task.skill, CompiledSkill):
        return task.skill
    path = Path(task.skill)
    if not path.is_absolute() and not path.exists():
        path = skills_dir() / path
    if path.suffix == ".sctc" or path.is_dir():
        return artifact.load(path)
    classes = {r: world.instance(i).cls for r, i in task.binding}
    res = check_file(path, db, instance_classes=classes)
    if res.skill is None:
        text = render_text(sorted(res.diagnostics, key=sort_key), res.sources).rstrip()
        raise EpisodeError(f"skill {path} does not compile for this world:\n{text}")
    return compile_skill(res.skill)


def _checked(cmd: Command) -> tuple[tuple[float, ...], bool, str]:
    """A user's command as the episode uses it: channels clipped to [-1, 1] and a 0/1
    trigger, or, if any channel or the trigger is not a finite number (NaN, inf, garbage),
    zero channels and no press, with the reason."""
    try:
        vals = [float(c) for c in cmd.channels]
        trig = float(cmd.trigger)
    except (TypeError, ValueError):
        return (0.0,) * len(tuple(cmd.channels or ())), False, f"unreadable command {cmd!r}"
    if not all(math.isfinite(v) for v in vals) or trig not in (0.0, 1.0):
        return (0.0,) * len(vals), False, f"non-finite input: channels {vals}, trigger {trig}"
    return tuple(min(1.0, max(-1.0, v)) for v in vals), trig == 1.0, ""


def _bind_native(skill, world, H_start, cfg):
    """The skill bound with its compiled functions and native QPs, or (no compiler, say)
    interpreted, with the reason logged."""
    try:
        return bind(skill, world, H_start, cfg, native=True)
    except NativeUnavailable as exc:
        _LOG.warning("%s: the skill's functions run interpreted", exc)
        return bind(skill, world, H_start, cfg)


def _native_runtime(rt, sim, stack):
    nc = native_cycle(sim, stack)
    if nc is None:
        return None
    try:
        return NativeRuntime(rt, nc)
    except NativeUnavailable as exc:
        _LOG.warning("%s: the runtime's cycle runs in Python", exc)
        return None


class StartPlan(NamedTuple):
    """How an episode starts: ``kind`` (home, before, in_hand), the ``instance`` the hand is
    before or holds, ``back`` [m], the arm posture ``arm_q`` [rad] (None: home), and the
    roles held from the start."""

    kind: str
    instance: str | None
    back: float
    arm_q: tuple[float, ...] | None
    held: tuple[str, ...]


def start_plan(task: TaskSpec, world: WorldFile) -> StartPlan:
    """The task's own start, or, when it sets none, the world's ``start``."""
    binding = dict(task.binding)
    ws = world.start
    if not task.start_explicit and ws is not None:
        role_of = {i: r for r, i in task.binding}
        if ws.kind == "in_hand":
            role = role_of.get(ws.instance or "")
            if role is None:
                raise EpisodeError(
                    f"the world starts with `{ws.instance}` in the hand, which the skill does "
                    f"not use (its roles: {', '.join(binding)}); bind it, or start otherwise"
                )
            return StartPlan("in_hand", ws.instance, ws.back, None, (role,))
        if ws.kind == "before":
            return StartPlan("before", ws.instance, ws.back, None, ())
        return StartPlan("home", None, ws.back, ws.arm_q, ())
    if task.start == "in_hand":
        held = tuple(task.in_hand)
        return StartPlan("in_hand", binding[held[0]], task.start_back, None, held)
    if task.start == "before":
        role = task.start_role or task.binding[0][0]
        return StartPlan("before", binding[role], task.start_back, None, ())
    return StartPlan("home", None, task.start_back, task.arm_q, ())


def _placements(world: WorldFile) -> dict[str, np.ndarray]:
    out = {i.name: pose_matrix(i.pose) for i in world.instances}
    out["wheelchair"] = pose_matrix(world.wheelchair)
    return out


class Episode:
    """One task run, one 1 ms cycle per :meth:`step`; :meth:`finish` gives the result.

    Arguments as for :func:`sctc.episode.run_episode`. Two live overrides, for the tablet:
    ``drive`` = (forward [m/s], yaw rate [rad/s]) drives the wheelchair directly (the skill's
    target moves with the chair, the user's channels are not applied); ``hold`` = True
    freezes the skill (no FSM step, the target kept) and stops the base.
    """

    def __init__(
        self,
        task: TaskSpec | str,
        user: User,
        control: str = "shared",
        seed: int = 0,
        out_dir: str | Path | None = None,
        config: EpisodeConfig | None = None,
        **options,
    ) -> None:
        """``config`` (:class:`~sctc.episode.config.EpisodeConfig`) says how the episode
        runs; ``options`` are its fields, overriding it (``max_time_s=5.0``)."""
        cfg = self.config = episode_config(config, **options)
        max_time_s, video, progress = cfg.max_time_s, cfg.video, cfg.progress
        world, pose_error, manual = cfg.world, cfg.pose_error, cfg.manual
        user_rate_hz, perception_rate_hz = cfg.user_rate_hz, cfg.perception_rate_hz
        settle_s, hook, vary_seed, native = cfg.settle_s, cfg.hook, cfg.vary_seed, cfg.native
        in_hand_rate_hz, rerun = cfg.in_hand_rate_hz, cfg.rerun
        task = resolve_task(task)
        if control not in CONTROLS:
            raise EpisodeError(f"control must be one of {CONTROLS}, got {control!r}")
        self.task, self.user, self.control, self.seed = task, user, control, seed
        self.out_dir = Path(out_dir) if out_dir is not None else None
        self.progress_cb, self.hook, self.settle_s = progress, hook, settle_s
        self.pose_error = pose_error
        wfile, diags = load_world(world or task.world, load_db())
        if wfile is None or has_errors(diags):
            raise EpisodeError(
                f"world {world or task.world!r} does not load:\n"
                + render_text(sorted(diags, key=sort_key), read_sources(diags)).rstrip()
            )
        db = wfile.db or load_db()  # with the instances' own classes (their ``params``)
        missing = [i for _, i in task.binding if i not in {x.name for x in wfile.instances}]
        if missing:
            raise EpisodeError(f"world {wfile.path} has no instances {missing}; add them")
        self.world_file = wfile
        skill = load_skill(task, wfile, db)
        self.skill = skill
        classes = {r: wfile.instance(i).cls for r, i in task.binding}
        # each role's known mass [kg]: the safety force is net of a held object's weight
        self._masses = {
            r: m.value
            for r, c in classes.items()
            if db.has(c) and (m := db.properties(c).get("mass")) is not None and m.dim == U.MASS
        }
        self._held_mass = 0.0
        self._held_seen: dict[str, bool] = {}  # role -> held, as the user sees the hand
        placements = _placements(wfile)
        self.offsets: tuple[Offset, ...] = ()
        if vary_seed is not None:  # the task's placement ranges, drawn from the seed
            self.offsets = draw(task.vary, vary_seed)
            placements = apply_offsets(placements, self.offsets)
        scene = scene_source(wfile)
        plan = start_plan(task, wfile)
        # how the hand holds an object in hand at the start: its class's `hold:` preset
        holding = POWER_GRASP
        if plan.kind == "in_hand":
            cls = wfile.instance(plan.instance).cls
            holding = dataclasses.replace(POWER_GRASP, configuration=db.hold(cls))
            sim, stack = start_in_hand(scene, placements, plan.instance, hand=holding)
        elif plan.kind == "before":
            sim, stack = start_before(scene, placements, plan.instance, plan.back)
        else:
            sim, stack = start_at_home(scene, placements, plan.arm_q)
        self.sim, self.stack = sim, stack
        # the person in the chair: keep-out volumes and the speed bound near the face
        self.keep_out = KeepOut(sim.model) if sim.scene.user is not None else None
        self._near_face = False
        self._limits = JointLimitWatch(sim.model)
        self._singular = SingularityWatch(sim.model, sim.index.tcp_site, sim._arm_dof)
        stack.bound_speed(None)
        self._n_safety0 = len(stack.safety.events)
        stack.reset_safety()
        self.crit = copy.deepcopy(task.criterion)
        self.crit.bind(sim)
        self.roles = tuple(r for r, _ in task.binding)
        errs = (
            pose_errors(self.roles, pose_error[0], pose_error[1], seed) if any(pose_error) else None
        )
        self.percept = Perception(db, dict(task.binding), classes, dict(task.tracked), errs)
        self.held = plan.held
        # what the robot senses of its grasp: the hand's joints, and an in-hand estimate
        self.in_hand = InHand(self.roles, pose_error[0], pose_error[1], seed, in_hand_rate_hz)
        self.grasp_sense = GraspSense(held=plan.held[0] if plan.held else None)
        self.inst_of = dict(task.binding)
        self.timeout = float(max_time_s if max_time_s is not None else task.timeout_s)
        self.dt = dt = sim.dt
        user.reset(seed, task.name, control)

        self.frames = sim.frames()
        H_start = stack.commanded_pose
        self.manual_ctl: ManualControl | None = None
        self.rt = None
        self._params_cache: dict[int, ControllerParams] = {}
        self._nrt = None  # the compiled cycle (sctc.native.skill), where it can be built
        # the compiled control cycle for cycles the runtime runs in Python (manual control)
        self._nc = native_cycle(sim, stack) if native and control != "shared" else None
        self._stale = False  # the compiled cycle ran since its output was last read
        if control == "shared":
            world0 = World(
                objects=self.percept.objects(self.frames),
                grasps=self._grasps_now(self.frames),
                wheelchair=sim.state().H_chair,
                grasped=dict.fromkeys(self.held, True),
            )
            self.rt = _bind_native(skill, world0, H_start, RuntimeConfig(dt=dt))
            if native and self.rt.native is not None:
                self._nrt = _native_runtime(self.rt, sim, stack)
            self.phase_names = tuple(p.name for p in skill.phases)
            # phases whose `auto drive` parks the chair (they run in Python, cycle by cycle)
            self._drives = tuple(p.drive_timeout for p in skill.phases)
        else:
            self._drives = ()
            cfg = manual or from_skill(skill, task.safety_force)
            self.manual_ctl = ManualControl(H_start, cfg, closed=bool(self.held))
            self.phase_names = tuple(f"manual:{m}" for m in MODES)
        self.rec = Recorder(self.phase_names)
        self.n_channels = len(skill.channels) if control == "shared" else 3
        self.cmd = Command((0.0,) * self.n_channels, False)
        self.channels: tuple[float, ...] = self.cmd.channels
        self._ch, self._trigger, self._rejected = self.cmd.channels, False, ""
        self._user_every = max(1, int(round(1.0 / (user_rate_hz * dt))))
        self._perc_every = max(1, int(round(1.0 / (perception_rate_hz * dt))))
        self._log_every = max(1, int(round(0.01 / dt)))
        self._prog_every = max(1, int(round(0.5 / dt)))
        self.phase_time: dict[str, float] = {}
        self.effort = 0.0
        self.max_viol = 0.0
        self.trips = 0
        self.reason = "timeout"
        self.success_at: float | None = None
        self._settle_until: float | None = None
        self.terminal: str | None = None
        # the hand as the start left it: holding the object of an in-hand start
        self._hand_kept = (
            dataclasses.replace(holding, grasp=plan.held[0]) if plan.held else HandCommand()
        )
        self._kept_cache: dict = {}
        self._t0_sim = sim.time
        stack.safety.epoch = sim.time  # trips are timed in the episode's clock, as its log
        self._wall0 = _time.perf_counter()
        self._measured = MeasuredState()
        self.wrench = np.zeros(6)
        self.H_tar = H_start.copy()
        self.out = None
        self.liquid: dict[str, float] | None = None
        self.objects_seen: dict[str, np.ndarray] = self.percept.objects(self.frames)
        self.phase = self.phase_names[0] if control != "shared" else self.rt.phase
        self.phase_index = 0 if control != "shared" else self.rt.phase_index
        self.params: ControllerParams | None = None
        self.renderer = None
        if video and (self.out_dir is not None or not isinstance(video, bool)):
            from sctc.episode.video import VideoWriter

            at = None if isinstance(video, bool) else Path(video)
            self.renderer = VideoWriter(sim, self.out_dir or at.parent, path=at)
        self.rerun = None  # the rerun recording (sctc.episode.rerun_log)
        if rerun is not None:
            from sctc.episode.rerun_log import RerunRecorder

            self.rerun = RerunRecorder(sim, rerun, skill if control == "shared" else None)
        self.steps = int(math.ceil(self.timeout / dt))
        self.k = 0
        self.finished = False
        self.drive: tuple[float, float] | None = None
        self.hold = False
        self._parking: Parking | None = None  # the chair parks itself (`auto drive`)
        self._base = BaseOverride()
        self._H_chair_prev = sim.state().H_chair
        self._H_chair_last = self._H_chair_prev  # manual control: the chair the target rode
        # manual control's cycles between the user's commands, compiled (sctc_manual_run)
        self._manual_native = False
        mc = self.manual_ctl
        if self._nc is not None and mc is not None and mc.law_library is not None:
            try:
                self._nc.bind_override(self._base.state, DRIVE_ACCEL)
                self._nc.override = self._override
                self._nc.bind_manual(mc.law, mc.law_library)
                self._manual_native = True
            except NativeUnavailable as exc:
                _LOG.warning("%s: manual control runs its cycles in Python", exc)

    # ------------------------------------------------------------------ helpers
    def _grasps_now(self, fr: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        return {r: np.linalg.inv(fr["ee.tcp"]) @ fr[f"{self.inst_of[r]}.origin"] for r in self.held}

    @property
    def time(self) -> float:
        """[s] since the episode started."""
        return self.k * self.dt

    def stop(self, reason: str) -> None:
        """End the episode now (the next :meth:`step` returns False)."""
        if not self.finished:
            self.reason = reason
            self.finished = True

    def observation(self, state) -> Observation:
        if self.control == "shared":
            mapping, H_obs = phase_mapping(self.rt), self.rt.target_pose
        else:
            mapping = self.manual_ctl.mapping(state.H_chair)
            H_obs = self.manual_ctl.H.copy()
        exits = self.rt.skill.phases[self.rt.phase_index].exits if self.rt is not None else ()
        return Observation(
            self.time,
            self.phase,
            self.phase_names,
            self.terminal,
            self.frames,
            self.liquid,
            H_obs,
            mapping,
            bool(self.out is not None and self.out.tripped),
            self.task.name,
            self.control,
            exits,
            self.inst_of,
            seen_outcomes(self.crit, self.sim, self.liquid, self.frames),
            self._held_seen,
            self._hand_closed(),
            self.skill if self.control == "manual" else None,
        )

    def _hand_closed(self) -> bool:
        """Whether the fingers are closed, as the user sees the hand."""
        if self.manual_ctl is not None:
            return self.manual_ctl.closed
        p = self.params
        return bool(p is not None and p.hand.configuration not in ("open", "ready", "keep"))

    # ------------------------------------------------------------------ the cycle
    def step(self) -> bool:
        """One control cycle; False once the episode has ended (see ``reason``)."""
        if self.finished:
            return False
        if self.k >= self.steps:
            self.finished = True
            return False
        try:
            self._cycle()
        except SimulationWarning as exc:
            self._warned(exc)
        if not self.finished:
            self.k += 1
        return not self.finished

    def advance(self, max_cycles: int = 10) -> bool:
        """Up to ``max_cycles`` cycles: the next one as :meth:`step`, then, where the compiled
        cycle can run them, the cycles up to the next one in which Python has work (the
        user's command, perception, the log). False once the episode has ended."""
        if not self.step():
            return False
        n = self._chunk(max_cycles - 1)
        if n > 0 and self._native_ok():
            try:
                self._native_chunk(n)
            except SimulationWarning as exc:
                self._warned(exc)
            self._sync()
        elif n > 0 and self._manual_ok():
            try:
                self._manual_chunk(n)
            except SimulationWarning as exc:
                self._warned(exc)
        return not self.finished

    def _warned(self, exc: SimulationWarning) -> None:
        self.reason = "simulation"
        self.rec.event(self.time, "simulation_warning", "", str(exc))
        self.finished = True

    # ------------------------------------------------------------------ the compiled cycle
    def _tick(self, k: int) -> bool:
        """Python has work at cycle ``k``: the user's command, perception, the log, the
        progress report."""
        return (
            k % self._user_every == 0
            or k % self._perc_every == 0
            or k % self._log_every == 0
            or (self.progress_cb is not None and k % self._prog_every == 0)
        )

    def _chunk(self, n: int) -> int:
        """How many of the next ``n`` cycles may run compiled: none that is a tick, past the
        settling time or past the timeout, nor past the liquid's next exchange point."""
        k0 = self.k
        n = min(n, self.steps - k0)
        m = 0
        while m < n and not self._tick(k0 + m):
            if self._settle_until is not None and (k0 + m) * self.dt >= self._settle_until:
                break
            m += 1
        return m

    def _park(self, state, t: float) -> None:
        """The current phase's ``auto drive``: this cycle's chair command towards its goal,
        which the runtime learns it has reached (``auto done``)."""
        rt = self.rt
        timeout = self._drives[rt.phase_index] if self._drives else None
        if timeout is None:  # the phase that drove the chair has ended
            self._parking, self.drive = None, None
            return
        goal = rt.drive_goal()
        if self._parking is None:
            self._parking = Parking()
            gx, gy = goal[0, 3], goal[1, 3]
            self.rec.event(t, "drive", rt.phase, f"parking at ({gx:.3f}, {gy:.3f}) m")
        if rt.t_phase > timeout:
            if self.drive != (0.0, 0.0):
                self.rec.event(t, "drive", rt.phase, f"not parked within {timeout:g} s: stopped")
            self.drive = (0.0, 0.0)
            return
        cmd = self._parking.compute_command(state.H_chair, goal)
        self.drive = (cmd.forward, cmd.yaw_rate)
        if cmd.arrived and not rt._drive_done:
            self.rec.event(t, "drive", rt.phase, "parked")
        rt.drive_arrived(cmd.arrived)

    def _native_ok(self) -> bool:
        return (
            self._nrt is not None
            and not self.finished
            and self.drive is None
            and not self.hold
            and not self._base.active
            and self.renderer is None
            and self.rerun is None
            and self.params is not None
            and self._nrt.ready(self.params)
        )

    # ------------------------------------------------------------------ manual, compiled
    def _manual_ok(self) -> bool:
        return (
            self._manual_native
            and not self.finished
            and not self.hold
            and self.renderer is None
            and self.rerun is None
            and self.params is not None
            and self.params is self.manual_ctl.params()
            and self._nc.ready(self.params)
        )

    def _manual_chunk(self, n: int) -> None:
        """Cycles ``k .. k+n-1`` (none of them a tick) of manual control in C++: the
        target's ride and motion, the chair's drive, the control cycle. A cycle the C++
        hands back is finished (or run) here, and the chunk goes on while it can."""
        nc, mc, liquid = self._nc, self.manual_ctl, self.sim.liquid
        e = math.sqrt(sum(c * c for c in self.channels)) * self.dt
        phase = self.phase
        while n > 0 and not self.finished:
            m = n
            if liquid is not None:  # up to the liquid's next sample of the containers
                m = min(n, 1 if liquid._parked else liquid.sub - liquid.k % liquid.sub)
            x1 = min(1.0, max(-1.0, float(mc.law.args[3][0])))
            flips = (x1 > 0.5 and not mc.closed) or (x1 < -0.5 and mc.closed)
            rc, done = nc.manual_run(
                m,
                self.k,
                mc.dead_until,
                mc.mode == "fingers" and flips,
                mc.mode == "wheelchair",
                self.params,
            )
            if done:
                pt = self.phase_time.get(phase, 0.0)
                for _ in range(done):
                    self.effort += e
                    pt += self.dt
                self.phase_time[phase] = pt
                if liquid is not None:
                    for _ in range(done):
                        liquid.after_step()
                self.k += done
                n -= done
                self._manual_sync()
            if rc == 0:
                if liquid is not None:
                    self.sim.check_warnings()
                continue
            if rc == 2:  # the warning is the last completed cycle's, as in step()
                self.k -= 1
                self.sim.check_warnings()
                self.k += 1
                if not self._manual_ok():
                    return
                continue
            if rc == 3:  # a live cycle would open or close the hand: Python's
                self._manual_sync()
                self.step()
            else:  # rc == 1: the law ran, the safety monitor decides
                self._manual_sync()
                state = self.sim.state()
                self._H_chair_prev = state.H_chair
                out = nc.decide(self.params, phase)
                self.effort += e
                self._control(self.params, state, self._ch, self._trigger, self.cmd, out)
                if not self.finished:
                    self.k += 1
            n -= 1
            if not self._manual_ok():
                return

    def _override(self, out):
        """``BaseOverride.apply`` for a cycle the compiled cycle hands back to Python."""
        return self._base.apply(out, self.stack, self.drive, self.hold, self.dt)

    def _manual_sync(self) -> None:
        """The compiled manual cycles' state as the Python cycle would have left it."""
        nc, mc, b = self._nc, self.manual_ctl, self._base.state
        base = mc.law.res[1]
        mc.base = (float(base[0]), float(base[1]))
        self.drive = mc.base if b[3] != 0.0 else None
        H_chair = mc.law.args[1].copy()
        self._H_chair_last = self._H_chair_prev = H_chair
        self.H_tar = mc.H
        out = self.out = nc.output()  # its base: the override's, where it drove the chair
        self.wrench = out.wrench

    def _native_chunk(self, n: int) -> None:
        """Cycles ``k .. k+n-1`` (none of them a tick) in C++; a cycle handed back to Python
        is finished here, and the chunk goes on while the compiled cycle can run."""
        nrt, liquid = self._nrt, self.sim.liquid
        e = math.sqrt(sum(c * c for c in self.channels)) * self.dt
        while n > 0 and not self.finished:
            params = self.params
            m = n
            if liquid is not None:  # up to the liquid's next sample of the containers
                m = min(n, 1 if liquid._parked else liquid.sub - liquid.k % liquid.sub)
            res = nrt.run(m, False, params)
            self._native_done(res.done, e)
            self.k += res.done
            n -= res.done
            if res.code == ALL_DONE:
                continue
            if res.code == WARNING:
                self.k -= 1  # the warning is the last completed cycle's, as in step()
                self.sim.check_warnings()
                self.k += 1
                if not self._native_ok():
                    return
                continue
            self.effort += e
            self._sync()
            self._finish_cycle(res.code)
            if self.finished:
                return
            self.k += 1
            n -= 1
            if not self._native_ok():
                return

    def _native_done(self, done: int, effort: float) -> None:
        """Book ``done`` cycles the compiled cycle completed (of the phase ``self.phase``)."""
        if not done:
            return
        sim, nrt = self.sim, self._nrt
        self.max_viol = max(self.max_viol, float(nrt.S[S_VIOLMAX]))
        pt = self.phase_time.get(self.phase, 0.0)
        for _ in range(done):
            self.effort += effort
            pt += self.dt
        self.phase_time[self.phase] = pt
        if sim.liquid is not None:
            for _ in range(done):
                sim.liquid.after_step()
            sim.check_warnings()
        self._stale = True

    def _sync(self) -> None:
        """The last compiled cycle's output, wrench, target and chair pose, as the Python
        cycle would have left them."""
        if not self._stale:
            return
        self._stale = False
        nc = self._nrt.nc
        self.out = nc.output()
        self.wrench = self.out.wrench
        self.H_tar = self.rt.target_pose
        self._H_chair_prev = nc.stack._law.args[11].copy()

    def _finish_cycle(self, code: int) -> None:
        """Cycle ``k``, handed back by the compiled cycle at ``code``, finished in Python."""
        rt, t, sim = self.rt, self.time, self.sim
        state = sim.state()
        self._H_chair_prev = state.H_chair
        if code == CONTROL:  # the target is accepted; the safety monitor decides
            self.max_viol = max(self.max_viol, float(self._nrt.S[S_VIOLMAX]))
            self.H_tar = rt.target_pose
            params = self.params
            out = self._nrt.nc.decide(params, self.phase)
        else:
            if code == NOT_BEGUN:
                r = rt.step(UserInput(self._ch, self._trigger), MeasuredState(wrench=self.wrench))
            else:
                r = self._nrt.resume(code)
            params = self._runtime_result(r, t)
            if params is None:
                return
            out = None
        self._control(params, state, self._ch, self._trigger, self.cmd, out)

    # ------------------------------------------------------------------ the cycle
    def _cycle(self) -> None:
        k, t, sim, rec = self.k, self.time, self.sim, self.rec
        crit, task = self.crit, self.task
        if k % self._perc_every == 0:
            self.frames = sim.frames()
            self._held_seen = {r: is_held(sim.model, sim.data, self.inst_of[r]) for r in self.roles}
            if crit is not None and task.liquid:
                self.liquid = crit.measure(sim)  # type: ignore[attr-defined]
        state = sim.state()
        if k % self._user_every == 0:
            if self.control == "shared":
                self.phase = self.rt.phase
            else:
                self.phase = f"manual:{self.manual_ctl.mode}"
            self.cmd = self.user.act(self.observation(state))
            if getattr(self.user, "gave_up", False):
                rec.event(t, "gave_up", self.phase, "the user stopped trying")
                self.stop("gave_up")
                return
            self._ch, self._trigger, bad = _checked(self.cmd)
            if bad != self._rejected:
                if bad:  # a non-finite channel or trigger: hold, never a press or a lurch
                    rec.event(t, "input_rejected", self.phase, bad)
                self._rejected = bad
        cmd = self.cmd
        ch, trigger = self._ch, self._trigger
        if self._parking is not None or (self._drives and self._drives[self.rt.phase_index]):
            self._park(state, t)
        if (self.drive is not None and self.control == "shared") or self.hold:
            ch, trigger = (0.0,) * len(ch), False
        self.channels = ch
        self.effort += math.sqrt(sum(c * c for c in ch)) * self.dt
        if self.drive is not None and self.rt is not None:
            # the arm rides on the chair: carry the skill's target along with it
            dH = state.H_chair @ np.linalg.inv(self._H_chair_prev)
            self.rt.move_target(dH @ self.rt.target_pose)
        self._H_chair_prev = state.H_chair
        if self.control == "shared":
            rt = self.rt
            if not self.hold:
                if k % self._perc_every == 0:
                    self.objects_seen = self.percept.objects(self.frames, skip=self.held)
                    self._measured = MeasuredState(
                        wrench=self.wrench,
                        objects=self.objects_seen,
                        grasped=self._sensed_grasp(state),
                        grasps=self.in_hand.estimate(t, self._grasps_now(self.frames)),
                        wheelchair=state.H_chair,
                    )
                else:
                    self._measured = MeasuredState(wrench=self.wrench)
                if self._native_ok():
                    # the cycle's input read here, the rest compiled (or handed back)
                    if rt.begin(UserInput(ch, trigger), self._measured):
                        self._native_first(state, ch, trigger, cmd)
                        return
                    r = rt._result("hold", 0, 1.0)
                else:
                    r = rt.step(UserInput(ch, trigger), self._measured)
                params = self._runtime_result(r, t)
                if params is None:
                    return
            else:
                params = self.params or controller_params(
                    rt.skill.phases[rt.phase_index].controller
                )
        else:
            mc = self.manual_ctl
            mode0 = mc.switches
            # the arm's target rides with the chair, then the mode moves it
            self.H_tar = mc.step(
                ch,
                bool(cmd.switch_mode) and not self.hold,
                t,
                state.H_chair,
                self.dt,
                self._H_chair_last,
            )
            self._H_chair_last = state.H_chair
            if mc.switches != mode0:
                rec.event(t, "mode_switch", f"manual:{mc.mode}", "")
            params = mc.params()
            driving = mc.mode == "wheelchair" or self._base.active
            self.drive = mc.base if driving else None
            self.phase_index = mc.mode_index
            self.phase = f"manual:{mc.mode}"
        self._control(params, state, ch, trigger, cmd)

    def _native_first(self, state, ch, trigger, cmd) -> None:
        """The rest of a begun cycle ``k`` in C++, or handed back and finished in Python."""
        res = self._nrt.run(1, True, self.params)
        if res.done == 1:
            self._native_done(1, 0.0)  # its effort is booked already
            self._sync()
            if res.code == WARNING:
                self.sim.check_warnings()
            self._after(state, ch, trigger, cmd, self.out)
        else:
            self._finish_cycle(res.code)

    def _runtime_result(self, r, t: float) -> ControllerParams | None:
        """The episode's side of a runtime step ``r``: its events, the phase's controller
        parameters (the hand kept where the phase has no ``hand`` line), the target, a
        terminal. None if the episode ended (an abort)."""
        rt, rec = self.rt, self.rec
        for e in r.events:
            if e.kind != "step_limited":
                rec.event(t, e.kind, e.phase, e.detail)
        params = self._params_cache.get(rt.phase_index)
        if params is None:
            params = controller_params(r.controller)
            self._params_cache[rt.phase_index] = params
        if params.hand.configuration == "keep":  # no `hand` line: as it was
            key = (rt.phase_index, self._hand_kept)
            kept = self._kept_cache.get(key)
            if kept is None:
                kept = dataclasses.replace(params, hand=self._hand_kept)
                self._kept_cache[key] = kept
            params = kept
        else:
            self._hand_kept = params.hand
        self.H_tar = r.target_pose
        self.phase, self.phase_index = r.phase, rt.phase_index
        self.max_viol = max(self.max_viol, float(r.violation))
        if r.terminal is not None and self.terminal is None:
            self.terminal = r.terminal
            rec.event(t, "terminal", self.phase, r.terminal)
            on_terminal = getattr(self.crit, "on_terminal", None)
            if on_terminal is not None:  # a task whose success is the skill's own
                on_terminal(r.terminal)
            if r.terminal == "abort":
                self.stop("abort")
                return None
            self._settle_until = t + self.settle_s
        return params

    def _control(self, params, state, ch, trigger, cmd, out=None) -> None:
        """The controller stack toward ``H_tar`` (``out``: its output, already computed),
        the safety check, the physics step, then :meth:`_after`."""
        sim, stack, t = self.sim, self.stack, self.time
        self.params = params
        phase = self.phase
        self.phase_time[phase] = self.phase_time.get(phase, 0.0) + self.dt
        nc = self._nc
        free = self.drive is None and not self.hold and not self._base.active
        # the compiled cycle drives the chair too where its override is bound (manual)
        if out is None and nc is not None and (free or (self._manual_native and not self.hold)):
            if not free:  # what BaseOverride.apply would be told, for the compiled cycle
                b = self._base.state
                b[3] = 0.0 if self.drive is None else 1.0
                b[4], b[5] = self.drive or (0.0, 0.0)
            nc.step(self.H_tar, params, phase, step_on_trip=False)  # applies and steps
            out = self.out = nc.output()
            self.wrench = out.wrench
            if not out.tripped:
                self._after(state, ch, trigger, cmd, out)
                return
        elif out is None:
            out = stack.step(self.H_tar, params, state, phase=phase)
        out = self._base.apply(out, stack, self.drive, self.hold, self.dt)
        self.out = out
        self.wrench = out.wrench
        if out.tripped:
            self.trips += 1
            ev = stack.safety.events[-1] if stack.safety.events else None
            detail = f"force {ev.force:.1f} N > {ev.threshold:.1f} N" if ev else ""
            stops = self._limits.at_limit(sim.data.qpos)
            if stops:  # the stop's reaction, which the observer cannot tell from a contact
                what = ", ".join(a.describe() for a in stops)
                detail += f" with {what}: the arm cannot follow its target there"
            singular = not stops and self._singular.sigma_min(sim.data) < SINGULAR
            if singular:
                detail += " near a singularity: the arm cannot follow its target there"
            self.rec.event(t, "safety_trip", phase, detail)
            self.stop("joint_limit" if stops else "singularity" if singular else "safety")
            return
        sim.apply(out)
        sim.step()
        self._after(state, ch, trigger, cmd, out)

    def _after(self, state, ch, trigger, cmd, out) -> None:
        """After cycle ``k``'s physics step: the video, the log, the outcome, the settling
        time, the progress report."""
        k, t, crit, phase = self.k, self.time, self.crit, self.phase
        if self.renderer is not None:
            self.renderer.maybe_frame(t)
        if k % self._log_every == 0:
            if self.hook is not None:
                self.hook(t, self.sim)
            lq = self.liquid["in_target"] if self.liquid else float("nan")
            u4 = (*ch[:3], *(0.0,) * (3 - len(ch[:3])), float(trigger))
            mi = self.manual_ctl.mode_index if self.manual_ctl else -1
            self.rec.row(
                t,
                self.phase_index,
                u4,
                self.H_tar,
                out.H_cmd,
                out.H_tcp,
                state.H_chair,
                out.wrench,
                mi,
                lq,
                bool(cmd.switch_mode),
            )
            if self.rerun is not None:
                self.rerun.log(
                    t,
                    self.phase,
                    self.phase_index if self.rt is not None else -1,
                    ch,
                    trigger,
                    self.H_tar,
                    out.H_cmd,
                    out.H_tcp,
                    out.wrench,
                    self.frames,
                    self.inst_of,
                )
        sim = self.sim
        if k % self._perc_every == 0:
            self._hold_weight()
            reached, left = self._limits.update(sim.data.qpos)
            for a in reached:
                self.rec.event(t, "joint_limit", phase, a.describe())
            for a in left:
                self.rec.event(t, "joint_limit", phase, f"{a.joint} left its {a.side} limit")
            if k % (10 * self._perc_every) == 0:  # 10 Hz: one SVD of the arm's Jacobian
                sg = self._singular.update(sim.data)
                if sg is not None:
                    what = "near a singularity" if sg[0] else "away from the singularity"
                    self.rec.event(t, "singularity", phase, f"{what} (sigma_min {sg[1]:.3f} m/rad)")
            if self._user_safety(t, phase):
                return
        if k % self._perc_every == 0 and self.success_at is None and crit.done(sim):
            self.success_at = t
            self.rec.event(t, "success", phase, "criterion met in simulation")
            self._settle_until = min(self._settle_until or math.inf, t + self.settle_s)
        if self._settle_until is not None and t >= self._settle_until:
            ok = self.success_at is not None or crit.done(sim)
            if self.success_at is None and ok:
                self.success_at = t
            self.stop("success" if ok else "terminal")
            return
        if self.progress_cb is not None and k % self._prog_every == 0:
            self.progress_cb(
                {
                    "time": t,
                    "phase": phase,
                    "progress": crit.progress(sim),
                    "realtime": self.realtime_factor,
                    "timeout": self.timeout,
                }
            )

    def _sensed_grasp(self, state) -> dict[str, bool]:
        """Role -> held, as the hand senses it (``sctc.episode.grasp_sense``)."""
        gs, p = self.grasp_sense, self.params
        if p is not None:
            h = p.hand
            closing = h.configuration not in ("open", "ready", "keep")
            gs.update(
                self.time,
                state.q[_HAND_IDX],
                state.v[_HAND_IDX],
                self.stack._hand_now,
                h.grasp,
                closing,
            )
        return gs.grasped(self.roles)

    def _hold_weight(self) -> None:
        """The safety force is the external force net of the held objects' known weight."""
        sim = self.sim
        held = self.grasp_sense.grasped(self.roles) if self.control == "shared" else None
        m = sum(
            mass
            for r, mass in self._masses.items()
            if (held[r] if held is not None else is_held(sim.model, sim.data, self.inst_of[r]))
        )
        if m != self._held_mass:
            self._held_mass = m
            self.stack.hold_weight(m)

    def _user_safety(self, t: float, phase: str) -> bool:
        """The person in the chair: a trip when the arm is inside a keep-out volume, and
        the hand's speed bound near the face. True when the episode stopped."""
        ko = self.keep_out
        if ko is None:
            return False
        data = self.sim.data
        hit = ko.check(data)
        if hit is not None:
            self.trips += 1
            self.stack.safety.tripped = True
            what = f"keep-out: {hit.body} {hit.depth * 100:.1f} cm inside the user's {hit.volume}"
            self.rec.event(t, "safety_trip", phase, what)
            self.stop("safety")
            return True
        user = self.sim.scene.user
        near = ko.head_distance(data, data.site_xpos[self.sim.index.tcp_site]) < user.face_zone
        if near != self._near_face:
            self._near_face = near
            self.stack.bound_speed(user.face_speed if near else None)
            what = f"entered: speed bounded to {user.face_speed * 100:.0f} cm/s"
            self.rec.event(t, "face_zone", phase, what if near else "left")
        return False

    @property
    def realtime_factor(self) -> float:
        """Simulated over wall time since the episode started."""
        wall = max(1e-9, _time.perf_counter() - self._wall0)
        return (self.sim.time - self._t0_sim) / wall

    # ------------------------------------------------------------------ the result
    def finish(self) -> EpisodeResult:
        """Metrics, and with ``out_dir`` the log, events, metrics (and video) files."""
        sim, stack, rec, crit, task = self.sim, self.stack, self.rec, self.crit, self.task
        elapsed = sim.time - self._t0_sim
        wall = _time.perf_counter() - self._wall0
        reason, success_at = self.reason, self.success_at
        if reason == "timeout" and crit.done(sim):
            reason, success_at = "success", success_at if success_at is not None else elapsed
        success = reason == "success"
        for ev in stack.safety.events[self._n_safety0 :]:
            if not any(e["kind"] == "safety_trip" for e in rec.events):
                rec.event(ev.time, "safety_trip", ev.phase, f"force {ev.force:.1f} N")
        metrics = {"task": task.name, "control": self.control, "seed": self.seed}
        metrics.update(
            success=success,
            reason=reason,
            completion_time_s=round(
                success_at if success and success_at is not None else elapsed, 3
            ),
            phase_times_s={p: round(v, 3) for p, v in self.phase_time.items()},
            input_effort=round(self.effort, 4),
            mode_switches=self.manual_ctl.switches if self.manual_ctl else 0,
            safety_trips=max(self.trips, len(stack.safety.events) - self._n_safety0),
            max_constraint_violation=self.max_viol,
            progress=round(float(crit.progress(sim)), 4),
            sim_time_s=round(elapsed, 3),
            wall_time_s=round(wall, 3),
            realtime_factor=round(elapsed / max(wall, 1e-9), 2),
            pose_error=list(self.pose_error),
            timeout_s=round(self.timeout, 3),
            final_phase=self.phase,
        )
        plan = getattr(getattr(self.user, "intent", None), "plan", None)
        if self.control != "shared" and plan is not None:
            # manual control has modes, not phases: the step of the task the user was at
            metrics["plan_phase"] = plan.phase
        if self.offsets:
            metrics["placement_offsets"] = [o.as_dict() for o in self.offsets]
        if self.control == "shared":
            metrics["phases_visited"] = list(
                dict.fromkeys(e["phase"] for e in rec.events if e["kind"] == "phase_entered")
            )
        if task.liquid:
            lq = crit.measure(sim)  # type: ignore[attr-defined]
            metrics["liquid_in_target_fraction"] = round(lq["in_target"], 4)
            metrics["liquid_spilled_fraction"] = round(lq["spilled"], 4)
            metrics["liquid_in_source_fraction"] = round(lq["in_source"], 4)
        log_path = video_path = None
        if self.renderer is not None:
            video_path = self.renderer.close()
        if self.rerun is not None:
            metrics["rerun"] = str(self.rerun.close())
        if self.out_dir is not None:
            log_path = rec.write(self.out_dir, metrics)
        return EpisodeResult(success, metrics, log_path, self.out_dir, reason, video_path)
