"""The study: plan, aggregation, table; and, in the real simulation, a tiny study (two
workers) and one short shared-control pour episode per profile, end to end."""

from __future__ import annotations

import os

import numpy as np
import pytest

from sctc import study

# the real-simulation tests take about a minute; SCTC_SKIP_SIM_TESTS=1 skips them
SIM = os.environ.get("SCTC_SKIP_SIM_TESTS") != "1"


def test_plan_pairs_seeds_across_conditions():
    p = study.plan(["pour_water"], trials=2, profiles=["spacemouse", "semg"], seed=10)
    assert len(p) == 2 * 2 * 2
    assert {t.seed for t in p} == {10, 11}
    with pytest.raises(ValueError, match="profile"):
        study.plan(["pour_water"], profiles=["joystick"])


def _rec(task, control, ok, t, sw=0, reason=None):
    return {
        "task": task,
        "control": control,
        "profile": "spacemouse",
        "seed": 0,
        "success": ok,
        "time_s": t,
        "mode_switches": sw,
        "safety_trips": 0,
        "reason": reason or ("success" if ok else "timeout"),
        "timeout_s": 90.0,
        "final_phase": "approach",
    }


def test_aggregate_and_table_shape():
    recs = [
        _rec("pour_water", "shared", True, 30.0),
        _rec("pour_water", "shared", False, 90.0),
        _rec("pour_water", "manual", True, 80.0, 7),
    ]
    res = study.aggregate(recs)
    s = res["tasks"]["pour_water"]["shared"]
    assert s["success_rate"] == 0.5 and s["time_s_mean"] == 30.0
    assert s["success_ci95"] == [0.095, 0.905]  # Wilson, 1 of 2
    assert s["time_s_median_all"] == 60.0  # the failure counted at its 90 s timeout
    assert s["failures_by_phase"] == {"timeout in approach": 1}
    c = res["comparisons"]["pour_water"]["spacemouse"]
    assert c["time_ratio_all"][0] == pytest.approx(80.0 / 60.0, abs=1e-3)
    assert res["tasks"]["pour_water"]["manual"]["mode_switches_mean"] == 7
    table = study.format_table(res)
    assert "37 s users / 30 s expert" in table and "6.7 switches" in table


def test_trial_errors_do_not_stop_the_study():
    rec = study.run_trial(study.Trial("no_such_task", "shared", "spacemouse", 0))
    assert rec["reason"] == "error" and "no_such_task" in rec["error"]


@pytest.mark.skipif(not SIM, reason="SCTC_SKIP_SIM_TESTS=1")
def test_tiny_study_two_workers():
    seen = []
    res = study.run_study(
        ["pour_water"],
        trials=1,
        profiles=["spacemouse"],
        workers=2,
        progress=lambda d, n, r: seen.append((d, n)),
        max_time_s=8.0,
    )
    cond = res["tasks"]["pour_water"]
    assert set(cond) == {"shared", "manual"}
    for c in cond.values():
        assert {"time_s_mean", "success_rate", "mode_switches_mean"} <= set(c)
    assert seen[-1] == (2, 2)
    assert all(r["reason"] != "error" for r in res["trials"]), res["trials"]
    manual = next(r for r in res["trials"] if r["control"] == "manual")
    # manual control reports the task's step the user was at, beside the mode
    assert manual["final_phase"].startswith("manual:")
    assert manual["plan_phase"] in {"lift", "carry", "tilt", "pour", "done"}, manual


def test_manual_failures_are_counted_by_the_plan_phase():
    r = _rec("open_door", "manual", False, 240.0) | {
        "final_phase": "manual:rotation",
        "plan_phase": "press",
    }
    s = study.aggregate([r])["tasks"]["open_door"]["manual"]
    assert s["failures_by_phase"] == {"timeout in press (manual:rotation)": 1}


