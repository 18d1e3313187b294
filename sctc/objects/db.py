"""Object classes with named frames and typed properties, and single inheritance.

Classes come from YAML files: the bundled ``models/objects/*.yaml``, then the ``objects/``
folder of each ``$SCTC_PATH`` root, then each folder named with ``--objects DIR`` (which
sets ``$SCTC_OBJECTS``). A class
is defined once; a user class may derive from a bundled one (``is: container``).

A property is a number with its unit, written ``65 cm``, ``80 deg`` or ``0.9 kg`` (a bare
number is dimensionless) and stored in SI units; skills read it as ``role.name``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from sctc.diagnostics import Diagnostic, did_you_mean, error
from sctc.ir import Span
from sctc.located_yaml import YamlError, load_located
from sctc.objects.class_file import _evaluated, parse_classes
from sctc.objects.class_file import parse_quantity as parse_quantity
from sctc.objects.db_types import CLASS_KEYS as CLASS_KEYS
from sctc.objects.db_types import HOLDING_PRESETS as HOLDING_PRESETS
from sctc.objects.db_types import RESERVED as RESERVED
from sctc.objects.db_types import ClassInfo as ClassInfo
from sctc.objects.db_types import FrameSpec as FrameSpec
from sctc.objects.db_types import ModelSpec as ModelSpec
from sctc.objects.db_types import ObjectDBError as ObjectDBError
from sctc.objects.db_types import Property as Property
from sctc.objects.expr import ExprError, Quantity
from sctc.paths import models_dir


@dataclass(frozen=True)
class ObjectDB:
    classes: tuple[ClassInfo, ...] = field(default=())
    _cache: dict = field(default_factory=dict, compare=False, hash=False, repr=False)

    def _get(self, name: str) -> ClassInfo | None:
        for c in self.classes:
            if c.name == name:
                return c
        return None

    def has(self, name: str) -> bool:
        return self._get(name) is not None

    def info(self, name: str) -> ClassInfo | None:
        return self._get(name)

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
        """All frames of a class, inherited ones overridden by the subclass's; frames written
        with property expressions are evaluated with this class's properties."""
        key = ("frames", name)
        if key in self._cache:
            return dict(self._cache[key])
        out: dict[str, FrameSpec] = {}
        for c in reversed(self.ancestry(name)):
            info = self._get(c)
            assert info is not None
            for f in info.frames:
                out[f.name] = f
        props = None
        for fname, f in out.items():
            if f.raw is not None:
                props = props if props is not None else self.quantities(name)
                try:
                    out[fname] = _evaluated(f, props)
                except ExprError:
                    pass  # reported by ``check_frames`` where the class is loaded
        self._cache[key] = out
        return dict(out)

    def quantities(self, name: str) -> dict[str, Quantity]:
        """The class's properties as expression operands [SI]."""
        return {p.name: Quantity(p.value, p.dim) for p in self.properties(name).values()}

    def model(self, name: str) -> tuple[str, ModelSpec] | None:
        """The nearest class in ``name``'s ancestry with a physical model, and that model."""
        for c in self.ancestry(name):
            info = self._get(c)
            if info is not None and info.model is not None:
                return c, info.model
        return None

    def override(self, name: str, props: tuple[Property, ...]) -> ObjectDB:
        """A database whose class ``name`` has ``props`` instead of its own of the same
        names (a world's own wheelchair user, whose class skills name directly)."""
        out = []
        for c in self.classes:
            if c.name == name:
                own = {p.name: p for p in c.properties}
                own.update({p.name: p for p in props})
                c = ClassInfo(
                    c.name,
                    c.parent,
                    c.doc,
                    c.frames,
                    tuple(own.values()),
                    c.span,
                    c.model,
                    c.hold,
                )
            out.append(c)
        return ObjectDB(tuple(out))

    def derive(self, name: str, parent: str, props: tuple[Property, ...]) -> ObjectDB:
        """A database with class ``name`` added: ``parent`` with ``props`` overridden (an
        instance's own sizes)."""
        base = self._get(parent)
        doc = base.doc if base is not None else ""
        cls = ClassInfo(name, parent, doc, (), props, None)
        return ObjectDB(self.classes + (cls,))

    def hold(self, name: str) -> str:
        """The hand preset that holds an object of class ``name`` (its own ``hold:``, the
        nearest ancestor's, else ``power``)."""
        for c in self.ancestry(name):
            info = self._get(c)
            if info is not None and info.hold is not None:
                return info.hold
        return "power"

    def properties(self, name: str) -> dict[str, Property]:
        """All properties of a class [SI], inherited ones overridden by the subclass's."""
        out: dict[str, Property] = {}
        for c in reversed(self.ancestry(name)):
            info = self._get(c)
            assert info is not None
            out.update({p.name: p for p in info.properties})
        return out


