"""Safety: the trip fires on a push, not in free motion; it latches until reset."""

import logging

import numpy as np

from sctc.ir import ControllerParams, WholeBodyBounds


def test_no_trip_in_free_motion(loop):
    lp = loop()
    params = ControllerParams(safety_force=10.0)
    peak = 0.0
    for offset in ((0.15, 0.0, 0.0), (0.0, 0.15, 0.1), (-0.1, -0.1, -0.1)):
        H_tar = lp.H0.copy()
        H_tar[:3, 3] += offset
        for _ in range(1200):
            lp.run(H_tar, params, 1)
            peak = max(peak, float(np.linalg.norm(lp.out.wrench[:3])))
    assert not lp.stack.safety.tripped and not lp.stack.safety.events
    assert peak < 3.0  # the observer sees (almost) nothing while moving freely


def test_trip_on_push_latches_and_resets(loop, caplog):
    lp = loop()
    box = (np.linalg.inv(lp.sim.state().H_chair) @ lp.H0)[:3, 3]
    params = ControllerParams(
        safety_force=25.0,
        whole_body=WholeBodyBounds(lo=tuple(box - 0.05), hi=tuple(box + 0.05), enabled=True),
    )
    H_tar = lp.H0.copy()
    H_tar[:3, 3] += (0.3, 0.0, 0.0)  # out of the box: the base drives
    lp.run(H_tar, params, 800)
    assert lp.out.base.forward > 0.05 and not lp.out.tripped
    hand = lp.sim.model.body("hand").id
    lp.sim.data.xfrc_applied[hand, :3] = (0.0, -40.0, 0.0)  # a push sideways
    with caplog.at_level(logging.WARNING, logger="sctc.control.safety"):
        lp.run(H_tar, params, 150)
    assert lp.out.tripped
    assert "safety trip" in caplog.text
    ev = lp.stack.safety.events
    assert len(ev) == 1 and ev[0].force > 25.0 and ev[0].threshold == 25.0
    f_est = float(np.linalg.norm(lp.out.wrench[:3]))
    assert 30.0 < f_est < 50.0  # the estimate is the push
    # tripped: gravity compensation only, base stopped
    lp.run(H_tar, params, 300)
    state = lp.sim.state()
    out = lp.stack.step(H_tar, params, state)
    np.testing.assert_allclose(out.base, (0.0, 0.0))
    g = lp.stack.robot.gravity(state.q)[3:10]
    np.testing.assert_allclose(out.arm_torque, g, atol=1e-9)
    assert np.linalg.norm(lp.sim.state().v[:2]) < 0.05
    # the push is gone, still latched until reset
    lp.sim.data.xfrc_applied[hand] = 0.0
    lp.run(H_tar, params, 300)
    assert lp.out.tripped and len(lp.stack.safety.events) == 1
    lp.stack.reset_safety()
    lp.run(H_tar, params, 50)
    assert not lp.out.tripped


def test_a_trip_is_timed_in_the_runs_clock(caplog):
    """The log line and the event carry the same time, from the monitor's epoch (an
    episode sets it at its start, so the time matches its events.json and metrics)."""
    from sctc.control.safety import SafetyMonitor

    m = SafetyMonitor(samples=1)
    m.epoch = 2.5  # [s] of simulation spent setting the start up
    with caplog.at_level(logging.WARNING, logger="sctc.control.safety"):
        assert m.check(30.0, 10.0, 10.0, "push")
    assert m.events[0].time == 7.5 and "t=7.500 s" in caplog.text
