"""The drawer and door users: reach a handle's grasp frame, grasp it, pull or push."""

from __future__ import annotations

import numpy as np

from sctc.runtime.se3 import euler_pose
from sctc.users.geometry import frame, rotation_error, saturate
from sctc.users.intents import V_MAX, W_MAX, Intent, Z, hand, lag, point


class _Handle:
    """Shared part of the drawer and door users: reach the handle's grasp frame, press, then
    the task-specific motion. ``grasp_rpy`` [rad]: under manual control, the hand's orientation
    relative to the grasp frame (under shared control the template sets it and the user takes
    the hand's current orientation); ``tol`` [m]: close enough to grasp. The user first lines the
    hand up ``pregrasp`` [m] in front of the handle (within ``lateral_tol`` [m] of the approach
    line), then moves in along it."""

    inst = ""
    grasp_rpy = (0.0, 0.0, 0.0)

    def __init__(self, tol: float = 0.015, pregrasp: float = 0.15, lateral_tol: float = 0.03):
        self.tol, self.pregrasp, self.lateral_tol = tol, pregrasp, lateral_tol
        self.reset()

    def reset(self) -> None:
        self._start: dict[str, np.ndarray] = {}
        self._held = False  # manual control: the user believes the hand holds the handle
        self._released = False
        self._lined_up = False
        self._aligned = False

    def _reach(self, obs, gain_pos: float, gain_rot: float) -> Intent:
        T_g = frame(obs.frames, f"{self.inst}.grasp")
        H = hand(obs)
        R_goal = T_g[:3, :3] @ euler_pose((0, 0, 0), self.grasp_rpy)[:3, :3]
        if obs.control != "manual":  # the template holds the hand's orientation: use it
            R_goal = np.asarray(obs.target_pose, dtype=float)[:3, :3]
        z = R_goal[:, 2]  # approach along the palm's normal
        rel = H[:3, 3] - T_g[:3, 3]
        lateral = float(np.linalg.norm(rel - z * (rel @ z)))
        if lateral > self.lateral_tol or rel @ z > 0.01:  # off the line, or past the handle
            self._lined_up = False
        if not self._lined_up and lateral < 0.5 * self.lateral_tol:
            self._lined_up = True
        r = rotation_error(H[:3, :3], R_goal)
        rn = float(np.linalg.norm(r))
        self._aligned = rn < (0.35 if self._aligned else 0.12)  # hysteresis [rad]
        aligned = obs.control != "manual" or self._aligned
        if self._lined_up and aligned:
            goal = T_g[:3, 3]
        elif self._lined_up:  # manual control: stop and turn the hand before moving on
            goal = H[:3, 3]
        elif rel @ z > -0.7 * self.pregrasp:  # too close to line up: back off along the axis
            goal = H[:3, 3] - (self.pregrasp + rel @ z) * z
        else:
            goal = T_g[:3, 3] - self.pregrasp * z
        err = goal - H[:3, 3]
        err_g = T_g[:3, 3] - H[:3, 3]
        w = saturate(gain_rot * r, W_MAX) if obs.control == "manual" else Z
        near = float(np.linalg.norm(err_g)) < self.tol
        return Intent(
            H[:3, 3],
            saturate(gain_pos * err, V_MAX),
            w,
            trigger=near and aligned and obs.control != "manual",
            grip="close" if near and aligned and obs.control == "manual" else None,
            pos_err=float(np.linalg.norm(err)),  # to the current sub-goal
            rot_err=float(np.linalg.norm(r)),
        )

    def on_grip(self, action: str) -> None:
        """Manual control: the user finished closing (``"close"``) or opening the hand."""
        self._held = action == "close"
        self._released = action == "open"

    def _remember(self, obs, name: str) -> np.ndarray:
        if name not in self._start:
            self._start[name] = frame(obs.frames, name).copy()
        return self._start[name]


class OpenDrawer(_Handle):
    """Reach the drawer's handle, press to grasp, pull it out ``open_m`` [m] at ``speed``
    [m/s], press to release. While the hand trails its target by more than ``max_lag`` [m]
    along the pull (the drawer resists) the
    user waits."""

    inst = "drawer"
    grasp_rpy = (0.0, 0.0, 0.0)  # the hook grasp of tests/sim/test_drawer.py

    def __init__(self, tol=0.015, open_m=0.24, speed=0.05, max_lag=0.03):
        super().__init__(tol)
        self.open_m, self.speed, self.max_lag = open_m, speed, max_lag

    def __call__(self, obs, gain_pos: float, gain_rot: float) -> Intent:
        F = obs.frames
        start = self._remember(obs, "drawer.grasp")
        out_dir = frame(F, "drawer.origin")[:3, 0].copy()
        out_dir[2] = 0.0
        out_dir /= np.linalg.norm(out_dir)
        opened = float((point(F, "drawer.grasp") - start[:3, 3]) @ out_dir)
        H = hand(obs)
        phase = obs.phase
        if obs.control == "manual":
            phase = "release" if self._released else "pull" if self._held else "approach"
        if phase == "approach":
            return self._reach(obs, gain_pos, gain_rot)
        if phase == "pull":
            done = opened >= self.open_m
            # the hand lags: the drawer resists, so the user waits for it to follow
            v = Z if done or lag(obs, out_dir) > self.max_lag else out_dir * self.speed
            return Intent(
                H[:3, 3],
                v,
                Z,
                trigger=done and obs.control != "manual",
                grip="open" if done and obs.control == "manual" else None,
                pos_err=max(0.0, self.open_m - opened),
            )
        return Intent(H[:3, 3], Z, Z)


class OpenDoor(_Handle):
    """Reach the door handle, press to grasp, push the door open (the hand moving the way the
    leaf swings, along its normal; phases ``push`` and ``press``) until the skill drives, then
    drive forward through the doorway, pushing at ``speed`` and driving at ``drive_speed``
    [m/s]; waits while the hand trails its target by more than ``max_lag`` [m]."""

    inst = "door"
    grasp_rpy = (0.0, 0.0, 0.0)

    def __init__(self, tol=0.015, speed=0.08, drive_speed=0.12, max_lag=0.03):
        super().__init__(tol)
        self.speed, self.drive_speed, self.max_lag = speed, drive_speed, max_lag

    def __call__(self, obs, gain_pos: float, gain_rot: float) -> Intent:
        F = obs.frames
        H = hand(obs)
        phase = obs.phase if obs.control != "manual" else ("push" if self._held else "approach")
        if phase == "approach":
            return self._reach(obs, gain_pos, gain_rot)
        if phase in ("push", "press") or (phase != "drive" and obs.control == "manual"):
            # push the door open: the hand moves the way the leaf swings (its normal)
            out = frame(F, "door.origin")[:3, 0].copy()
            out[2] = 0.0
            out /= np.linalg.norm(out)
            v = Z if lag(obs, out) > self.max_lag else out * self.speed
            return Intent(H[:3, 3], v, Z, pos_err=1.0)
        if phase == "drive":  # drive forward through the doorway
            fwd = frame(F, "wheelchair.origin")[:3, 0]
            v = Z if lag(obs, fwd) > self.max_lag else fwd * self.drive_speed
            return Intent(H[:3, 3], v, Z, pos_err=1.0)
        return Intent(H[:3, 3], Z, Z)
