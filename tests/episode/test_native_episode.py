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


class _ModeScript:
    """Switches through the four manual modes on a timetable, pushing each one's channels:
    the target moves and turns, the hand closes at once, the chair drives and turns, and
    after the last switch the drive ramps to a stop while the target translates again."""

    # (from [s], switch pressed, channels)
    PLAN = (
        (0.0, False, (0.6, -0.3, 0.2)),  # translation
        (0.6, True, (0.0, 0.0, 0.0)),
        (0.7, False, (0.4, 0.5, -0.6)),  # rotation (after 1.5 s of dead time)
        (2.6, True, (0.0, 0.0, 0.0)),
        (2.7, False, (0.9, 0.0, 0.0)),  # fingers: x1 > 0.5 closes when the dead time ends
        (4.6, True, (0.0, 0.0, 0.0)),
        (4.7, False, (-0.8, 0.6, 0.0)),  # wheelchair: backwards, turning left
        (7.6, True, (0.0, 0.0, 0.0)),
        (7.7, False, (-0.5, 0.4, 0.3)),  # translation again: the drive ramps to a stop
    )

    def reset(self, seed: int, task: str, control: str) -> None:
        pass

    def act(self, obs):
        from sctc.episode import Command

        row = [r for r in self.PLAN if r[0] <= obs.time + 1e-9][-1]
        return Command(row[2], switch_mode=row[1])


def _manual(native: bool, user, seconds: float) -> Episode:
    ep = Episode("open_drawer", user, "manual", seed=1, max_time_s=seconds, native=native)
    while ep.advance():
        pass
    return ep


def test_manual_modes_and_drive_compiled_equal_python():
    """Manual control whole, compiled (sctc_manual_run): the target's ride and motion in
    every mode, a mode switch's dead time ending between the user's commands, the hand
    closing, the chair driven and its drive ramping to a stop, bit for bit the Python cycle."""
    a, b = _manual(True, _ModeScript(), 9.5), _manual(False, _ModeScript(), 9.5)
    assert a._manual_native and not b._manual_native
    assert a._nc is not None and a._nc.native_cycles > 0.85 * a.k
    assert a.manual_ctl.switches == b.manual_ctl.switches == 4
    assert a.manual_ctl.closed and b.manual_ctl.closed
    assert a.rec.events == b.rec.events
    for col, va in a.rec.rows.items():
        assert np.array_equal(np.asarray(va), np.asarray(b.rec.rows[col]), equal_nan=True), col
    assert np.array_equal(a.sim.data.qpos, b.sim.data.qpos)
    assert np.array_equal(a.sim.data.qvel, b.sim.data.qvel)
    assert a.effort == b.effort and a.phase_time == b.phase_time
    base = np.asarray(a.rec.rows["base"])
    t = np.asarray(a.rec.rows["t"])
    moved = np.linalg.norm(base[t > 7.5, :2] - base[(t > 4.6) & (t < 4.7)][0, :2], axis=1)
    assert moved.max() > 0.1  # the chair drove [m]
    assert not a.trips and a._base.now == (0.0, 0.0)  # and its drive ramped to a stop


def test_pour_with_the_liquid_sampled_compiled_equals_python():
    """The pour, the liquid co-simulated: the compiled cycle takes the liquid's samples of
    the containers (``sctc_cycle_sample``) and runs to the block's end; the liquid, the log
    and the state equal the Python cycle's, bit for bit."""

    def run(native: bool) -> Episode:
        ep = Episode(
            "pour_water", make_user("semg", 1), "shared", 1, max_time_s=12.0, native=native
        )
        while ep.advance():
            pass
        return ep

    a, b = run(True), run(False)
    liq = a.sim.liquid
    assert a._nrt is not None and a._nrt.nc._liquid is liq
    assert a._nrt.native_cycles > 0.8 * a.k
    assert liq.k == b.sim.liquid.k and liq.skipped == b.sim.liquid.skipped
    assert liq.skipped < liq.k // 40  # the liquid moved: most blocks were stepped
    assert a.rec.events == b.rec.events
    for col, va in a.rec.rows.items():
        assert np.array_equal(np.asarray(va), np.asarray(b.rec.rows[col]), equal_nan=True), col
    assert np.array_equal(a.sim.data.qpos, b.sim.data.qpos)
    assert np.array_equal(a.sim.model.geom_pos, b.sim.model.geom_pos)  # the spheres drawn
    assert np.array_equal(a.sim.data.xfrc_applied, b.sim.data.xfrc_applied)


def test_an_episode_without_its_log_rows_runs_the_same(tmp_path):
    """``log=False`` (a study's trial without files) keeps no rows and changes nothing else;
    an output folder still gets its ``log.npz``."""
    a = _run(True, max_time_s=2.0)
    b = Episode("open_drawer", make_user("semg", 1), seed=1, max_time_s=2.0, log=False)
    while b.advance():
        pass
    assert len(a.rec.rows["t"]) == 200 and all(not v for v in b.rec.rows.values())
    assert a.rec.events == b.rec.events and a.k == b.k
    assert np.array_equal(a.sim.data.qpos, b.sim.data.qpos) and a.effort == b.effort
    c = Episode(
        "open_drawer", make_user("semg", 1), seed=1, out_dir=tmp_path, max_time_s=0.5, log=False
    )
    while c.advance():
        pass
    c.finish()
    assert len(np.load(tmp_path / "log.npz")["t"]) == 50
