"""`sctc bench --quick`: every section runs and reports its keys (speed targets are checked
by `sctc bench` itself, not by timed unit tests)."""

from __future__ import annotations

import json
import subprocess
import sys

from sctc.bench.table import format_table


def test_bench_quick_frontend_and_skills():
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "sctc.cli",
            "bench",
            "--quick",
            "--json",
            "--only",
            "frontend,skills",
        ],
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    fe = data["frontend"]
    assert fe["lines"] >= 190 and fe["parse_ms"] > 0
    skills = data["skills"]
    assert {"pour_water", "open_drawer", "open_door", "grasp_object"} <= set(skills)
    for name, e in skills.items():
        assert "error" not in e, (name, e)
        for key in (
            "parse_ms",
            "lines",
            "compile_ms",
            "load_ms",
            "step_us",
            "baseline_step_us",
            "max_violation",
            "baseline_max_violation",
            "fallbacks",
            "approach_cycles",
            "approach_max_violation",
        ):
            assert key in e, (name, key)
        assert set(e["step_us"]) == {"p50", "p99"}
        assert e["max_violation"] <= 1e-6, (name, e["max_violation"])


def test_bench_quick_tablet():
    from sctc.bench.tablet_loop import tablet_bench

    r = tablet_bench(quick=True, clients=2)
    for k in ("alone", "watched", "paced"):
        assert r[k]["cycle_us"]["p50"] > 0 and r[k]["wall_s"] > 0
    assert r["slowdown"] > 0
    assert r["update_hz_min"] > 0 and r["watched"]["message_bytes"] > 100
    br = r["browser"]  # Chromium showing the 3D view, paced to real time
    assert br["measured"], br
    assert br["view_frames_hz"] > 0 and br["view_geoms"] > 30 and br["realtime"] > 0


def test_bench_quick_controller_and_scenes():
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "sctc.cli",
            "bench",
            "--quick",
            "--json",
            "--only",
            "controller,scenes",
        ],
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert {"p50", "p99"} <= set(data["controller"]["step_us"])
    scenes = data["scenes"]
    assert set(scenes) == {"kitchen", "drawer", "door"}
    runs = [scenes["drawer"], scenes["door"], scenes["kitchen"]]
    runs += [scenes["kitchen"]["liquid_moving"], scenes["kitchen"]["liquid_moving_coupled"]]
    for e in runs:
        assert "error" not in e, e
        assert e["realtime_factor"] > 0 and e["reference_step_us"] > 0
        w = e["window_realtime_factor"]
        assert 0 < w["min"] <= w["median"] <= w["max"]
        assert e["cycle"] == "compiled"  # bash .ci/test installs g++
    for e in runs[:3]:  # the Python cycle's figure, for comparison
        assert e["python_cycle_realtime_factor"] > 0
    for e in runs[:2]:  # the drawer and the door run on one thread: CPU time ~ wall time
        assert e["realtime_factor_one_core"] > 0.8 * e["realtime_factor"]
    moving = scenes["kitchen"]["liquid_moving"]
    assert moving["realtime_factor_one_core"] > 0 and moving["liquid_contacts"] > 50
    assert moving["slip_m"] < 0.005  # 1 s of tilting; the 10 s target is checked by the bench
    # the text table names each figure's target
    table = format_table(data).splitlines()
    assert any(s.startswith("controller") and "target p50 ≤ 30" in s for s in table)
    for name, goal in (("kitchen ", "5x"), ("drawer ", "10x"), ("door ", "10x")):
        assert any(s.startswith(f"scenes.{name}") and f"target ≥ {goal}" in s for s in table)
    assert any(s.startswith("scenes.kitchen.liquid_moving ") and "target ≥ 5x" in s for s in table)


def test_bench_quick_cli():
    """`sctc bench --only cli`: each command's median wall time, its ratio to
    `python -c pass` and its target (the figures only: no speed is asserted here)."""
    r = subprocess.run(
        [sys.executable, "-m", "sctc.cli", "bench", "--quick", "--json", "--only", "cli"],
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert set(data) == {"cli", "machine"}
    cli = data["cli"]
    assert cli["runs"] == 2 and cli["skill"] == "pour_water.sct"
    assert isinstance(cli["bytecode_cache"], bool)
    cmds = cli["commands"]
    targets = {"version": 0.2, "help": 0.2, "fmt_check": 0.5, "lint_no_geometry": 0.5, "lint": 1.5}
    assert set(cmds) == {"python", *targets}
    assert cmds["python"]["argv"] == "python -c pass" and cmds["python"]["target_s"] is None
    assert cmds["python"]["ratio"] == 1.0
    assert cmds["lint_no_geometry"]["argv"] == "sctc lint --fast pour_water.sct"
    for name, e in cmds.items():
        assert e["exit_code"] == 0 and "error" not in e, (name, e)
        assert e["wall_s"] > 0 and e["ratio"] > 0, (name, e)
        assert len(e["runs_s"]) == 2 and all(t > 0 for t in e["runs_s"]), (name, e)
        if name != "python":
            assert e["target_s"] == targets[name], (name, e)
    table = format_table(data).splitlines()
    for name, goal in targets.items():
        line = next(s for s in table if s.startswith(f"cli.{name} "))
        assert f"target ≤ {goal:g} s" in line and "x python -c pass" in line, line
    assert any(s.startswith("cli.python ") and "reference" in s for s in table)


def test_bench_quick_episodes_run_the_compiled_cycle():
    """The headline section: each bundled task's episode with the sEMG user, its real-time
    factor beside a bare mj_step loop of the same model, on the compiled cycle."""
    from sctc.bench.episodes import TASKS, episodes_section, format_lines

    sec = episodes_section(quick=True)
    assert set(sec) == set(TASKS)
    for task, e in sec.items():
        assert "error" not in e, (task, e)
        for key in (
            "realtime_factor",
            "bare_mj_step_us",
            "bare_realtime_factor",
            "share_of_bare",
            "compiled_share",
            "sim_time_s",
            "wall_time_s",
            "compiled_us_per_cycle",
            "compiled_realtime_factor",
            "python_us_per_tick",
        ):
            assert e[key] is not None and e[key] > 0, (task, key, e)
        assert e["cycle"] == "compiled", (task, e)
        assert e["compiled_share"] > 0.5, (task, e)
        # the compiled calls' time is part of the episode's: their ceiling is above it
        assert e["compiled_realtime_factor"] > e["realtime_factor"], (task, e)
        # the Python a tick runs, by part: every part ran, and the parts are within the whole
        parts = e["python_parts_us_per_tick"]
        base = {"user", "observation", "watch", "log", "perception", "runtime", "outcomes"}
        # the liquid's exchange where the scene has a liquid
        assert set(parts) - {"results"} == base | ({"liquid"} if task == "pour_water" else set())
        assert all(v > 0 for k, v in parts.items() if k != "results"), (task, parts)
        assert sum(parts.values()) < e["python_us_per_tick"], (task, parts)
    assert len(format_lines(sec, quick=True)) == 3 * len(TASKS)
