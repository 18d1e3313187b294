"""The person in the wheelchair: their head and torso as keep-out volumes, and the monitor
that keeps the arm out of them.

The volumes ride on the chair (geoms of the ``wheelchair`` body that collide with nothing,
drawn translucent): a sphere about the head and a capsule along the spine, each inflated by
the class's ``keep_out`` margin. Their sizes are the ``wheelchair`` class's properties
(models/objects/classes.yaml). :class:`KeepOut` measures, at the user's rate, the signed
distance of every collision geom of the arm and the hand to both volumes
(``mj_geomDistance``, after a bounding-sphere test); an episode trips its safety layer when
one is inside, whatever the skill says. The speed bound near the face is
``SeatedUser.face_speed`` within ``face_zone`` of the head (``sctc.episode``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import NamedTuple

import mujoco
import numpy as np

CHAIR_BODY = "wheelchair"
ARM_ROOT = "arm_base"
VOLUMES = ("user_head", "user_torso")
_RGBA = (0.85, 0.7, 0.6, 0.25)


@dataclass(frozen=True)
class SeatedUser:
    """The seated person's keep-out volumes in the chair's frame [m] and the speed bound
    near their face [m/s]."""

    head: tuple[float, float, float]
    head_radius: float
    torso_from: tuple[float, float, float]
    torso_to: tuple[float, float, float]
    torso_radius: float
    margin: float
    face_zone: float
    face_speed: float
    # the class's frames of the person (mouth, chin, ...) as sites ``wheelchair.<frame>``
    # of the chair: (name, xyz [m]) in the chair's frame, x forward and z up
    frames: tuple[tuple[str, tuple[float, float, float]], ...] = ()


def seated_user(
    props: Mapping[str, float], frames: tuple[tuple[str, tuple[float, float, float]], ...] = ()
) -> SeatedUser:
    """The volumes of the ``wheelchair`` class's properties (SI units); ``frames`` become
    sites of the chair."""
    seat, sit, hx = props["seat_height"], props["sitting_height"], props["head_x"]
    head = (hx, 0.0, seat + sit - 0.12)
    return SeatedUser(
        head=head,
        head_radius=props["head_radius"],
        # the capsule's rounded ends at the hip and at the shoulders (58 % of the sitting
        # height): the neck and the chin above it stay free for a cup at the mouth
        torso_from=(hx - 0.03, 0.0, seat + 0.10),
        torso_to=(hx - 0.01, 0.0, seat + 0.58 * sit - props["torso_radius"]),
        torso_radius=props["torso_radius"],
        margin=props["keep_out"],
        face_zone=props["face_zone"],
        face_speed=props["face_speed"],
        frames=frames,
    )


def add_user(spec: mujoco.MjSpec, user: SeatedUser) -> None:
    """The keep-out volumes as massless, collision-free geoms of the chair's body."""
    chair = spec.body(CHAIR_BODY)
    if chair is None:
        raise ValueError(f"the scene has no body {CHAIR_BODY!r} to seat the user in")
    m = user.margin
    kw = dict(contype=0, conaffinity=0, density=0.0, group=2, rgba=list(_RGBA))
    sphere, capsule = mujoco.mjtGeom.mjGEOM_SPHERE, mujoco.mjtGeom.mjGEOM_CAPSULE
    head = [user.head_radius + m, 0, 0]
    chair.add_geom(name="user_head", type=sphere, size=head, pos=list(user.head), **kw)
    g = chair.add_geom(name="user_torso", type=capsule, size=[user.torso_radius + m, 0, 0], **kw)
    g.fromto = [*user.torso_from, *user.torso_to]
    have = {st.name for st in chair.sites}
    for name, xyz in user.frames:
        if f"wheelchair.{name}" not in have:
            chair.add_site(name=f"wheelchair.{name}", pos=list(xyz), size=[0.01], group=2)


class Intrusion(NamedTuple):
    """A robot geom inside a keep-out volume: its body, the volume, the depth [m] (> 0)."""

    body: str
    volume: str
    depth: float


class KeepOut:
    """The arm's and the hand's collision geoms against the user's keep-out volumes."""

    def __init__(self, model: mujoco.MjModel) -> None:
        self.model = model
        self.volumes = np.array([model.geom(n).id for n in VOLUMES], dtype=int)
        root = model.body(ARM_ROOT).id
        in_arm = np.zeros(model.nbody, dtype=bool)
        for b in range(model.nbody):
            p = b
            while p > 0 and p != root:
                p = model.body_parentid[p]
            in_arm[b] = p == root
        collides = (model.geom_contype != 0) | (model.geom_conaffinity != 0)
        self.geoms = np.flatnonzero(in_arm[model.geom_bodyid] & collides)
        self._rb = model.geom_rbound[self.geoms]
        v = self.volumes
        capsule = model.geom_type[v] == mujoco.mjtGeom.mjGEOM_CAPSULE
        self._half = np.where(capsule, model.geom_size[v, 1], 0.0)[:, None]  # (2, 1) [m]
        self._radius = model.geom_size[v, 0][:, None]  # (2, 1) [m]
        self._names = [model.geom(int(g)).name[len("user_") :] for g in v]

    def bounds(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, float]:
        """What :meth:`near` tests: the robot's geoms and their bounding radii [m], the
        volumes, their half lengths and radii [m], and the head's radius [m]."""
        v = self.volumes
        head_r = float(self.model.geom_size[v[0], 0])
        return self.geoms, self._rb, v, self._half[:, 0], self._radius[:, 0], head_r

    def check(self, data: mujoco.MjData) -> Intrusion | None:
        """The deepest intrusion now, or None (positions from the last ``mj_forward`` or
        ``mj_step``)."""
        return self.deepest(data, self.near(data))

    def near(self, data: mujoco.MjData) -> list[tuple[int, int]]:
        """The (volume, geom) index pairs that may intersect: a lower bound of each geom's
        distance, its bounding sphere to each volume's axis, under its bounding radius."""
        vols = self.volumes
        gpos = data.geom_xpos[self.geoms]  # (G, 3)
        axes = data.geom_xmat[vols][:, 2::3]  # (2, 3): each volume's z axis
        rel = gpos[None, :, :] - data.geom_xpos[vols][:, None, :]  # (2, G, 3)
        along = np.clip(np.einsum("vgk,vk->vg", rel, axes), -self._half, self._half)
        perp = rel - along[:, :, None] * axes[:, None, :]
        gap = np.sqrt(np.einsum("vgk,vgk->vg", perp, perp)) - self._radius
        i, j = np.nonzero(gap < self._rb)
        return list(zip(i.tolist(), j.tolist()))

    def deepest(self, data: mujoco.MjData, pairs) -> Intrusion | None:
        """The deepest intrusion among the (volume, geom) index ``pairs`` (of :meth:`near`),
        by ``mj_geomDistance``, or None."""
        m, vols = self.model, self.volumes
        worst: Intrusion | None = None
        for i, j in pairs:
            g, v = int(self.geoms[j]), int(vols[i])
            d = mujoco.mj_geomDistance(m, data, g, v, 0.05, None)
            if d < 0.0 and (worst is None or -d > worst.depth):
                body = m.body(m.geom_bodyid[g]).name
                worst = Intrusion(body, self._names[i], -d)
        return worst

    def head_distance(self, data: mujoco.MjData, point: np.ndarray) -> float:
        """Distance [m] from ``point`` (world) to the head volume's surface."""
        v = self.volumes[0]
        return float(np.linalg.norm(point - data.geom_xpos[v]) - self.model.geom_size[v, 0])
