"""Scene assembly: EDAN plus a scene's objects, with object poses overridable at load time."""

from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from sctc.geometry.spatial import yaw_of
from sctc.paths import models_dir, scene_path
from sctc.robot import ARM_HOME, ARM_JOINTS, BASE_JOINTS
from sctc.sim.build import SceneSource, build_into
from sctc.sim.liquid import LiquidModel, compile_liquid, split_liquid
from sctc.sim.robot import RobotIndex, robot_index
from sctc.sim.user import SeatedUser


@dataclass(frozen=True)
class Scene:
    """A compiled scene. ``data`` is mutable simulation state; the rest is fixed, but for the
    ``geom_pos`` of the drawn liquid's spheres, which its co-simulation moves."""

    name: str
    model: mujoco.MjModel
    data: mujoco.MjData
    index: RobotIndex
    instances: tuple[str, ...]  # object instances (bodies with an ``<instance>.origin`` site)
    liquid: LiquidModel | None = None  # the liquid's own model, co-simulated (sctc.sim.liquid)
    user: SeatedUser | None = None  # the person in the chair (sctc.sim.user)


def _quat(R: np.ndarray) -> np.ndarray:
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(R, dtype=float).ravel())
    return q


def _compiled_pose(model: mujoco.MjModel, name: str) -> np.ndarray:
    """Pose (4x4) of top-level body ``name`` relative to the world, as compiled."""
    i = model.body(name).id
    H = np.eye(4)
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, model.body_quat[i])
    H[:3, :3] = R.reshape(3, 3)
    H[:3, 3] = model.body_pos[i]
    return H


def _set_body_pose(body: mujoco.MjsBody, H: np.ndarray) -> None:
    body.pos = H[:3, 3]
    body.quat = _quat(H[:3, :3])
    body.alt.type = mujoco.mjtOrientation.mjORIENTATION_QUAT  # drop any euler/axisangle


def _check_pose(name: str, H: np.ndarray) -> np.ndarray:
    H = np.asarray(H, dtype=float)
    if H.shape != (4, 4) or not np.allclose(H[:3, :3] @ H[:3, :3].T, np.eye(3), atol=1e-6):
        raise ValueError(f"placement of {name!r} must be a 4x4 homogeneous transform")
    return H


def load_scene(
    name: str | SceneSource,
    placements: dict[str, np.ndarray] | None = None,
    arm_q: np.ndarray | None = None,
    cosim_liquid: bool = True,
) -> Scene:
    """Compile scene ``name`` with EDAN at home: a bundled scene's name, an MJCF file, or a
    :class:`SceneSource` (a base scene and the objects built into it, sctc.sim.build).

    ``placements`` maps object instances (``thermos``, ``drawer``, ...) to their world pose
    (4x4); top-level bodies named ``<instance>_*`` (the thermos's liquid) move rigidly with
    their instance. ``wheelchair`` sets the chair's planar pose (x, y and the yaw of the x
    axis; height and tilt are ignored). ``arm_q`` [rad] overrides the arm's home posture.

    A process compiles each scene, placed, once (:func:`_scene_key`): every later load gets
    a copy of that model (a few ms against 20-60 ms for a compile), so that the trials of a
    study in the same world do not compile it again.
    """
    src = name if isinstance(name, SceneSource) else SceneSource(name)
    chair = None
    for inst, H in (placements or {}).items():
        H = _check_pose(inst, H)
        if inst == "wheelchair":
            chair = H
    key = _scene_key(src, placements, cosim_liquid)
    got = _SCENES.get(key) if key is not None else None
    if got is None:
        got = _compile_scene(src, placements, cosim_liquid)
        if key is not None:
            if len(_SCENES) >= _MAX_SCENES:
                _SCENES.clear()
            _SCENES[key] = got
    # copies: a scene's model is its own (the liquid's co-simulation moves its geoms)
    model = copy.copy(got[0])
    liquid = got[1]
    if liquid is not None:
        liquid = LiquidModel(copy.copy(liquid.model), liquid.spheres, liquid.driven)
    data = mujoco.MjData(model)
    index = robot_index(model)
    q_arm = ARM_HOME if arm_q is None else np.asarray(arm_q, dtype=float)
    if q_arm.shape != (len(ARM_JOINTS),):
        raise ValueError(f"arm_q needs {len(ARM_JOINTS)} joint angles [rad]")
    data.qpos[index.qpos[len(BASE_JOINTS) : len(BASE_JOINTS) + len(ARM_JOINTS)]] = q_arm
    if chair is not None:
        data.qpos[index.qpos[:3]] = (
            chair[0, 3],
            chair[1, 3],
            yaw_of(chair),
        )
    mujoco.mj_forward(model, data)
    instances = tuple(
        sorted(
            model.site(i).name[: -len(".origin")]
            for i in range(model.nsite)
            if model.site(i).name.endswith(".origin") and model.site(i).name != "wheelchair.origin"
        )
    )
    return Scene(src.base, model, data, index, instances, liquid, src.user)