# ---------------------------------------------------------------------- parsing
def link(classes: list[ClassInfo], diags: list[Diagnostic]) -> ObjectDB:
    """One database from the classes of several files: each defined once, parents known."""
    seen: dict[str, ClassInfo] = {}
    for c in classes:
        if c.name in seen:
            first = seen[c.name].span
            diags.append(
                error(
                    "duplicate-class",
                    f"class `{c.name}` is defined twice",
                    c.span,
                    f"it is already defined at {first.path}:{first.line}; derive a new class "
                    f"from it instead (`my_{c.name}: {{is: {c.name}}}`)"
                    if first
                    else None,
                )
            )
            continue
        seen[c.name] = c
    db = ObjectDB(tuple(seen.values()))
    for c in db.classes:
        if c.parent and not db.has(c.parent):
            diags.append(
                error(
                    "unknown-class",
                    f"class `{c.name}` is a `{c.parent}`, which is not defined",
                    c.span,
                    did_you_mean(c.parent, db.names) or f"classes: {', '.join(db.names)}",
                )
            )
    check_frames(db, diags)
    for c in db.classes:  # a cycle in `is` would make ancestry stop early: say so
        cur, chain = c, [c.name]
        while cur.parent and db.has(cur.parent):
            if cur.parent in chain:
                diags.append(error("class-cycle", f"class `{c.name}` derives from itself", c.span))
                break
            chain.append(cur.parent)
            cur = db.info(cur.parent)  # type: ignore[assignment]
    return db


def check_frames(db: ObjectDB, diags: list[Diagnostic]) -> None:
    """A diagnostic at each frame expression that does not evaluate for a class that has
    the frame (its own, or a subclass whose properties change its dimension)."""
    seen: set[tuple[int, str]] = set()
    for c in db.classes:
        props = None
        for f in _own_and_inherited(db, c.name):
            if f.raw is None:
                continue
            props = props if props is not None else db.quantities(c.name)
            try:
                _evaluated(f, props)
            except ExprError as exc:
                key = (id(f), str(exc))
                if key not in seen:
                    seen.add(key)
                    diags.append(
                        error("frame-expression", f"frame `{f.name}` of `{c.name}`: {exc}", f.span)
                    )


def _own_and_inherited(db: ObjectDB, name: str) -> list[FrameSpec]:
    out: dict[str, FrameSpec] = {}
    for c in reversed(db.ancestry(name)):
        info = db.info(c)
        if info is not None:
            out.update({f.name: f for f in info.frames})
    return list(out.values())


def parse_db(data: object, source: str = "<db>") -> ObjectDB:
    """A database from already-loaded plain YAML data (no positions). Raises ObjectDBError."""
    import yaml

    text = yaml.safe_dump(data, sort_keys=False)
    diags: list[Diagnostic] = []
    try:
        root = load_located(text, source)
    except YamlError as e:
        raise ObjectDBError([error(e.code, e.message, e.span, e.hint)]) from None
    db = link(parse_classes(root, source, diags), diags)
    if diags:
        raise ObjectDBError(diags)
    return db


# ---------------------------------------------------------------------- files
def class_dirs(extra: tuple[str, ...] = ()) -> tuple[Path, ...]:
    """Folders of class files, in load order: bundled, ``$SCTC_PATH``'s ``objects/``, the
    folders of ``$SCTC_OBJECTS`` (``--objects DIR``), then ``extra``."""
    dirs = [models_dir() / "objects"]
    env = os.environ.get("SCTC_PATH", "")
    dirs += [Path(p) / "objects" for p in env.split(os.pathsep) if p]
    objs = os.environ.get("SCTC_OBJECTS", "")  # what `--objects DIR` sets
    dirs += [Path(p) for p in objs.split(os.pathsep) if p]
    dirs += [Path(p) for p in extra]
    out: list[Path] = []
    for d in dirs:
        r = d.resolve()
        if r.is_dir() and r not in out:
            out.append(r)
    return tuple(out)


def class_files(extra: tuple[str, ...] = ()) -> tuple[Path, ...]:
    return tuple(f for d in class_dirs(extra) for f in sorted(d.glob("*.yaml")))


@lru_cache(maxsize=16)
def _load(files: tuple[tuple[str, int], ...]) -> tuple[ObjectDB, tuple[Diagnostic, ...]]:
    diags: list[Diagnostic] = []
    classes: list[ClassInfo] = []
    for path, _mtime in files:
        try:
            text = Path(path).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            diags.append(error("cannot-read", f"cannot read {path}: {exc}", Span(path, 1, 1)))
            continue
        try:
            root = load_located(text, path)
        except YamlError as e:
            diags.append(error(e.code, e.message, e.span, e.hint))
            continue
        classes += parse_classes(root, path, diags)
    return link(classes, diags), tuple(diags)


def load_db_checked(
    extra: tuple[str, ...] = (), path: str | None = None
) -> tuple[ObjectDB, list[Diagnostic]]:
    """All classes on the search path (or only the file ``path``) and what is wrong with
    them. The database holds every class that loaded."""
    files = (Path(path),) if path else class_files(tuple(extra))
    stamp = []
    for f in files:
        try:
            stamp.append((str(f), f.stat().st_mtime_ns))
        except OSError:
            stamp.append((str(f), -1))
    db, diags = _load(tuple(stamp))
    return db, list(diags)


def load_db(path: str | None = None, extra: tuple[str, ...] = ()) -> ObjectDB:
    """The object database; raises :class:`ObjectDBError` if any class file is wrong."""
    db, diags = load_db_checked(tuple(extra), path)
    if diags:
        raise ObjectDBError(diags)
    return db
