"""Experience levels of the simulated users: how well a person sees, aims and persists.

The device profile (``sctc.users.profiles``) says what the interface does to a command; the
experience says what the person behind it does. A novice misjudges where things are by more,
pushes more gently, waits longer before reacting to a stalled hand and gives up later; an
expert is the other way round. ``regular`` is the default of ``--user semg``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Experience:
    """``view_error_m`` [m] and ``view_error_rad`` [rad]: the standard deviation of how far off
    the user sees each object (one error per object and episode, about its origin);
    ``gain_scale``: multiplies the profile's reaction gains; ``stall_s`` [s]: how long a
    stalled hand is watched before backing off; ``patience_s`` [s]: time in one phase before
    giving up; ``reaction_scale``: multiplies the profile's reaction time and trigger delay;
    ``noise_scale``: multiplies the profile's input noise (steadier hands, or a better
    trained sEMG decoder); ``switch_slack``: under manual control, multiplies how far the
    hand may fall behind the plan before the user switches modes (an expert lets one mode
    run longer and switches less, a novice corrects every small error at once)."""

    name: str
    view_error_m: float
    view_error_rad: float
    gain_scale: float
    stall_s: float
    patience_s: float
    reaction_scale: float = 1.0
    noise_scale: float = 1.0
    switch_slack: float = 1.0

    def __post_init__(self) -> None:
        if min(self.view_error_m, self.view_error_rad) < 0 or self.gain_scale <= 0:
            raise ValueError(f"experience {self.name!r}: errors >= 0 and gain_scale > 0")
        if self.stall_s <= 0 or self.patience_s <= 0:
            raise ValueError(f"experience {self.name!r}: stall_s and patience_s > 0")
        if min(self.reaction_scale, self.noise_scale, self.switch_slack) <= 0:
            raise ValueError(f"experience {self.name!r}: the scales must be > 0")

    def apply(self, profile):
        """``profile`` as this person uses the device: its reaction times and noise scaled."""
        import dataclasses

        return dataclasses.replace(
            profile,
            delay_s=profile.delay_s * self.reaction_scale,
            trigger_delay_s=profile.trigger_delay_s * self.reaction_scale,
            noise_std=profile.noise_std * self.noise_scale,
        )


# An orientation error about an object's origin moves its far frames by the lever: 1 deg
# about a door's floor-level hinge is 2 cm at its handle. A person misjudges where a thing
# is more than how it is turned, so the regular user's error is a shift alone.
# Where the numbers come from (docs/users.md has the table): they are assumptions, set so
# that the levels span the paper's users (Sec. V: user A knew the system; B and C had used it
# briefly). The paper's expert needed 0.81x the users' mean time with shared control and
# 0.71x with manual control (Table I); `sctc study --profiles semg@novice,semg,semg@expert`
# measures what these levels give. Reaction times: a simple visual reaction takes about
# 0.2-0.25 s, a choice under uncertainty half as long again (Hick's law), hence 1.5x for a
# novice and 0.8x for an expert who anticipates.
NOVICE = Experience(
    "novice",
    0.015,
    math.radians(1.0),
    0.7,
    3.0,
    90.0,
    reaction_scale=1.5,
    noise_scale=1.3,
    switch_slack=0.7,
)
REGULAR = Experience("regular", 0.005, 0.0, 1.0, 2.0, 60.0)
EXPERT = Experience(
    "expert", 0.002, 0.0, 1.2, 1.5, 45.0, reaction_scale=0.8, noise_scale=0.8, switch_slack=1.4
)
EXPERIENCES: dict[str, Experience] = {e.name: e for e in (NOVICE, REGULAR, EXPERT)}


def get_experience(name: str) -> Experience:
    """The experience level called ``name``; raises ``KeyError`` listing the known ones."""
    try:
        return EXPERIENCES[name]
    except KeyError:
        raise KeyError(
            f"unknown experience {name!r}: use one of {', '.join(EXPERIENCES)}"
        ) from None
