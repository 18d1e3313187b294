"""Object classes with named frames and properties, and single inheritance."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import yaml

from sctc.ir import IDENTITY, Pose
from sctc.paths import models_dir


class ObjectDBError(ValueError):
    """The object database file is malformed; the message names the class and field."""


@dataclass(frozen=True)
class FrameSpec:
    """A class frame: a constant offset from the object origin, or a derived facing frame."""

    name: str
    offset: Pose = IDENTITY
    facing_body: str | None = None  # frame of the same object
    facing_toward: tuple[str, str] | None = None  # (role, frame); role "goal" = skill target


@dataclass(frozen=True)
class ClassInfo:
    name: str
    parent: str | None
    doc: str = ""
    frames: tuple[FrameSpec, ...] = ()
    properties: tuple[tuple[str, float], ...] = ()


@dataclass(frozen=True)
class ObjectDB:
    classes: tuple[ClassInfo, ...] = field(default=())

    def _get(self, name: str) -> ClassInfo | None:
        for c in self.classes:
            if c.name == name:
                return c
        return None

    def has(self, name: str) -> bool:
        return self._get(name) is not None

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.classes)

    def ancestry(self, name: str) -> tuple[str, ...]:
        """``thermos`` -> ("thermos", "bottle", "container", "object")."""
        out: list[str] = []
        cur = self._get(name)
        while cur is not None and cur.name not in out:
            out.append(cur.name)
            cur = self._get(cur.parent) if cur.parent else None
        return tuple(out)

    def is_a(self, cls: str, base: str) -> bool:
        return base in self.ancestry(cls)

    def frames(self, name: str) -> dict[str, FrameSpec]:
        """All frames of a class, inherited ones overridden by the subclass's."""
        out: dict[str, FrameSpec] = {}
        for c in reversed(self.ancestry(name)):
            info = self._get(c)
            assert info is not None
            for f in info.frames:
                out[f.name] = f
        return out

    def properties(self, name: str) -> dict[str, float]:
        out: dict[str, float] = {}
        for c in reversed(self.ancestry(name)):
            info = self._get(c)
            assert info is not None
            out.update(dict(info.properties))
        return out


def _vec3(v: object, where: str) -> tuple[float, float, float]:
    if not (isinstance(v, list) and len(v) == 3 and all(isinstance(x, (int, float)) for x in v)):
        raise ObjectDBError(f"{where}: expected a list of three numbers, got {v!r}")
    return (float(v[0]), float(v[1]), float(v[2]))


def parse_db(data: object, source: str = "<db>") -> ObjectDB:
    if not isinstance(data, dict):
        raise ObjectDBError(f"{source}: the top level must map class names to classes")
    classes: list[ClassInfo] = []
    for name, body in data.items():
        if not isinstance(body, dict):
            raise ObjectDBError(f"{source}: class `{name}` must be a mapping")
        frames: list[FrameSpec] = []
        for fname, fb in (body.get("frames") or {}).items():
            fb = fb or {}
            where = f"{source}: {name}.frames.{fname}"
            if "facing" in fb:
                fc = fb["facing"]
                toward = fc.get("toward")
                if not (isinstance(toward, list) and len(toward) == 2):
                    raise ObjectDBError(f"{where}.facing.toward: expected [role, frame]")
                frames.append(
                    FrameSpec(
                        str(fname),
                        IDENTITY,
                        str(fc.get("body", "origin")),
                        (str(toward[0]), str(toward[1])),
                    )
                )
            else:
                xyz = _vec3(fb.get("xyz", [0, 0, 0]), where + ".xyz")
                rpy = _vec3(fb.get("rpy", [0, 0, 0]), where + ".rpy")
                frames.append(FrameSpec(str(fname), Pose(xyz, rpy)))
        props = tuple(
            (str(k), float(v))
            for k, v in (body.get("properties") or {}).items()
            if isinstance(v, (int, float))
        )
        parent = body.get("is")
        classes.append(
            ClassInfo(
                str(name),
                str(parent) if parent else None,
                str(body.get("doc", "")),
                tuple(frames),
                props,
            )
        )
    db = ObjectDB(tuple(classes))
    for c in classes:
        if c.parent and not db.has(c.parent):
            raise ObjectDBError(
                f"{source}: class `{c.name}` is a `{c.parent}`, which is not defined"
            )
    return db


@lru_cache(maxsize=8)
def load_db(path: str | None = None) -> ObjectDB:
    """Load the object database (default: the bundled ``models/objects/classes.yaml``)."""
    p = Path(path) if path else models_dir() / "objects" / "classes.yaml"
    with open(p, encoding="utf-8") as fh:
        data = yaml.safe_load(fh)
    return parse_db(data, str(p))
