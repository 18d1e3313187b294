"""A plausible world for any skill, with no world file: where its roles stand, and what
the hand holds. The geometric lint and the step benchmarks bind skills to it."""

from __future__ import annotations

import numpy as np

from sctc import ir


def _grasped_roles(skill: ir.Skill) -> set[str]:
    found: set[str] = set()

    def walk(x: object) -> None:
        if isinstance(x, ir.EEFrame) and x.via:
            found.add(x.via)
        if hasattr(x, "__dataclass_fields__"):
            for k in x.__dataclass_fields__:
                walk(getattr(x, k))
        elif isinstance(x, tuple):
            for v in x:
                walk(v)

    walk(skill.phases)
    return found


def default_world(skill: ir.Skill) -> dict:
    """A plausible world for any skill: EE at (0.55, 0.10, 0.85) m; each grasped role in
    the hand 5 cm below the EE; other roles 0.2 m lower, spread along y in front."""
    ee = np.eye(4)
    ee[:3, 3] = (0.55, 0.10, 0.85)
    held = _grasped_roles(skill)
    objects, grasps = {}, {}
    free = [r for r in skill.roles if r not in held]
    for r in skill.roles:
        T = np.eye(4)
        if r in held:
            T[:3, 3] = ee[:3, 3] + (0.0, 0.0, -0.05)
            grasps[r] = np.linalg.inv(ee) @ T
        else:
            i = free.index(r)
            T[:3, 3] = (0.70, -0.25 + 0.3 * i, 0.75)
        objects[r] = T
    return {"ee": ee, "objects": objects, "grasps": grasps, "wheelchair": np.eye(4)}
