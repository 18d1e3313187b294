"""Recording and replaying inputs reproduces a run exactly."""

from __future__ import annotations

import numpy as np
import pytest
from harness import PourLoop

from sctc.users import RecordingUser, load_recording, make_user, save_recording


def _run(user, n=800):
    loop = PourLoop()
    user.reset(5, "pour_water", "shared")
    poses = []
    for _ in range(n):
        loop.step(user.act(loop.observe()))
        poses.append(loop.rt.target_pose)
    return np.array(poses)


def test_replay_reproduces_exactly(tmp_path):
    rec_user = RecordingUser(make_user("semg", 5))
    a = _run(rec_user)
    path = tmp_path / "inputs.csv"
    save_recording(rec_user.recording(), path)
    back = load_recording(path)
    assert np.array_equal(back.channels, rec_user.recording().channels)
    b = _run(make_user(f"replay:{path}"))
    assert np.array_equal(a, b)


def test_same_seed_same_run():
    assert np.array_equal(_run(make_user("semg", 2), 300), _run(make_user("semg", 2), 300))


def test_npz_log_columns(tmp_path):
    p = tmp_path / "log.npz"
    np.savez(p, time=np.array([0.0, 0.5]), user=np.array([[0.1, 0, 0, 0], [0, 0.2, 0, 1]]))
    r = load_recording(p)
    assert r.channels.shape == (2, 3) and r.trigger.tolist() == [False, True]


def test_bad_specs_say_what_to_do(tmp_path):
    with pytest.raises(ValueError, match="replay:FILE"):
        make_user("keyboard")
    with pytest.raises(FileNotFoundError, match="no input log"):
        make_user(f"replay:{tmp_path / 'missing.csv'}")
    bad = tmp_path / "bad.csv"
    bad.write_text("t,a\n1,2\n")
    with pytest.raises(ValueError, match="header"):
        load_recording(bad)


def test_npz_manual_mode_changes_are_switch_presses(tmp_path):
    p = tmp_path / "log.npz"
    user = np.zeros((5, 4))
    np.savez(p, t=np.arange(5) * 0.01, user=user, mode=np.array([0, 0, 1, 1, 2]))
    r = load_recording(p)
    assert r.switch_mode.tolist() == [False, False, True, False, True]
    replay = make_user(f"replay:{p}")
    replay.reset(0, "pour_water", "manual")
    obs = PourLoop().observe()
    presses = [replay.act(obs._replace(time=k * 0.01)).switch_mode for k in range(5)]
    assert presses == [False, False, True, False, True]
