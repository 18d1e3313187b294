"""Containers: cup, bottle, bowl and plate, free objects standing on their base at z = 0.

A shell is ``staves`` box staves around the z axis whose inner faces lie at ``inner_radius``
[m], on a base disc. Cup and bottle walls hold the liquid but do not touch the robot
(``contype=4 conaffinity=5``: liquid, furniture, floor, loose objects and other walls, as
kitchen.xml's ``thermos_wall``); the hand grasps their outside, one convex geom in the child
body ``<instance>_shell`` (``contype=0 conaffinity=2``, no mass), as kitchen.xml's
``thermos_shell``. Bowl and plate are grasped by their walls and rim (``contype=1
conaffinity=3``). A container's ``liquid`` [count] adds that many spheres
(``<instance>_liquid<k>``, top-level, free) in a grid inside it, above its base.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import TypedDict, Unpack

import mujoco
import numpy as np

from sctc.objects.models.registry import Builder, Param, register

BOX = mujoco.mjtGeom.mjGEOM_BOX
CYLINDER = mujoco.mjtGeom.mjGEOM_CYLINDER
CAPSULE = mujoco.mjtGeom.mjGEOM_CAPSULE
SPHERE = mujoco.mjtGeom.mjGEOM_SPHERE
ELLIPSOID = mujoco.mjtGeom.mjGEOM_ELLIPSOID

LIQUID_RADIUS = 0.0055  # [m] one sphere of liquid (kitchen.xml's class ``liquid``)
LIQUID_GAP = 0.001  # [m] between spheres and from the walls as they are placed
LIQUID_RGBA = (0.45, 0.3, 0.15, 1.0)

# collision bits (models/edan/README.md): walls that hold liquid but not the robot; surfaces
# the robot touches only; loose objects and furniture
WALL_BITS = (4, 5)
HANDLE_BITS = (4, 7)  # a wall the robot may also touch (a mug's handle)
# the solimp of a dry-friction joint (a hinge, a slide): near-rigid, as EDAN's base joints;
# the model has no noslip pass to hold a soft one
DRY_FRICTION = [0.9999, 0.9999, 0.001, 0.5, 2.0]
SHELL_BITS = (0, 2)
SOLID_BITS = (1, 3)


class GeomAttrs(TypedDict, total=False):
    """Keyword arguments of :func:`add_geom` that geoms share: collision bits, colour, and
    MjsGeom attributes set as given."""

    bits: tuple[int, int]
    rgba: Sequence[float]
    condim: int
    friction: Sequence[float]
    solref: Sequence[float]


def quat_z(angle: float) -> np.ndarray:
    """Quaternion of a rotation by ``angle`` [rad] about z."""
    return np.array([math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)])


def quat_zy(yaw: float, pitch: float) -> np.ndarray:
    """Quaternion of Rz(yaw) Ry(pitch) [rad]."""
    qy = np.array([math.cos(pitch / 2), 0.0, math.sin(pitch / 2), 0.0])
    q = np.zeros(4)
    mujoco.mju_mulQuat(q, quat_z(yaw), qy)
    return q


def add_geom(
    body: mujoco.MjsBody,
    gtype: mujoco.mjtGeom,
    size: Sequence[float],
    pos: Sequence[float] = (0.0, 0.0, 0.0),
    quat: Sequence[float] | np.ndarray | None = None,
    bits: tuple[int, int] = SOLID_BITS,
    rgba: Sequence[float] = (0.8, 0.8, 0.8, 1.0),
    name: str = "",
    **attrs: object,
) -> mujoco.MjsGeom:
    """A geom of ``body``: type, size [m], pose in the body, collision bits, colour."""
    g = body.add_geom(name=name, type=gtype, pos=list(pos), rgba=list(rgba))
    g.size = list(size) + [0.0] * (3 - len(size))
    if quat is not None:
        g.quat = list(quat)
    g.contype, g.conaffinity = bits
    for k, v in attrs.items():
        setattr(g, k, v)
    return g


def geom_volume(g: mujoco.MjsGeom) -> float:
    """Volume [m^3] of a box, sphere, ellipsoid, cylinder or capsule geom."""
    s = np.asarray(g.size, float)
    if g.type == BOX:
        return 8.0 * s[0] * s[1] * s[2]
    if g.type == SPHERE:
        return 4.0 / 3.0 * math.pi * s[0] ** 3
    if g.type == ELLIPSOID:
        return 4.0 / 3.0 * math.pi * s[0] * s[1] * s[2]
    if g.type == CYLINDER:
        return math.pi * s[0] ** 2 * 2.0 * s[1]
    if g.type == CAPSULE:
        return math.pi * s[0] ** 2 * 2.0 * s[1] + 4.0 / 3.0 * math.pi * s[0] ** 3
    raise ValueError(f"no volume for geom type {g.type}")


def set_mass(geoms: Sequence[mujoco.MjsGeom], mass: float) -> None:
    """Give ``geoms`` one density so that together they weigh ``mass`` [kg]."""
    if mass <= 0:
        raise ValueError(f"mass must be positive, got {mass} kg")
    density = mass / sum(geom_volume(g) for g in geoms)
    for g in geoms:
        g.density = density


def staves(
    body: mujoco.MjsBody,
    n: int,
    r_in: float,
    wall: float,
    z0: float,
    z1: float,
    slope: float = 0.0,
    **kw: Unpack[GeomAttrs],
) -> list[mujoco.MjsGeom]:
    """``n`` box staves [m] around z whose inner faces are at ``r_in`` at height ``z0``,
    from ``z0`` to ``z1``, leaning out by ``slope`` [rad]."""
    h = (z1 - z0) / 2 / math.cos(slope)  # half-length along the stave
    r_top = r_in + (z1 - z0) * math.tan(slope) + wall
    half_w = r_top * math.tan(math.pi / n) + wall / 2
    rc = r_in + (z1 - z0) / 2 * math.tan(slope) + wall / 2 / math.cos(slope)
    out = []
    for k in range(n):
        phi = 2 * math.pi * k / n
        pos = (rc * math.cos(phi), rc * math.sin(phi), (z0 + z1) / 2)
        out.append(add_geom(body, BOX, (wall / 2, half_w, h), pos, quat_zy(phi, slope), **kw))
    return out


def liquid_grid(r_in: float, z_base: float, z_top: float, count: int) -> list[np.ndarray]:
    """``count`` sphere centres [m] on a square grid inside radius ``r_in`` from ``z_base``
    up, in layers; raises if they do not fit below ``z_top``."""
    r, step = LIQUID_RADIUS, 2 * LIQUID_RADIUS + LIQUID_GAP
    reach = r_in - r - LIQUID_GAP
    m = int(reach // step)
    layer = [
        np.array([i * step, j * step])
        for i in range(-m, m + 1)
        for j in range(-m, m + 1)
        if math.hypot(i * step, j * step) <= reach
    ]
    if not layer:
        raise ValueError(f"no liquid sphere fits in an inner radius of {r_in} m")
    out = []
    for k in range(count):
        z = z_base + r + LIQUID_GAP + (k // len(layer)) * step
        if z + r > z_top:
            raise ValueError(f"{count} liquid spheres do not fit in the container")
        xy = layer[k % len(layer)]
        out.append(np.array([xy[0], xy[1], z]))
    return out


def add_liquid(
    spec: mujoco.MjSpec,
    root: mujoco.MjsBody,
    instance: str,
    r_in: float,
    z_base: float,
    z_top: float,
    count: int,
) -> list[mujoco.MjsBody]:
    """Top-level free bodies ``<instance>_liquid<k>`` of one sphere each, in the container
    as ``root`` stands now (its ``pos``/``quat`` at build time)."""
    pos0 = np.asarray(root.pos, float)
    quat0 = np.asarray(root.quat, float)
    bodies = []
    for k, p in enumerate(liquid_grid(r_in, z_base, z_top, count)):
        w = np.zeros(3)
        mujoco.mju_rotVecQuat(w, p, quat0)
        b = spec.worldbody.add_body(name=f"{instance}_liquid{k:02d}", pos=list(pos0 + w))
        b.add_freejoint(name=f"{instance}_liquid{k:02d}")
        add_geom(
            b,
            SPHERE,
            (LIQUID_RADIUS,),
            bits=(1, 3),
            rgba=LIQUID_RGBA,
            condim=1,
            priority=1,
            density=1000.0,
            solref=[0.004, 1.0],
        )
        bodies.append(b)
    return bodies


def _wall_kw(rgba: Sequence[float]) -> dict:
    return dict(
        bits=WALL_BITS,
        rgba=rgba,
        condim=4,
        friction=[1.0, 0.05, 0.002],
        solref=[0.005, 1.0],
    )


def _shell(
    root: mujoco.MjsBody, instance: str, gtype: mujoco.mjtGeom, radius: float, height: float
) -> mujoco.MjsBody:
    """The outside the hand grasps: one capsule or cylinder in ``<instance>_shell``."""
    shell = root.add_body(name=f"{instance}_shell")
    if gtype == CAPSULE:
        size = (radius, max(height / 2 - radius, 1e-4))
    else:
        size = (radius, height / 2)
    add_geom(
        shell,
        gtype,
        size,
        (0.0, 0.0, height / 2),
        bits=SHELL_BITS,
        rgba=(0.5, 0.5, 0.5, 0.2),
        name=f"{instance}_shell",
        condim=4,
        friction=[1.0, 0.05, 0.002],
        solref=[0.005, 1.0],
        density=0.0,
        group=3,
    )
    return shell


def _inner(p: Mapping[str, float]) -> tuple[float, float]:
    r_in = p["inner_radius"]
    wall = p["wall"] if p["wall"] > 0 else p.get("radius", 0.0) - r_in
    if r_in <= 0 or wall <= 0:
        raise ValueError("need 0 < inner_radius < radius (or a positive wall)")
    return r_in, wall


def build_cup(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A mug: ``staves`` wall staves on a base disc, a handle on +y, a cylinder shell."""
    root.add_freejoint(name=instance)
    r_in, wall = _inner(p)
    h, base = p["height"], p["base"]
    rgba = (0.9, 0.9, 0.85, 1.0)
    kw = _wall_kw(rgba)
    geoms = [add_geom(root, CYLINDER, (r_in + wall, base / 2), (0, 0, base / 2), **kw)]
    geoms += staves(root, int(p["staves"]), r_in, wall, base, h, **kw)
    if p["handle"] >= 0.5:
        r_out = r_in + wall
        reach = 0.03  # [m] from the wall to the grip's axis; the loop's middle at radius + 15 mm
        hk = dict(kw, bits=HANDLE_BITS)
        for z in (0.3 * h, 0.8 * h):
            geoms.append(
                add_geom(
                    root, BOX, (0.006, reach / 2 + 0.002, 0.004), (0, r_out + reach / 2, z), **hk
                )
            )
        geoms.append(
            add_geom(
                root,
                CAPSULE,
                (0.005, 0.25 * h),
                (0, r_out + reach, 0.55 * h),
                **hk,
                name=f"{instance}_handle",
            )
        )
    set_mass(geoms, p["mass"])
    _shell(root, instance, CYLINDER, p["radius"], h)
    if p["liquid"] >= 1:
        add_liquid(spec, root, instance, r_in, base, h, int(p["liquid"]))
    return {"body": root}


