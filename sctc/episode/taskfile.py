"""Task files: a skill, the world it runs in, how an episode starts and what counts as done.

The bundled tasks are ``models/tasks/*.yaml``; a ``tasks/`` folder in a ``$SCTC_PATH`` root
adds more. A task file (every problem a located diagnostic)::

    skill: open_drawer.sct          # next to the task file, else in the bundled skills/
    world: drawer                   # a world file or a bundled world's name
    bind: {drawer: drawer}          # role -> instance; else bound by class
    start: {before: drawer, back: 15 cm}   # or {in_hand: ROLE}, or home
    tracked: {drawer: handle}       # the frame perception sees of each role's object
    timeout: 90 s
    safety_force: 60 N              # manual control's threshold (shared uses the skill's)
    outcomes:                       # sctc.episode.outcomes
      - joint: {role: drawer, joint: slide, at_least: 20 cm}
      # also: offset {of, from, along, at_least}, liquid {from, into, at_least},
      # reach {of: cup.opening, to: wheelchair.mouth, within: 3 cm, tilt_at_most: 35 deg}
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from sctc.diagnostics import Diagnostic, did_you_mean, error
from sctc.episode.liquid import Container
from sctc.episode.outcomes import (
    JointOpen,
    LiquidIn,
    OffsetPast,
    Outcome,
    Outcomes,
    Reached,
    SkillSuccess,
)
from sctc.episode.task_spec import TaskSpec
from sctc.episode.vary import VaryGroup
from sctc.errors import SctcError
from sctc.ir import Span
from sctc.ir import units as U
from sctc.located_yaml import LV, YamlError, load_located, unknown_keys
from sctc.objects.db import ObjectDB, load_db_checked, parse_quantity
from sctc.objects.world import World, load_world
from sctc.paths import models_dir, skills_dir

TASK_KEYS = (
    "skill",
    "world",
    "bind",
    "start",
    "tracked",
    "timeout",
    "safety_force",
    "outcomes",
    "vary",
)
OUTCOME_KINDS = ("skill", "liquid", "joint", "offset", "reach")


class TaskFileError(SctcError, ValueError):
    """A task file does not load; ``diagnostics`` say where and why."""

    def __init__(self, diagnostics: list[Diagnostic]):
        self.diagnostics = diagnostics
        d = diagnostics[0]
        where = f"{d.span.path}:{d.span.line}:{d.span.column}: " if d.span else ""
        super().__init__(where + d.message)


@dataclass
class _Ctx:
    path: str
    world: World
    db: ObjectDB
    binding: dict[str, str]
    diags: list[Diagnostic]

    def err(self, code: str, msg: str, span: Span | None, hint: str | None = None) -> None:
        self.diags.append(error(code, msg, span or Span(self.path, 1, 1), hint))

    def instance(self, role: str, span: Span) -> str | None:
        if role in self.binding:
            return self.binding[role]
        hint = did_you_mean(role, self.binding) or f"roles: {', '.join(self.binding)}"
        self.err("task-role", f"`{role}` is not a bound role", span, hint)
        return None

    def quantity(self, v: LV | None, dim: U.Dim | tuple[U.Dim, ...], what: str) -> float | None:
        if v is None:
            self.err("task-format", f"{what} is missing", None)
            return None
        try:
            value, d = parse_quantity(v.value)
        except ValueError as exc:
            self.err("task-value", f"{what}: {exc}", v.span)
            return None
        dims = (dim,) if isinstance(dim, U.Dim) else dim
        if d not in dims:
            want = " or ".join(U.describe(x) for x in dims)
            self.err("task-value", f"{what} should be {want}, got {v.value!r}", v.span)
            return None
        return value

    def site(self, v: LV | None, what: str) -> str | None:
        """``role.frame`` or ``wheelchair.origin`` -> the scene's site name."""
        if v is None or not isinstance(v.value, str) or "." not in v.value:
            self.err("task-format", f"{what}: expected ROLE.FRAME", v.span if v else None)
            return None
        role, frame = v.value.split(".", 1)
        if role in ("wheelchair", "ee"):
            return f"{role}.{frame}"
        inst = self.instance(role, v.span)
        return f"{inst}.{frame}" if inst else None


