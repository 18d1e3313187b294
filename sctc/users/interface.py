"""The interface model: a profile applied to the user's intended channels, reproducibly."""

from __future__ import annotations

import collections
import math

import numpy as np

from sctc.users.profiles import Profile


class InputModel:
    """Stateful device model for ``n`` channels plus a trigger; call :meth:`__call__` with
    strictly increasing times [s]. All randomness comes from ``rng`` (seeded by the caller)."""

    def __init__(self, profile: Profile, n: int, rng: np.random.Generator) -> None:
        self.p = profile
        self.n = n
        self.rng = rng
        k = profile.crosstalk
        self.mix = np.eye(n) + (rng.uniform(-k, k, (n, n)) * (1 - np.eye(n)) if k else 0.0)
        self._queue: collections.deque[tuple[float, np.ndarray, bool]] = collections.deque()
        self._decided = (np.zeros(n), False)
        self._noise = np.zeros(n)
        self._lp = np.zeros(n)
        self._t_last: float | None = None
        self._t_report = -math.inf
        self._drop_until = -math.inf
        self._out = (np.zeros(n), False)

    @property
    def dropped(self) -> bool:
        """True while the signal is lost."""
        return self._t_last is not None and self._t_last < self._drop_until

    def __call__(self, t: float, intended: np.ndarray, trigger: bool) -> tuple[np.ndarray, bool]:
        """Device output at time ``t`` [s] for what the user intends now: (channels, trigger)."""
        p = self.p
        self._queue.append((t, np.asarray(intended, dtype=float), bool(trigger)))
        while self._queue and self._queue[0][0] <= t - p.delay_s + 1e-12:
            _, c, trig = self._queue.popleft()
            self._decided = (c, trig)
        if t < self._t_report + 1.0 / p.update_hz - 1e-12:
            return self._out
        dt = 1.0 / p.update_hz if self._t_last is None else t - self._t_last
        self._t_last = t
        self._t_report = t
        c, trig = self._decided
        # np.maximum and np.minimum: np.clip's values, without its ~4 us of wrapper
        x = self.mix @ (p.gain * np.minimum(np.maximum(c, -1.0), 1.0))
        if p.noise_std:
            a = math.exp(-dt / p.noise_tau_s)
            self._noise = a * self._noise + p.noise_std * math.sqrt(1 - a * a) * (
                self.rng.standard_normal(self.n)
            )
            x = x + self._noise
        if p.lowpass_hz:
            alpha = 1.0 - math.exp(-2 * math.pi * p.lowpass_hz * dt)
            self._lp = self._lp + alpha * (x - self._lp)
            x = self._lp
        if p.dropout_rate_hz and t >= self._drop_until:
            if self.rng.random() < 1.0 - math.exp(-p.dropout_rate_hz * dt):
                self._drop_until = t + self.rng.exponential(p.dropout_s)
        if t < self._drop_until:
            self._out = (np.zeros(self.n), False)
            return self._out
        dz = p.deadzone
        mag = np.abs(x)
        x = np.where(mag < dz, 0.0, np.sign(x) * (mag - dz) / (1.0 - dz))
        x = np.minimum(np.maximum(x, -p.saturation), p.saturation)
        self._out = (x, trig)
        return self._out
