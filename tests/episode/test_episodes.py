"""The three tasks end to end in shared control with a goal-directed scripted user: phases
advance as expected, and the log, events and metrics are written with the documented keys."""

import json
from pathlib import Path

import numpy as np
import pytest
from scripted_users import ScriptedUser

from sctc.episode import TASKS, Command, run_episode
from sctc.episode.record import LOG_COLUMNS

METRIC_KEYS = {
    "success",
    "completion_time_s",
    "phase_times_s",
    "input_effort",
    "mode_switches",
    "safety_trips",
    "max_constraint_violation",
}


def _check_files(out, pour=False):
    m = json.loads((out / "metrics.json").read_text())
    assert METRIC_KEYS <= set(m)
    if pour:
        assert {"liquid_in_target_fraction", "liquid_spilled_fraction"} <= set(m)
    log = np.load(out / "log.npz")
    assert set(LOG_COLUMNS) | {"phase_names"} <= set(log.files)
    n = len(log["t"])
    assert n > 10 and np.allclose(np.diff(log["t"]), 0.01)
    assert log["user"].shape == (n, 4) and log["wrench"].shape == (n, 6)
    assert log["target_pos"].shape == (n, 3) and log["base"].shape == (n, 3)
    events = json.loads((out / "events.json").read_text())
    assert all({"t", "kind", "phase", "detail"} <= set(e) for e in events)
    return m, log, events


def test_registry_names_the_paper_tasks_and_the_new_ones():
    assert {"pour_water", "open_drawer", "open_door", "press_switch"} <= set(TASKS)
    for t in TASKS.values():
        assert t.timeout_s > 0 and t.binding


def test_open_drawer_succeeds(tmp_path):
    r = run_episode("open_drawer", ScriptedUser(), seed=0, out_dir=tmp_path, max_time_s=20.0)
    m, log, events = _check_files(tmp_path)
    entered = [e["phase"] for e in events if e["kind"] == "phase_entered"]
    assert entered[:2] == ["grasp", "pull"]
    assert r.success and m["success"] and r.reason == "success", m
    assert m["safety_trips"] == 0 and m["completion_time_s"] < 20.0
    assert set(m["phase_times_s"]) >= {"approach", "grasp", "pull"}


def test_open_door_reaches_the_push(tmp_path):
    angle = []

    def hook(t, sim):
        angle.append(float(sim.data.qpos[sim.model.joint("door_hinge").qposadr[0]]))

    from sctc.users.factory import make_user

    r = run_episode(
        "open_door",
        make_user("spacemouse", 0),
        seed=0,
        out_dir=tmp_path,
        max_time_s=10.0,
        hook=hook,
    )
    m, log, events = _check_files(tmp_path)
    entered = [e["phase"] for e in events if e["kind"] == "phase_entered"]
    # the chair lines up, the hand takes the handle, then pushes the leaf
    assert entered[:4] == ["approach", "grasp", "push", "release"], entered
    assert max(angle) > 0.15  # the door is opening
    assert m["safety_trips"] == 0 and r.metrics is not None


class _Still:
    def reset(self, seed, task, control):
        pass

    def act(self, obs):
        assert obs.mapping.shape == (6, 3) and obs.task == "pour_water"
        return Command((0.0, 0.0, 0.0), False)


def test_pour_starts_with_the_thermos_held_by_contact(tmp_path):
    r = run_episode("pour_water", _Still(), out_dir=tmp_path, max_time_s=2.5)
    m, log, events = _check_files(tmp_path, pour=True)
    assert [e["phase"] for e in events if e["kind"] == "phase_entered"] == ["carry"]
    lift = log["meas_pos"][-1, 2] - log["meas_pos"][0, 2]
    assert lift > 0.08  # the automatic 10 cm lift, with the thermos in the hand
    assert m["liquid_in_source_fraction"] == 1.0 and not r.success