def _container(ctx: _Ctx, role_lv: LV | None, what: str) -> Container | None:
    if role_lv is None:
        ctx.err("task-format", f"{what} is missing", None)
        return None
    inst = ctx.instance(str(role_lv.value), role_lv.span)
    if inst is None:
        return None
    cls = ctx.world.instance(inst).cls
    props = ctx.db.properties(cls)
    if "inner_radius" not in props or "height" not in props:
        ctx.err(
            "task-value",
            f"`{inst}` (a `{cls}`) holds no liquid",
            role_lv.span,
            "its class needs the properties inner_radius and height",
        )
        return None
    return Container(inst, props["inner_radius"].value, props["height"].value)


def _outcome(ctx: _Ctx, item: LV) -> Outcome | None:
    if not item.is_map or len(item.keys) != 1:
        ctx.err("task-format", "an outcome is one of: " + ", ".join(OUTCOME_KINDS), item.span)
        return None
    ((kind, kspan),) = item.keys
    body: LV = item.value[kind]
    if kind not in OUTCOME_KINDS:
        ctx.err(
            "unknown-outcome",
            f"unknown outcome `{kind}`",
            kspan,
            did_you_mean(kind, OUTCOME_KINDS) or f"use {', '.join(OUTCOME_KINDS)}",
        )
        return None
    if kind == "skill":
        if body.value != "success":
            ctx.err("task-value", "the skill outcome is `skill: success`", body.span)
            return None
        return SkillSuccess()
    if not body.is_map:
        ctx.err("task-format", f"`{kind}` takes a mapping of its fields", body.span)
        return None
    allowed = {
        "liquid": ("from", "into", "at_least"),
        "joint": ("role", "joint", "at_least", "ever"),
        "offset": ("of", "from", "along", "at_least", "ever"),
        "reach": ("of", "to", "within", "tilt_at_most", "ever"),
    }[kind]
    for k, ks in body.keys:
        if k not in allowed:
            ctx.err(
                "task-format",
                f"{kind}: unknown field `{k}`",
                ks,
                did_you_mean(k, allowed) or f"its fields: {', '.join(allowed)}",
            )
    ever_lv = body.get("ever")
    ever = bool(ever_lv.value) if ever_lv is not None else False
    if kind == "liquid":
        src = _container(ctx, body.get("from"), "liquid.from")
        dst = _container(ctx, body.get("into"), "liquid.into")
        f = ctx.quantity(body.get("at_least"), U.NONE, "liquid.at_least (a fraction)")
        if src is None or dst is None or f is None:
            return None
        if not 0.0 < f <= 1.0:
            ctx.err(
                "task-value", "liquid.at_least is a fraction in (0, 1]", body.key_span("at_least")
            )
            return None
        return LiquidIn(src, dst, f)
    if kind == "joint":
        role = body.get("role")
        joint = body.get("joint")
        q = ctx.quantity(body.get("at_least"), (U.LENGTH, U.ANGLE), "joint.at_least")
        if role is None or joint is None:
            ctx.err("task-format", "joint needs role and joint", body.span)
            return None
        inst = ctx.instance(str(role.value), role.span)
        if inst is None or q is None:
            return None
        return JointOpen(f"{inst}_{joint.value}", q, ever)
    if kind == "reach":
        of, to = ctx.site(body.get("of"), "reach.of"), ctx.site(body.get("to"), "reach.to")
        d = ctx.quantity(body.get("within"), U.LENGTH, "reach.within")
        tv = body.get("tilt_at_most")
        tilt = ctx.quantity(tv, U.ANGLE, "reach.tilt_at_most") if tv is not None else None
        if of is None or to is None or d is None or (tv is not None and tilt is None):
            return None
        return Reached(of, to, d, tilt, ever)
    of, ref = ctx.site(body.get("of"), "offset.of"), ctx.site(body.get("from"), "offset.from")
    axis = body.get("along")
    d = ctx.quantity(body.get("at_least"), U.LENGTH, "offset.at_least")
    if axis is None or axis.value not in ("x", "y", "z"):
        ctx.err("task-value", "offset.along is x, y or z", axis.span if axis else body.span)
        return None
    if of is None or ref is None or d is None:
        return None
    return OffsetPast(of, ref, str(axis.value), d, ever)


