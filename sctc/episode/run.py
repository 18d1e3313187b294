"""The episode loop: a user, a skill (or manual control), the controller stack and MuJoCo.

Each 1 ms cycle: the user's command (at ``user_rate_hz``, held in between) -> runtime step
(shared) or manual mapping -> ``ControllerStack.step`` -> simulation step. Perception
(object poses, grasp state) updates at ``perception_rate_hz``; the log is written at 100 Hz.
"""

from __future__ import annotations

import copy
import math
import time as _time
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

import numpy as np

from sctc import artifact
from sctc.codegen import compile_skill
from sctc.codegen.compile import CompiledSkill
from sctc.episode.manual import MODES, ManualConfig, ManualControl
from sctc.episode.mapping import phase_mapping
from sctc.episode.observation import Command, Observation, User
from sctc.episode.params import controller_params
from sctc.episode.perception import Perception, pose_errors, pose_matrix
from sctc.episode.record import Recorder
from sctc.episode.start import start_at_home, start_before, start_in_hand
from sctc.episode.tasks import TaskSpec, default_tasks
from sctc.frontend import check_file
from sctc.ir import ControllerParams
from sctc.objects.db import ObjectDB, load_db
from sctc.objects.world import World as WorldFile
from sctc.objects.world import load_world
from sctc.paths import skills_dir
from sctc.runtime import MeasuredState, RuntimeConfig, UserInput, World, bind
from sctc.sim import Simulation, SimulationWarning, is_held

CONTROLS = ("shared", "manual")


class EpisodeResult(NamedTuple):
    success: bool
    metrics: dict
    log_path: Path | None  # log.npz (None without out_dir)
    out_dir: Path | None
    reason: str  # "success", "timeout", "abort", "safety", "simulation"
    video_path: Path | None = None


class EpisodeError(ValueError):
    """The task cannot run (skill does not compile, world does not fit); says what to fix."""


def resolve_task(task: TaskSpec | str) -> TaskSpec:
    if isinstance(task, TaskSpec):
        return task
    tasks = default_tasks()
    if task not in tasks:
        raise EpisodeError(f"unknown task {task!r}: use one of {sorted(tasks)}")
    return tasks[task]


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
        msgs = "; ".join(str(getattr(d, "message", d)) for d in res.diagnostics[:5])
        raise EpisodeError(f"skill {path} does not compile: {msgs}; run `sctc check {path}`")
    return compile_skill(res.skill)


def _placements(world: WorldFile) -> dict[str, np.ndarray]:
    out = {i.name: pose_matrix(i.pose) for i in world.instances}
    out["wheelchair"] = pose_matrix(world.wheelchair)
    return out


def _metrics_base(task: TaskSpec, control: str, seed: int) -> dict:
    return {"task": task.name, "control": control, "seed": seed}


