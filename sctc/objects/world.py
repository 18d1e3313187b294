"""World files: a base scene, the object instances it holds, their classes and poses, and
how the robot starts.

A world names its base scene (``kitchen``, ``drawer``, ``door``, an MJCF file of its own
that includes ``edan/scene.xml``; by default ``edan``, the robot alone on a floor) and its
objects. An object is either one of the scene's own (the scene declares them with their
classes, in its MJCF's ``<custom><text name="sctc.objects" data="thermos:thermos"/>``)
or is built from its class's physical model (``model: {builder: cup}``,
sctc.objects.models), with the instance's own ``params`` (``height: 12 cm``). The rest of a
scene (a table, walls) is furniture: a world cannot move it, and no object may take its
name. Every problem is a diagnostic with the file, line and column, never an exception.

``wheelchair: {xyz, rpy, params: {sitting_height: 80 cm}}`` places the chair and sizes the
person seated in it (the ``wheelchair`` class's properties: their frames and keep-out
volumes follow). ``start`` says how an episode begins: ``home`` (the arm at home),
``{arm: [7 angles]}``, ``{before: OBJECT, back: 20 cm}`` (the hand turned towards the
object's grasp frame) or ``{in_hand: OBJECT}`` (held through a real contact grasp).
"""

from __future__ import annotations

import os
from pathlib import Path

from sctc.diagnostics import Diagnostic, did_you_mean, error
from sctc.ir import IDENTITY, Pose, Span
from sctc.ir import units as U
from sctc.located_yaml import LV, YamlError, load_located, numbers, unknown_keys
from sctc.objects.db import ObjectDB, Property, load_db, parse_quantity
from sctc.objects.scene_info import scene_bodies as scene_bodies
from sctc.objects.scene_info import scene_objects as scene_objects
from sctc.objects.world_types import Instance as Instance
from sctc.objects.world_types import World as World
from sctc.objects.world_types import WorldStart as WorldStart
from sctc.paths import SCENES, models_dir

WORLD_KEYS = ("scene", "wheelchair", "objects", "start")
INSTANCE_KEYS = ("class", "xyz", "rpy", "in_hand", "params")
START_KINDS = ("home", "arm", "before", "in_hand")
N_ARM = 7
# a builder parameter's dimension (sctc.objects.models.Param.dim) -> the units it accepts
_PARAM_DIMS: dict[str, tuple[U.Dim, ...]] = {
    "length": (U.LENGTH,),
    "angle": (U.ANGLE,),
    "mass": (U.MASS,),
    "count": (U.NONE,),
    "none": (U.NONE,),
    "stiffness": (U.ROT_STIFFNESS, U.LIN_STIFFNESS, U.NONE),
    "damping": (
        U.Dim(length=1, time=1, angle=-1, force=1),
        U.Dim(length=-1, time=1, force=1),
        U.NONE,
    ),
}


def resolve_world_path(name_or_path: str, near: Path | None = None) -> Path:
    """A path (relative to the folder ``near``, else to the current one), or the name of a
    world in a ``$SCTC_PATH`` root's ``worlds/`` or the bundled ones (``kitchen`` ->
    models/worlds/kitchen.yaml)."""
    p = Path(name_or_path)
    if near is not None and not p.is_absolute() and (near / p).exists():
        return near / p
    if p.exists():
        return p
    roots = [Path(r) / "worlds" for r in os.environ.get("SCTC_PATH", "").split(os.pathsep) if r]
    for d in roots + [models_dir() / "worlds"]:
        named = d / f"{name_or_path}.yaml"
        if named.exists():
            return named
    return p


def bundled_worlds() -> tuple[str, ...]:
    return tuple(sorted(p.stem for p in (models_dir() / "worlds").glob("*.yaml")))


def _pose(v: LV, where: str, diags: list[Diagnostic]) -> Pose:
    xyz = numbers(v.get("xyz"), 3, f"{where}.xyz [m]", "world-pose", diags)
    rpy = numbers(v.get("rpy"), 3, f"{where}.rpy [rad]", "world-pose", diags)
    return Pose(xyz, rpy)  # type: ignore[arg-type]


