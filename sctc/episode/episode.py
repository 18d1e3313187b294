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
from typing import cast

import numpy as np

from sctc.control.parking import Parking
from sctc.episode.compiled import CompiledCycles
from sctc.episode.config import EpisodeConfig, episode_config
from sctc.episode.exchange import Exchange, checked_command
from sctc.episode.grasp_sense import GraspSense
from sctc.episode.manual import MODES, ManualControl, from_skill
from sctc.episode.override import DRIVE_ACCEL, BaseOverride
from sctc.episode.params import controller_params
from sctc.episode.perception import InHand, Perception, pose_errors
from sctc.episode.prepare import (
    EpisodeError,
    EpisodeResult,
    _bind_native,
    _native_runtime,
    resolve_task,
    set_up,
)
from sctc.episode.record import Recorder
from sctc.episode.results import finish_episode
from sctc.episode.tasks import TaskSpec
from sctc.episode.watch import Watches
from sctc.ir import ControllerParams, HandCommand
from sctc.native.build import NativeUnavailable
from sctc.native.cycle import native_cycle
from sctc.native.watch import native_watch
from sctc.runtime import MeasuredState, RuntimeConfig, UserInput, World
from sctc.sim import SimulationWarning, is_held
from sctc.sim.limits import SINGULAR, JointLimitWatch, SingularityWatch
from sctc.sim.user import KeepOut
from sctc.users.observation import Command, User

_LOG = logging.getLogger("sctc.episode")
CONTROLS = ("shared", "manual")


class Episode(CompiledCycles, Exchange, Watches):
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
        w = set_up(task, world, vary_seed)
        wfile, db, skill, classes, plan, holding, sim, stack = (
            w.world_file,
            w.db,
            w.skill,
            w.classes,
            w.plan,
            w.holding,
            w.sim,
            w.stack,
        )
        self.world_file, self.skill, self.offsets = wfile, skill, w.offsets
        # each role's known mass [kg]: the safety force is net of a held object's weight
        self._masses = w.masses
        self._held_mass = 0.0
        self._held_seen: dict[str, bool] = {}  # role -> held, as the user sees the hand
        self.sim, self.stack = sim, stack
        # the person in the chair: keep-out volumes and the speed bound near the face
        self.keep_out = KeepOut(sim.model) if sim.scene.user is not None else None
        self._near_face = False
        self._limits = JointLimitWatch(sim.model)
        self._singular = SingularityWatch(sim.model, sim.index.tcp_site, sim._arm_dof)
        # their tests compiled, where they can be built
        self._nwatch = native_watch(sim, self.keep_out, self._limits) if native else None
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
            mcfg = manual or from_skill(skill, task.safety_force)
            self.manual_ctl = ManualControl(H_start, mcfg, closed=bool(self.held))
            self.phase_names = tuple(f"manual:{m}" for m in MODES)
        self.rec = Recorder(self.phase_names, keep=cfg.log or self.out_dir is not None)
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
        if control == "shared":
            assert self.rt is not None
            self.phase = self.rt.phase
            self.phase_index = self.rt.phase_index
        else:
            self.phase = self.phase_names[0]
            self.phase_index = 0
        self.params: ControllerParams | None = None
        self.renderer = None
        if video and (self.out_dir is not None or not isinstance(video, bool)):
            from sctc.episode.video import VideoWriter

            at = None if isinstance(video, bool) else Path(video)
            # no output folder: ``video`` is a path, and the video goes there
            self.renderer = VideoWriter(sim, self.out_dir or cast(Path, at).parent, path=at)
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
        if sim.liquid is not None:  # the compiled cycle samples the liquid's containers
            for c in (self._nc, self._nrt.nc if self._nrt is not None else None):
                if c is not None:
                    c.bind_liquid(sim.liquid)

    # ------------------------------------------------------------------ helpers
    @property
    def time(self) -> float:
        """[s] since the episode started."""
        return self.k * self.dt

    def stop(self, reason: str) -> None:
        """End the episode now (the next :meth:`step` returns False)."""
        if not self.finished:
            self.reason = reason
            self.finished = True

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

    # ------------------------------------------------------------------ the cycle
    def _cycle(self) -> None:
        k, t, sim, rec = self.k, self.time, self.sim, self.rec
        crit, task = self.crit, self.task
        if k % self._perc_every == 0:
            self.frames = sim.frames()
            self._held_seen = {r: is_held(sim.model, sim.data, self.inst_of[r]) for r in self.roles}
            if crit is not None and task.liquid:
                self.liquid = crit.measure(sim)
        state = sim.state()
        if k % self._user_every == 0:
            if self.control == "shared":
                assert self.rt is not None
                self.phase = self.rt.phase
            else:
                assert self.manual_ctl is not None
                self.phase = f"manual:{self.manual_ctl.mode}"
            self.cmd = self.user.act(self.observation(state))
            if getattr(self.user, "gave_up", False):
                rec.event(t, "gave_up", self.phase, "the user stopped trying")
                self.stop("gave_up")
                return
            self._ch, self._trigger, bad = checked_command(self.cmd)
            if bad != self._rejected:
                if bad:  # a non-finite channel or trigger: hold, never a press or a lurch
                    rec.event(t, "input_rejected", self.phase, bad)
                self._rejected = bad
        cmd = self.cmd
        ch, trigger = self._ch, self._trigger
        if self._parking is not None or (  # ``_drives`` is empty without ``rt`` (manual)
            self._drives and self.rt is not None and self._drives[self.rt.phase_index]
        ):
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
            assert rt is not None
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
            assert mc is not None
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
        if k % self._perc_every == 0 and self._watch(t, phase):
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

    @property
    def realtime_factor(self) -> float:
        """Simulated over wall time since the episode started."""
        wall = max(1e-9, _time.perf_counter() - self._wall0)
        return (self.sim.time - self._t0_sim) / wall

    # ------------------------------------------------------------------ the result
    def finish(self) -> EpisodeResult:
        """Metrics, and with ``out_dir`` the log, events, metrics (and video) files."""
        return finish_episode(self)
