"""Objects built into a scene from their classes' models (parametric builders or MJCF
assets), and the frames of their classes as sites.

A world's objects that its base scene does not hold are built here, each at the world
origin in its own frame; ``sctc.sim.scene.load_scene`` then places them where the world
(or a varied trial) puts them, as it places a scene's own objects. Each class frame becomes
a site ``<instance>.<frame>`` on the part of the model it rides on, so perception,
outcomes and the start conditions read built objects exactly as the bundled scenes' ones.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from sctc.errors import SctcError
from sctc.ir import Pose
from sctc.objects.db import ObjectDB
from sctc.objects.world import World
from sctc.sim.user import SeatedUser, add_user, seated_user


class BuildError(SctcError, ValueError):
    """An object's model cannot be built (its builder or MJCF file is wrong)."""


@dataclass(frozen=True)
class SiteSpec:
    """A class frame as a site: ``part`` of the model it rides on (None: the model's
    default), ``pos`` [m] and ``quat`` (w, x, y, z) in that part's frame."""

    frame: str
    part: str | None
    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float]


@dataclass(frozen=True)
class BuiltObject:
    """One object to build: by ``builder`` with ``params`` [SI], or from the ``mjcf`` file."""

    instance: str
    builder: str | None
    mjcf: str | None
    params: tuple[tuple[str, float], ...]
    sites: tuple[SiteSpec, ...]


@dataclass(frozen=True)
class SceneSource:
    """What a scene is compiled from: a ``base`` scene (a bundled name or an MJCF path) and
    the objects built into it."""

    base: str
    objects: tuple[BuiltObject, ...] = ()
    user: SeatedUser | None = None  # the person in the chair (sctc.sim.user)

    @property
    def name(self) -> str:
        return self.base


def quat_of(p: Pose) -> tuple[float, float, float, float]:
    """Quaternion (w, x, y, z) of a database offset's R = Rz(yaw) Ry(pitch) Rx(roll)."""
    q = np.zeros(4)
    # MuJoCo's upper-case sequence turns about the fixed axes, in order: x, then y, then z
    mujoco.mju_euler2Quat(q, np.asarray(p.rpy, dtype=float), "XYZ")
    return tuple(float(x) for x in q)  # type: ignore[return-value]


def built_object(instance: str, cls: str, db: ObjectDB) -> BuiltObject:
    """The build recipe of ``instance`` of class ``cls``: its model, its parameters (the
    class's properties, an instance's own included) and its constant frames as sites."""
    found = db.model(cls)
    if found is None:
        raise BuildError(f"class {cls!r} has no physical model")
    _, model = found
    props = {name: p.value for name, p in db.properties(cls).items()}
    params: tuple[tuple[str, float], ...] = ()
    if model.builder is not None:
        from sctc.objects.models import builder

        b = builder(model.builder)
        if b is None:
            raise BuildError(f"class {cls!r} names the unknown builder {model.builder!r}")
        params = tuple(sorted(b.values(props).items()))
    sites = tuple(
        SiteSpec(f.name, f.on, tuple(float(x) for x in f.offset.xyz), quat_of(f.offset))  # type: ignore[arg-type]
        for f in db.frames(cls).values()
        if f.facing_body is None
    )
    return BuiltObject(instance, model.builder, model.mjcf, params, sites)


