"""Scene assembly: EDAN plus a scene's objects, with object poses overridable at load time."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from sctc.geometry.spatial import yaw_of
from sctc.paths import scene_path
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
    """
    src = name if isinstance(name, SceneSource) else SceneSource(name)
    name = src.base
    spec = mujoco.MjSpec.from_file(str(scene_path(src.base)))
    build_into(spec, src)
    top = {b.name: b for b in spec.worldbody.bodies}
    chair = None
    default = spec.compile() if placements else None
    for inst, H in (placements or {}).items():
        H = _check_pose(inst, H)
        if inst == "wheelchair":
            chair = H
            continue
        if inst not in top:
            raise KeyError(
                f"scene {name!r} has no top-level object body {inst!r}; objects: "
                f"{sorted(n for n in top if n and '_' not in n and n != 'base')}"
            )
        delta = H @ np.linalg.inv(_compiled_pose(default, inst))
        _set_body_pose(top[inst], H)
        for bname, body in top.items():
            if bname.startswith(inst + "_"):
                _set_body_pose(body, delta @ _compiled_pose(default, bname))
    liq = split_liquid(spec) if cosim_liquid else None
    model = spec.compile()
    liquid = compile_liquid(liq) if liq is not None else None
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
    return Scene(name, model, data, index, instances, liquid, src.user)
