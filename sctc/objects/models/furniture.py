"""Furniture: table, counter, shelf (fixed) and a cabinet with one drawer.

Fixed geoms are furniture (``contype=1 conaffinity=3``: they hold objects and touch the
robot). The cabinet's drawer touches only the robot (``contype=0 conaffinity=2``), so its
slide joint alone guides it, as in models/scenes/drawer.xml; with the defaults the cabinet
is that scene's ``drawer``.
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

WOOD = (0.55, 0.4, 0.25, 1.0)
CARCASS = (0.85, 0.82, 0.75, 1.0)
DRAWER = (0.8, 0.75, 0.65, 1.0)
METAL = (0.7, 0.7, 0.72, 1.0)
Y_AXIS_QUAT = (0.70710678, -0.70710678, 0.0, 0.0)  # a capsule's axis (z) along y


def _box(body: mujoco.MjsBody, pos, half, rgba=WOOD, bits=SOLID_BITS, **kw) -> mujoco.MjsGeom:  # noqa: ANN001
    return add_geom(body, BOX, half, pos, bits=bits, rgba=rgba, **kw)


def build_table(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A table: a top whose surface is at ``height``, on four square legs; origin on the
    floor under the top's centre."""
    lx, ly, h, t, leg = p["length"] / 2, p["width"] / 2, p["height"], p["thickness"], p["leg"]
    _box(root, (0, 0, h - t / 2), (lx, ly, t / 2), name=f"{instance}_top")
    ix, iy = lx - p["inset"] - leg / 2, ly - p["inset"] - leg / 2
    for sx in (1, -1):
        for sy in (1, -1):
            _box(root, (sx * ix, sy * iy, (h - t) / 2), (leg / 2, leg / 2, (h - t) / 2))
    return {"body": root}