def test_manual_control_counts_switches(tmp_path):
    class Switcher:
        def reset(self, seed, task, control):
            assert control == "manual"

        def act(self, obs):
            assert obs.phase.startswith("manual:")
            return Command((0.5, 0.0, 0.0), False, switch_mode=int(obs.time * 10) % 20 == 6)

    r = run_episode("open_drawer", Switcher(), control="manual", out_dir=tmp_path, max_time_s=4.0)
    m, log, _ = _check_files(tmp_path)
    assert m["mode_switches"] == 2  # presses at 0.6 s and 2.6 s
    assert set(log["mode"]) == {0, 1, 2}
    moved = log["target_pos"][59] - log["target_pos"][0]
    assert 0.022 < np.linalg.norm(moved) < 0.025  # 0.5 x 8 cm/s for 0.59 s, in translation
    assert not r.success


def test_pour_water_pours_into_the_mug(tmp_path):
    r = run_episode("pour_water", ScriptedUser(), seed=0, out_dir=tmp_path, max_time_s=20.0)
    m, log, events = _check_files(tmp_path, pour=True)
    entered = [e["phase"] for e in events if e["kind"] == "phase_entered"]
    assert entered[:3] == ["carry", "tilt", "pour"], entered
    assert r.success and m["success"], m
    assert m["liquid_in_target_fraction"] >= 0.8, m
    # a few spheres: this pour's spill is chaotic at that level, 0 %, 4 % and 8 % for three
    # versions of the controller whose torques differ by rounding (measured 2026-12-13)
    assert m["liquid_spilled_fraction"] <= 0.10
    assert m["safety_trips"] == 0 and m["completion_time_s"] < 20.0
    assert log["liquid_in_target"][-1] >= 0.8


def test_video_is_an_mp4_at_real_time(tmp_path):  # MUJOCO_GL=egl (tests/conftest.py)
    import imageio_ffmpeg

    r = run_episode("open_drawer", ScriptedUser(), out_dir=tmp_path, max_time_s=0.6, video=True)
    assert r.video_path == tmp_path / "video.mp4"
    frames = imageio_ffmpeg.read_frames(str(r.video_path))  # a decoder reads it back
    meta = next(frames)
    n = sum(1 for f in frames if len(f) == 640 * 480 * 3)
    assert meta["codec"] == "h264" and meta["size"] == (640, 480) and meta["fps"] == 25.0
    assert n == 15  # 0.6 s at 25 frames per simulated second: it plays at real time
    at = tmp_path / "elsewhere" / "clip.mp4"
    r = run_episode("open_drawer", ScriptedUser(), out_dir=tmp_path / "b", max_time_s=0.2, video=at)
    assert r.video_path == at and at.stat().st_size > 0


def test_a_rerun_recording_that_rerun_reads(tmp_path):
    """``--rerun``: rerun's own CLI verifies the file and finds every stream in it."""
    import shutil
    import subprocess
    import sys

    from sctc.users import make_user

    rrd = tmp_path / "run.rrd"
    r = run_episode(
        "open_drawer", make_user("semg", 0), out_dir=tmp_path, max_time_s=1.0, rerun=rrd
    )
    assert r.metrics["rerun"] == str(rrd)
    exe = shutil.which("rerun") or str(Path(sys.executable).with_name("rerun"))
    subprocess.run([exe, "rrd", "verify", str(rrd)], check=True, capture_output=True)
    out = subprocess.run(
        [exe, "rrd", "print", str(rrd)], check=True, capture_output=True, text=True
    ).stdout
    for path in (
        "/world/bodies/",
        "/world/ee/target",
        "/world/ee/command",
        "/world/ee/measured",
        "/world/constraints/0_cone",
        "/phase",
        "/input/x1",
        "/input/trigger",
        "/wrench/force",
    ):
        assert path in out, path


def test_the_episode_options_are_one_config():
    from sctc.episode import EpisodeConfig
    from sctc.episode.config import EpisodeConfigError, episode_config

    cfg = episode_config(EpisodeConfig(max_time_s=3.0), settle_s=0.5)
    assert cfg.max_time_s == 3.0 and cfg.settle_s == 0.5
    with pytest.raises(EpisodeConfigError, match="max_time_s"):
        episode_config(max_time=3.0)  # a misspelt option names the real ones
