"""docs/new-task.md, "a new task without Python": every file it writes and every command it
runs, in an empty folder, with the output it shows."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

DOC = Path(__file__).resolve().parents[1] / "docs" / "new-task.md"


def _blocks() -> list[tuple[str, str]]:
    return re.findall(r"```(\w+)\n(.*?)```", DOC.read_text(), re.S)


def test_the_tutorial_runs_from_an_empty_folder(tmp_path):
    env = dict(os.environ, SCTC_PATH=str(tmp_path / "lift"), MUJOCO_GL="egl")
    files = commands = 0
    for lang, body in _blocks():
        first, _, rest = body.partition("\n")
        if first.startswith("# file: "):
            p = tmp_path / first[len("# file: ") :].strip()
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_text(rest)
            files += 1
            continue
        if lang != "console":
            continue
        lines = body.strip().splitlines()
        i = 0
        while i < len(lines):
            cmd = lines[i][2:]
            shown = []
            i += 1
            while i < len(lines) and not lines[i].startswith("$ "):
                shown.append(lines[i])
                i += 1
            if cmd.startswith(("mkdir", "export")):
                continue  # the folder is tmp_path; SCTC_PATH is set above
            argv = cmd.split()
            assert argv[0] == "sctc", cmd
            r = subprocess.run(
                [sys.executable, "-m", "sctc.cli", *argv[1:]],
                cwd=tmp_path,
                env=env,
                capture_output=True,
                text=True,
                timeout=600,
            )
            assert r.returncode == 0, (cmd, r.stdout, r.stderr)
            for line in shown:
                assert line in r.stdout, (cmd, line, r.stdout)
            commands += 1
    assert files == 4 and commands == 2
    run = tmp_path / "lift" / "run"
    assert (run / "report.html").exists() and (run / "metrics.json").exists()
    # the other commands the tutorial names work on its files too
    for argv in (["objects", "lift_button"], ["tasks", "lift/worlds/lift_hall.yaml"]):
        r = subprocess.run(
            [sys.executable, "-m", "sctc.cli", *argv],
            cwd=tmp_path,
            env=env,
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert r.returncode == 0, r.stderr
    assert "call_lift(button=call)" in r.stdout
