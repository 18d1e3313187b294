"""Placements varied within the ranges a task declares: a chair never stops at the same spot.

A task file's ``vary`` lists groups of instances that move together (a door in its doorway),
each with its ranges in the wheelchair's frame: ``depth`` [m] along the chair's x (forward),
``lateral`` [m] along its y, and ``yaw`` [rad] about the vertical through the group's first
instance. A trial draws one offset per group, uniformly, from its seed::

    vary:
      - {objects: [door, doorway], lateral: 15 cm, depth: 15 cm, yaw: 10 deg}
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import NamedTuple

import numpy as np


class VaryGroup(NamedTuple):
    instances: tuple[str, ...]
    depth: float = 0.0  # [m] half-range along the chair's x
    lateral: float = 0.0  # [m] half-range along the chair's y
    yaw: float = 0.0  # [rad] half-range about the vertical


class Offset(NamedTuple):
    """One group's drawn offset: chair-frame translation [m] and yaw [rad]."""

    instances: tuple[str, ...]
    depth: float
    lateral: float
    yaw: float

    def as_dict(self) -> dict:
        return {
            "objects": list(self.instances),
            "depth_m": round(self.depth, 4),
            "lateral_m": round(self.lateral, 4),
            "yaw_deg": round(math.degrees(self.yaw), 3),
        }


def draw(groups: tuple[VaryGroup, ...], seed: int) -> tuple[Offset, ...]:
    """The offsets of one trial: reproducible from ``seed``, independent of other draws."""
    rng = np.random.default_rng([seed, 0x5CA7E])
    out = []
    for g in groups:
        d, lat, yaw = rng.uniform(-1.0, 1.0, size=3) * (g.depth, g.lateral, g.yaw)
        out.append(Offset(g.instances, float(d), float(lat), float(yaw)))
    return tuple(out)


def apply(
    placements: Mapping[str, np.ndarray], offsets: tuple[Offset, ...]
) -> dict[str, np.ndarray]:
    """``placements`` (instance -> 4x4, ``wheelchair`` included) with each group moved
    rigidly: turned by its yaw about its first instance's vertical, then shifted in the
    chair's frame."""
    out = {k: np.array(v, dtype=float) for k, v in placements.items()}
    chair = out.get("wheelchair", np.eye(4))
    for o in offsets:
        pivot = out[o.instances[0]][:3, 3].copy()
        c, s = math.cos(o.yaw), math.sin(o.yaw)
        R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        shift = chair[:3, :3] @ np.array([o.depth, o.lateral, 0.0])
        for name in o.instances:
            H = out[name]
            H[:3, :3] = R @ H[:3, :3]
            H[:3, 3] = pivot + R @ (H[:3, 3] - pivot) + shift
    return out
