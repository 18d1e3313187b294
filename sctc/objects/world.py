"""World files: a base scene, the object instances it holds, their classes and poses.

A world names its scene (``kitchen``, ``drawer``, ``door``; the robot alone is ``edan``)
and places the scene's objects, which the scene declares with their classes (its MJCF's
``<custom><text name="sctc.objects" data="thermos:thermos mug:mug"/>``). The rest of a
scene (a table, walls) is furniture: a world cannot move it. Every problem is a diagnostic
with the file, line and column, never an exception.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from sctc.diagnostics import Diagnostic, did_you_mean, error
from sctc.ir import IDENTITY, Pose, Span
from sctc.located_yaml import LV, YamlError, load_located, numbers, unknown_keys
from sctc.objects.db import ObjectDB, load_db
from sctc.paths import SCENES, models_dir, scene_path

WORLD_KEYS = ("scene", "wheelchair", "objects")
INSTANCE_KEYS = ("class", "xyz", "rpy", "in_hand")


@dataclass(frozen=True)
class Instance:
    name: str
    cls: str
    pose: Pose = IDENTITY
    in_hand: bool = False
    span: Span | None = None  # where the instance is written


@dataclass(frozen=True)
class World:
    path: str
    scene: str | None
    wheelchair: Pose
    instances: tuple[Instance, ...]

    def instance(self, name: str) -> Instance:
        for i in self.instances:
            if i.name == name:
                return i
        raise KeyError(name)


def resolve_world_path(name_or_path: str) -> Path:
    """A path, or the name of a bundled world (``kitchen`` -> models/worlds/kitchen.yaml)."""
    p = Path(name_or_path)
    if p.exists():
        return p
    bundled = models_dir() / "worlds" / f"{name_or_path}.yaml"
    return bundled if bundled.exists() else p


def bundled_worlds() -> tuple[str, ...]:
    return tuple(sorted(p.stem for p in (models_dir() / "worlds").glob("*.yaml")))


@lru_cache(maxsize=16)
def scene_objects(scene: str) -> dict[str, str]:
    """The objects scene ``scene`` lets a world place: instance -> class (read from its MJCF
    without compiling it). Empty for the robot alone."""
    path = scene_path(scene)
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError):
        return {}
    for text in root.iter("text"):
        if text.get("name") == "sctc.objects":
            pairs = (item.split(":", 1) for item in (text.get("data") or "").split())
            return {name: cls for name, cls in pairs}
    return {}


def _pose(v: LV, where: str, diags: list[Diagnostic]) -> Pose:
    xyz = numbers(v.get("xyz"), 3, f"{where}.xyz [m]", "world-pose", diags)
    rpy = numbers(v.get("rpy"), 3, f"{where}.rpy [rad]", "world-pose", diags)
    return Pose(xyz, rpy)  # type: ignore[arg-type]


def _instance(
    name: str, key_span: Span, body: LV, scene: str | None, db: ObjectDB, diags: list[Diagnostic]
) -> Instance | None:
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
        return None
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
        return None
    if scene is not None:
        objects = scene_objects(scene)
        placeable = ", ".join(sorted(objects)) or "none"
        if name not in objects:
            diags.append(
                error(
                    "unknown-object",
                    f"scene `{scene}` has no object `{name}` a world can place",
                    key_span,
                    did_you_mean(name, objects)
                    or f"the objects of `{scene}` are: {placeable}; the rest of the scene "
                    "(its furniture) stays where the scene puts it",
                )
            )
            return None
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
            return None
    hand = body.get("in_hand")
    if hand is not None and not isinstance(hand.value, bool):
        diags.append(error("world-format", f"{where}.in_hand: expected true or false", hand.span))
    in_hand = bool(hand.value) if hand is not None and isinstance(hand.value, bool) else False
    return Instance(name, cls, _pose(body, where, diags), in_hand, key_span)


def load_world(
    name_or_path: str, db: ObjectDB | None = None
) -> tuple[World | None, list[Diagnostic]]:
    """Load a world file (a path, or a bundled world's name). Returns the world (None when it
    cannot be read at all) and its diagnostics; instances with errors are left out."""
    db = db or load_db()
    p = resolve_world_path(name_or_path)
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
                "a world file maps `scene`, `wheelchair` and `objects`",
                root.span if root is not None else Span(path, 1, 1),
            )
        ]
    diags: list[Diagnostic] = []
    unknown_keys(root, WORLD_KEYS, "world", "world-format", diags)
    scene = None
    sv = root.get("scene")
    if sv is not None and sv.value is not None:
        scene = str(sv.value)
        if scene not in SCENES:
            diags.append(
                error(
                    "unknown-scene",
                    f"unknown scene `{scene}`",
                    sv.span,
                    did_you_mean(scene, SCENES) or f"scenes: {', '.join(SCENES)}",
                )
            )
            scene = None
    instances = []
    objects = root.get("objects")
    if objects is not None and objects.value is not None:
        if not objects.is_map:
            diags.append(
                error("world-format", "`objects` must map names to instances", objects.span)
            )
        else:
            for name, ks in objects.keys:
                inst = _instance(name, ks, objects.value[name], scene, db, diags)  # type: ignore[index]
                if inst is not None:
                    instances.append(inst)
    chair = IDENTITY
    cv = root.get("wheelchair")
    if cv is not None:
        if cv.is_map:
            unknown_keys(cv, ("xyz", "rpy"), "wheelchair", "world-format", diags)
            chair = _pose(cv, "wheelchair", diags)
        else:
            diags.append(
                error("world-pose", "wheelchair: expected {xyz: [..], rpy: [..]}", cv.span)
            )
    return World(path, scene, chair, tuple(instances)), diags
