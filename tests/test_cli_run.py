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