def _params(
    name: str, cls: str, pv: LV, db: ObjectDB, diags: list[Diagnostic], models: bool = True
) -> tuple[Property, ...]:
    """An instance's own properties: the class's (with their dimension) or its model's
    builder parameters (not checked without ``models``: that needs MuJoCo)."""
    if pv.value is None:
        return ()
    if not pv.is_map:
        diags.append(error("world-format", f"objects.{name}.params: expected name: value", pv.span))
        return ()
    props = db.properties(cls)
    bparams: dict = {}
    found = db.model(cls)
    if found is not None and found[1].builder and models:
        from sctc.objects.models import builder

        b = builder(found[1].builder)
        bparams = {p.name: p for p in b.params} if b is not None else {}
    out = []
    for pname, ps in pv.keys:
        v = pv.value[pname]
        unchecked = not models and pname not in props
        if pname not in props and pname not in bparams and not unchecked:
            known = sorted(set(props) | set(bparams))
            diags.append(
                error(
                    "unknown-param",
                    f"`{cls}` has no property `{pname}`",
                    ps,
                    did_you_mean(pname, known) or f"its properties: {', '.join(known) or 'none'}",
                )
            )
            continue
        try:
            value, dim = parse_quantity(v.value)
        except ValueError as exc:
            diags.append(error("property-value", f"objects.{name}.params.{pname}: {exc}", v.span))
            continue
        if pname in props:
            want: tuple[U.Dim, ...] = (props[pname].dim,)
        elif unchecked:
            want = ()
        else:
            want = _PARAM_DIMS.get(bparams[pname].dim, ())
        if want and dim not in want and not (dim == U.NONE and U.NONE in want):
            diags.append(
                error(
                    "property-value",
                    f"objects.{name}.params.{pname} is {U.describe(want[0])}, got {v.value!r}",
                    v.span,
                    f"write it with its unit, as the class does: "
                    f"{props[pname].text if pname in props else ''}".rstrip(": "),
                )
            )
            continue
        out.append(Property(pname, value, dim, str(v.value), v.span))
    return tuple(out)


def _model_ok(name: str, cls: str, span: Span, db: ObjectDB, diags: list[Diagnostic]) -> bool:
    """The class of a built instance has a model that can be built; else a diagnostic."""
    found = db.model(cls)
    if found is None:
        return False
    owner, model = found
    if model.builder is not None:
        from sctc.objects.models import builders

        known = builders()
        if model.builder not in known:
            diags.append(
                error(
                    "unknown-builder",
                    f"class `{owner}` names the unknown builder `{model.builder}`",
                    model.span or span,
                    did_you_mean(model.builder, known) or f"builders: {', '.join(sorted(known))}",
                )
            )
            return False
    elif model.mjcf is not None and not Path(model.mjcf).is_file():
        diags.append(
            error(
                "cannot-read",
                f"class `{owner}`'s model {model.mjcf} does not exist",
                model.span or span,
            )
        )
        return False
    return True


