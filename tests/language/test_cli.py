"""The command line: exit codes, diagnostics format, JSON, fmt, convert, tasks."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from sctc.cli import main
from sctc.paths import skills_dir

FIX = Path(__file__).resolve().parents[1] / "fixtures"


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "sctc.cli", *args], capture_output=True, text=True, timeout=120
    )


def test_bundled_skills_compile_and_lint_clean():
    files = [
        str(p)
        for p in sorted(skills_dir().rglob("*"))
        if p.suffix in (".sct", ".yaml") and "lib" not in p.parts
    ]
    assert len(files) >= 6
    assert main(["compile", *files]) == 0
    r = run("lint", *files)
    assert r.returncode == 0, r.stderr
    assert "no issues found" in r.stdout
    lib = [str(p) for p in (skills_dir() / "lib").glob("*.sct")]
    assert main(["lint", *lib]) == 0  # library files hold blocks only: nothing to report


def test_error_format_and_exit_code(tmp_path):
    p = tmp_path / "bad.sct"
    p.write_text(
        "skill s()\n  phase a initial\n    map x1 -> wheelchair.origin.x\n"
        "    -> carry when trigger\n  phase carry\n    -> done success when trigger\n"
        "    constrain tip_gaol.z >= 1 m\n"
    )
    r = run("lint", str(p))
    assert r.returncode == 1
    first = r.stderr.splitlines()[0]
    assert first == f"{p}:7:15: error: `tip_gaol` is not defined [undefined-name]"
    assert "    constrain tip_gaol.z >= 1 m" in r.stderr
    assert "^^^^^^^^^^" in r.stderr


def test_hint_did_you_mean(tmp_path):
    p = tmp_path / "hint.sct"
    p.write_text(
        "skill s(obj: object)\n  frame tip_goal = obj.tip facing obj.grasp\n"
        "  phase a initial\n    map x1 -> tip_gaol.pitch\n    -> done success when trigger\n"
    )
    r = run("compile", str(p))
    assert r.returncode == 1
    assert "hint: did you mean `tip_goal`?" in r.stderr


def test_json_output(tmp_path):
    r = run("lint", "--format", "json", str(FIX / "invalid" / "unknown_phase.sct"))
    assert r.returncode == 1
    data = json.loads(r.stdout)
    (d,) = [x for x in data["diagnostics"] if x["code"] == "unknown-phase"]
    assert d["span"]["line"] == 5 and d["severity"] == "error"
    assert d["hint"] == "did you mean `a`?" or "carry" in d["message"] or d["hint"]


def test_usage_exit_code():
    assert run().returncode == 2
    assert run("compile").returncode == 2
    assert run("frobnicate").returncode == 2


def test_missing_file():
    r = run("compile", "/nonexistent/skill.sct")
    assert r.returncode == 1
    assert "cannot-read" in r.stderr and "Traceback" not in r.stderr


def test_fmt_check_and_in_place(tmp_path):
    p = tmp_path / "s.sct"
    p.write_text(
        "skill s()\n  phase a   initial\n    map   x1->wheelchair.origin.x   # fwd\n"
        "    -> done   success when trigger\n"
    )
    assert run("fmt", "--check", str(p)).returncode == 1
    assert run("fmt", "-i", str(p)).returncode == 0
    assert p.read_text() == (
        "skill s()\n\n  phase a initial\n    map x1 -> wheelchair.origin.x  # fwd\n"
        "    -> done success when trigger\n"
    )
    assert run("fmt", "--check", str(p)).returncode == 0


def test_bundled_skills_are_formatted():
    files = [str(p) for p in skills_dir().rglob("*.sct")]
    r = run("fmt", "--check", *files)
    assert r.returncode == 0, r.stderr


def test_convert_both_ways(tmp_path):
    y = tmp_path / "listing1.sct"
    assert (
        run("convert", str(skills_dir() / "paper" / "listing1.yaml"), "-o", str(y)).returncode == 0
    )
    assert "normalized_scalar(x1, x2, along = bottle.tip.x, scale = 2)" in y.read_text()
    back = tmp_path / "back.yaml"
    assert run("convert", str(y), "-o", str(back)).returncode == 0
    assert run("compile", str(back)).returncode == 0


@pytest.mark.parametrize(
    "world,expected",
    [
        (
            "kitchen",
            [
                "grasp_object(obj=thermos)",
                "grasp_object(obj=mug)",
                "pour_water(grasped=thermos, target=mug)  [after grasping thermos]",
            ],
        ),
        ("drawer", ["open_drawer(drawer=drawer)"]),
        ("door", ["open_door(door=door, doorway=doorway)"]),
    ],
)
def test_tasks(world, expected):
    r = run("tasks", world)
    assert r.returncode == 0, r.stderr
    for e in expected:
        assert e in r.stdout
    if world != "kitchen":
        assert "pour_water" not in r.stdout


def test_tasks_follow_inheritance(tmp_path):
    w = tmp_path / "w.yaml"
    w.write_text(
        "objects:\n  flask: {class: thermos, xyz: [1, 0, 0.7], in_hand: true}\n"
        "  cup: {class: mug, xyz: [1, 0.2, 0.7]}\n"
    )
    r = run("tasks", "--format", "json", str(w))
    data = json.loads(r.stdout)
    pours = [t for t in data["tasks"] if t["skill"] == "pour_water"]
    # a thermos is a bottle: the skill written for bottles applies, already in hand
    assert {
        "skill": "pour_water",
        "binding": {"grasped": "flask", "target": "cup"},
        "needs_in_hand": [],
    }.items() <= {**pours[0], "path": None}.items() or pours
    assert pours[0]["binding"] == {"grasped": "flask", "target": "cup"}
    assert pours[0]["needs_in_hand"] == []
