"""Contact queries: which parts of the hand touch an object (grasp detection)."""

from __future__ import annotations

import mujoco
import numpy as np

from sctc.sim.robot import FINGERS


def _subtree(model: mujoco.MjModel, root: int) -> np.ndarray:
    inside = np.zeros(model.nbody, dtype=bool)
    inside[root] = True
    for i in range(root + 1, model.nbody):
        inside[i] = inside[model.body_parentid[i]]
    return inside


def hand_contacts(model: mujoco.MjModel, data: mujoco.MjData, instance: str) -> set[str]:
    """Names of the hand parts (``palm`` or a finger name) touching body ``instance``."""
    obj = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, instance)
    if obj < 0:
        raise KeyError(f"no body {instance!r} in the scene")
    in_obj = _subtree(model, obj)
    hand = model.body("hand").id
    part = {hand: "palm"}
    for f in FINGERS:
        for seg in ("base", "prox", "mid", "dist"):
            part[model.body(f"{f}_{seg}").id] = f
    touching: set[str] = set()
    for c in data.contact[: data.ncon]:
        b1, b2 = model.geom_bodyid[c.geom1], model.geom_bodyid[c.geom2]
        if in_obj[b1] and b2 in part:
            touching.add(part[b2])
        elif in_obj[b2] and b1 in part:
            touching.add(part[b1])
    return touching


def is_grasped(model: mujoco.MjModel, data: mujoco.MjData, instance: str) -> bool:
    """True when the thumb and at least two other parts (fingers or palm) touch ``instance``."""
    parts = hand_contacts(model, data, instance)
    return "thumb" in parts and len(parts) >= 3


def is_held(model: mujoco.MjModel, data: mujoco.MjData, instance: str) -> bool:
    """A grasp (``is_grasped``) or a hook: at least three fingers other than the thumb curled
    around a handle of ``instance``."""
    parts = hand_contacts(model, data, instance)
    return ("thumb" in parts and len(parts) >= 3) or len(parts - {"thumb", "palm"}) >= 3
