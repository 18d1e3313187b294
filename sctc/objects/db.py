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
import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from sctc.analyze import units as U
from sctc.diagnostics import Diagnostic, did_you_mean, error
from sctc.errors import SctcError
from sctc.ir import IDENTITY, Pose, Span
from sctc.located_yaml import LV, YamlError, load_located, unknown_keys
from sctc.objects.expr import ExprError, Quantity, coordinate
from sctc.paths import models_dir

# names a property may not take: they already mean something after `role.`
RESERVED = frozenset(
    {"x", "y", "z", "roll", "pitch", "yaw", "alpha", "beta", "gamma", "position", "orientation"}
)
CLASS_KEYS = ("is", "doc", "frames", "properties", "model", "hold")
# the hand presets that hold an object (`hold:` of a class: how the hand takes it)
HOLDING_PRESETS = ("power", "pinch", "hook", "hold")
_QUANTITY = re.compile(r"^\s*([-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)\s*([A-Za-z*/]*)\s*$")


class ObjectDBError(SctcError, ValueError):
    """The object classes do not load; ``diagnostics`` say where and why."""

    def __init__(self, diagnostics: list[Diagnostic]):
        self.diagnostics = diagnostics
        first = diagnostics[0] if diagnostics else None
        where = f"{first.span.path}:{first.span.line}: " if first and first.span else ""
        super().__init__(where + (first.message if first else "object classes do not load"))


@dataclass(frozen=True)
class FrameSpec:
    """A class frame: a constant offset from the object origin, or a derived facing frame.

    ``raw`` keeps the six coordinates as written (x, y, z [m], roll, pitch, yaw [rad]) when
    any is an expression of the class's properties (``height / 2``); ``offset`` is then
    evaluated for the class that uses the frame (a subclass's or an instance's sizes).
    ``on`` (written ``part:``) names the part of the object's model the frame rides on (a
    door's ``leaf``); None is the model's default part."""

    name: str
    offset: Pose = IDENTITY
    facing_body: str | None = None  # frame of the same object
    facing_toward: tuple[str, str] | None = None  # (role, frame); role "goal" = skill target
    raw: tuple[object, ...] | None = None
    on: str | None = None
    span: Span | None = None


@dataclass(frozen=True)
class ModelSpec:
    """A class's physical model: a parametric ``builder`` (sctc.objects.models) or an MJCF
    file (``mjcf``, an absolute path) whose first body is the object."""

    builder: str | None = None
    mjcf: str | None = None
    span: Span | None = None


@dataclass(frozen=True)
class Property:
    """A typed property: ``value`` in SI units, its dimension, and how it was written."""

    name: str
    value: float
    dim: U.Dim = U.NONE
    text: str = ""
    span: Span | None = None


@dataclass(frozen=True)
class ClassInfo:
    name: str
    parent: str | None
    doc: str = ""
    frames: tuple[FrameSpec, ...] = ()
    properties: tuple[Property, ...] = ()
    span: Span | None = None  # where the class is defined
    model: ModelSpec | None = None
    hold: str | None = None  # the hand preset that holds it (None: the parent's, or power)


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
def parse_quantity(v: object) -> tuple[float, U.Dim]:
    """``"65 cm"`` -> (0.65, LENGTH); a bare number is dimensionless. Raises ValueError."""
    if isinstance(v, bool) or v is None:
        raise ValueError(f"expected a number with its unit, got {v!r}")
    if isinstance(v, (int, float)):
        return float(v), U.NONE
    m = _QUANTITY.match(str(v))
    if not m:
        raise ValueError(f"expected a number with its unit (`65 cm`, `80 deg`), got {v!r}")
    value = float(m.group(1))
    if not m.group(2):
        return value, U.NONE
    try:
        scale, dim = U.parse_unit(m.group(2))
    except U.UnitError as exc:
        raise ValueError(f"{exc} in {v!r}") from None
    return value * scale, dim


def _evaluated(f: FrameSpec, props: dict[str, Quantity]) -> FrameSpec:
    """``f`` with its raw coordinates evaluated with ``props``. Raises ExprError."""
    assert f.raw is not None
    v = [coordinate(x, props, U.LENGTH if i < 3 else U.ANGLE) for i, x in enumerate(f.raw)]
    return FrameSpec(
        f.name,
        Pose(tuple(v[:3]), tuple(v[3:])),
        f.facing_body,  # type: ignore[arg-type]
        f.facing_toward,
        f.raw,
        f.on,
        f.span,
    )


def _coords(v: LV | None, where: str, diags: list[Diagnostic]) -> tuple[object, ...] | None:
    """Three coordinates: plain numbers, or expression strings (kept raw)."""
    if v is None:
        return (0.0, 0.0, 0.0)
    items = v.value if isinstance(v.value, list) else None
    ok = items is not None and len(items) == 3
    if ok:
        for x in items:  # type: ignore[union-attr]
            if isinstance(x.value, bool) or not isinstance(x.value, (int, float, str)):
                ok = False
    if not ok:
        diags.append(
            error(
                "class-format",
                f"{where}: expected 3 numbers or expressions of "
                f"the class's properties, got {v.plain()!r}",
                v.span,
            )
        )
        return None
    return tuple(x.value for x in items)  # type: ignore[union-attr]