def _instance(
    name: str,
    key_span: Span,
    body: LV,
    scene: str,
    db: ObjectDB,
    diags: list[Diagnostic],
    models: bool = True,
) -> tuple[Instance | None, ObjectDB]:
    where = f"objects.{name}"
    if not body.is_map or body.get("class") is None:
        diags.append(
            error(
                "world-format",
                f"object `{name}` needs a `class`",
                body.span if body.is_map else key_span,
                f"write `{name}: {{class: ..., xyz: [x, y, z], rpy: [r, p, y]}}`",
            )
        )
        return None, db
    unknown_keys(body, INSTANCE_KEYS, f"object `{name}`", "world-format", diags)
    cls_lv = body.get("class")
    assert cls_lv is not None
    cls = str(cls_lv.value)
    if not db.has(cls):
        diags.append(
            error(
                "unknown-class",
                f"object `{name}` has unknown class `{cls}`",
                cls_lv.span,
                did_you_mean(cls, db.names) or f"classes: {', '.join(sorted(db.names))}",
            )
        )
        return None, db
    objects = scene_objects(scene)
    built = name not in objects
    if not built:
        want = objects[name]
        if db.has(want) and not db.is_a(cls, want):
            diags.append(
                error(
                    "wrong-class",
                    f"`{name}` in scene `{scene}` is a `{want}`; `{cls}` is not",
                    cls_lv.span,
                    f"use class `{want}` or a class derived from it",
                )
            )
            return None, db
    else:
        placeable = ", ".join(sorted(objects)) or "none"
        taken = [b for b in scene_bodies(scene) if b == name or b.startswith(name + "_")]
        if taken:
            diags.append(
                error(
                    "name-taken",
                    f"scene `{scene}` already has a body `{taken[0]}`: an object named `{name}` "
                    "would take the scene's furniture for its own",
                    key_span,
                    "give the object another name"
                    + (f"; the objects of `{scene}` are: {placeable}" if objects else ""),
                )
            )
            return None, db
        if db.model(cls) is None:
            diags.append(
                error(
                    "no-model",
                    f"`{name}` is not an object of scene `{scene}`, and class `{cls}` has no "
                    "physical model to build it from",
                    cls_lv.span,
                    (f"the objects of `{scene}` are: {placeable}; " if objects else "")
                    + "or give the class a `model: {builder: ...}` (`sctc objects --builders` "
                    "lists them)",
                )
            )
            return None, db
        if models and not _model_ok(name, cls, cls_lv.span, db, diags):
            return None, db
    hand = body.get("in_hand")
    if hand is not None and not isinstance(hand.value, bool):
        diags.append(error("world-format", f"{where}.in_hand: expected true or false", hand.span))
    in_hand = bool(hand.value) if hand is not None and isinstance(hand.value, bool) else False
    pv = body.get("params")
    own = _params(name, cls, pv, db, diags, models) if pv is not None else ()
    icls, base = cls, ""
    if own:
        icls, base = f"{cls}@{name}", cls
        db = db.derive(icls, cls, own)
    inst = Instance(name, icls, _pose(body, where, diags), in_hand, key_span, base, built)
    return inst, db


def _start(sv: LV, names: set[str], diags: list[Diagnostic]) -> WorldStart | None:
    if sv.value in (None, "home"):
        return WorldStart("home", span=sv.span)
    if not sv.is_map or len(sv.keys) != 1 or sv.keys[0][0] not in START_KINDS[1:]:
        diags.append(
            error(
                "world-format",
                "start is home, {arm: [7 angles]}, "
                "{before: OBJECT, back: 20 cm} or {in_hand: OBJECT}",
                sv.span,
            )
        )
        return None
    kind = sv.keys[0][0]
    v: LV = sv.value[kind]
    if kind == "arm":
        items = v.value if isinstance(v.value, list) else None
        if items is None or len(items) != N_ARM:
            diags.append(
                error(
                    "world-format",
                    f"start.arm: expected {N_ARM} joint angles "
                    "(`[0, 30 deg, ...]`; bare numbers are radians)",
                    v.span,
                )
            )
            return None
        q = []
        for x in items:
            try:
                val, dim = parse_quantity(x.value)
            except ValueError as exc:
                diags.append(error("world-pose", f"start.arm: {exc}", x.span))
                return None
            if dim not in (U.ANGLE, U.NONE):
                diags.append(error("world-pose", f"start.arm: {x.value!r} is not an angle", x.span))
                return None
            q.append(val)
        return WorldStart("arm", arm_q=tuple(q), span=sv.span)
    inst = str(v.value)
    if inst not in names:
        diags.append(
            error(
                "unknown-object",
                f"start.{kind}: the world has no object `{inst}`",
                v.span,
                did_you_mean(inst, names) or f"its objects: {', '.join(sorted(names)) or 'none'}",
            )
        )
        return None
    return WorldStart(kind, inst, span=sv.span)