def _vary(ctx: _Ctx, v: LV | None) -> tuple[VaryGroup, ...]:
    """``vary: [{objects: [..], depth: .., lateral: .., yaw: ..}]`` (sctc.episode.vary)."""
    if v is None or v.value is None:
        return ()
    if not v.is_list:
        ctx.err("task-format", "vary is a list of groups", v.span)
        return ()
    names = {i.name for i in ctx.world.instances}
    out = []
    for g in v.value:
        if not g.is_map or g.get("objects") is None or not g.get("objects").is_list:
            ctx.err("task-format", "a vary group names its `objects` (a list)", g.span)
            continue
        for k, ks in g.keys:
            if k not in ("objects", "depth", "lateral", "yaw"):
                ctx.err(
                    "task-format",
                    f"vary: unknown field `{k}`",
                    ks,
                    did_you_mean(k, ("objects", "depth", "lateral", "yaw")),
                )
        insts = []
        for o in g.get("objects").value:
            if str(o.value) not in names:
                ctx.err(
                    "task-role",
                    f"vary: the world has no object `{o.value}`",
                    o.span,
                    did_you_mean(str(o.value), names),
                )
            insts.append(str(o.value))
        ranges = []
        for key, dim in (("depth", U.LENGTH), ("lateral", U.LENGTH), ("yaw", U.ANGLE)):
            q = g.get(key)
            ranges.append(ctx.quantity(q, dim, f"vary.{key}") if q is not None else 0.0)
        if insts and all(r is not None for r in ranges):
            out.append(VaryGroup(tuple(insts), *(abs(r) for r in ranges)))  # type: ignore[arg-type]
    return tuple(out)


def _skill_path(v: str, task_path: Path) -> Path:
    p = Path(v)
    if p.is_absolute():
        return p
    here = task_path.parent / p
    return here if here.exists() else skills_dir() / p


def parse_task(
    text: str, path: str, db: ObjectDB | None = None
) -> tuple[TaskSpec | None, list[Diagnostic]]:
    """A task from the text of a task file; (None, diagnostics) when it has errors."""
    diags: list[Diagnostic] = []
    if db is None:
        db, diags = load_db_checked()
    try:
        root = load_located(text, path)
    except YamlError as e:
        return None, [error(e.code, e.message, e.span, e.hint)]
    if root is None or not root.is_map:
        return None, [
            error("task-format", "a task file maps skill, world, outcomes, ...", Span(path, 1, 1))
        ]
    unknown_keys(root, TASK_KEYS, "task", "task-format", diags)
    sk, wv = root.get("skill"), root.get("world")
    if sk is None or wv is None:
        diags.append(error("task-format", "a task names its `skill` and its `world`", root.span))
        return None, diags
    skill = _skill_path(str(sk.value), Path(path))
    world, wd = load_world(str(wv.value), db, near=Path(path).resolve().parent)
    if world is None and [d.code for d in wd] == ["cannot-read"]:  # say it where it is named
        from sctc.objects.world import bundled_worlds

        name = str(wv.value)
        hint = did_you_mean(name, bundled_worlds()) or (
            f"name a world file, or a bundled world: {', '.join(bundled_worlds())}"
        )
        wd = [error("unknown-world", f"no world `{name}`", wv.span, hint)]
    diags += wd
    if world is None or world.scene is None:
        if world is not None:
            diags.append(error("task-format", "the task's world names no scene", wv.span))
        return None, diags
    bind: dict[str, str] = {}
    bv = root.get("bind")
    if bv is not None and bv.is_map:
        names = {i.name for i in world.instances}
        for role, rs in bv.keys:
            inst = str(bv.value[role].value)
            if inst not in names:
                diags.append(
                    error(
                        "task-role",
                        f"bind.{role}: the world has no `{inst}`",
                        rs,
                        did_you_mean(inst, names),
                    )
                )
            bind[role] = inst
    else:
        from sctc.objects.binding import bind_roles
        from sctc.verify import check_file

        res = check_file(skill, db, run_lint=False)
        if res.skill is None:
            diags.append(error("task-skill", f"the skill {skill} does not compile", sk.span))
            return None, diags
        b = bind_roles(res.skill, world, world.db or db)
        diags += list(b.diagnostics)
        bind = dict(b.roles)
    ctx = _Ctx(path, world, world.db or db, bind, diags)
    in_hand: tuple[str, ...]
    start, in_hand, back, start_role = "home", (), 0.15, None
    st = root.get("start")
    if st is not None and st.value not in (None, "home"):
        if not st.is_map or len(st.keys) == 0:
            ctx.err("task-format", "start is home, {in_hand: ROLE} or {before: ROLE}", st.span)
        elif st.get("in_hand") is not None:
            rv = st.get("in_hand")
            assert rv is not None
            if ctx.instance(str(rv.value), rv.span):
                start, in_hand = "in_hand", (str(rv.value),)
        elif st.get("before") is not None:
            rv = st.get("before")
            assert rv is not None
            if ctx.instance(str(rv.value), rv.span):
                start, in_hand, start_role = "before", (), str(rv.value)
            bk = st.get("back")
            if bk is not None:
                back = ctx.quantity(bk, U.LENGTH, "start.back") or back
        else:
            ctx.err("task-format", "start is home, {in_hand: ROLE} or {before: ROLE}", st.span)
    tracked: tuple[tuple[str, str], ...] = ()
    tv = root.get("tracked")
    if tv is not None and tv.is_map:
        for role, rs in tv.keys:
            ctx.instance(role, rs)
            tracked += ((role, str(tv.value[role].value)),)
    tm = root.get("timeout")
    timeout = ctx.quantity(tm, U.TIME, "timeout") if tm is not None else 120.0
    sf = root.get("safety_force")
    safety = ctx.quantity(sf, U.FORCE, "safety_force") if sf is not None else None
    items: list[Outcome] = []
    ov = root.get("outcomes")
    if ov is None or not ov.is_list or not ov.value:
        span = ov.span if ov is not None else root.span
        ctx.err(
            "task-format",
            "a task declares its `outcomes` (a list)",
            span,
            "for example `- skill: success`",
        )
    else:
        for item in ov.value:
            o = _outcome(ctx, item)
            if o is not None:
                items.append(o)
    vary = _vary(ctx, root.get("vary"))
    if any(d.is_error for d in diags):
        return None, diags
    crit = Outcomes(tuple(items))
    return (
        TaskSpec(
            name=Path(path).stem,
            skill=skill,
            scene=world.scene,
            world=world.path,
            binding=tuple(bind.items()),
            criterion=crit,
            timeout_s=float(timeout or 120.0),
            start=start,
            in_hand=in_hand,
            tracked=tracked,
            start_back=back,
            start_role=start_role,
            start_explicit=st is not None,
            safety_force=float(safety) if safety is not None else None,
            liquid=crit.liquid is not None,
            vary=vary,
        ),
        diags,
    )


