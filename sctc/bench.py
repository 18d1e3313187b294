"""`sctc bench`: sctc's speed and accuracy figures and their targets, measured in one process.

* ``skills.<name>``: ``parse_ms`` (read, parse, resolve imports, lower and lint, cold:
  nothing cached), ``lines``, and from the runtime ``compile_ms``, ``load_ms``,
  ``step_us {p50, p99}``, ``baseline_step_us``, ``max_violation``,
  ``baseline_max_violation``.
* ``frontend``: ``parse_ms`` of the 200-line benchmark skill (target ≤ 100 ms).
* ``controller``: ``step_us`` of interpolator + impedance + whole-body law.
* ``scenes.<kitchen|drawer|door>``: ``realtime_factor`` with the controller in the loop (the
  kitchen also with its liquid moving), the spread over 1 s windows, the bare ``mj_step``
  time measured just before (the machine's speed at the time), the ``cycle`` that ran
  (``compiled``: ``sctc.native``) and, for comparison, ``python_cycle_realtime_factor``.
* ``cli``: how long the ``sctc`` command takes to start and finish, each run a fresh
  interpreter (a subprocess of this Python): ``commands.<name>`` with its ``argv``, median
  ``wall_s`` over ``runs`` runs (after one untimed run: disk caches warm), ``ratio`` to
  ``python -c pass`` (``commands.python``, the reference) and ``target_s``; ``bytecode_cache``
  says whether Python may write ``.pyc`` files (``PYTHONDONTWRITEBYTECODE`` unset: without
  them every run compiles sctc's sources again).
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

from sctc.analyze.program import _parse_cached
from sctc.frontend import check_file
from sctc.paths import skills_dir

LONG_SKILL = "long_skill.sct"


def cold_parse_ms(path: Path, repeat: int = 15) -> float:
    """Median time [ms] to check a file with every cache cleared (the grammar excepted)."""
    check_file(path)  # build the Lark parser once: a process cost, not a per-file one
    ts = []
    for _ in range(repeat):
        _parse_cached.cache_clear()
        t0 = time.perf_counter()
        res = check_file(path)
        ts.append((time.perf_counter() - t0) * 1e3)
        assert res.ok, res.diagnostics
    return statistics.median(ts)


def frontend_bench(repeat: int = 15) -> dict:
    path = _long_skill()
    return {
        "file": path.name,
        "lines": len(path.read_text().splitlines()),
        "parse_ms": cold_parse_ms(path, repeat),
    }


def _long_skill() -> Path:
    here = Path(__file__).resolve().parents[1] / "tests" / "fixtures" / "valid" / LONG_SKILL
    return here if here.exists() else skills_dir() / "pour_water.sct"


def bundled() -> list[Path]:
    return sorted(p for p in skills_dir().glob("*.sct"))


def skills_bench(quick: bool = False, progress: Callable[[str], None] | None = None) -> dict:
    out: dict = {}
    try:
        from sctc.bench_runtime import bench_skill
    except ImportError:  # the runtime is not installed: front-end numbers only
        bench_skill = None
    for path in bundled():
        if progress:
            progress(f"skills.{path.stem}")
        entry: dict = {
            "lines": len(path.read_text().splitlines()),
            "parse_ms": cold_parse_ms(path, 5 if quick else 15),
        }
        res = check_file(path)
        if bench_skill is not None and res.skill is not None:
            try:
                entry.update(bench_skill(res.skill, n_steps=600 if quick else 8000))
            except Exception as exc:  # noqa: BLE001 - a bench failure is reported, not fatal
                entry["error"] = f"{type(exc).__name__}: {exc}"
        out[path.stem] = entry
    return out


def controller_section(quick: bool = False) -> dict | None:
    try:
        from sctc.control.bench import controller_bench
    except ImportError:
        return None
    return controller_bench(2000 if quick else 20000)


def scenes_section(quick: bool = False, progress=None) -> dict | None:
    try:
        from sctc.sim.bench import scene_bench
    except ImportError:
        return None
    out = {}
    for name in ("kitchen", "drawer", "door"):
        if progress:
            progress(f"scenes.{name}")
        try:
            out[name] = scene_bench(name, 1.0 if quick else 10.0)
        except Exception as exc:  # noqa: BLE001
            out[name] = {"error": f"{type(exc).__name__}: {exc}"}
    return out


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


def run_bench(
    quick: bool = False,
    sections: tuple[str, ...] = ("frontend", "skills", "controller", "scenes"),
    progress: Callable[[str], None] | None = None,
) -> dict:
    result: dict = {}
    if "episodes" in sections:
        from sctc.episode.speed import episodes_section

        result["episodes"] = episodes_section(quick, progress)
    if "frontend" in sections:
        if progress:
            progress("frontend")
        result["frontend"] = frontend_bench(5 if quick else 15)
    if "skills" in sections:
        result["skills"] = skills_bench(quick, progress)
    if "controller" in sections:
        if progress:
            progress("controller")
        c = controller_section(quick)
        if c is not None:
            result["controller"] = c
    if "scenes" in sections:
        s = scenes_section(quick, progress)
        if s is not None:
            result["scenes"] = s
    if "tablet" in sections:
        if progress:
            progress("tablet")
        from sctc.tablet.bench import tablet_bench

        result["tablet"] = tablet_bench(quick)
    if "cli" in sections:
        if progress:
            progress("cli")
        result["cli"] = cli_bench(quick)
    result["machine"] = {"python": sys.version.split()[0], "quick": quick}
    return result


# real-time targets for each scene, liquid included
SCENE_TARGETS = {"kitchen": 5.0, "drawer": 10.0, "door": 10.0}


def _scene_line(e: dict) -> str:
    s = f"{e['realtime_factor']:.1f}x real time"
    w = e.get("window_realtime_factor")
    if w:
        s += f" (1 s windows {w['min']:.1f}-{w['max']:.1f}x)"
    if "liquid_contacts" in e:
        s += f", {e['realtime_factor_one_core']:.1f}x counting both threads"
    if "slip_m" in e:
        s += f", slip {e['slip_m'] * 1e3:.1f} mm"
    if "reference_step_us" in e:
        s += f"; bare mj_step {e['reference_step_us']:.0f} us"
    if e.get("cycle") == "python":
        s += "; Python control cycle (the compiled one could not be built)"
    elif "python_cycle_realtime_factor" in e:
        s += f"; Python cycle {e['python_cycle_realtime_factor']:.1f}x"
    return s


def format_table(result: dict) -> str:
    lines = []
    quick = bool((result.get("machine") or {}).get("quick"))
    ep = result.get("episodes")
    if ep:
        from sctc.episode.speed import format_lines

        lines += format_lines(ep, quick)
    fe = result.get("frontend")
    if fe:
        lines.append(
            f"frontend  {fe['file']} ({fe['lines']} lines): parse {fe['parse_ms']:.1f} ms "
            "(target ≤ 100)"
        )
    for name, e in result.get("skills", {}).items():
        s = f"skills.{name:14s} {e['lines']:4d} lines  parse {e['parse_ms']:6.1f} ms"
        if "step_us" in e:
            s += (
                f"  compile {e['compile_ms']:6.1f} ms  load {e['load_ms']:5.1f} ms  "
                f"step p50 {e['step_us']['p50']:6.1f} us p99 {e['step_us']['p99']:6.1f} us  "
                f"baseline p50 {e['baseline_step_us']['p50']:6.1f} us  "
                f"violation {e['max_violation']:.1e} (baseline {e['baseline_max_violation']:.1e})"
            )
            if e.get("approach_cycles"):
                s += (
                    f"  approaching new hard rows {e['approach_cycles']} cycles "
                    f"(violation {e['approach_max_violation']:.1e}, decreasing)"
                )
        if "error" in e:
            s += f"  error: {e['error']}"
        lines.append(s)
    c = result.get("controller")
    if c:
        lines.append(
            f"controller step p50 {c['step_us']['p50']:.1f} us p99 {c['step_us']['p99']:.1f} us"
            " (target p50 ≤ 30)"
        )
    for name, e in (result.get("scenes") or {}).items():
        if "realtime_factor" not in e:
            lines.append(f"scenes.{name:8s} {e}")
            continue
        target = SCENE_TARGETS.get(name)
        span = " over 10 s; --quick times 1 s from a scene still settling" if quick else ""
        goal = f" (target ≥ {target:g}x{span})" if target else ""
        lines.append(f"scenes.{name:8s} {_scene_line(e)}{goal} [proxy: the arm tracks a sine]")
        for sub in ("liquid_moving", "liquid_moving_coupled"):
            if sub in e:
                also = goal if sub == "liquid_moving" else " (for comparison)"
                lines.append(f"scenes.{name}.{sub} {_scene_line(e[sub])}{also}")
    tb = result.get("tablet")
    if tb:
        a, w, p = tb["alone"], tb["watched"], tb["paced"]
        lines.append(
            f"tablet    loop cycle p50 {a['cycle_us']['p50']:.0f} us alone, "
            f"{w['cycle_us']['p50']:.0f} us with {w['clients']} tabs; slowdown "
            f"{tb['slowdown']:.3f}x; updates {tb['update_hz_min']} Hz per tab (target ≥ 10); "
            f"paced: {p['late_chunks']} late 10 ms chunks, {tb['paced_update_hz_min']} Hz"
        )
        br = tb.get("browser") or {}
        if br.get("measured"):
            lines.append(
                f"tablet.browser  Chromium showing the 3D view ({br['view_frames_hz']} frames/s, "
                f"{br['view_geoms']} geoms): loop {br['realtime']:.2f}x real time (target 1.0), "
                f"cycle p50 {br['cycle_us']['p50']:.0f} us, p99 {br['cycle_us']['p99']:.0f} us, "
                f"{br['late_chunks']} late 10 ms chunks"
            )
        elif br:
            lines.append(f"tablet.browser  not measured: {br['why']}")
    cl = result.get("cli")
    if cl:
        lines += _cli_lines(cl)
    return "\n".join(lines)


def _cli_lines(cl: dict) -> list[str]:
    lines = []
    for name, e in cl["commands"].items():
        s = f"cli.{name:16s} {e['argv']:34s} {e['wall_s']:6.3f} s"
        if e["target_s"] is None:
            s += f"  (the reference; median of {cl['runs']})"
        else:
            s += f"  {e['ratio']:5.1f}x python -c pass  (target ≤ {e['target_s']:g} s)"
        if e.get("exit_code"):
            s += f"  exit {e['exit_code']}: {e.get('error', '')[-200:]}"
        lines.append(s)
    if not cl.get("bytecode_cache", True):
        lines.append(
            "cli: PYTHONDONTWRITEBYTECODE is set: each run compiles sctc's sources again "
            "(an installed sctc has its .pyc files)"
        )
    return lines
