"""One object-class file's YAML -> its classes (``ClassInfo``), with a diagnostic at the
line of every mistake: frames, the MJCF model, properties with their units.

``sctc.objects.db`` links the classes of every file into the ``ObjectDB``.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import cast

from sctc.diagnostics import Diagnostic, error
from sctc.ir import IDENTITY, Pose
from sctc.ir import units as U
from sctc.located_yaml import LV, unknown_keys
from sctc.objects.db_types import (
    _QUANTITY,
    CLASS_KEYS,
    HOLDING_PRESETS,
    RESERVED,
    ClassInfo,
    FrameSpec,
    ModelSpec,
    Property,
)
from sctc.objects.expr import Quantity, coordinate

_Vec3 = tuple[float, float, float]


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
        Pose(cast(_Vec3, tuple(v[:3])), cast(_Vec3, tuple(v[3:]))),  # raw holds six coordinates
        f.facing_body,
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
    val = mv.value[kind]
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
        pv = pb.value[pname]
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
        body: LV = root.value[name]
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
                    f = _frame(name, fname, fb.value[fname], diags)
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
