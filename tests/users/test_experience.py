"""Experience levels: how far off a simulated user sees the objects, how it reacts."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from sctc.users import make_user
from sctc.users.experience import EXPERIENCES, NOVICE, REGULAR
from sctc.users.goal import View, ViewError


def _obs():
    H = np.eye(4)
    H[:3, 3] = (1.0, 0.2, 0.9)
    return SimpleNamespace(frames={"door.origin": H, "ee.tcp": np.eye(4)}, roles={"d": "door"})


def test_each_user_sees_each_object_off_by_its_own_fixed_error():
    e = ViewError(NOVICE.view_error_m, NOVICE.view_error_rad, seed=3)
    a = View(_obs(), e).origin("d")
    b = View(_obs(), e).origin("d")
    assert np.array_equal(a, b)  # fixed for the episode: a person's misjudgement, not jitter
    off = np.linalg.norm(a[:3, 3] - _obs().frames["door.origin"][:3, 3])
    assert 0.0 < off < 6 * NOVICE.view_error_m * math.sqrt(3)
    other = View(_obs(), ViewError(NOVICE.view_error_m, NOVICE.view_error_rad, seed=4)).origin("d")
    assert not np.allclose(a, other)  # another seed, another user
    exact = View(_obs(), ViewError(0.0, 0.0, seed=3)).origin("d")
    assert np.array_equal(exact, _obs().frames["door.origin"])


def test_experience_levels_are_ordered_from_novice_to_expert():
    n, r, x = EXPERIENCES["novice"], EXPERIENCES["regular"], EXPERIENCES["expert"]
    assert n.view_error_m > r.view_error_m > x.view_error_m
    assert n.view_error_rad >= r.view_error_rad >= x.view_error_rad
    assert n.gain_scale < r.gain_scale < x.gain_scale
    assert n.stall_s > r.stall_s > x.stall_s


def test_a_user_spec_takes_an_experience_level():
    assert make_user("semg").experience is REGULAR
    assert make_user("semg@novice", 2).experience is NOVICE
    assert make_user("generic:spacemouse@expert").experience.name == "expert"
    with pytest.raises(ValueError, match="experience level"):
        make_user("semg@guru")
    with pytest.raises(ValueError, match="experience level"):
        make_user("device:spacemouse@novice")


def test_a_view_judges_each_expression_once_a_tick(monkeypatch):
    obs = _obs()
    obs.frames["ee.tcp"] = np.eye(4)
    E = {
        "kind": "distance",
        "a": {"kind": "ee", "frame": "tcp", "offset": None},
        "b": {"kind": "world", "role": "d", "offset": None},
        "dofs": ["x", "y", "z"],
        "weights": [1.0, 1.0, 1.0],
    }
    calls = []
    now = View._components_now
    monkeypatch.setattr(View, "_components_now", lambda self, e: calls.append(1) or now(self, e))
    v = View(obs)
    d = v.value(E)
    assert d == v.value(E) == float(np.linalg.norm(obs.frames["door.origin"][:3, 3]))
    comp, dirs, at = v._components(E)
    assert len(calls) == 1  # the value and the motion towards it share one computation
    assert np.array_equal(comp, -obs.frames["door.origin"][:3, 3]) and np.array_equal(
        at, np.zeros(3)
    )
    assert View(obs).value(E) == d and len(calls) == 2  # the next tick's view sees anew
