"""Contact queries: which parts of the hand touch an object (grasp detection)."""

from __future__ import annotations

import weakref
from typing import NamedTuple

import mujoco
import numpy as np

from sctc.robot import FINGERS


def _subtree(model: mujoco.MjModel, root: int) -> np.ndarray:
    inside = np.zeros(model.nbody, dtype=bool)
    inside[root] = True
    for i in range(root + 1, model.nbody):
        inside[i] = inside[model.body_parentid[i]]
    return inside


class _HandTable(NamedTuple):
    part_of_geom: np.ndarray  # per geom: index into ``names`` of its hand part, or -1
    names: tuple[str, ...]  # "palm", then the fingers
    body_of_geom: np.ndarray
    parts: list[int]  # ``part_of_geom`` as a list, for the few contacts a step has


# up to this many contacts, a loop over them beats numpy's fixed cost (~1 us an operation)
_FEW = 32


_TABLES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


# per object instance: its subtree's geoms, as a mask over the model's geoms and as a set
_Objects = dict[str, tuple[np.ndarray, frozenset[int]]]


def _table(model: mujoco.MjModel) -> tuple[_HandTable, _Objects]:
    """Per model, once: each geom's hand part, and the object subtrees' geom masks."""
    got = _TABLES.get(model)
    if got is None:
        names = ("palm", *FINGERS)
        part_of_body = np.full(model.nbody, -1, dtype=np.int64)
        part_of_body[model.body("hand").id] = 0
        for i, f in enumerate(FINGERS, start=1):
            for seg in ("base", "prox", "mid", "dist"):
                part_of_body[model.body(f"{f}_{seg}").id] = i
        body = np.asarray(model.geom_bodyid, dtype=np.int64)
        part = part_of_body[body]
        got = (_HandTable(part, names, body, part.tolist()), {})
        _TABLES[model] = got
    return got


def hand_contacts(model: mujoco.MjModel, data: mujoco.MjData, instance: str) -> set[str]:
    """Names of the hand parts (``palm`` or a finger name) touching body ``instance``."""
    tab, objects = _table(model)
    got = objects.get(instance)
    if got is None:
        obj = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, instance)
        if obj < 0:
            raise KeyError(f"no body {instance!r} in the scene")
        in_obj = _subtree(model, obj)[tab.body_of_geom]
        got = objects[instance] = (in_obj, frozenset(np.flatnonzero(in_obj).tolist()))
    in_obj, obj_geoms = got
    n = data.ncon
    if n == 0:
        return set()
    g = data.contact.geom[:n]
    if n <= _FEW:
        part, hit = tab.parts, set()
        for a, b in g.tolist():
            if a in obj_geoms and part[b] >= 0:
                hit.add(part[b])
            if b in obj_geoms and part[a] >= 0:
                hit.add(part[a])
        return {tab.names[i] for i in hit}
    g1, g2 = g[:, 0], g[:, 1]
    p1, p2 = tab.part_of_geom[g1], tab.part_of_geom[g2]
    hit = set(p2[in_obj[g1] & (p2 >= 0)].tolist())
    hit.update(p1[in_obj[g2] & (p1 >= 0)].tolist())
    return {tab.names[i] for i in hit}


def is_grasped(model: mujoco.MjModel, data: mujoco.MjData, instance: str) -> bool:
    """True when the thumb and at least two other parts (fingers or palm) touch ``instance``."""
    parts = hand_contacts(model, data, instance)
    return "thumb" in parts and len(parts) >= 3


def is_held(model: mujoco.MjModel, data: mujoco.MjData, instance: str) -> bool:
    """A grasp (``is_grasped``) or a hook: at least three fingers other than the thumb curled
    around a handle of ``instance``."""
    parts = hand_contacts(model, data, instance)
    return ("thumb" in parts and len(parts) >= 3) or len(parts - {"thumb", "palm"}) >= 3
