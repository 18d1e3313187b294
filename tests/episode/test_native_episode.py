"""An episode on the compiled cycle is the episode in Python, bit for bit: the drawer with
the sEMG user through its approach, grasp and pull (transitions, a grasp, contact forces),
with the log, the events and the final state compared exactly. Most cycles run compiled."""

from __future__ import annotations

import numpy as np

from sctc.episode.episode import Episode
from sctc.users import make_user


def _run(native: bool, control: str = "shared", max_time_s: float = 7.0) -> Episode:
    ep = Episode(
        "open_drawer", make_user("semg", 1), control, seed=1, max_time_s=max_time_s, native=native
    )
    while ep.advance():
        pass
    return ep


def test_drawer_episode_compiled_equals_python():
    a, b = _run(True), _run(False)
    assert a._nrt is not None and a._nrt.native_cycles > 0.8 * a.k
    assert b._nrt is None
    assert a.k == b.k
    assert a.rec.events == b.rec.events
    assert {e["kind"] for e in a.rec.events} >= {"phase_entered"}
    assert {e["phase"] for e in a.rec.events if e["kind"] == "phase_entered"} >= {"grasp", "pull"}
    for col, va in a.rec.rows.items():
        assert np.array_equal(np.asarray(va), np.asarray(b.rec.rows[col]), equal_nan=True), col
    assert np.array_equal(a.sim.data.qpos, b.sim.data.qpos)
    assert np.array_equal(a.sim.data.qvel, b.sim.data.qvel)
    assert a.effort == b.effort and a.phase_time == b.phase_time and a.max_viol == b.max_viol


def test_manual_episode_compiled_control_equals_python():
    """Manual control: the mode mapping in Python, the control cycle compiled."""
    a, b = _run(True, "manual", 4.0), _run(False, "manual", 4.0)
    assert a._nc is not None and a._nc.native_cycles > 0.8 * a.k
    assert a.rec.events == b.rec.events
    for col, va in a.rec.rows.items():
        assert np.array_equal(np.asarray(va), np.asarray(b.rec.rows[col]), equal_nan=True), col
    assert np.array_equal(a.sim.data.qpos, b.sim.data.qpos)