def load_world(
    name_or_path: str, db: ObjectDB | None = None, models: bool = True, near: Path | None = None
) -> tuple[World | None, list[Diagnostic]]:
    """Load a world file (a path, or a bundled world's name). Returns the world (None when it
    cannot be read at all) and its diagnostics; instances with errors are left out.
    ``models=False`` leaves the built objects' models (builders, their parameters)
    unchecked, which needs MuJoCo: for readers of poses and classes only (the linter)."""
    db = db or load_db()
    p = resolve_world_path(name_or_path, near)
    path = str(p)
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        why = getattr(exc, "strerror", None) or str(exc)
        return None, [
            error(
                "cannot-read",
                f"cannot read world {path}: {why}",
                Span(path, 1, 1),
                f"name a file, or a bundled world: {', '.join(bundled_worlds())}",
            )
        ]
    try:
        root = load_located(text, path)
    except YamlError as e:
        return None, [error(e.code, e.message, e.span, e.hint)]
    if root is None or not root.is_map:
        return None, [
            error(
                "world-format",
                "a world file maps `scene`, `wheelchair`, `objects` and `start`",
                root.span if root is not None else Span(path, 1, 1),
            )
        ]
    diags: list[Diagnostic] = []
    unknown_keys(root, WORLD_KEYS, "world", "world-format", diags)
    scene = "edan"  # the robot alone on a floor
    sv = root.get("scene")
    if sv is not None and sv.value is not None:
        scene = str(sv.value)
        if scene.endswith(".xml"):
            f = Path(scene)
            f = f if f.is_absolute() else p.resolve().parent / f
            if not f.is_file():
                diags.append(
                    error(
                        "unknown-scene",
                        f"the scene file {f} does not exist",
                        sv.span,
                        f"or use a bundled scene: {', '.join(SCENES)}",
                    )
                )
                return None, diags
            scene = str(f)
        elif scene not in SCENES:
            diags.append(
                error(
                    "unknown-scene",
                    f"unknown scene `{scene}`",
                    sv.span,
                    did_you_mean(scene, SCENES)
                    or f"scenes: {', '.join(SCENES)}, or an MJCF file (`my_room.xml`)",
                )
            )
            return None, diags
    instances = []
    objects = root.get("objects")
    if objects is not None and objects.value is not None:
        if not objects.is_map:
            diags.append(
                error("world-format", "`objects` must map names to instances", objects.span)
            )
        else:
            for name, ks in objects.keys:
                if name in ("wheelchair", "ee", "world"):
                    diags.append(
                        error(
                            "name-taken",
                            f"`{name}` names the robot's own frames; give the object another name",
                            ks,
                        )
                    )
                    continue
                lv = objects.value[name]
                inst, db = _instance(name, ks, lv, scene, db, diags, models)
                if inst is not None:
                    instances.append(inst)
    chair = IDENTITY
    cv = root.get("wheelchair")
    if cv is not None:
        if cv.is_map:
            unknown_keys(cv, ("xyz", "rpy", "params"), "wheelchair", "world-format", diags)
            chair = _pose(cv, "wheelchair", diags)
            pv = cv.get("params")  # the seated user's sizes (sitting height, ...)
            own = _params("wheelchair", "wheelchair", pv, db, diags) if pv is not None else ()
            if own:
                db = db.override("wheelchair", own)
        else:
            diags.append(
                error("world-pose", "wheelchair: expected {xyz: [..], rpy: [..]}", cv.span)
            )
    start = None
    st = root.get("start")
    if st is not None:
        start = _parse_start(st, {i.name for i in instances}, diags)
    return World(path, scene, chair, tuple(instances), start, db), diags


def _parse_start(st: LV, names: set[str], diags: list[Diagnostic]) -> WorldStart | None:
    """``start``: home, ``{arm: [..]}``, ``{before: OBJECT, back: 20 cm}``, ``{in_hand: X}``."""
    if st.is_map and st.get("before") is not None:
        unknown_keys(st, ("before", "back"), "start", "world-format", diags)
        one = LV({"before": st.value["before"]}, st.span, (("before", st.key_span("before")),))
        got = _start(one, names, diags)
        b = st.get("back")
        if got is not None and b is not None:
            try:
                val, dim = parse_quantity(b.value)
            except ValueError as exc:
                diags.append(error("world-pose", f"start.back: {exc}", b.span))
                return None
            if dim != U.LENGTH:
                diags.append(error("world-pose", "start.back is a length (`20 cm`)", b.span))
                return None
            got = WorldStart("before", got.instance, val, span=st.span)
        return got
    return _start(st, names, diags)
