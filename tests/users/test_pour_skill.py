"""The bundled pour water skill's pour phase: Listing 2's 0.4 rad limit, in its frame of interest
(runtime only, no physics)."""

from __future__ import annotations

import math

import numpy as np
from harness import PourLoop

from sctc.users import make_user
from sctc.users.observation import Command

POUR_POSTURE = math.radians(70.0)  # [rad] pour_ref: tip_goal tipped towards the mug
LIMIT = 0.4  # [rad] Listing 2, past the pouring posture


def _in_pour() -> PourLoop:
    loop, user = PourLoop(), make_user("spacemouse", 0)
    user.reset(0, "pour_water", "shared")
    for _ in range(4000):
        obs = loop.observe()
        if obs.phase == "pour":
            return loop
        loop.step(user.act(obs))
    raise AssertionError(f"never reached pour (in {obs.phase})")


def _tilt(loop: PourLoop) -> float:
    """The thermos's tilt from upright [rad]."""
    z = loop.observe().frames["thermos.tip"][:3, 2]
    return math.acos(float(np.clip(z[2], -1.0, 1.0)))


def test_pour_tilts_to_0p4_rad_past_the_pouring_posture_and_no_further():
    loop = _in_pour()
    assert _tilt(loop) < 0.35  # arrives from tilt with at most 0.3 rad
    tilts = []
    for _ in range(600):  # 6 s of full input towards the mug
        loop.step(Command((1.0, 0.0, 0.0)))
        tilts.append(_tilt(loop))
    # 1.62 rad from upright, never beyond (the 3 deg of roll the phase allows add < 2 mrad)
    assert max(tilts) <= POUR_POSTURE + LIMIT + 3e-3
    assert tilts[-1] > POUR_POSTURE + LIMIT - 0.01  # and the user gets there
    # with the spout over the mug the frames stay defined: no jump from one cycle to the next
    # (facing the mug from the spout itself, the tilt jumped by up to 0.1 rad here)
    assert np.abs(np.diff(tilts)).max() < 0.01
    assert loop.rt.phase == "pour"
    back = []
    for _ in range(300):  # back to upright and beyond: the limit is one-sided (-inf)
        loop.step(Command((-1.0, 0.0, 0.0)))
        back.append(_tilt(loop))
    assert min(back) < 0.05
