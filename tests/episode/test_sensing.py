"""What the robot senses of its grasp: fingers held back by an object (not the simulator's
contact list) and an in-hand pose estimate with its own error and rate."""

from __future__ import annotations

import numpy as np
import pytest

from sctc.control.stack import _HAND_IDX
from sctc.episode.episode import Episode
from sctc.episode.grasp_sense import GraspSense
from sctc.episode.perception import InHand
from sctc.robot import HAND_ACTUATED
from sctc.sim import is_held
from sctc.users import make_user


def _hand(**flex) -> np.ndarray:
    q = np.zeros(len(HAND_ACTUATED))
    for f, v in flex.items():
        q[HAND_ACTUATED.index(f"{f}_prox")] = v / 2
        q[HAND_ACTUATED.index(f"{f}_mid")] = v / 2
    return q


def test_blocked_fingers_mean_a_grasp_moving_ones_do_not():
    closed = _hand(thumb=0, index=2.6, middle=2.6, ring=2.6, little=2.6)  # the hook's targets
    on_bar = _hand(index=1.8, middle=1.8, ring=1.9, little=2.6)  # three held back by a bar
    still = np.zeros_like(closed)
    gs = GraspSense()
    gs.update(0.0, on_bar, still, closed, "drawer", True)
    assert not gs.holding  # not yet for settle_s
    gs.update(0.2, on_bar, still, closed, None, True)
    assert gs.grasped(("drawer", "door")) == {"drawer": True, "door": False}
    # the same shortfall while the fingers still move: closing, not holding
    gs = GraspSense()
    moving = np.full_like(closed, 2.0)
    for t in (0.0, 0.2, 0.4):
        gs.update(t, on_bar, moving, closed, "drawer", True)
    assert not gs.holding
    # fully curled fingers reached their targets: nothing in the hand
    gs.update(0.6, closed, still, closed, "drawer", True)
    assert not gs.holding
    # an opened hand holds nothing, whatever it was told before
    gs.update(0.8, on_bar, still, np.zeros_like(closed), None, False)
    assert gs.grasped(("drawer",)) == {"drawer": False}


def test_in_hand_estimate_has_its_own_error_and_rate():
    G = np.eye(4)
    G[:3, 3] = (0.0, 0.0, 0.1)
    est = InHand(("grasped",), 0.01, np.radians(3.0), seed=2, rate_hz=10.0)
    e0 = est.estimate(0.0, {"grasped": G})["grasped"]
    assert np.linalg.norm(e0[:3, 3] - G[:3, 3]) == pytest.approx(0.01, abs=1e-9)
    moved = G.copy()
    moved[2, 3] = 0.12  # it slipped 2 cm
    assert np.array_equal(est.estimate(0.05, {"grasped": moved})["grasped"], e0)  # not yet
    assert est.estimate(0.1, {"grasped": moved})["grasped"][2, 3] != e0[2, 3]  # sampled
    assert np.array_equal(InHand(("grasped",)).estimate(0.0, {"grasped": G})["grasped"], G)


def test_the_drawer_grasp_is_sensed_by_the_hand():
    """Over a real drawer episode the sensed grasp agrees with the contacts, trailing them by
    the fingers' settling, and never claims a grasp the contacts do not show."""
    ep = Episode("open_drawer", make_user("semg", 0), seed=0, native=False)
    sensed_at = contact_at = None
    false_pos = 0
    while ep.step():
        if ep.k % 10 or ep.params is None:
            continue
        s = ep.grasp_sense.grasped(ep.roles)["drawer"]
        c = is_held(ep.sim.model, ep.sim.data, "drawer")
        false_pos += s and not c
        if c and contact_at is None:
            contact_at = ep.time
        if s and sensed_at is None:
            sensed_at = ep.time
    res = ep.finish()
    assert res.success, res.metrics
    assert contact_at is not None and sensed_at is not None
    assert 0.0 <= sensed_at - contact_at < 1.0
    assert false_pos <= 3  # a contact flickering under a held finger, at most
    assert ep.sim.state().q[_HAND_IDX].shape == (len(HAND_ACTUATED),)
