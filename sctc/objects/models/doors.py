"""Doors: a door leaf on a hinge with a closer, its doorway, and a cupboard with a door.

Walls and carcasses are furniture (``contype=1 conaffinity=3``); leaves, doors and handles
touch only the robot (``contype=0 conaffinity=2``), so the hinge alone guides them, as in
models/scenes/door.xml. With the defaults ``door`` and ``doorway`` are that scene's.
"""

from __future__ import annotations

from collections.abc import Mapping

import mujoco

from sctc.objects.models.containers import (
    BOX,
    CAPSULE,
    DRY_FRICTION,
    SHELL_BITS,
    SOLID_BITS,
    GeomAttrs,
    add_geom,
)
from sctc.objects.models.registry import Builder, Param, register

WALL = (0.9, 0.9, 0.88, 1.0)
LEAF = (0.6, 0.45, 0.3, 1.0)
METAL = (0.75, 0.75, 0.78, 1.0)
CARCASS = (0.92, 0.92, 0.9, 1.0)
Y_AXIS_QUAT = (0.70710678, -0.70710678, 0.0, 0.0)  # a capsule's axis (z) along y
HANDLE_KW: GeomAttrs = dict(bits=SHELL_BITS, rgba=METAL, condim=4, friction=[1.0, 0.02, 0.002])
# door.xml's leaf about its centre [kg m^2] for 15 kg and 0.744 x 1.99 x 0.04 m
_LEAF_REF = ((5.0, 4.2, 0.8), 15.0, (0.04, 0.744, 1.99))


def _hinge(
    body: mujoco.MjsBody, name: str, axis: tuple[float, float, float], p: Mapping[str, float]
) -> mujoco.MjsJoint:
    return body.add_joint(
        name=name,
        type=mujoco.mjtJoint.mjJNT_HINGE,
        axis=list(axis),
        range=[0.0, p["range"]],
        limited=mujoco.mjtLimited.mjLIMITED_TRUE,
        stiffness=[p["stiffness"], 0.0, 0.0],
        springref=p["springref"],
        damping=p["damping"],
        frictionloss=p["frictionloss"],
        solimp_friction=DRY_FRICTION,
    )


def _slab_inertia(mass: float, t: float, w: float, h: float) -> list[float]:
    """A slab's principal inertia [kg m^2] about its centre (x thickness, y width, z height),
    scaled so that door.xml's leaf gets door.xml's values."""
    (ix, iy, iz), m0, (t0, w0, h0) = _LEAF_REF

    def box(m: float, a: float, b: float, c: float) -> tuple[float, float, float]:
        return m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12

    ref, new = box(m0, t0, w0, h0), box(mass, t, w, h)
    return [new[0] * ix / ref[0], new[1] * iy / ref[1], new[2] * iz / ref[2]]