def task_dirs() -> tuple[Path, ...]:
    """Folders of task files: the bundled ``models/tasks``, then each ``$SCTC_PATH``'s
    ``tasks/``."""
    dirs = [models_dir() / "tasks"]
    env = os.environ.get("SCTC_PATH", "")
    dirs += [Path(p) / "tasks" for p in env.split(os.pathsep) if p]
    return tuple(d for d in dirs if d.is_dir())


def load_task(path: str | Path, db: ObjectDB | None = None) -> TaskSpec:
    """A task file; raises :class:`TaskFileError` with its diagnostics."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise TaskFileError(
            [error("cannot-read", f"cannot read {p}: {exc}", Span(str(p), 1, 1))]
        ) from None
    task, diags = parse_task(text, str(p), db)
    if task is None:
        raise TaskFileError(diags)
    return task


def load_tasks(
    db: ObjectDB | None = None, broken: dict[str, list[Diagnostic]] | None = None
) -> dict[str, TaskSpec]:
    """Every task file on the search path, by name (a later folder's task of the same name
    is an error, not a silent override). With ``broken``, a file that does not load is
    left out and its diagnostics are put there, by name, instead of raising: one broken
    user file must not take every other task with it."""
    out: dict[str, TaskSpec] = {}
    for d in task_dirs():
        for f in sorted(d.glob("*.yaml")):
            try:
                if f.stem in out:
                    raise TaskFileError(
                        [
                            error(
                                "duplicate-task",
                                f"task `{f.stem}` is defined twice",
                                Span(str(f), 1, 1),
                            )
                        ]
                    )
                out[f.stem] = load_task(f, db)
            except TaskFileError as exc:
                if broken is None:
                    raise
                broken[f.stem] = list(exc.diagnostics)
    return out
