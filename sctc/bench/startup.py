"""``sctc bench --only cli``: how long the ``sctc`` command takes to start and finish, each
run a fresh interpreter, as medians and as ratios to ``python -c pass``."""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from sctc.paths import skills_dir

# `sctc bench --only cli`: (name, what it runs, target wall time [s] or None)
CLI_COMMANDS: tuple[tuple[str, tuple[str, ...], float | None], ...] = (
    ("python", (), None),  # `python -c pass`: the interpreter's own start-up, the reference
    ("version", ("--version",), 0.2),
    ("help", ("--help",), 0.2),
    ("fmt_check", ("fmt", "--check", "{skill}"), 0.5),
    ("lint_no_geometry", ("lint", "--fast", "{skill}"), 0.5),
    ("lint", ("lint", "{skill}"), 1.5),
)
CLI_SKILL = "pour_water.sct"
# what the `sctc` console script runs (pyproject.toml: sctc = "sctc.cli:main")
_ENTRY = "import sys\nfrom sctc.cli import main\nsys.exit(main())"


def _sctc_argv() -> list[str]:
    """The `sctc` command of this Python: its console script, else the same via ``-c``."""
    script = Path(sys.executable).with_name("sctc")
    if script.is_file() and os.access(script, os.X_OK):
        return [str(script)]
    return [sys.executable, "-c", _ENTRY]


def cli_bench(quick: bool = False, repeat: int | None = None) -> dict:
    """Median wall time [s] of each of :data:`CLI_COMMANDS` on the bundled pour-water skill.

    The commands take turns (one run of each, ``repeat`` times), so a change in the machine's
    load shifts them alike and their ratios to ``python -c pass`` hold."""
    repeat = repeat or (2 if quick else 5)
    skill = str(skills_dir() / CLI_SKILL)
    sctc = _sctc_argv()
    argvs = {
        name: [sys.executable, "-c", "pass"]
        if not args
        else sctc + [a.format(skill=skill) for a in args]
        for name, args, _ in CLI_COMMANDS
    }
    times: dict[str, list[float]] = {name: [] for name in argvs}
    codes: dict[str, int] = {}
    errors: dict[str, str] = {}

    def run(name: str) -> float:
        t0 = time.perf_counter()
        r = subprocess.run(argvs[name], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        dt = time.perf_counter() - t0
        codes[name] = r.returncode
        if r.returncode != 0:
            errors[name] = r.stderr.decode("utf-8", "replace").strip()[-500:]
        return dt

    for name in argvs:  # untimed: the files in the page cache, the parser's tables built
        run(name)
    for _ in range(repeat):
        for name in argvs:
            times[name].append(run(name))
    ref = statistics.median(times["python"])
    commands: dict = {}
    for name, args, target in CLI_COMMANDS:
        wall = statistics.median(times[name])
        shown = ["python", "-c", "pass"] if not args else ["sctc", *args]
        entry: dict = {
            "argv": " ".join(a.format(skill=CLI_SKILL) for a in shown),
            "wall_s": wall,
            "runs_s": times[name],
            "ratio": wall / ref,
            "target_s": target,
            "exit_code": codes[name],
        }
        if name in errors:
            entry["error"] = errors[name]
        commands[name] = entry
    return {
        "runs": repeat,
        "skill": CLI_SKILL,
        "sctc": " ".join(sctc) if len(sctc) == 1 else f"{sys.executable} -c <sctc.cli:main>",
        # the subprocesses inherit the variable (not this process's -B)
        "bytecode_cache": not os.environ.get("PYTHONDONTWRITEBYTECODE"),
        "commands": commands,
    }