# the scenes compiled in this process (``load_scene``), by ``_scene_key``; bounded
_SCENES: dict[tuple, tuple[mujoco.MjModel, LiquidModel | None]] = {}
_MAX_SCENES = 16


def _scene_key(
    src: SceneSource, placements: dict[str, np.ndarray] | None, cosim_liquid: bool
) -> tuple | None:
    """What a compiled scene depends on, or None where it cannot be told: the source, the
    stamps of its files (:func:`source_stamps`), the placements, the liquid's split."""
    try:
        stamps = source_stamps(src)
    except (KeyError, OSError):
        return None  # an unknown scene or an unreadable file: the compile says why
    placed = tuple(
        sorted((k, np.asarray(v, dtype=float).tobytes()) for k, v in (placements or {}).items())
    )
    key = (src, stamps, placed, bool(cosim_liquid))
    try:
        hash(key)
    except TypeError:
        return None
    return key


def source_stamps(src: SceneSource) -> tuple[tuple[str, int], ...]:
    """The files a scene compiles from, with their modification times [ns]: its base scene,
    the MJCF files beside it and the bundled models it may include, its objects' own."""
    base = scene_path(src.base)
    files = {base, *base.parent.glob("*.xml"), *models_dir().glob("*/*.xml")}
    files.update(Path(o.mjcf) for o in src.objects if o.mjcf)
    return tuple(sorted((str(f), f.stat().st_mtime_ns if f.is_file() else -1) for f in files))


def _compile_scene(
    src: SceneSource, placements: dict[str, np.ndarray] | None, cosim_liquid: bool
) -> tuple[mujoco.MjModel, LiquidModel | None]:
    """The scene's model with its objects placed, and its liquid's model, compiled (see
    :func:`load_scene`; the chair's placement is the state's, not the model's)."""
    name = src.base
    spec = mujoco.MjSpec.from_file(str(scene_path(src.base)))
    build_into(spec, src)
    top = {b.name: b for b in spec.worldbody.bodies}
    default = spec.compile() if placements else None
    for inst, H in (placements or {}).items():
        if inst == "wheelchair":
            continue
        if inst not in top:
            raise KeyError(
                f"scene {name!r} has no top-level object body {inst!r}; objects: "
                f"{sorted(n for n in top if n and '_' not in n and n != 'base')}"
            )
        H = _check_pose(inst, H)
        delta = H @ np.linalg.inv(_compiled_pose(default, inst))
        _set_body_pose(top[inst], H)
        for bname, body in top.items():
            if bname.startswith(inst + "_"):
                _set_body_pose(body, delta @ _compiled_pose(default, bname))
    liq = split_liquid(spec) if cosim_liquid else None
    model = spec.compile()
    return model, (compile_liquid(liq) if liq is not None else None)
