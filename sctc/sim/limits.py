"""The arm's joint limits, watched: a joint at its stop is its own event, not a contact.

At a joint stop MuJoCo's limit constraint pushes back on the joint. The momentum observer
cannot tell that torque from a contact's, so a target the arm cannot reach shows up as an
"external force" near the stop. :class:`JointLimitWatch` names the joint instead.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import mujoco
import numpy as np

from sctc.robot import ARM_JOINTS

MARGIN = math.radians(1.0)  # [rad] this close to a stop counts as at it
RELEASE = math.radians(2.0)  # [rad] and this far from it as away again


class AtLimit(NamedTuple):
    joint: str
    side: str  # "lower" or "upper"
    limit: float  # [rad]

    def describe(self) -> str:
        return f"{self.joint} at its {self.side} limit ({math.degrees(self.limit):.0f} deg)"


class JointLimitWatch:
    """Which of the arm's limited joints sit at a stop (with hysteresis between checks)."""

    def __init__(self, model: mujoco.MjModel, joints: tuple[str, ...] = ARM_JOINTS) -> None:
        rows = []
        for name in joints:
            j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
            if j < 0 or not model.jnt_limited[j]:
                continue
            lo, hi = model.jnt_range[j]
            rows.append((name, int(model.jnt_qposadr[j]), float(lo), float(hi)))
        self._names = [r[0] for r in rows]
        self._adr = np.array([r[1] for r in rows], dtype=int)
        self._lo = np.array([r[2] for r in rows])
        self._hi = np.array([r[3] for r in rows])
        self._at: dict[str, AtLimit] = {}
        self._last: tuple[int, ...] | None = None  # the codes of the last update

    def at_limit(self, qpos: np.ndarray, margin: float = MARGIN) -> list[AtLimit]:
        """The joints within ``margin`` [rad] of a stop now (no hysteresis)."""
        q = qpos[self._adr]
        out = []
        for i in np.flatnonzero((q <= self._lo + margin) | (q >= self._hi - margin)):
            low = q[i] <= self._lo[i] + margin
            lim = self._lo[i] if low else self._hi[i]
            out.append(AtLimit(self._names[i], "lower" if low else "upper", float(lim)))
        return out

    def bands(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """What :meth:`codes` tests: the watched joints' qpos addresses, the bounds [rad]
        of being at a stop (``lo + MARGIN``, ``hi - MARGIN``) and of being near one
        (``lo + RELEASE``, ``hi - RELEASE``)."""
        lo, hi = self._lo, self._hi
        return self._adr, lo + MARGIN, hi - MARGIN, lo + RELEASE, hi - RELEASE

    def codes(self, qpos: np.ndarray) -> tuple[int, ...]:
        """Per watched joint: 1 at its lower stop, 2 at its upper stop (within ``MARGIN``),
        4 near a stop (within ``RELEASE``), or'ed."""
        q = qpos[self._adr]
        lo, hi = self._lo, self._hi
        c = (q <= lo + MARGIN) * 1 + (q >= hi - MARGIN) * 2
        c += ((q <= lo + RELEASE) | (q >= hi - RELEASE)) * 4
        return tuple(c.tolist())

    def update(
        self, qpos: np.ndarray, codes: tuple[int, ...] | None = None
    ) -> tuple[list[AtLimit], list[AtLimit]]:
        """The joints that reached a stop and those that left one since the last call;
        ``codes``: :meth:`codes` of ``qpos``, where the caller has them already."""
        if codes is None:
            if not self._at:  # the common case: nowhere near a stop, nor at one before
                q = qpos[self._adr]
                if bool(((q > self._lo + RELEASE) & (q < self._hi - RELEASE)).all()):
                    self._last = None
                    return [], []
            codes = self.codes(qpos)
        if codes == self._last:  # as at the last call, which left ``_at`` consistent
            return [], []
        self._last = codes
        now, held = {}, set()
        for i, c in enumerate(codes):
            if not c:
                continue
            name = self._names[i]
            if c & 4:
                held.add(name)
            if c & 3:  # at a stop: the lower one where both are within reach
                side, lim = ("lower", self._lo[i]) if c & 1 else ("upper", self._hi[i])
                now[name] = AtLimit(name, side, float(lim))
        reached = [a for j, a in now.items() if j not in self._at]
        left = [a for j, a in self._at.items() if j not in held]
        for a in reached:
            self._at[a.joint] = a
        for a in left:
            del self._at[a.joint]
        return reached, left

    @property
    def current(self) -> list[AtLimit]:
        return list(self._at.values())


SINGULAR = 0.02  # [m/rad] the arm's smallest singular value under this: near a singularity
SINGULAR_LEFT = 0.03  # and over this: away again


class SingularityWatch:
    """How near the arm is to a singularity: the smallest singular value of its 6 x 7
    Jacobian at the TCP (the rotation rows scaled by ``lever`` [m], so that both halves are
    in metres per radian of joint motion). Near one, a target the arm cannot move towards
    shows up, like a joint stop, as an "external force"; this names it."""

    def __init__(
        self, model: mujoco.MjModel, site: int, dofs: np.ndarray, lever: float = 0.1
    ) -> None:
        self.model, self.site, self.dofs, self.lever = model, int(site), np.asarray(dofs), lever
        self._jp = np.zeros((3, model.nv))
        self._jr = np.zeros((3, model.nv))
        self.near = False

    def sigma_min(self, data: mujoco.MjData) -> float:
        """The smallest singular value [m/rad] now."""
        mujoco.mj_jacSite(self.model, data, self._jp, self._jr, self.site)
        J = np.vstack([self._jp[:, self.dofs], self.lever * self._jr[:, self.dofs]])
        return float(np.linalg.svd(J, compute_uv=False)[-1])

    def update(self, data: mujoco.MjData) -> tuple[bool, float] | None:
        """``(entered, sigma)`` when the arm came near a singularity or left it since the
        last call, else None."""
        s = self.sigma_min(data)
        if not self.near and s < SINGULAR:
            self.near = True
            return True, s
        if self.near and s > SINGULAR_LEFT:
            self.near = False
            return False, s
        return None