def run_episode(
    task: TaskSpec | str,
    user: User,
    control: str = "shared",
    seed: int = 0,
    out_dir: str | Path | None = None,
    max_time_s: float | None = None,
    viewer: bool = False,
    video: bool = False,
    progress: Callable[[dict], None] | None = None,
    *,
    world: str | None = None,
    pose_error: tuple[float, float] = (0.0, 0.0),
    manual: ManualConfig | None = None,
    user_rate_hz: float = 100.0,
    perception_rate_hz: float = 100.0,
    settle_s: float = 1.0,
    hook: Callable[[float, Simulation], None] | None = None,
) -> EpisodeResult:
    """Run ``task`` with ``user`` until success, abort, a safety trip or the timeout.

    ``control``: ``"shared"`` (the task's skill) or ``"manual"`` (mode switching).
    ``world``: a world file overriding the task's. ``pose_error``: constant perception error
    per object, (position [m], angle [rad]), drawn from ``seed``. ``max_time_s`` [s]: overrides
    the task's timeout. ``progress`` is called about twice per simulated second with a dict
    (``time``, ``phase``, ``progress``, ``realtime``). ``settle_s`` [s]: after the skill's
    success phase (or the liquid reaching the mug) the episode runs on this long so the
    outcome is measured at rest. ``hook(t, sim)`` is called at the log rate (100 Hz), for
    tests and instrumentation. With ``out_dir``, writes ``log.npz``, ``events.json`` and
    ``metrics.json`` (and ``video.gif`` + frames with ``video``).
    """
    task = resolve_task(task)
    if control not in CONTROLS:
        raise EpisodeError(f"control must be one of {CONTROLS}, got {control!r}")
    db = load_db()
    wfile, diags = load_world(world or task.world, db)
    if wfile is None or any(getattr(d, "severity", "") == "error" for d in diags):
        raise EpisodeError(f"world {world or task.world!r} does not load: {diags}")
    missing = [i for _, i in task.binding if i not in {x.name for x in wfile.instances}]
    if missing:
        raise EpisodeError(f"world {wfile.path} has no instances {missing}; add them")
    skill = load_skill(task, wfile, db)
    classes = {r: wfile.instance(i).cls for r, i in task.binding}
    placements = _placements(wfile)
    scene = wfile.scene or task.scene
    if task.start == "in_hand":
        held_inst = dict(task.binding)[task.in_hand[0]]
        sim, stack = start_in_hand(scene, placements, held_inst)
    elif task.start == "before":
        inst = dict(task.binding)[task.binding[0][0]]
        sim, stack = start_before(scene, placements, inst, task.start_back)
    else:
        sim, stack = start_at_home(scene, placements, task.arm_q)
    n_safety0 = len(stack.safety.events)
    stack.reset_safety()
    crit = copy.deepcopy(task.criterion)
    crit.bind(sim)
    roles = tuple(r for r, _ in task.binding)
    errs = pose_errors(roles, pose_error[0], pose_error[1], seed) if any(pose_error) else None
    percept = Perception(db, dict(task.binding), classes, dict(task.tracked), errs)
    held = tuple(task.in_hand)
    inst_of = dict(task.binding)
    timeout = float(max_time_s if max_time_s is not None else task.timeout_s)
    dt = sim.dt
    user.reset(seed, task.name, control)

    frames = sim.frames()
    frames["ee.tcp"]
    H_start = stack.commanded_pose

    def grasps_now(fr):
        return {r: np.linalg.inv(fr["ee.tcp"]) @ fr[f"{inst_of[r]}.origin"] for r in held}

    manual_ctl: ManualControl | None = None
    rt = None
    if control == "shared":
        rt = bind(
            skill,
            World(
                objects=percept.objects(frames),
                grasps=grasps_now(frames),
                wheelchair=sim.state().H_chair,
                grasped=dict.fromkeys(held, True),
            ),
            H_start,
            RuntimeConfig(dt=dt),
        )
        phase_names = tuple(p.name for p in skill.phases)
        params_cache: dict[int, ControllerParams] = {}
    else:
        cfg = manual or ManualConfig(safety_force=task.safety_force)
        manual_ctl = ManualControl(H_start, cfg, closed=bool(held))
        phase_names = tuple(f"manual:{m}" for m in MODES)

    rec = Recorder(phase_names)
    n_ch = len(skill.channels) if control == "shared" else 3
    cmd = Command((0.0,) * n_ch, False)
    user_every = max(1, int(round(1.0 / (user_rate_hz * dt))))
    perc_every = max(1, int(round(1.0 / (perception_rate_hz * dt))))
    log_every = max(1, int(round(0.01 / dt)))
    prog_every = max(1, int(round(0.5 / dt)))
    phase_time: dict[str, float] = {}
    effort = 0.0
    max_viol = 0.0
    trips = 0
    reason = "timeout"
    success_at: float | None = None
    settle_until: float | None = None
    terminal: str | None = None
    t0_sim = sim.time
    wall0 = _time.perf_counter()
    measured = MeasuredState()
    wrench = np.zeros(6)
    H_tar = H_start.copy()
    out = None
    liquid = None
    renderer = None
    if video and out_dir is not None:
        from sctc.episode.video import VideoWriter

        renderer = VideoWriter(sim, Path(out_dir))
    view = None
    if viewer:
        from sctc.episode.viewer import KeyboardViewer

        view = KeyboardViewer(sim)
    steps = int(math.ceil(timeout / dt))
    k = 0
    try:
        for k in range(steps):
            t = k * dt
            if k % perc_every == 0:
                frames = sim.frames()
                if crit is not None and task.liquid:
                    liquid = crit.measure(sim)  # type: ignore[attr-defined]
            state = sim.state()
            if k % user_every == 0:
                if control == "shared":
                    mapping = phase_mapping(rt)
                    phase = rt.phase
                    H_obs = rt.target_pose
                else:
                    mapping = manual_ctl.mapping(state.H_chair)
                    phase = f"manual:{manual_ctl.mode}"
                    H_obs = manual_ctl.H.copy()
                obs = Observation(t, phase, phase_names, terminal, frames, liquid, H_obs,
                                  mapping, bool(out is not None and out.tripped), task.name,
                                  control)  # fmt: skip
                if view is not None:
                    cmd = view.command(n_ch)
                    if not view.running:
                        reason = "closed"
                        break
                else:
                    cmd = user.act(obs)
            ch = tuple(float(np.clip(c, -1.0, 1.0)) for c in cmd.channels)
            effort += math.sqrt(sum(c * c for c in ch)) * dt
            if control == "shared":
                if k % perc_every == 0:
                    grasped = {r: is_held(sim.model, sim.data, inst_of[r]) for r in roles}
                    measured = MeasuredState(
                        wrench=wrench,
                        objects=percept.objects(frames, skip=held),
                        grasped=grasped,
                        grasps=grasps_now(frames),
                        wheelchair=state.H_chair,
                    )
                else:
                    measured = MeasuredState(wrench=wrench)
                r = rt.step(UserInput(ch, bool(cmd.trigger)), measured)
                for e in r.events:
                    if e.kind != "step_limited":
                        rec.event(t, e.kind, e.phase, e.detail)
                params = params_cache.get(rt.phase_index)
                if params is None:
                    params = controller_params(r.controller)
                    params_cache[rt.phase_index] = params
                H_tar = r.target_pose
                phase, pidx = r.phase, rt.phase_index
                max_viol = max(max_viol, float(r.violation))
                if r.terminal is not None and terminal is None:
                    terminal = r.terminal
                    rec.event(t, "terminal", phase, r.terminal)
                    if r.terminal == "abort":
                        reason = "abort"
                        break
                    settle_until = t + settle_s
            else:
                mode0 = manual_ctl.switches
                H_tar = manual_ctl.step(ch, bool(cmd.switch_mode), t, state.H_chair, dt)
                if manual_ctl.switches != mode0:
                    rec.event(t, "mode_switch", f"manual:{manual_ctl.mode}", "")
                params = manual_ctl.params()
                pidx = manual_ctl.mode_index
                phase = f"manual:{manual_ctl.mode}"
            phase_time[phase] = phase_time.get(phase, 0.0) + dt
            out = stack.step(H_tar, params, state, phase=phase)
            wrench = out.wrench
            if out.tripped:
                trips += 1
                ev = stack.safety.events[-1] if stack.safety.events else None
                detail = f"force {ev.force:.1f} N > {ev.threshold:.1f} N" if ev else ""
                rec.event(t, "safety_trip", phase, detail)
                reason = "safety"
                break
            sim.apply(out)
            sim.step()
            if view is not None:
                view.sync()
            if renderer is not None:
                renderer.maybe_frame(t)
            if k % log_every == 0:
                if hook is not None:
                    hook(t, sim)
                lq = liquid["in_target"] if liquid else float("nan")
                u4 = (*ch[:3], *(0.0,) * (3 - len(ch[:3])), float(cmd.trigger))
                rec.row(t, pidx, u4, H_tar, out.H_cmd, out.H_tcp, state.H_chair, out.wrench,
                        manual_ctl.mode_index if manual_ctl else -1, lq,
                        bool(cmd.switch_mode))  # fmt: skip
            if k % perc_every == 0 and success_at is None and crit.done(sim):
                success_at = t
                rec.event(t, "success", phase, "criterion met in simulation")
                settle_until = min(settle_until or math.inf, t + settle_s)
            if settle_until is not None and t >= settle_until:
                reason = "success" if (success_at is not None or crit.done(sim)) else "terminal"
                if success_at is None and reason == "success":
                    success_at = t
                break
            if progress is not None and k % prog_every == 0:
                wall_now = max(1e-9, _time.perf_counter() - wall0)
                progress(
                    {
                        "time": t,
                        "phase": phase,
                        "progress": crit.progress(sim),
                        "realtime": (sim.time - t0_sim) / wall_now,
                    }
                )
    except SimulationWarning as exc:
        reason = "simulation"
        rec.event(k * dt, "simulation_warning", "", str(exc))
    finally:
        if view is not None:
            view.close()
    elapsed = sim.time - t0_sim
    wall = _time.perf_counter() - wall0
    if reason == "timeout" and crit.done(sim):
        reason, success_at = "success", success_at if success_at is not None else elapsed
    success = reason == "success"
    for ev in stack.safety.events[n_safety0:]:
        if not any(e["kind"] == "safety_trip" for e in rec.events):
            rec.event(ev.time - t0_sim, "safety_trip", ev.phase, f"force {ev.force:.1f} N")
    metrics = _metrics_base(task, control, seed)
    metrics.update(
        success=success,
        reason=reason,
        completion_time_s=round(success_at if success and success_at is not None else elapsed, 3),
        phase_times_s={p: round(v, 3) for p, v in phase_time.items()},
        input_effort=round(effort, 4),
        mode_switches=manual_ctl.switches if manual_ctl else 0,
        safety_trips=max(trips, len(stack.safety.events) - n_safety0),
        max_constraint_violation=max_viol,
        progress=round(float(crit.progress(sim)), 4),
        sim_time_s=round(elapsed, 3),
        wall_time_s=round(wall, 3),
        realtime_factor=round(elapsed / max(wall, 1e-9), 2),
        pose_error=list(pose_error),
    )
    if control == "shared":
        metrics["final_phase"] = rt.phase
        metrics["phases_visited"] = list(dict.fromkeys(
            e["phase"] for e in rec.events if e["kind"] == "phase_entered"))  # fmt: skip
    if task.liquid:
        lq = crit.measure(sim)  # type: ignore[attr-defined]
        metrics["liquid_in_target_fraction"] = round(lq["in_target"], 4)
        metrics["liquid_spilled_fraction"] = round(lq["spilled"], 4)
        metrics["liquid_in_source_fraction"] = round(lq["in_source"], 4)
    log_path = video_path = None
    if out_dir is not None:
        out_dir = Path(out_dir)
        if renderer is not None:
            video_path = renderer.close()
        log_path = rec.write(out_dir, metrics)
    return EpisodeResult(success, metrics, log_path, Path(out_dir) if out_dir else None,
                         reason, video_path)  # fmt: skip