def build_bottle(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A bottle: a tall narrow stave wall on a thick base, a capsule shell (the thermos)."""
    root.add_freejoint(name=instance)
    r_in, wall = _inner(p)
    h, base = p["height"], p["base"]
    kw = _wall_kw((0.2, 0.35, 0.6, 1.0))
    geoms = [add_geom(root, CYLINDER, (r_in + wall, base / 2), (0, 0, base / 2), **kw)]
    geoms += staves(root, int(p["staves"]), r_in, wall, base, h, **kw)
    set_mass(geoms, p["mass"])
    _shell(root, instance, CAPSULE, max(p["radius"], r_in + wall), h)
    if p["liquid"] >= 1:
        add_liquid(spec, root, instance, r_in, base, h, int(p["liquid"]))
    return {"body": root}


def build_bowl(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A bowl: staves leaning out by ``slope`` from a base disc of ``inner_radius``."""
    root.add_freejoint(name=instance)
    r_in, wall = _inner(p)
    h, base, slope = p["height"], p["base"], p["slope"]
    kw: GeomAttrs = dict(
        bits=SOLID_BITS, rgba=(0.85, 0.55, 0.3, 1.0), condim=4, solref=[0.005, 1.0]
    )
    kw["friction"] = [1.0, 0.05, 0.002]
    geoms = [add_geom(root, CYLINDER, (r_in + wall, base / 2), (0, 0, base / 2), **kw)]
    geoms += staves(root, int(p["staves"]), r_in, wall, base, h, slope=slope, **kw)
    set_mass(geoms, p["mass"])
    if p["liquid"] >= 1:
        add_liquid(spec, root, instance, r_in, base, h, int(p["liquid"]))
    return {"body": root}


def build_plate(
    spec: mujoco.MjSpec, root: mujoco.MjsBody, instance: str, p: Mapping[str, float]
) -> dict[str, mujoco.MjsBody]:
    """A plate: a flat disc and a low rim of staves leaning out by ``slope``."""
    root.add_freejoint(name=instance)
    r, t, rim = p["radius"], p["thickness"], p["rim"]
    kw: GeomAttrs = dict(
        bits=SOLID_BITS, rgba=(0.95, 0.95, 0.95, 1.0), condim=4, solref=[0.005, 1.0]
    )
    r_flat = r - rim * math.tan(p["slope"]) - t
    geoms = [add_geom(root, CYLINDER, (r_flat + t, t / 2), (0, 0, t / 2), **kw)]
    geoms += staves(root, int(p["staves"]), r_flat, t, t, t + rim, slope=p["slope"], **kw)
    set_mass(geoms, p["mass"])
    return {"body": root}


def _liquid_param() -> Param:
    return Param("liquid", 0, "count", "spheres of liquid (5.5 mm, 1000 kg/m^3) inside")


register(
    Builder(
        name="cup",
        doc="A mug: cylindrical shell of box staves on a base disc, optional handle on +y.",
        params=(
            Param("height", 0.10, "length", "to the rim [m]"),
            Param("radius", 0.04, "length", "outer radius, the grasped shell [m]"),
            Param("inner_radius", 0.035, "length", "the walls' inner faces [m]"),
            Param("wall", 0.0, "length", "wall thickness [m]; 0: radius - inner_radius"),
            Param("base", 0.005, "length", "base thickness [m]"),
            Param("staves", 12, "count", "wall staves"),
            Param("handle", 1, "count", "1: a handle on +y, 0: none"),
            Param("mass", 0.3, "mass", "empty [kg]"),
            _liquid_param(),
        ),
        build=build_cup,
        free=True,
    )
)

register(
    Builder(
        name="bottle",
        doc="A bottle or thermos: a tall narrow stave shell on a thick base, capsule shell.",
        params=(
            Param("height", 0.25, "length", "to the rim [m]"),
            Param("radius", 0.04, "length", "outer radius, the grasped shell [m]"),
            Param("inner_radius", 0.034, "length", "the walls' inner faces [m]"),
            Param("wall", 0.006, "length", "wall thickness [m]; 0: radius - inner_radius"),
            Param("base", 0.02, "length", "base thickness [m]"),
            Param("staves", 12, "count", "wall staves"),
            Param("mass", 0.8, "mass", "empty [kg]"),
            _liquid_param(),
        ),
        build=build_bottle,
        free=True,
    )
)

register(
    Builder(
        name="bowl",
        doc="A bowl: a wide, low shell of staves leaning out from a base disc.",
        params=(
            Param("height", 0.07, "length", "to the rim [m]"),
            Param("inner_radius", 0.05, "length", "the walls' inner faces at the base [m]"),
            Param("wall", 0.004, "length", "wall thickness [m]"),
            Param("base", 0.006, "length", "base thickness [m]"),
            Param("slope", 0.5, "angle", "the walls' lean out from vertical [rad]"),
            Param("staves", 16, "count", "wall staves"),
            Param("mass", 0.35, "mass", "empty [kg]"),
            _liquid_param(),
        ),
        build=build_bowl,
        free=True,
    )
)

register(
    Builder(
        name="plate",
        doc="A dinner plate: a flat disc with a low rim.",
        params=(
            Param("radius", 0.13, "length", "outer radius at the rim [m]"),
            Param("thickness", 0.005, "length", "of the disc and the rim [m]"),
            Param("rim", 0.015, "length", "rim height above the disc [m]"),
            Param("slope", 1.0, "angle", "the rim's lean out from vertical [rad]"),
            Param("staves", 24, "count", "rim staves"),
            Param("mass", 0.5, "mass", "[kg]"),
        ),
        build=build_plate,
        free=True,
    )
)
