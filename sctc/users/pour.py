"""The pour-water user: carry the thermos over the mug, tilt it about its tip, watch the liquid."""

from __future__ import annotations

import numpy as np

from sctc.users.geometry import frame, instance_with, saturate
from sctc.users.intents import V_MAX, W_MAX, Intent, Z, liquid, point


class PourWater:
    """Carry the thermos over the mug; there tilt it about its tip, hold the tilt while liquid
    visibly flows (into the mug or beside it), tilt further when it stops; press the trigger
    when the mug looks full, the thermos looks empty, or trying to tilt has moved neither the
    liquid nor the thermos for a while (the template allows no more).

    ``clearance`` [m]: the aimed point (halfway between the tip and the opening's centre) is
    held above the target's opening at the object's visible height times the squared cosine
    of its tilt plus this; ``xy_tol`` [m]: close enough to pour; ``tilt_rate`` [rad/s], 40 % of
    it beyond ``slow_from`` [rad], up to 3 times that while the tilt makes no progress;
    ``tilted_speed``: share of the top speed once tilted over 0.3 rad; ``max_tilt`` [rad]: the
    most the user tilts; ``fill`` [fraction of the liquid]; ``flow_s`` [s]: liquid moved this
    recently means it flows; ``stall_s`` [s]: trying to tilt this long without progress ends
    the pour; ``give_up_s`` [s]: the pour ends after this long.
    """

    def __init__(
        self, clearance=0.03, xy_tol=0.025, tilt_rate=0.35, slow_from=0.9, max_tilt=2.3,
        fill=0.9, flow_s=1.0, stall_s=4.0, give_up_s=60.0, tilted_speed=0.3,
    ):  # fmt: skip
        self.slow_from, self.tilted_speed = slow_from, tilted_speed
        self.clearance, self.xy_tol, self.tilt_rate, self.max_tilt = (
            clearance, xy_tol, tilt_rate, max_tilt)  # fmt: skip
        self.fill, self.flow_s, self.stall_s, self.give_up_s = fill, flow_s, stall_s, give_up_s
        self.reset()

    def reset(self) -> None:
        self._pouring = False  # manual control: the stage the user is in
        self._height: float | None = None
        self._best = 0.0  # most liquid seen in the target
        self._t_best = -np.inf  # when it last grew [s]
        self._tilt_best = 0.0  # largest tilt seen [rad]
        self._t_obs = 0.0
        self._trying = 0.0  # [s] spent trying to tilt without any progress
        self._spilled = 0.0  # most liquid seen spilled
        self._t_spill = -np.inf
        self._wants_tilt = False
        self._t_pour: float | None = None
        self._done_flag = False

    def _watch(self, obs, tilt: float) -> tuple[bool, bool]:
        """(flowing, done) from the visible liquid and the thermos's tilt. The stall clock runs
        only while the user tries to tilt and the current mapping can rotate."""
        t = float(obs.time)
        if self._t_pour is None:
            self._t_pour = self._t_best = self._t_obs = t
        dt, self._t_obs = t - self._t_obs, t
        inside = liquid(obs, "in_target_fraction", "in_target", "target") or 0.0
        left = liquid(obs, "in_source_fraction", "in_source", "source")
        progress = False
        if inside > self._best + 0.01:
            self._best, self._t_best, progress = inside, t, True
        spilled = liquid(obs, "spilled_fraction", "spilled") or 0.0
        if spilled > self._spilled + 0.01:  # liquid misses the target: stop tilting, correct
            self._spilled, self._t_spill = spilled, t
        if tilt > self._tilt_best + 0.02:
            self._tilt_best, progress = tilt, True
        flowing = (t - self._t_best < self.flow_s and self._best > 0) or (
            t - self._t_spill < self.flow_s
        )
        can_rotate = bool(np.abs(np.asarray(obs.mapping, dtype=float)[3:]).sum() > 1e-9)
        if progress:
            self._trying = 0.0
        elif self._wants_tilt and can_rotate:
            self._trying += dt
        empty = left is not None and left < 0.03 and inside > 0
        self._done_flag |= (
            inside >= self.fill
            or empty
            or self._trying > self.stall_s
            or t - self._t_pour > self.give_up_s
        )
        return flowing, self._done_flag

    def __call__(self, obs, gain_pos: float, gain_rot: float) -> Intent:
        F = obs.frames
        src = instance_with(F, "tip")
        dst = instance_with(F, "opening", exclude=(src,))
        T_tip = frame(F, f"{src}.tip")
        z = T_tip[:3, 2]
        # liquid leaves over the whole rim on the tip's side: aim between tip and opening
        tip = 0.5 * (T_tip[:3, 3] + point(F, f"{src}.opening"))
        if self._height is None:  # the held object's height, seen once upright
            self._height = float((tip - point(F, f"{src}.origin")) @ z)
        # as it tilts, the bottom rises: bring the tip down to just above the rim
        # (cos^2: once well tilted the bottom is no longer over the target)
        hover = self.clearance + self._height * max(0.0, float(z[2])) ** 2
        goal = point(F, f"{dst}.opening") + np.array([0.0, 0.0, hover])
        err = goal - tip
        exy = float(np.hypot(err[0], err[1]))
        tilt = float(np.arccos(np.clip(z[2], -1.0, 1.0)))
        # a tilted, open thermos is carried gently (``tilted_speed`` of the top speed)
        v = saturate(gain_pos * err, V_MAX * (1.0 if tilt < 0.3 else self.tilted_speed))
        if obs.control == "manual":
            stage = "pour" if self._pouring or exy < self.xy_tol else "carry"
            self._pouring = stage == "pour" and exy < 2.5 * self.xy_tol
        else:
            stage = obs.phase
        if stage == "pour":
            d = T_tip[:3, 3] - point(F, f"{src}.opening")
            d = d - z * (d @ z)
            axis = np.cross(z, d)
            n = float(np.linalg.norm(axis))
            flowing, done = self._watch(obs, tilt)
            if done and obs.control == "manual":  # no click to give: just stop
                return Intent(tip, Z, Z)
            more = not (done or flowing or n < 1e-9 or tilt >= self.max_tilt)
            self._wants_tilt = more
            rate = self.tilt_rate * (1.0 if tilt < self.slow_from else 0.4)  # gently near it
            rate *= 1.0 + 2.0 * min(1.0, self._trying / self.stall_s)  # nothing moves: push harder
            w = axis / n * rate if more else Z
            rot_err = max(0.0, self.max_tilt - tilt) if more else 0.0
            return Intent(tip, v, w, trigger=done, pos_err=float(np.linalg.norm(err)),
                          rot_err=rot_err)  # fmt: skip
        if stage == "lift":
            return Intent(tip, Z, Z)
        # carry / tilt: move the tip; keep the thermos upright (manual control must do it)
        upright = np.cross(z, np.array([0.0, 0.0, 1.0]))
        w = saturate(gain_rot * upright, W_MAX) if obs.control == "manual" else Z
        return Intent(tip, v, w, pos_err=float(np.linalg.norm(err)), rot_err=tilt)
