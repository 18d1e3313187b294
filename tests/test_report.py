"""Run reports: plots and the self-contained HTML, from a trajectory the runtime produced."""

from __future__ import annotations

import json

import numpy as np

from sctc.codegen import compile_skill
from sctc.objects.nominal import default_world
from sctc.paths import skills_dir
from sctc.plots import phase_times
from sctc.report import write_report
from sctc.runtime import World, bind
from sctc.verify import check_file


def _runtime_log(tmp_path):
    """Pour water stepped by the runtime alone (no robot: measured = commanded), logged at
    100 Hz in the episode's columnar format."""
    skill = check_file(skills_dir() / "pour_water.sct").skill
    w = default_world(skill)
    rt = bind(compile_skill(skill), World(w["objects"], w["grasps"], w["wheelchair"]), w["ee"])
    names = [p.name for p in skill.phases]
    cols = {k: [] for k in ("t", "phase_index", "user", "target_pos", "meas_pos")}
    goal = w["objects"]["target"][:3, 3]
    for k in range(8000):
        H = rt.target_pose
        d = goal - H[:3, 3]
        u = np.clip(4 * d, -1, 1)
        r = rt.step((u[0], u[1], 0.0, 0.0))
        if k % 10 == 0:
            cols["t"].append(k * 1e-3)
            cols["phase_index"].append(names.index(r.phase))
            cols["user"].append([u[0], u[1], 0.0, 0.0])
            cols["target_pos"].append(r.target_pose[:3, 3])
            cols["meas_pos"].append(r.target_pose[:3, 3])
    log = {k: np.asarray(v) for k, v in cols.items()}
    log["phase_names"] = np.asarray(names)
    np.savez(tmp_path / "log.npz", **log)
    (tmp_path / "metrics.json").write_text(
        json.dumps({"success": False, "completion_time_s": 8.0, "phase_times_s": phase_times(log)})
    )
    (tmp_path / "events.json").write_text(
        json.dumps([{"t": 0.0, "kind": "phase_entered", "phase": "lift", "detail": "initial"}])
    )
    return skill, log


def test_report_has_plots_diagram_and_phase_times(tmp_path):
    skill, log = _runtime_log(tmp_path)
    times = phase_times(log)
    assert times["lift"] > 1.5 and "carry" in times  # the auto lift, then translation
    assert abs(sum(times.values()) - 8.0) < 0.02
    page = write_report(tmp_path, skill, "pour water").read_text()
    assert (tmp_path / "paths.png").stat().st_size > 5000
    assert (tmp_path / "timeline.png").stat().st_size > 5000
    assert page.count("data:image/png;base64,") == 2
    assert "<svg" in page and "phase_entered" in page
    assert f"lift (initial) — {times['lift']:.1f} s" in page  # time per phase, in the diagram
    assert "not visited" in page  # `done` is never reached: nobody pressed the trigger
