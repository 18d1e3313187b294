"""Small things: a box, a sponge, a spoon (free, resting at z = 0) and a push-button switch.

Loose objects touch everything (``contype=1 conaffinity=3``). The switch's plate is
furniture; its button touches only the robot (``contype=0 conaffinity=2``), so the
prismatic joint alone guides it.
"""

from __future__ import annotations

from collections.abc import Mapping

import mujoco

from sctc.objects.models.containers import (
    BOX,
    CAPSULE,
    ELLIPSOID,
    SHELL_BITS,
    SOLID_BITS,
    GeomAttrs,
    add_geom,
    set_mass,
)
from sctc.objects.models.registry import Builder, Param, register

X_AXIS_QUAT = (0.70710678, 0.0, 0.70710678, 0.0)  # a capsule's axis (z) along x


def build_box(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A rigid box (a package); origin at the centre of its bottom face."""
    root.add_freejoint(name=instance)
    hx, hy, hz = p["size_x"] / 2, p["size_y"] / 2, p["size_z"] / 2
    g = add_geom(
        root, BOX, (hx, hy, hz), (0, 0, hz), rgba=(0.75, 0.6, 0.4, 1.0), name=instance, condim=4
    )
    set_mass([g], p["mass"])
    return {"body": root}


def build_sponge(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A kitchen sponge: a light box with soft contacts and a high friction; origin at the
    centre of its bottom face."""
    root.add_freejoint(name=instance)
    hx, hy, hz = p["size_x"] / 2, p["size_y"] / 2, p["size_z"] / 2
    g = add_geom(
        root,
        BOX,
        (hx, hy, hz),
        (0, 0, hz),
        rgba=(0.95, 0.85, 0.2, 1.0),
        name=instance,
        condim=4,
        priority=1,
        friction=[p["friction"], 0.02, 0.002],
        solref=[p["timeconst"], 1.0],
        solimp=[0.7, 0.95, 0.005, 0.5, 2.0],
    )
    set_mass([g], p["mass"])
    return {"body": root}


def build_spoon(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A spoon lying on its back: a handle capsule from x = 0 to ``handle_length`` and a
    shallow bowl (a flat ellipsoid and a rim of two capsules) beyond it along +x; origin at
    the handle's end, on the surface it lies on."""
    root.add_freejoint(name=instance)
    r, hl = p["handle_radius"], p["handle_length"] / 2
    bl, bw, bd = p["bowl_length"] / 2, p["bowl_width"] / 2, p["bowl_depth"] / 2
    xb = 2 * hl + bl  # the bowl's centre
    kw: GeomAttrs = dict(rgba=(0.8, 0.8, 0.82, 1.0), condim=4)
    geoms = [
        add_geom(
            root, CAPSULE, (r, hl - r), (hl, 0, r), X_AXIS_QUAT, name=f"{instance}_handle", **kw
        ),
        add_geom(root, ELLIPSOID, (bl, bw, bd), (xb, 0, bd), name=f"{instance}_bowl", **kw),
    ]
    rim = 0.6 * r
    for sy in (1, -1):
        geoms.append(
            add_geom(root, CAPSULE, (rim, 0.7 * bl), (xb, sy * 0.8 * bw, 2 * bd), X_AXIS_QUAT, **kw)
        )
    set_mass(geoms, p["mass"])
    return {"body": root}


def build_switch(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A wall plate with a push button on a spring-returned slide into the plate (axis -x);
    origin at the centre of the button's face at rest, x out of the wall, z up."""
    pw, pt, proud = p["plate_size"] / 2, p["plate_thickness"], p["protrusion"]
    bw, bd = p["button_size"] / 2, p["button_depth"]
    add_geom(
        root,
        BOX,
        (pt / 2, pw, pw),
        (-proud - pt / 2, 0, 0),
        bits=SOLID_BITS,
        rgba=(0.95, 0.95, 0.93, 1.0),
        name=f"{instance}_plate",
    )
    button = root.add_body(name=f"{instance}_button")
    button.explicitinertial = True
    button.mass = p["mass"]
    button.ipos = [-bd / 2, 0.0, 0.0]
    m = p["mass"]
    button.inertia = [
        m * 8 * bw * bw / 12,
        m * (bd * bd + 4 * bw * bw) / 12,
        m * (bd * bd + 4 * bw * bw) / 12,
    ]
    button.add_joint(
        name=f"{instance}_press",
        type=mujoco.mjtJoint.mjJNT_SLIDE,
        axis=[-1.0, 0.0, 0.0],
        range=[0.0, p["travel"]],
        limited=mujoco.mjtLimited.mjLIMITED_TRUE,
        stiffness=[p["stiffness"], 0.0, 0.0],
        springref=-p["preload"] / p["stiffness"],
        damping=p["damping"],
        armature=p["armature"],
        # stiff end stops: a 10 N push bottoms the light button out by < 1 mm past its travel
        solref_limit=[0.002, 1.0],
        solimp_limit=[0.95, 0.99, 0.001, 0.5, 2.0],
    )
    add_geom(
        button,
        BOX,
        (bd / 2, bw, bw),
        (-bd / 2, 0, 0),
        bits=SHELL_BITS,
        rgba=(0.85, 0.85, 0.82, 1.0),
        name=f"{instance}_button",
        condim=3,
        friction=[1.0, 0.005, 0.0001],
    )
    return {"body": root, "button": button}


register(
    Builder(
        name="box",
        doc="A rigid box (a package); origin at the centre of its bottom face.",
        params=(
            Param("size_x", 0.1, "length", "[m]"),
            Param("size_y", 0.07, "length", "[m]"),
            Param("size_z", 0.05, "length", "[m]"),
            Param("mass", 0.2, "mass", "[kg]"),
        ),
        build=build_box,
        free=True,
    )
)

register(
    Builder(
        name="sponge",
        doc="A kitchen sponge: a light box with soft, grippy contacts.",
        params=(
            Param("size_x", 0.09, "length", "[m]"),
            Param("size_y", 0.06, "length", "[m]"),
            Param("size_z", 0.03, "length", "[m]"),
            Param("mass", 0.02, "mass", "[kg]"),
            Param("friction", 1.2, "none", "sliding friction coefficient"),
            Param("timeconst", 0.01, "none", "contact time constant (solref) [s]"),
        ),
        build=build_sponge,
        free=True,
    )
)

register(
    Builder(
        name="spoon",
        doc="A tablespoon lying on its back: a handle capsule and a shallow bowl.",
        params=(
            Param("handle_length", 0.13, "length", "of the handle, from its end to the bowl [m]"),
            Param("handle_radius", 0.004, "length", "[m]"),
            Param("bowl_length", 0.06, "length", "[m]"),
            Param("bowl_width", 0.04, "length", "[m]"),
            Param("bowl_depth", 0.008, "length", "[m]"),
            Param("mass", 0.04, "mass", "[kg]"),
        ),
        build=build_spoon,
        free=True,
    )
)

register(
    Builder(
        name="switch",
        doc="A wall switch: a plate with a spring-returned push button.",
        params=(
            Param("plate_size", 0.08, "length", "side of the square plate [m]"),
            Param("plate_thickness", 0.008, "length", "[m]"),
            Param("button_size", 0.03, "length", "side of the square button [m]"),
            Param("button_depth", 0.012, "length", "[m]"),
            Param("protrusion", 0.006, "length", "the face's height over the plate at rest [m]"),
            Param("travel", 0.004, "length", "the press's range [m]"),
            Param("stiffness", 500.0, "stiffness", "the return spring [N/m]"),
            Param("preload", 2.0, "none", "the spring's force at rest [N]"),
            Param("damping", 1.0, "damping", "[N s/m]"),
            Param("armature", 0.02, "mass", "reflected inertia of the slide [kg]"),
            Param("mass", 0.01, "mass", "of the button [kg]"),
        ),
        build=build_switch,
        parts=("body", "button"),
        joints=("press",),
        frames_on="button",
    )
)