@pytest.mark.skipif(not SIM, reason="SCTC_SKIP_SIM_TESTS=1")
@pytest.mark.parametrize("profile", ["spacemouse", "semg"])
def test_shared_pour_episode_runs(profile, tmp_path):
    from sctc.episode import run_episode
    from sctc.users import load_recording, make_user

    res = run_episode("pour_water", make_user(profile, 0), "shared", 0, tmp_path, max_time_s=6.0)
    assert res.reason in ("timeout", "success", "safety", "terminal")
    assert "pour_water" == res.metrics["task"]
    rec = load_recording(res.log_path)
    assert rec.channels.shape[1] == 3 and len(rec.time) > 100
    # replaying the episode's own log reproduces it exactly
    again = run_episode(
        "pour_water",
        make_user(f"replay:{res.log_path}"),
        "shared",
        0,
        tmp_path / "replay",
        max_time_s=6.0,
    )
    a, b = np.load(res.log_path), np.load(again.log_path)
    for k in ("user", "target_pos", "meas_pos"):
        assert np.array_equal(a[k], b[k]), k


def test_plan_carries_the_perception_error():
    from sctc.study import plan

    trials = plan(("open_drawer",), 2, ("semg",), ("shared",), pose_error=(0.02, 0.087))
    assert [t.pose_error for t in trials] == [(0.02, 0.087)] * 2


@pytest.mark.skipif(not SIM, reason="SCTC_SKIP_SIM_TESTS=1")
def test_a_varied_trial_moves_the_objects_and_records_where():
    rec = study.run_trial(study.Trial("open_drawer", "shared", "semg", 4, 1.0, vary=True))
    assert rec["reason"] != "error", rec
    (off,) = rec["placement_offsets"]
    assert off["objects"] == ["drawer"] and abs(off["lateral_m"]) <= 0.1
    assert (
        off
        != study.run_trial(study.Trial("open_drawer", "shared", "semg", 5, 1.0, vary=True))[
            "placement_offsets"
        ][0]
    )


def test_the_longest_trials_are_started_first():
    from sctc.study.trials import longest_first

    todo = study.plan(["open_drawer", "pour_water", "open_door"], 2, ["semg"])
    order = [(t.task, t.control) for t in longest_first(todo)]
    # the time limit (door 240 s, pour 180 s, drawer 120 s), doubled under manual control
    assert order[:2] == [("open_door", "manual")] * 2
    assert order[-2:] == [("open_drawer", "shared")] * 2
    assert sorted(longest_first(todo)) == sorted(todo)  # every trial, once
    capped = [t._replace(max_time_s=1.0) if t.task == "open_door" else t for t in todo]
    assert longest_first(capped)[-1].task == "open_door"  # its cap, not the task's
    assert longest_first([study.Trial("no_such_task", "shared", "semg", 0)])


def test_the_eta_weighs_the_trials_left_by_their_expected_cost(monkeypatch):
    import io
    import re

    from sctc.study import progress as prog
    from sctc.study.trials import expected_costs, longest_first

    todo = longest_first(study.plan(["open_drawer", "open_door"], 1, ["semg"]))
    costs = expected_costs(todo)  # door manual 480, door shared 240, drawer 240, 120
    assert [costs[t.key] for t in todo] == [480.0, 240.0, 240.0, 120.0]
    clock = iter([0.0, 48.0, 72.0, 96.0, 108.0])  # each trial as long as its cost / 10
    monkeypatch.setattr(prog.time, "perf_counter", lambda: next(clock))
    out = io.StringIO()
    bar = prog.ProgressBar(out)
    bar.planned(costs)
    for i, t in enumerate(todo, 1):
        bar(
            i,
            len(todo),
            _rec(t.task, t.control, True, 10.0) | {"seed": t.seed, "profile": t.profile},
        )
    etas = [float(x) for x in re.findall(r"ETA ([0-9.]+) min", out.getvalue())]
    # 48 s for the first 480 of 1080: 60 s left (an unweighted ETA would say 144 s)
    assert etas == [1.0, 0.6, 0.2, 0.0]


def test_a_study_reports_what_it_cost():
    res = study.run_study(["no_such_task"], trials=2, profiles=["semg"], workers=1)
    tm = res["timing"]
    assert tm["trials_run"] == 4 and tm["wall_time_s"] >= 0.0 and tm["cpu_time_s"] >= 0.0
    assert tm["episodes_wall_time_s"] == 0.0  # errors, no episode ran
    from sctc.study.report import render

    page = render(res)
    assert "This run: 4 trial(s) in 0.0 min of wall time" in page
    assert "This run" not in render({k: v for k, v in res.items() if k != "timing"})
