"""Simulated users: an intent (what the user wants), turned into channels through the phase's
mapping (shared control) or through the current manual mode, then through the device model."""

from __future__ import annotations

import numpy as np

from sctc.users.experience import REGULAR, Experience
from sctc.users.geometry import channels_for, ee_twist
from sctc.users.intents import Intent, TaskIntent
from sctc.users.interface import InputModel
from sctc.users.profiles import Profile
from sctc.users.tasks import make_intent

MODES = ("translation", "rotation", "fingers")  # manual control, in switch order


def _command(channels, trigger: bool, switch_mode: bool = False):
    from sctc.episode.observation import Command

    return Command(tuple(float(c) for c in channels), bool(trigger), bool(switch_mode))


class _Trigger:
    """Press logic: wait ``delay`` [s] after the goal is seen, hold ``hold`` [s], then wait
    ``retry`` [s] before pressing again if the goal is still wanted."""

    def __init__(self, delay: float, hold: float, miss: float, rng, retry: float = 1.5):
        self.delay, self.hold, self.miss, self.rng, self.retry = delay, hold, miss, rng, retry
        self.seen: float | None = None
        self.until = -np.inf
        self.next_ok = -np.inf
        self.registered = True

    def __call__(self, t: float, want: bool) -> bool:
        if t < self.until:
            return self.registered
        if not want:
            self.seen = None
            return False
        if self.seen is None:
            self.seen = t
        if t - self.seen >= self.delay and t >= self.next_ok:
            self.until = t + self.hold
            self.next_ok = self.until + self.retry
            self.registered = bool(self.rng.random() >= self.miss)
            return self.registered
        return False


class _Manual:
    """Mode choice under manual control: stay in a mode while it helps, switch with
    hysteresis (a switch costs dead time). Tolerances in [m] and [rad]."""

    def __init__(self, pos_ok=0.012, pos_bad=0.06, rot_ok=0.06, rot_bad=0.15, grip_s=2.0):
        self.pos_ok, self.pos_bad, self.rot_ok, self.rot_bad = pos_ok, pos_bad, rot_ok, rot_bad
        self.grip_s = grip_s
        self.reset()

    def reset(self) -> None:
        self.mode = 0
        self.t_switch = -np.inf
        self.t_grip: float | None = None

    def observe_mode(self, obs) -> None:
        mode = obs.phase.removeprefix("manual:")
        if mode in MODES:
            self.mode = MODES.index(mode)

    def wanted(self, it: Intent) -> int:
        """Index in ``MODES`` of the mode the user wants for intent ``it``."""
        if it.grip is not None:
            return 2
        if MODES[self.mode] == "rotation":
            return 0 if it.rot_err < self.rot_ok or it.pos_err > self.pos_bad else 1
        return 1 if it.pos_err < self.pos_ok and it.rot_err > self.rot_bad else 0


class SimulatedUser:
    """A user with a device ``profile`` wanting ``task``'s goal; implements the episode loop's
    ``User`` protocol (``reset(seed, task, control)``, ``act(obs) -> Command``).

    Shared control: the wanted motion of the watched point (the thermos tip, the hand) becomes
    an end-effector twist, and the channels are its least-squares image through
    ``obs.mapping``. Manual control: the user picks the mode it needs (translation in the
    wheelchair frame, rotation about the end-effector, fingers), pays the switch dead time,
    and drives the same wanted motion through the mode's mapping.
    """

    def __init__(self, profile: Profile, seed: int = 0, n_channels: int = 3,
                 generic: bool = False, experience: Experience = REGULAR) -> None:  # fmt: skip
        self.profile = profile
        self.experience = experience
        self.generic = generic  # the generic user (sctc.users.goal) even for a known task
        self.n = n_channels
        self.seed = seed
        self.reset(seed, "pour_water", "shared")

    def reset(self, seed: int, task: str, control: str) -> None:
        if control not in ("shared", "manual"):
            raise ValueError(f"control must be 'shared' or 'manual', got {control!r}")
        self.seed, self.task, self.control = int(seed), task, control
        rng = np.random.default_rng([self.seed, 0x5C7C])
        self.device = InputModel(self.profile, self.n, rng)
        self.intent: TaskIntent = make_intent(
            task, getattr(self, "generic", False), control, self.experience, self.seed
        )
        p = self.profile
        self.trigger = _Trigger(p.trigger_delay_s, p.trigger_hold_s, p.trigger_miss, rng)
        self.manual = _Manual()
        self._switch_pending = False
        self.last_intent: Intent | None = None

    def _push(self, c: np.ndarray) -> np.ndarray:
        """Users push at least ``min_push`` when they want motion at all."""
        peak = float(np.max(np.abs(c), initial=0.0))
        if 1e-3 < peak < self.profile.min_push:
            c = c * (self.profile.min_push / peak)
        return c

    def _intended(self, obs, it: Intent) -> tuple[np.ndarray, bool, bool]:
        M = np.asarray(obs.mapping, dtype=float)
        t = float(obs.time)
        if self.control == "shared":
            H = np.asarray(obs.target_pose, dtype=float)
            tw = ee_twist(it.point, it.v, it.w, H[:3, 3])
            return self._push(channels_for(M, tw)), self.trigger(t, it.trigger), False
        m = self.manual
        m.observe_mode(obs)
        want = m.wanted(it)
        if want != m.mode:
            if t - m.t_switch > 2.0:  # one press, then wait for the switch to take effect
                m.t_switch = t
                m.mode = (m.mode + 1) % len(MODES)
                m.t_grip = None
                return np.zeros(self.n), False, True
            return np.zeros(self.n), False, False
        if MODES[m.mode] == "fingers":
            if m.t_grip is None:
                m.t_grip = t
            c = np.zeros(self.n)
            c[0] = 1.0 if it.grip == "close" else -1.0
            if t - m.t_grip > m.grip_s and it.grip is not None:
                self.intent.on_grip(it.grip)
                m.t_grip = None
            return c, False, False
        tw = np.concatenate([it.v, np.zeros(3)] if m.mode == 0 else [np.zeros(3), it.w])
        return self._push(channels_for(M, tw)), self.trigger(t, it.trigger), False

    def act(self, obs):
        """The command for observation ``obs`` (``sctc.episode.observation.Command``)."""
        k = self.experience.gain_scale
        it = self.intent(obs, k * self.profile.gain_pos, k * self.profile.gain_rot)
        self.last_intent = it
        c, trig, switch = self._intended(obs, it)
        out, trig_out = self.device(float(obs.time), c, trig)
        if switch:
            self._switch_pending = True
        sw, self._switch_pending = self._switch_pending and not self.device.dropped, False
        return _command(out, trig_out, sw)
