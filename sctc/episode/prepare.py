"""What an episode needs before its first cycle: its task, its skill compiled, how it
starts, and its runtime bound (compiled where it can be); and what it returns."""

from __future__ import annotations

import dataclasses
import logging
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from sctc import artifact
from sctc.codegen import compile_skill
from sctc.codegen.compile import CompiledSkill
from sctc.diagnostics import has_errors, read_sources, render_text, sort_key
from sctc.episode.perception import pose_matrix
from sctc.episode.start import POWER_GRASP, start_at_home, start_before, start_in_hand
from sctc.episode.tasks import TaskSpec, default_tasks
from sctc.episode.vary import Offset, draw
from sctc.episode.vary import apply as apply_offsets
from sctc.errors import SctcError
from sctc.ir import HandCommand
from sctc.ir import units as U
from sctc.native.build import NativeUnavailable
from sctc.native.cycle import native_cycle
from sctc.native.skill import NativeRuntime
from sctc.objects.db import ObjectDB, load_db
from sctc.objects.world import World as WorldFile
from sctc.objects.world import load_world
from sctc.paths import skills_dir
from sctc.runtime import bind
from sctc.sim.build import scene_source
from sctc.verify import check_file

if TYPE_CHECKING:
    from sctc.control.stack import ControllerStack
    from sctc.sim import Simulation

_LOG = logging.getLogger("sctc.episode")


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
    got = _COMPILED.get(res.skill)
    if got is None:
        if len(_COMPILED) >= _MAX_COMPILED:
            _COMPILED.clear()
        got = _COMPILED[res.skill] = compile_skill(res.skill)
    return got


# the skills compiled in this process, by their lowered form (a frozen, hashable IR that
# holds all a compilation depends on): a study compiles each task's skill once per worker
# (a door's compile takes about 0.17 s of its trial's 0.34 s of set-up)
_COMPILED: dict[object, CompiledSkill] = {}
_MAX_COMPILED = 32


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


class SetUp(NamedTuple):
    """An episode's world and robot before its first cycle (:func:`set_up`)."""

    world_file: WorldFile
    db: ObjectDB  # with the world's own classes
    skill: CompiledSkill
    classes: dict[str, str]  # role -> its instance's class
    masses: dict[str, float]  # role -> its known mass [kg]
    offsets: tuple[Offset, ...]  # the placements' draw (empty: as the world places them)
    plan: StartPlan
    holding: HandCommand  # how the hand holds an object in hand at the start
    sim: Simulation
    stack: ControllerStack


def set_up(task: TaskSpec, world: str | None = None, vary_seed: int | None = None) -> SetUp:
    """``task``'s world (``world`` in its place) loaded, its placements drawn from
    ``vary_seed`` within the task's ``vary`` ranges, its skill compiled for it, and the robot
    at the task's start; ``EpisodeError`` says what to fix."""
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
    skill = load_skill(task, wfile, db)
    classes = {r: wfile.instance(i).cls for r, i in task.binding}
    masses = {
        r: m.value
        for r, c in classes.items()
        if db.has(c) and (m := db.properties(c).get("mass")) is not None and m.dim == U.MASS
    }
    placements = _placements(wfile)
    offsets: tuple[Offset, ...] = ()
    if vary_seed is not None:  # the task's placement ranges, drawn from the seed
        offsets = draw(task.vary, vary_seed)
        placements = apply_offsets(placements, offsets)
    scene = scene_source(wfile)
    plan = start_plan(task, wfile)
    # how the hand holds an object in hand at the start: its class's `hold:` preset
    holding = POWER_GRASP
    if plan.kind == "in_hand":
        assert plan.instance is not None
        cls = wfile.instance(plan.instance).cls
        holding = dataclasses.replace(POWER_GRASP, configuration=db.hold(cls))
        sim, stack = start_in_hand(scene, placements, plan.instance, hand=holding)
    elif plan.kind == "before":
        assert plan.instance is not None
        sim, stack = start_before(scene, placements, plan.instance, plan.back)
    else:
        sim, stack = start_at_home(scene, placements, plan.arm_q)
    return SetUp(wfile, db, skill, classes, masses, offsets, plan, holding, sim, stack)