def _frame(cls: str, fname: str, fb: LV, diags: list[Diagnostic]) -> FrameSpec | None:
    where = f"{cls}.frames.{fname}"
    if fb.value is None:
        return FrameSpec(fname, span=fb.span)
    if not fb.is_map:
        diags.append(error("class-format", f"{where}: expected {{xyz: [..], rpy: [..]}}", fb.span))
        return None
    unknown_keys(fb, ("xyz", "rpy", "facing", "part"), where, "class-format", diags)
    on_lv = fb.get("part")
    on = str(on_lv.value) if on_lv is not None and on_lv.value is not None else None
    fc = fb.get("facing")
    if fc is not None:
        toward = fc.get("toward") if fc.is_map else None
        pair = toward.value if toward is not None else None
        if not (isinstance(pair, list) and len(pair) == 2):
            diags.append(
                error("class-format", f"{where}.facing.toward: expected [role, frame]", fc.span)
            )
            return None
        body = fc.get("body")
        return FrameSpec(
            fname,
            IDENTITY,
            str(body.value) if body is not None else "origin",
            (str(pair[0].value), str(pair[1].value)),
            span=fb.span,
        )
    xyz = _coords(fb.get("xyz"), where + ".xyz [m]", diags)
    rpy = _coords(fb.get("rpy"), where + ".rpy [rad]", diags)
    if xyz is None or rpy is None:
        return None
    raw = xyz + rpy
    if all(isinstance(x, (int, float)) for x in raw):
        pose = Pose(tuple(float(x) for x in xyz), tuple(float(x) for x in rpy))  # type: ignore[arg-type]
        return FrameSpec(fname, pose, on=on, span=fb.span)
    return FrameSpec(fname, IDENTITY, raw=raw, on=on, span=fb.span)


def _model(cls: str, mv: LV, path: str, diags: list[Diagnostic]) -> ModelSpec | None:
    """``model: {builder: NAME}`` or ``model: {mjcf: FILE}`` (relative to the class file)."""
    if not mv.is_map or len(mv.keys) != 1 or mv.keys[0][0] not in ("builder", "mjcf"):
        diags.append(
            error(
                "class-format",
                f"{cls}.model: expected {{builder: NAME}} or {{mjcf: FILE}}",
                mv.span,
                "`sctc objects --builders` lists the builders",
            )
        )
        return None
    ((kind, _),) = mv.keys
    val = mv.value[kind]  # type: ignore[index]
    if not isinstance(val.value, str) or not val.value:
        diags.append(error("class-format", f"{cls}.model.{kind}: expected a name", val.span))
        return None
    if kind == "builder":
        return ModelSpec(builder=val.value, span=val.span)
    f = Path(val.value)
    if not f.is_absolute():
        f = Path(path).resolve().parent / f
    return ModelSpec(mjcf=str(f), span=val.span)


def _properties(cls: str, pb: LV, diags: list[Diagnostic]) -> tuple[Property, ...]:
    if pb.value is None:
        return ()
    if not pb.is_map:
        diags.append(error("class-format", f"{cls}.properties: expected name: value", pb.span))
        return ()
    out = []
    for pname, ps in pb.keys:
        pv = pb.value[pname]  # type: ignore[index]
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", pname) or pname in RESERVED:
            diags.append(
                error(
                    "class-format",
                    f"`{pname}` cannot name a property of `{cls}`",
                    ps,
                    "use a plain name that is not a DoF or axis (x, pitch, position, ...)",
                )
            )
            continue
        try:
            value, dim = parse_quantity(pv.value)
        except ValueError as exc:
            diags.append(error("property-value", f"{cls}.{pname}: {exc}", pv.span))
            continue
        out.append(Property(pname, value, dim, str(pv.value), pv.span))
    return tuple(out)


def parse_classes(root: LV | None, path: str, diags: list[Diagnostic]) -> list[ClassInfo]:
    """The classes of one located YAML file; problems are appended to ``diags``."""
    if root is None:
        return []
    if not root.is_map:
        diags.append(error("class-format", "a class file maps class names to classes", root.span))
        return []
    classes = []
    for name, ks in root.keys:
        body: LV = root.value[name]  # type: ignore[index]
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name):
            diags.append(error("class-format", f"`{name}` is not a class name", ks))
            continue
        if body.value is None:
            body = LV({}, body.span)
        if not body.is_map:
            diags.append(error("class-format", f"class `{name}` must be a mapping", body.span))
            continue
        unknown_keys(body, CLASS_KEYS, f"class `{name}`", "class-format", diags)
        frames: list[FrameSpec] = []
        fb = body.get("frames")
        if fb is not None and fb.value is not None:
            if not fb.is_map:
                diags.append(error("class-format", f"{name}.frames: expected a mapping", fb.span))
            else:
                for fname, _ in fb.keys:
                    f = _frame(name, fname, fb.value[fname], diags)  # type: ignore[index]
                    if f is not None:
                        frames.append(f)
        pb = body.get("properties")
        props = _properties(name, pb, diags) if pb is not None else ()
        names = {f.name for f in frames}
        for p in props:
            if p.name in names:
                diags.append(
                    error(
                        "class-format",
                        f"`{name}` has a frame and a property both named `{p.name}`",
                        p.span,
                        "rename one: `role.name` must mean one thing",
                    )
                )
        parent = body.get("is")
        doc = body.get("doc")
        mv = body.get("model")
        model = _model(name, mv, path, diags) if mv is not None and mv.value is not None else None
        hv = body.get("hold")
        hold = None
        if hv is not None and hv.value is not None:
            if str(hv.value) in HOLDING_PRESETS:
                hold = str(hv.value)
            else:
                diags.append(
                    error(
                        "class-format",
                        f"{name}.hold: `{hv.value}` is not a holding preset",
                        hv.span,
                        f"use one of {', '.join(HOLDING_PRESETS)}",
                    )
                )
        classes.append(
            ClassInfo(
                name,
                str(parent.value) if parent is not None and parent.value else None,
                str(doc.value) if doc is not None and doc.value is not None else "",
                tuple(frames),
                props,
                ks,
                model,
                hold,
            )
        )
    return classes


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
