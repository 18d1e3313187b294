"""What perception reports: object poses read from the simulation's sites, with an optional
constant pose error (the perception-error target: 2 cm / 5 deg)."""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from sctc.geometry.spatial import exp3
from sctc.ir import Pose
from sctc.objects.db import ObjectDB


def pose_matrix(p: Pose) -> np.ndarray:
    """4x4 of a database offset: translation [m], R = Rz(yaw) Ry(pitch) Rx(roll) [rad]."""
    r, pi, y = p.rpy
    cr, sr, cp, sp, cy, sy = (
        math.cos(r),
        math.sin(r),
        math.cos(pi),
        math.sin(pi),
        math.cos(y),
        math.sin(y),
    )
    H = np.eye(4)
    H[:3, :3] = [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
    H[:3, 3] = p.xyz
    return H


def frame_offset(db: ObjectDB, cls: str, frame: str) -> np.ndarray:
    """Constant offset (4x4) of ``frame`` from the origin of class ``cls``."""
    spec = db.frames(cls).get(frame)
    if spec is None or spec.facing_body is not None:
        raise KeyError(
            f"class {cls!r} has no constant frame {frame!r}; add it to models/objects/classes.yaml"
        )
    return pose_matrix(spec.offset)


def pose_errors(
    roles: tuple[str, ...], position_m: float, angle_rad: float, seed: int
) -> dict[str, np.ndarray]:
    """A constant error per role (4x4, applied to the tracked frame's pose, about that frame:
    a drawer's handle, not the floor under the cabinet): ``position_m`` [m] in a random
    direction and ``angle_rad`` [rad] about a random axis, drawn from ``seed``."""
    rng = np.random.default_rng(seed + 7919)
    out = {}
    for r in roles:
        d = rng.normal(size=3)
        a = rng.normal(size=3)
        E = np.eye(4)
        E[:3, :3] = exp3(a / np.linalg.norm(a) * angle_rad)
        E[:3, 3] = position_m * d / np.linalg.norm(d)
        out[r] = E
    return out


class Perception:
    """Object origins (4x4 world) of the bound roles, from the sites a camera would track.

    ``tracked`` maps a role to the frame seen (``origin`` by default); the origin is
    recovered through the class's database offset, so a site on a moving part (a drawer's
    handle, a door leaf's hinge) carries the object frame with it.
    """

    def __init__(
        self,
        db: ObjectDB,
        binding: Mapping[str, str],
        classes: Mapping[str, str],
        tracked: Mapping[str, str] | None = None,
        errors: Mapping[str, np.ndarray] | None = None,
    ) -> None:
        self.binding = dict(binding)
        self._inv = {}
        self._site = {}
        for role, inst in binding.items():
            frame = (tracked or {}).get(role, "origin")
            self._site[role] = f"{inst}.{frame}"
            self._inv[role] = np.linalg.inv(frame_offset(db, classes[role], frame))
        self.errors = dict(errors or {})

    def objects(self, frames: Mapping[str, np.ndarray], skip: tuple[str, ...] = ()) -> dict:
        """role -> measured origin pose (4x4); roles in ``skip`` (held objects) are left out."""
        out = {}
        for role, site in self._site.items():
            if role in skip:
                continue
            Hs = frames[site]
            E = self.errors.get(role)
            if E is not None:  # the error is in the pose of what the camera tracks
                Hs = Hs.copy()
                Hs[:3, :3] = E[:3, :3] @ Hs[:3, :3]
                Hs[:3, 3] += E[:3, 3]
            H = Hs @ self._inv[role]
            out[role] = H
        return out


class InHand:
    """The held objects' in-hand poses (end-effector -> object, 4x4) as the robot estimates
    them: sampled at ``rate_hz`` [Hz] (an in-hand tracker, slower than the control cycle) and
    off by a constant error of its own per role (``position_m`` [m], ``angle_rad`` [rad],
    drawn from ``seed`` independently of the scene's pose errors), applied in the object's
    frame. A slipping object is seen where it was at the last sample."""

    def __init__(
        self,
        roles: tuple[str, ...],
        position_m: float = 0.0,
        angle_rad: float = 0.0,
        seed: int = 0,
        rate_hz: float = 10.0,
    ) -> None:
        self.rate_hz = float(rate_hz)
        self.errors = (
            pose_errors(roles, position_m, angle_rad, seed + 104729)
            if position_m or angle_rad
            else {}
        )
        self._t = -math.inf
        self._last: dict[str, np.ndarray] = {}

    def estimate(self, t: float, true: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
        """The estimate at time ``t`` [s] given the true in-hand poses ``true``."""
        if t - self._t >= 1.0 / self.rate_hz - 1e-9 or set(true) != set(self._last):
            self._t = t
            self._last = {
                r: (G @ self.errors[r] if r in self.errors else np.array(G))
                for r, G in true.items()
            }
        return self._last
