"""Simulated users: an intent (what the user wants), turned into channels through the phase's
mapping (shared control) or through the current manual mode, then through the device model."""

from __future__ import annotations

import numpy as np

from sctc.users.experience import REGULAR, Experience
from sctc.users.geometry import channels_for, ee_twist
from sctc.users.intents import Intent, TaskIntent
from sctc.users.interface import InputModel
from sctc.users.observation import MODES  # manual control, in switch order
from sctc.users.profiles import Profile
from sctc.users.tasks import make_intent


def _command(channels, trigger: bool, switch_mode: bool = False):
    from sctc.users.observation import Command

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
    """Mode choice under manual control: the fingers for a grip, the wheelchair for a drive,
    else translation or rotation, whichever the gap to the plan needs; a mode is kept while
    it still helps (above ``keep`` of the switch-in tolerances ``pos_in`` [m], ``rot_in``
    [rad]), since a switch costs dead time."""

    def __init__(self, pos_in: float = 0.012, rot_in: float = 0.06, keep: float = 0.6) -> None:
        self.pos_in, self.rot_in, self.keep = pos_in, rot_in, keep
        self.reset()

    def reset(self) -> None:
        self.mode = 0
        self.t_switch = -np.inf

    def observe_mode(self, obs) -> None:
        mode = obs.phase.removeprefix("manual:")
        if mode in MODES:
            self.mode = MODES.index(mode)

    def wanted(self, it: Intent) -> int:
        """Index in ``MODES`` of the mode the user wants for intent ``it``."""
        if it.grip is not None:
            return MODES.index("fingers")
        if it.drive is not None:
            return MODES.index("wheelchair")
        now = MODES[self.mode]
        if now == "translation" and it.pos_err > self.keep * self.pos_in:
            return self.mode
        if now == "rotation" and it.rot_err > self.keep * self.rot_in:
            return self.mode
        if it.pos_err > self.pos_in:
            return MODES.index("translation")
        if it.rot_err > self.rot_in:
            return MODES.index("rotation")
        return self.mode if now in ("translation", "rotation") else 0


class SimulatedUser:
    """A user with a device ``profile`` wanting ``task``'s goal; implements the episode loop's
    ``User`` protocol (``reset(seed, task, control)``, ``act(obs) -> Command``).

    Shared control: the wanted motion of the watched point (the thermos tip, the hand) becomes
    an end-effector twist, and the channels are its least-squares image through
    ``obs.mapping``. Manual control: the user picks the mode it needs (translation in the
    wheelchair frame, rotation about the end-effector, fingers), pays the switch dead time,
    and drives the same wanted motion through the mode's mapping.
    """

    def __init__(
        self,
        profile: Profile,
        seed: int = 0,
        n_channels: int = 3,
        generic: bool = False,
        experience: Experience = REGULAR,
    ) -> None:
        self.device_profile = profile  # the device as specified
        self.profile = experience.apply(profile)  # as this person uses it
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
        self.intent: TaskIntent = make_intent(control, self.experience, self.seed)
        p = self.profile
        self.trigger = _Trigger(p.trigger_delay_s, p.trigger_hold_s, p.trigger_miss, rng)
        it = self.intent  # the plan's own tolerances decide when a mode is needed
        self.manual = _Manual(getattr(it, "done_m", 0.012), getattr(it, "done_rad", 0.06))
        self._switch_pending = False
        self.last_intent: Intent | None = None

    def _push(self, c: np.ndarray) -> np.ndarray:
        """Users push at least ``min_push`` when they want motion at all."""
        peak = max(map(abs, c.tolist()), default=0.0)  # np.max(np.abs(c), initial=0.0)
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
                return np.zeros(self.n), False, True
            return np.zeros(self.n), False, False
        if MODES[m.mode] == "fingers":
            c = np.zeros(self.n)
            c[0] = 1.0 if it.grip == "close" else -1.0
            return c, False, False
        if MODES[m.mode] == "wheelchair":
            fwd, yaw = it.drive or (0.0, 0.0)
            H = np.asarray(obs.frames["wheelchair.origin"], dtype=float)
            tw = np.concatenate([H[:3, 0] * fwd, [0.0, 0.0, yaw]])
            return channels_for(M, tw, rot_weight=1.0), False, False
        tw = np.concatenate([it.v, np.zeros(3)] if m.mode == 0 else [np.zeros(3), it.w])
        return self._push(channels_for(M, tw)), False, False

    @property
    def gave_up(self) -> bool:
        """The user stopped trying (its patience in one phase ran out): the trial ends."""
        it = self.intent
        return bool(getattr(getattr(it, "goal", it), "gave_up", False))

    def act(self, obs):
        """The command for observation ``obs`` (``sctc.users.observation.Command``)."""
        k = self.experience.gain_scale
        it = self.intent(obs, k * self.profile.gain_pos, k * self.profile.gain_rot)
        self.last_intent = it
        c, trig, switch = self._intended(obs, it)
        out, trig_out = self.device(float(obs.time), c, trig)
        if switch:
            self._switch_pending = True
        sw, self._switch_pending = self._switch_pending and not self.device.dropped, False
        return _command(out, trig_out, sw)
