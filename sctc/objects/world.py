"""World files: the object instances a scene holds, their classes and poses."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from sctc.diagnostics import Diagnostic, error
from sctc.ir import IDENTITY, Pose, Span
from sctc.objects.db import ObjectDB, load_db
from sctc.paths import models_dir


@dataclass(frozen=True)
class Instance:
    name: str
    cls: str
    pose: Pose = IDENTITY
    in_hand: bool = False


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


def _pose(v: object, where: str, path: str, diags: list[Diagnostic]) -> Pose:
    if not isinstance(v, dict):
        diags.append(
            error("world-pose", f"{where}: expected {{xyz: [..], rpy: [..]}}", Span(path, 0, 0))
        )
        return IDENTITY
    out = []
    for key in ("xyz", "rpy"):
        x = v.get(key, [0, 0, 0])
        if not (
            isinstance(x, list)
            and len(x) == 3
            and all(isinstance(e, (int, float)) and not isinstance(e, bool) for e in x)
        ):
            diags.append(
                error("world-pose", f"{where}.{key}: expected three numbers", Span(path, 0, 0))
            )
            x = [0, 0, 0]
        out.append(tuple(float(e) for e in x))
    return Pose(out[0], out[1])  # type: ignore[arg-type]


def load_world(
    name_or_path: str, db: ObjectDB | None = None
) -> tuple[World | None, list[Diagnostic]]:
    db = db or load_db()
    p = resolve_world_path(name_or_path)
    path = str(p)
    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except OSError as exc:
        return None, [
            error(
                "cannot-read",
                f"cannot read world {path}: {exc.strerror}",
                Span(path, 0, 0),
                "name a file, or a bundled world: kitchen, drawer, door",
            )
        ]
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark else 1
        return None, [
            error(
                "yaml-syntax",
                f"world file is not valid YAML: {exc}".splitlines()[0],
                Span(path, line, 1),
            )
        ]
    diags: list[Diagnostic] = []
    if not isinstance(data, dict):
        return None, [
            error("world-format", "a world file maps `objects` to instances", Span(path, 1, 1))
        ]
    instances = []
    objects = data.get("objects") or {}
    if not isinstance(objects, dict):
        return None, [
            error("world-format", "`objects` must map names to instances", Span(path, 1, 1))
        ]
    for name, body in objects.items():
        if not isinstance(body, dict) or "class" not in body:
            diags.append(
                error("world-format", f"object `{name}` needs a `class`", Span(path, 0, 0))
            )
            continue
        cls = str(body["class"])
        if not db.has(cls):
            diags.append(
                error(
                    "unknown-class", f"object `{name}` has unknown class `{cls}`", Span(path, 0, 0)
                )
            )
            continue
        instances.append(
            Instance(
                str(name),
                cls,
                _pose(body, f"objects.{name}", path, diags),
                bool(body.get("in_hand", False)),
            )
        )
    chair = _pose(data.get("wheelchair", {}), "wheelchair", path, diags)
    scene = data.get("scene")
    return World(path, str(scene) if scene else None, chair, tuple(instances)), diags
