"""Input-device profiles of the simulated users: what the interface does to an intended command.

Channel values are dimensionless in [-1, 1] (full deflection); times are in seconds.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Profile:
    """How an interface turns the user's intended 3-D command into channel values.

    The pipeline, in order (see :class:`sctc.users.interface.InputModel`):

    * ``delay_s`` [s]: reaction time; the device emits what the user decided this long ago.
    * ``gain``: throughput, the largest command the user sustains (1 = full deflection).
    * ``crosstalk``: off-diagonal channel coupling; each off-diagonal entry of the mixing
      matrix is drawn once per user uniformly in [-crosstalk, crosstalk].
    * ``noise_std``: stationary standard deviation of coloured (Ornstein-Uhlenbeck) noise
      added to each channel, with correlation time ``noise_tau_s`` [s].
    * ``lowpass_hz`` [Hz]: first-order low-pass of the signal (``0``: none).
    * ``dropout_rate_hz`` [1/s] and ``dropout_s`` [s]: the signal is lost (all channels and the
      trigger read 0) at this mean rate, for exponentially distributed durations of this mean.
    * ``deadzone``: deflections below it read 0; above it the output is rescaled to stay
      continuous.
    * ``saturation``: the largest absolute value the device outputs.
    * ``min_push``: the smallest deflection the user applies when wanting motion at all (users
      learn to push through the deadzone).
    * ``trigger_delay_s`` [s], ``trigger_hold_s`` [s], ``trigger_miss``: extra time to decide
      on a press, how long a press is held, and the probability a press is not registered.
    * ``update_hz`` [Hz]: the device's report rate; the output is held between reports.
    * ``gain_pos`` [1/s], ``gain_rot`` [1/s]: how strongly the user reacts to a position or
      angle error (desired velocity = gain x error, before saturation).
    """

    name: str
    delay_s: float
    gain: float
    crosstalk: float
    noise_std: float
    noise_tau_s: float
    lowpass_hz: float
    dropout_rate_hz: float
    dropout_s: float
    deadzone: float
    saturation: float
    min_push: float
    trigger_delay_s: float
    trigger_hold_s: float
    trigger_miss: float
    update_hz: float
    gain_pos: float = 3.0
    gain_rot: float = 2.0

    def __post_init__(self) -> None:
        for k in ("delay_s", "crosstalk", "noise_std", "lowpass_hz", "dropout_rate_hz"):
            if getattr(self, k) < 0:
                raise ValueError(f"profile {self.name!r}: {k} must be >= 0")
        if not 0 < self.gain <= 1 or not 0 < self.saturation <= 1:
            raise ValueError(f"profile {self.name!r}: gain and saturation must be in (0, 1]")
        if not 0 <= self.deadzone < 1 or not 0 <= self.trigger_miss < 1:
            raise ValueError(f"profile {self.name!r}: deadzone and trigger_miss must be in [0, 1)")
        if self.noise_tau_s <= 0 or self.update_hz <= 0 or self.dropout_s <= 0:
            raise ValueError(f"profile {self.name!r}: noise_tau_s, update_hz, dropout_s > 0")


SPACEMOUSE = Profile(
    name="spacemouse",
    delay_s=0.2,
    gain=1.0,
    crosstalk=0.03,
    noise_std=0.02,
    noise_tau_s=0.05,
    lowpass_hz=0.0,
    dropout_rate_hz=0.0,
    dropout_s=0.1,
    deadzone=0.05,
    saturation=1.0,
    min_push=0.12,
    trigger_delay_s=0.1,
    trigger_hold_s=0.2,
    trigger_miss=0.0,
    update_hz=100.0,
)

SEMG = Profile(
    name="semg",
    delay_s=0.3,
    gain=0.6,
    crosstalk=0.2,
    noise_std=0.15,
    noise_tau_s=0.1,
    lowpass_hz=2.0,
    dropout_rate_hz=0.1,
    dropout_s=0.4,
    deadzone=0.1,
    saturation=1.0,
    min_push=0.3,
    trigger_delay_s=0.4,
    trigger_hold_s=0.4,
    trigger_miss=0.15,
    update_hz=50.0,
    gain_pos=2.0,
    gain_rot=1.5,
)

PROFILES: dict[str, Profile] = {p.name: p for p in (SPACEMOUSE, SEMG)}


def get_profile(name: str) -> Profile:
    """The profile called ``name``; raises ``KeyError`` listing the known ones."""
    try:
        return PROFILES[name]
    except KeyError:
        raise KeyError(f"unknown user profile {name!r}: use one of {sorted(PROFILES)}") from None
