"""What a viewer draws of a MuJoCo model: its visible geoms as primitives (or meshes), each
fixed to a body, and the bodies' poses.

Both the rerun recording (``sctc run --rerun``) and the tablet's 3D view read the model
through :func:`visuals`, so that they draw the same things: every geom with a non-zero
alpha in groups 0-2 (group 3 and up hold collision-only geoms by MuJoCo's convention).
"""

from __future__ import annotations

import base64
from typing import NamedTuple

import mujoco
import numpy as np

_G = mujoco.mjtGeom
KINDS = {
    int(_G.mjGEOM_PLANE): "plane",
    int(_G.mjGEOM_SPHERE): "sphere",
    int(_G.mjGEOM_CAPSULE): "capsule",
    int(_G.mjGEOM_ELLIPSOID): "ellipsoid",
    int(_G.mjGEOM_CYLINDER): "cylinder",
    int(_G.mjGEOM_BOX): "box",
    int(_G.mjGEOM_MESH): "mesh",
}


class Visual(NamedTuple):
    """One visible geom: ``size`` is MuJoCo's (half sizes [m]; a capsule's or a cylinder's
    radius and half length), ``pos`` [m] and ``quat`` (w, x, y, z) in its body's frame."""

    geom: int
    body: int
    kind: str
    size: tuple[float, float, float]
    rgba: tuple[float, float, float, float]
    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float]
    mesh: int  # the mesh's index for kind "mesh", else -1
    robot: bool  # on the wheelchair's kinematic tree (chair, arm, hand)


def _robot_root(model: mujoco.MjModel) -> int:
    bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "wheelchair")
    return int(model.body_rootid[bid]) if bid >= 0 else -1


def _f3(a) -> tuple[float, float, float]:
    return (float(a[0]), float(a[1]), float(a[2]))


def _f4(a) -> tuple[float, float, float, float]:
    return (float(a[0]), float(a[1]), float(a[2]), float(a[3]))


def visuals(model: mujoco.MjModel) -> list[Visual]:
    """The model's visible geoms (heightfields and SDFs left out)."""
    root = _robot_root(model)
    out = []
    for g in range(model.ngeom):
        kind = KINDS.get(int(model.geom_type[g]))
        if kind is None or model.geom_rgba[g, 3] == 0.0 or model.geom_group[g] > 2:
            continue
        b = int(model.geom_bodyid[g])
        out.append(
            Visual(
                geom=g,
                body=b,
                kind=kind,
                size=_f3(model.geom_size[g]),
                rgba=_f4(np.clip(model.geom_rgba[g], 0.0, 1.0)),
                pos=_f3(model.geom_pos[g]),
                quat=_f4(model.geom_quat[g]),
                mesh=int(model.geom_dataid[g]) if kind == "mesh" else -1,
                robot=root >= 0 and int(model.body_rootid[b]) == root,
            )
        )
    return out


def mesh_arrays(model: mujoco.MjModel, mesh: int) -> tuple[np.ndarray, np.ndarray]:
    """A mesh's vertices (n, 3) [m] and triangles (m, 3), in the geom's frame."""
    va, vn = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
    fa, fn = model.mesh_faceadr[mesh], model.mesh_facenum[mesh]
    return model.mesh_vert[va : va + vn], model.mesh_face[fa : fa + fn]


def drawn_bodies(vis: list[Visual]) -> list[int]:
    """The bodies that carry a visual, in order: the rows of :func:`body_poses`."""
    return sorted({v.body for v in vis})


def body_poses(data: mujoco.MjData, bodies: list[int], digits: int = 4) -> list[float]:
    """Each body's position [m] and orientation (w, x, y, z), flattened: 7 numbers a body."""
    x = np.hstack([data.xpos[bodies], data.xquat[bodies]])
    return np.round(x, digits).ravel().tolist()


def scene_message(model: mujoco.MjModel, scene_id: int) -> dict:
    """The model's visuals as JSON for the tablet's 3D view: ``geoms`` (each with the index
    of its body's row in the ``scene.pose`` of a state message) and ``meshes`` (float32
    vertices and uint32 triangles, base64, little-endian)."""
    vis = visuals(model)
    bodies = drawn_bodies(vis)
    row = {b: i for i, b in enumerate(bodies)}
    meshes = {}
    for v in vis:
        if v.mesh >= 0 and str(v.mesh) not in meshes:
            vert, face = mesh_arrays(model, v.mesh)
            meshes[str(v.mesh)] = {
                "vert": base64.b64encode(vert.astype("<f4").tobytes()).decode(),
                "face": base64.b64encode(face.astype("<u4").tobytes()).decode(),
            }
    geoms = [
        {
            "kind": v.kind,
            "row": row[v.body],
            "size": [round(s, 5) for s in v.size],
            "rgba": [round(c, 3) for c in v.rgba],
            "pos": [round(p, 5) for p in v.pos],
            "quat": [round(q, 6) for q in v.quat],
            "mesh": v.mesh,
            "robot": v.robot,
        }
        for v in vis
    ]
    return {
        "type": "scene",
        "id": scene_id,
        "body_ids": bodies,
        "geoms": geoms,
        "meshes": meshes,
    }