def build_door(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A door leaf on a vertical hinge (axis -z: it opens towards +x) with a closer spring,
    and a lever handle on its -x face; origin on the hinge axis at floor level."""
    w, h, t, gap, yc = (
        p["width"],
        p["height"],
        p["thickness"],
        p["gap"],
        p["hinge_gap"] + p["width"] / 2,
    )
    leaf = root.add_body(name=f"{instance}_leaf")
    leaf.explicitinertial = True
    leaf.mass = p["mass"]
    leaf.ipos = [0.0, yc, h / 2]
    leaf.inertia = _slab_inertia(p["mass"], t, w, h - 2 * gap)
    _hinge(leaf, f"{instance}_hinge", (0.0, 0.0, -1.0), p)
    add_geom(
        leaf,
        BOX,
        (t / 2, w / 2, h / 2 - gap),
        (0.0, yc, h / 2),
        bits=SHELL_BITS,
        rgba=LEAF,
        name=f"{instance}_leaf",
        priority=1,
        friction=[0.3, 0.005, 0.0001],
    )
    r, hl, hx = p["handle_radius"], p["handle_length"] / 2, p["handle_offset"]
    hy, hz = p["handle_y"], p["handle_height"]
    half = (hx - r + 0.004 - t / 2) / 2  # the lever's neck, from the leaf into the bar
    add_geom(leaf, BOX, (half, 0.008, 0.008), (-(t / 2 + half), hy - hl + 0.01, hz), **HANDLE_KW)
    add_geom(
        leaf, CAPSULE, (r, hl), (-hx, hy, hz), Y_AXIS_QUAT, name=f"{instance}_handle", **HANDLE_KW
    )
    return {"body": root, "leaf": leaf}


def build_doorway(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A wall with an opening of ``width`` x ``height``: two wall boxes and a lintel; origin
    on the hinge axis at floor level, x the passage direction, y along the opening."""
    w, h, t, lw, top = (
        p["width"],
        p["height"],
        p["wall_thickness"],
        p["wall_length"],
        p["wall_height"],
    )
    x = p["wall_offset"]
    kw: GeomAttrs = dict(bits=SOLID_BITS, rgba=WALL)
    add_geom(
        root,
        BOX,
        (t / 2, lw / 2, top / 2),
        (x, w + lw / 2, top / 2),
        name=f"{instance}_wall_left",
        **kw,
    )
    add_geom(
        root,
        BOX,
        (t / 2, lw / 2, top / 2),
        (x, -lw / 2, top / 2),
        name=f"{instance}_wall_right",
        **kw,
    )
    if top > h:
        add_geom(
            root,
            BOX,
            (t / 2, w / 2, (top - h) / 2),
            (x, w / 2, (top + h) / 2),
            name=f"{instance}_lintel",
            **kw,
        )
    return {"body": root}


def build_cupboard(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A box cupboard (a wall cupboard, a microwave) behind a front door that opens towards
    +x (pull) on a vertical hinge at one front edge, a bar handle at its free edge; origin on
    the hinge axis at the door's bottom, x out of the front, z up. The free edge is at +y for
    ``hinge_side`` -1 (hinge on the left, seen from the front) and at -y for +1 (right)."""
    w, h, d, t, dt = p["width"], p["height"], p["depth"], p["panel"], p["door_thickness"]
    s = -1.0 if p["hinge_side"] > 0 else 1.0  # the free edge's side along y
    c: GeomAttrs = dict(bits=SOLID_BITS, rgba=CARCASS)
    x0, x1 = -d, -dt - 0.002  # the carcass behind the door
    xm, xl = (x0 + x1) / 2, (x1 - x0) / 2
    ym = s * w / 2
    add_geom(root, BOX, (xl, t / 2, h / 2), (xm, s * t / 2, h / 2), **c)
    add_geom(root, BOX, (xl, t / 2, h / 2), (xm, s * (w - t / 2), h / 2), **c)
    add_geom(root, BOX, (xl, w / 2 - t, t / 2), (xm, ym, t / 2), **c)
    add_geom(root, BOX, (xl, w / 2 - t, t / 2), (xm, ym, h - t / 2), **c)
    add_geom(root, BOX, (t / 2, w / 2 - t, h / 2 - t), (x0 + t / 2, ym, h / 2), **c)
    if p["mount_height"] > 0:  # a stand down to the floor
        mh = p["mount_height"]
        add_geom(root, BOX, (xl, w / 2, mh / 2), (xm, ym, -mh / 2), **c)

    door = root.add_body(name=f"{instance}_door")
    door.explicitinertial = True
    m = p["mass"]
    door.mass = m
    door.ipos = [-dt / 2, ym, h / 2]
    door.inertia = [
        m * (w * w + h * h) / 12,
        m * (dt * dt + h * h) / 12,
        m * (dt * dt + w * w) / 12,
    ]
    _hinge(door, f"{instance}_hinge", (0.0, 0.0, -s), p)
    add_geom(
        door,
        BOX,
        (dt / 2, w / 2 - 0.001, h / 2 - 0.001),
        (-dt / 2, ym, h / 2),
        bits=SHELL_BITS,
        rgba=(0.3, 0.3, 0.32, 1.0),
        name=f"{instance}_door",
    )
    r, hl, hx = 0.008, p["handle_length"] / 2, p["handle_offset"]
    hy = s * (w - p["handle_inset"])
    for sz in (1, -1):
        add_geom(
            door, BOX, (hx / 2, 0.006, 0.006), (hx / 2, hy, h / 2 + sz * (hl - 0.01)), **HANDLE_KW
        )
    add_geom(door, CAPSULE, (r, hl), (hx, hy, h / 2), name=f"{instance}_handle", **HANDLE_KW)
    return {"body": root, "door": door}


_HINGE_DOC = "the hinge's range from closed [rad]"

register(
    Builder(
        name="door",
        doc="A door leaf on a vertical hinge with a door closer (models/scenes/door.xml).",
        params=(
            Param("width", 0.744, "length", "of the leaf [m]"),
            Param("height", 2.0, "length", "from the floor to the leaf's top [m]"),
            Param("thickness", 0.04, "length", "of the leaf [m]"),
            Param("gap", 0.005, "length", "under and over the leaf [m]"),
            Param("hinge_gap", 0.003, "length", "between the hinge axis and the leaf [m]"),
            Param("mass", 15.0, "mass", "of the leaf [kg]"),
            Param("range", 1.75, "angle", _HINGE_DOC),
            Param("stiffness", 6.0, "stiffness", "the closer's spring [N m/rad]"),
            Param("springref", -0.3, "angle", "the spring's rest angle (< 0: preloaded) [rad]"),
            Param("damping", 4.0, "damping", "[N m s/rad]"),
            Param("frictionloss", 0.5, "none", "dry friction [N m]"),
            Param("handle_height", 1.0, "length", "the bar's axis above the floor [m]"),
            Param("handle_y", 0.64, "length", "the bar's centre from the hinge axis [m]"),
            Param(
                "handle_offset", 0.067, "length", "the bar's axis off the leaf's plane, on -x [m]"
            ),
            Param("handle_length", 0.12, "length", "of the bar [m]"),
            Param("handle_radius", 0.011, "length", "of the bar [m]"),
        ),
        build=build_door,
        parts=("body", "leaf"),
        joints=("hinge",),
        frames_on="leaf",
    )
)

register(
    Builder(
        name="doorway",
        doc="A wall with a door opening: two wall boxes and a lintel (models/scenes/door.xml).",
        params=(
            Param("width", 0.76, "length", "of the opening [m]"),
            Param("height", 2.0, "length", "of the opening [m]"),
            Param("wall_thickness", 0.1, "length", "[m]"),
            Param("wall_length", 1.2, "length", "of each wall beside the opening [m]"),
            Param("wall_height", 2.3, "length", "[m]"),
            Param("wall_offset", -0.02, "length", "the wall's mid-plane along x [m]"),
        ),
        build=build_doorway,
    )
)

register(
    Builder(
        name="cupboard",
        doc="A box cupboard or microwave with one hinged front door that opens towards +x.",
        params=(
            Param("width", 0.4, "length", "of the door and the carcass, along y [m]"),
            Param("height", 0.35, "length", "[m]"),
            Param("depth", 0.35, "length", "behind the door's front face [m]"),
            Param("panel", 0.015, "length", "carcass panel thickness [m]"),
            Param("door_thickness", 0.02, "length", "[m]"),
            Param(
                "hinge_side", -1, "none", "+1: hinge on the right (seen from the front), -1: left"
            ),
            Param("mount_height", 0.0, "length", "> 0: a stand under it down to the floor [m]"),
            Param("mass", 1.2, "mass", "of the door [kg]"),
            Param("range", 1.9, "angle", _HINGE_DOC),
            Param("stiffness", 0.2, "stiffness", "the closer's spring [N m/rad]"),
            Param("springref", -0.2, "angle", "the spring's rest angle (< 0: preloaded) [rad]"),
            Param("damping", 0.1, "damping", "[N m s/rad]"),
            Param("frictionloss", 0.01, "none", "dry friction [N m]"),
            Param("handle_offset", 0.035, "length", "the bar's axis in front of the door [m]"),
            Param("handle_length", 0.12, "length", "of the vertical bar [m]"),
            Param("handle_inset", 0.03, "length", "the bar's axis in from the free edge [m]"),
        ),
        build=build_cupboard,
        parts=("body", "door"),
        joints=("hinge",),
        frames_on="door",
    )
)
