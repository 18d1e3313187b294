"""`sctc run`: a skill on the simulated robot, with its log, metrics, plots and report."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np

from sctc.paths import skills_dir


def test_run_writes_log_metrics_and_report(tmp_path):
    out = tmp_path / "run"
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "sctc.cli",
            "run",
            str(skills_dir() / "open_drawer.sct"),
            "--user",
            "spacemouse",
            "--max-time",
            "2.5",
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert r.returncode == 1, r.stderr  # 2.5 s is too short to open the drawer: a failure
    assert "open_drawer (shared, spacemouse, seed 0): failure (timeout)" in r.stdout
    metrics = json.loads((out / "metrics.json").read_text())
    for key in (
        "success",
        "completion_time_s",
        "phase_times_s",
        "input_effort",
        "mode_switches",
        "safety_trips",
        "max_constraint_violation",
    ):
        assert key in metrics, key
    assert metrics["success"] is False and metrics["max_constraint_violation"] < 1e-3
    log = np.load(out / "log.npz")
    assert {"t", "phase_index", "user", "target_pos", "meas_pos", "base", "wrench"} <= set(
        log.files
    )
    assert 200 <= len(log["t"]) <= 300  # 100 Hz
    page = (out / "report.html").read_text()
    assert "<svg" in page and "approach (initial) —" in page and "data:image/png" in page


def test_run_rejects_bad_arguments(tmp_path):
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "sctc.cli",
            "run",
            "pour_water",
            "--user",
            "nobody",
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 1 and "unknown user 'nobody'" in r.stderr
    assert "Traceback" not in r.stderr


NEW_SKILL = """\
import "lib/motion.sct"

# A new skill, no bundled task: reach towards a container of the world, press to finish.
skill reach_container(cup: container)
  interface: x1, x2, x3, trigger

  phase reach initial
    use translate()
    hand ready
    -> done success when trigger and distance(ee, cup.opening) < 40 cm
"""


def _sctc(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "sctc.cli", *args],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=cwd,
    )


def test_any_skill_runs_in_a_world_with_its_roles_bound_by_class(tmp_path):
    skill = tmp_path / "reach.sct"
    skill.write_text(NEW_SKILL)
    # forward for 3 s (the arm reaches towards the table), then a trigger press
    rows = ["time,x1,x2,x3,trigger"]
    rows += [f"{k / 100:.2f},0.3,0,0,{1 if 300 <= k < 330 else 0}" for k in range(600)]
    inputs = tmp_path / "inputs.csv"
    inputs.write_text("\n".join(rows) + "\n")
    r = _sctc("run", str(skill), "--world", "kitchen", "--user", f"replay:{inputs}")
    assert r.returncode == 1
    assert f"{skill}:4:23: error: parameter `cup` (a `container`) could be any of" in r.stderr
    assert "--bind cup=thermos" in r.stderr  # the thermos and the mug both are containers
    out = tmp_path / "run"
    r = _sctc(
        "run",
        str(skill),
        "--world",
        "kitchen",
        "--bind",
        "cup=mug",
        "--user",
        f"replay:{inputs}",
        "--out",
        str(out),
    )
    assert r.returncode == 0, r.stderr
    m = json.loads((out / "metrics.json").read_text())
    assert m["task"] == "reach_container" and m["success"] and m["reason"] == "success"
    assert 3.0 <= m["completion_time_s"] <= 3.4  # the press, not a timeout
    # the generic simulated user pursues the new skill's own goal: no task-specific code
    out = tmp_path / "semg"
    r = _sctc(
        "run",
        str(skill),
        "--world",
        "kitchen",
        "--bind",
        "cup=mug",
        "--user",
        "semg",
        "--seed",
        "0",
        "--out",
        str(out),
    )
    assert r.returncode == 0, r.stderr
    m = json.loads((out / "metrics.json").read_text())
    assert m["success"] and m["reason"] == "success" and m["safety_trips"] == 0
    r = _sctc("run", str(skill), "--user", "semg")
    assert r.returncode == 1 and "--world FILE" in r.stderr


def test_a_user_class_from_objects_dir_reaches_the_run(tmp_path):
    objects = tmp_path / "my_objects"
    objects.mkdir()
    (objects / "cups.yaml").write_text("beaker: {is: mug, properties: {rim: 9 cm}}\n")
    world = tmp_path / "w.yaml"
    world.write_text("scene: kitchen\nobjects:\n  mug: {class: beaker, xyz: [0.85, -0.05, 0.72]}\n")
    skill = tmp_path / "reach.sct"
    skill.write_text(NEW_SKILL.replace("cup: container", "cup: beaker"))
    r = _sctc("tasks", str(world))
    assert r.returncode == 1 and "unknown class `beaker`" in r.stderr
    r = _sctc("lint", "--fast", "--objects", str(objects), str(skill))
    assert r.returncode == 0, r.stderr
    r = _sctc(
        "run",
        str(skill),
        "--objects",
        str(objects),
        "--world",
        str(world),
        "--user",
        "replay:/nonexistent.csv",
    )
    assert r.returncode == 1 and "nonexistent.csv" in r.stderr, r.stderr  # it got that far


def test_a_start_the_arm_cannot_reach_is_a_message_not_a_traceback(tmp_path):
    # a world that starts the hand before a handle 2.5 m away
    world = tmp_path / "far.yaml"
    world.write_text(
        "scene: door\n"
        "objects:\n"
        "  door: {class: door, xyz: [2.5, -0.38, 0]}\n"
        "  doorway: {class: doorway, xyz: [2.5, -0.38, 0]}\n"
        "start: {before: door, back: 20 cm}\n"
    )
    r = _sctc(
        "run",
        str(skills_dir() / "open_door.sct"),
        "--world",
        str(world),
        "--user",
        "semg",
        "--max-time",
        "1",
        "--out",
        str(tmp_path / "run"),
    )
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr
    assert "no arm posture reaches the start pose before 'door'" in r.stderr


def test_the_run_progress_bar_fills_against_the_timeout(capsys, monkeypatch):
    import sys

    from sctc.cli.episodes import live as _live

    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)
    show = _live(width=10)
    show({"time": 30.0, "phase": "pull", "progress": 0.5, "realtime": 4.0, "timeout": 120.0})
    err = capsys.readouterr().err
    assert "[##........] of 120 s" in err and "phase pull" in err and "4.0x real time" in err
