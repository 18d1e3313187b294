"""Grasp state from what the hand senses, not from the simulator's contact list.

A finger that closes on something stops short of where its joint impedance pulls it: its
flexion (proximal plus middle joint) falls behind its target, and the joint torque
``k (q_t - q)`` holds it there. The hand knows both, its joint positions from its encoders
and its targets from its own controller, so a grasp is sensed as fingers *blocked*: flexion
wanted beyond ``min_flex`` [rad], measured at least ``min_deficit`` [rad] short of it, the
finger still, for ``settle_s`` [s]. The hand holds something when at least three fingers
besides the thumb are blocked, or the thumb and two others. What it holds is the object the hand was
commanded to grasp (the phase's ``hand ... grasp ROLE``, or the object of an in-hand start).
"""

from __future__ import annotations

from typing import cast

import numpy as np

from sctc.robot import FINGERS, HAND_ACTUATED

_PROX = np.array([HAND_ACTUATED.index(f"{f}_prox") for f in FINGERS])
_MID = np.array([HAND_ACTUATED.index(f"{f}_mid") for f in FINGERS])
_PAIRS = tuple(zip(_PROX.tolist(), _MID.tolist()))


class GraspSense:
    """``update(t, q, targets, grasp_role)`` each perception tick; ``grasped(roles)``."""

    def __init__(
        self,
        min_flex: float = 0.5,
        min_deficit: float = 0.12,
        settle_s: float = 0.1,
        max_speed: float = 0.3,
        held: str | None = None,
    ) -> None:
        self.min_flex, self.min_deficit, self.settle_s = min_flex, min_deficit, settle_s
        self.max_speed = max_speed  # [rad/s] a blocked finger's flexion speed at most
        self.role = held  # what the hand was told to hold
        self._since: float | None = None
        self.holding = held is not None

    def blocked(self, q: np.ndarray, targets: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Per finger (``FINGERS`` order): wanted closed, and held back by something (still:
        a finger still moving lags its target without touching anything)."""
        return np.array(self._blocked(np.asarray(q, float), np.asarray(targets, float), qd))

    def _blocked(self, q: np.ndarray, targets: np.ndarray, qd) -> list[bool]:
        """:meth:`blocked` on Python floats (five fingers: numpy's fixed costs dominate)."""
        ql, tl, vl = q.tolist(), targets.tolist(), np.asarray(qd, float).tolist()
        lo, short, vmax = self.min_flex, self.min_deficit, self.max_speed
        out = []
        for p, m in _PAIRS:
            want = tl[p] + tl[m]
            out.append(want > lo and want - (ql[p] + ql[m]) > short and abs(vl[p] + vl[m]) < vmax)
        return out

    def update(
        self,
        t: float,
        q: np.ndarray,
        qd: np.ndarray,
        targets: np.ndarray,
        grasp_role: str | None,
        closing: bool,
    ) -> None:
        """``q``, ``targets``: the actuated hand joints [rad] (``HAND_ACTUATED`` order);
        ``grasp_role``: the role the hand command grasps (None: none named); ``closing``:
        the command closes the fingers at all."""
        if grasp_role is not None:
            self.role = grasp_role
        elif not closing:
            self.role = None
        b = self._blocked(np.asarray(q, float), np.asarray(targets, float), qd)
        others = sum(b[1:])
        now = (b[0] and others >= 2) or others >= 3
        if not now:
            self._since = None
            self.holding = False
        elif self._since is None:
            self._since = t
        # ``_since`` is set whenever ``now``
        self.holding = now and (t - cast(float, self._since) >= self.settle_s or self.holding)

    def grasped(self, roles) -> dict[str, bool]:
        return {r: bool(self.holding and r == self.role) for r in roles}