def build_counter(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A kitchen counter: a solid block up to ``height``; origin on the floor under the
    centre of its front edge, x into the counter."""
    d, w, h = p["depth"], p["width"], p["height"]
    _box(root, (d / 2, 0, h / 2), (d / 2, w / 2, h / 2), rgba=CARCASS, name=f"{instance}_block")
    return {"body": root}


def build_shelf(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A bookcase: two side panels, a back panel and ``boards`` boards whose top surfaces are
    at ``first`` and then every ``spacing`` (0: evenly up to the top at ``height``); origin on
    the floor at the centre of its front, x into it."""
    d, w, h, t = p["depth"], p["width"] / 2, p["height"], p["thickness"]
    n = max(int(p["boards"]), 1)
    _box(root, (d / 2, w - t / 2, h / 2), (d / 2, t / 2, h / 2))
    _box(root, (d / 2, -(w - t / 2), h / 2), (d / 2, t / 2, h / 2))
    _box(root, (d - t / 4, 0, h / 2), (t / 4, w - t, h / 2))  # a thin back
    spacing = p["spacing"] if p["spacing"] > 0 else (h - p["first"]) / max(n - 1, 1)
    for k in range(n):
        z = p["first"] + k * spacing
        if z > h + 1e-9:
            raise ValueError(f"shelf board {k} at {z:.3f} m is above the shelf's height {h} m")
        _box(root, ((d - t / 2) / 2, 0, z - t / 2), ((d - t / 2) / 2, w - t, t / 2))
    return {"body": root}


def build_cabinet(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A cabinet (carcass, plinth, lower front) with one drawer on a slide along +x and a bar
    handle on its front; origin on the floor under the closed drawer's front face."""
    w, d, h, t = p["width"] / 2, p["depth"], p["height"], p["panel"]
    zc, fh = p["drawer_z"], p["drawer_height"] / 2
    plinth = p["plinth"]
    c = dict(rgba=CARCASS)
    _box(root, (-d / 2, w - t / 2, h / 2), (d / 2, t / 2, h / 2), **c)
    _box(root, (-d / 2, -(w - t / 2), h / 2), (d / 2, t / 2, h / 2), **c)
    _box(root, (-d / 2, 0, h - t / 2), (d / 2, w, t / 2), **c)
    _box(root, (-(d - t / 2), 0, h / 2), (t / 2, w - t, h / 2 - t / 2), **c)
    _box(root, (-d / 2, 0, plinth / 2), (d / 2 - t / 2, w - t, plinth / 2), **c)
    low = zc - fh - 0.005  # the lower front's top, under the drawer
    if low > plinth:
        _box(root, (-t / 2, 0, (plinth + low) / 2), (t / 2, w - t, (low - plinth) / 2), **c)

    drawer = root.add_body(name=f"{instance}_drawer")
    length = d - 0.05  # the drawer box behind its front [m]
    drawer.explicitinertial = True
    drawer.mass = p["mass"]
    drawer.ipos = [-length / 2, 0.0, zc]
    ex, ey, ez = length + 0.024, 2 * (w - 0.022), 2 * fh
    m = p["mass"]
    drawer.inertia = [m * (ey**2 + ez**2) / 12, m * (ex**2 + ez**2) / 12, m * (ex**2 + ey**2) / 12]
    drawer.add_joint(
        name=f"{instance}_slide",
        type=mujoco.mjtJoint.mjJNT_SLIDE,
        axis=[1.0, 0.0, 0.0],
        range=[0.0, p["travel"]],
        limited=mujoco.mjtLimited.mjLIMITED_TRUE,
        damping=p["damping"],
        frictionloss=p["frictionloss"],
        solimp_friction=DRY_FRICTION,
        armature=p["armature"],
    )
    dk = dict(rgba=DRAWER, bits=SHELL_BITS)
    wb = w - 0.04  # the box's side walls [m]
    _box(drawer, (0, 0, zc), (0.012, w - 0.022, fh), name=f"{instance}_drawer_front", **dk)
    _box(drawer, (-0.01 - length / 2, 0, zc - fh + 0.02), (length / 2, wb, 0.006), **dk)
    s_bot = -fh + 0.025
    s_top = s_bot + max(0.03, 2 * fh - 0.15)
    sz, sh = zc + (s_bot + s_top) / 2, (s_top - s_bot) / 2
    for sy in (1, -1):
        _box(drawer, (-0.01 - length / 2, sy * wb, sz), (length / 2, 0.006, sh), **dk)
    _box(drawer, (-0.01 - length, 0, sz), (0.006, wb, sh), **dk)
    hk: GeomAttrs = dict(
        rgba=METAL, bits=SHELL_BITS, condim=4, friction=[1.0, 0.02, 0.002], solref=[0.02, 1.0]
    )
    hz, hx, hl = p["handle_height"], p["handle_offset"], p["handle_length"] / 2
    for sy in (1, -1):
        _box(
            drawer,
            (0.012 + (hx - 0.012) / 2, sy * (hl - 0.01), hz),
            ((hx - 0.012) / 2, 0.006, 0.006),
            **hk,
        )
    add_geom(drawer, CAPSULE, (0.01, hl), (hx, 0, hz), Y_AXIS_QUAT, name=f"{instance}_handle", **hk)
    return {"body": root, "drawer": drawer}


register(
    Builder(
        name="table",
        doc="A table: a top on four legs; origin on the floor under the top's centre.",
        params=(
            Param("length", 1.2, "length", "along x [m]"),
            Param("width", 0.7, "length", "along y [m]"),
            Param("height", 0.72, "length", "of the top surface [m]"),
            Param("thickness", 0.04, "length", "of the top [m]"),
            Param("leg", 0.05, "length", "square legs' side [m]"),
            Param("inset", 0.025, "length", "legs in from the top's edges [m]"),
        ),
        build=build_table,
    )
)

register(
    Builder(
        name="counter",
        doc="A kitchen counter, a solid block; origin on the floor under its front edge.",
        params=(
            Param("depth", 0.6, "length", "along x, from the front edge [m]"),
            Param("width", 1.2, "length", "along y [m]"),
            Param("height", 0.9, "length", "of the top surface [m]"),
        ),
        build=build_counter,
    )
)

register(
    Builder(
        name="shelf",
        doc="A bookcase of side and back panels and boards; origin under its front, x in.",
        params=(
            Param("width", 0.8, "length", "along y [m]"),
            Param("depth", 0.3, "length", "along x, from the front [m]"),
            Param("height", 1.8, "length", "to the top board's surface [m]"),
            Param("thickness", 0.018, "length", "of the panels and boards [m]"),
            Param("boards", 5, "count", "boards, bottom to top"),
            Param("first", 0.08, "length", "the lowest board's top surface [m]"),
            Param("spacing", 0.0, "length", "between boards [m]; 0: even up to height"),
        ),
        build=build_shelf,
    )
)

register(
    Builder(
        name="cabinet",
        doc="A cabinet with one drawer sliding out along +x (models/scenes/drawer.xml).",
        params=(
            Param("width", 0.5, "length", "along y [m]"),
            Param("depth", 0.45, "length", "along x, behind the front [m]"),
            Param("height", 0.8, "length", "[m]"),
            Param("panel", 0.02, "length", "carcass panel thickness [m]"),
            Param("plinth", 0.1, "length", "height of the base block [m]"),
            Param("drawer_z", 0.63, "length", "height of the drawer front's centre [m]"),
            Param("drawer_height", 0.29, "length", "of the drawer front [m]"),
            Param("travel", 0.35, "length", "the slide's range [m]"),
            Param("mass", 3.0, "mass", "of the drawer [kg]"),
            Param("damping", 8.0, "damping", "of the slide [N s/m]"),
            Param("frictionloss", 4.0, "none", "dry friction of the slide [N]"),
            Param("armature", 0.5, "mass", "the slide's reflected inertia [kg]"),
            Param("handle_height", 0.68, "length", "height of the bar's axis [m]"),
            Param("handle_offset", 0.05, "length", "the bar's axis in front of x = 0 [m]"),
            Param("handle_length", 0.16, "length", "of the bar [m]"),
        ),
        build=build_cabinet,
        parts=("body", "drawer"),
        joints=("slide",),
        frames_on="drawer",
    )
)