def _attach_mjcf(spec: mujoco.MjSpec, obj: BuiltObject) -> dict[str, tuple]:
    """The MJCF asset's first body as the object's root (named ``<instance>``; its other
    elements prefixed ``<instance>_``; a free joint named ``<instance>``). Returns each part
    (the root is ``body``, the others by their names in the asset) with its pose at rest in
    the object's frame: class frames are offsets from the object's origin."""
    assert obj.mjcf is not None
    try:
        child = mujoco.MjSpec.from_file(obj.mjcf)
    except (ValueError, RuntimeError) as exc:
        raise BuildError(f"{obj.mjcf}: {exc}") from None
    first = child.worldbody.first_body()
    if first is None:
        raise BuildError(f"{obj.mjcf} has no body to use as the object")
    rest = _rest_poses(child, first.name)
    frame = spec.worldbody.add_frame()
    root = frame.attach_body(first, f"{obj.instance}_", "")
    root.name = obj.instance
    for j in root.joints:
        if j.type == mujoco.mjtJoint.mjJNT_FREE:
            j.name = obj.instance
    parts = {"body": (root, np.eye(4))}
    stack = list(root.bodies)
    while stack:
        b = stack.pop()
        name = b.name[len(obj.instance) + 1 :]
        parts[name] = (b, rest.get(name, np.eye(4)))
        stack += list(b.bodies)
    return parts


def _rest_poses(child: mujoco.MjSpec, first: str) -> dict[str, np.ndarray]:
    """Each body's pose (4x4) in the asset's first body's frame, at the asset's qpos0."""
    m = child.copy().compile()
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)

    def pose(i: int) -> np.ndarray:
        H = np.eye(4)
        H[:3, :3] = d.xmat[i].reshape(3, 3)
        H[:3, 3] = d.xpos[i]
        return H

    inv = np.linalg.inv(pose(m.body(first).id))
    return {m.body(i).name: inv @ pose(i) for i in range(1, m.nbody)}


def build_into(spec: mujoco.MjSpec, src: SceneSource) -> None:
    """``src``'s objects and seated user, into the base scene's ``spec``."""
    add_objects(spec, src.objects)
    if src.user is not None:
        add_user(spec, src.user)


def add_objects(spec: mujoco.MjSpec, objects: tuple[BuiltObject, ...]) -> None:
    """Build ``objects`` into ``spec`` at the origin, with a site per class frame."""
    from sctc.objects.models import builder

    for obj in objects:
        default_part = "body"
        if obj.builder is not None:
            b = builder(obj.builder)
            if b is None:
                raise BuildError(f"unknown builder {obj.builder!r}")
            root = spec.worldbody.add_body(name=obj.instance)
            built = b.build(spec, root, obj.instance, dict(obj.params))
            parts = {k: (v, None) for k, v in built.items()}  # at the origin, by convention
            default_part = b.frames_on
        else:
            parts = _attach_mjcf(spec, obj)
        for s in obj.sites:
            part = s.part or default_part
            if part not in parts:
                raise BuildError(
                    f"frame {s.frame!r} of {obj.instance!r} rides on part {part!r}, which its "
                    f"model does not have (its parts: {', '.join(sorted(parts))})"
                )
            body, rest = parts[part]
            pos, quat = np.asarray(s.pos, float), np.asarray(s.quat, float)
            if rest is not None:  # the offset from the object's origin, in the part's frame
                R = np.zeros(9)
                mujoco.mju_quat2Mat(R, quat)
                H = np.eye(4)
                H[:3, :3], H[:3, 3] = R.reshape(3, 3), pos
                H = np.linalg.inv(rest) @ H
                pos = H[:3, 3]
                mujoco.mju_mat2Quat(quat, np.ascontiguousarray(H[:3, :3]).ravel())
            body.add_site(
                name=f"{obj.instance}.{s.frame}", pos=list(pos), quat=list(quat), size=[0.008]
            )


def scene_source(world: World) -> SceneSource:
    """What ``world``'s scene is compiled from: its base scene and its built objects."""
    from sctc.objects.db import load_db

    db = world.db or load_db()
    objs = tuple(built_object(i.name, i.cls, db) for i in world.built)
    frames = tuple(
        (f.name, tuple(float(x) for x in f.offset.xyz))
        for f in db.frames("wheelchair").values()
        if f.facing_body is None and f.name != "origin"
    )
    user = seated_user({n: p.value for n, p in db.properties("wheelchair").items()}, frames)  # type: ignore[arg-type]
    return SceneSource(world.scene or "edan", objs, user)
