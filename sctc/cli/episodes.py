"""What the commands that run episodes share (run, demo, study): the task a skill runs as,
the run itself with its progress line and report, ``--pose-error``.

At module level the standard library only: each function imports the runtime and the
simulation when it runs."""

from __future__ import annotations

import math
import sys
from pathlib import Path


def task_for(
    skill: str,
    task_name: str | None,
    world: str | None = None,
    binds: list[str] | None = None,
):
    """The task a skill file runs as: `--task`, else the bundled task of the same name, else
    (with `--world`) the skill in that world, its roles bound by class (`--bind`)."""
    import dataclasses

    from sctc.episode import TASKS, EpisodeError

    path = Path(skill)
    res = None
    if path.suffix in (".sct", ".yaml", ".yml", ".sctc") and not path.exists():
        raise EpisodeError(f"cannot read {path}: no such file")
    if path.suffix in (".sct", ".yaml", ".yml"):
        from sctc.diagnostics import render_text
        from sctc.verify import check_file

        res = check_file(path, run_lint=False)
        if res.skill is None:
            raise EpisodeError(
                f"{path} does not compile:\n" + render_text(res.diagnostics, res.sources)
            )
    if task_name is None:
        if res is not None and res.skill is not None:
            task_name = res.skill.name
        elif path.suffix == ".sctc" or path.is_dir():
            from sctc import artifact

            task_name = str(artifact.read_manifest(path).get("name", path.stem))
        else:
            task_name = skill
        if task_name not in TASKS and res is not None and (world or binds):
            return world_task(res.skill, path, world, binds or [])
    if task_name not in TASKS:
        from sctc.episode.tasks import broken_tasks

        if task_name in broken_tasks():
            from sctc.episode.prepare import _missing_task

            raise EpisodeError(_missing_task(task_name, sorted(TASKS)))
        raise EpisodeError(
            f"no task runs skill `{task_name}`: run it in a world with --world FILE (its "
            "roles are bound by class), or name a task with --task "
            f"({', '.join(sorted(TASKS))})"
        )
    task = TASKS[task_name]
    if path.exists():
        task = dataclasses.replace(task, skill=path.resolve())
    return task


def world_task(skill, path: Path, world: str | None, binds: list[str]):
    """Any skill in any world: its roles bound to the world's objects by class; success is
    the skill's `success` phase. Problems are located diagnostics."""
    from sctc.diagnostics import has_errors, read_sources, render_text, sort_key
    from sctc.episode import EpisodeError
    from sctc.episode.tasks import task_for_world
    from sctc.objects.binding import bind_roles, parse_binds
    from sctc.objects.db import load_db_checked
    from sctc.objects.world import load_world

    if world is None:
        raise EpisodeError(f"skill `{skill.name}` needs a world to run in: add --world FILE")
    db, diags = load_db_checked()
    wfile, wd = load_world(world, db)
    diags += wd
    chosen, bd = parse_binds(binds)
    diags += bd
    if wfile is not None and not has_errors(diags):
        if wfile.scene is None:
            from sctc.diagnostics import error
            from sctc.ir import Span

            diags.append(
                error(
                    "no-scene",
                    "the world names no scene to run in",
                    Span(wfile.path, 1, 1),
                    "add `scene: kitchen` (or drawer, door, edan)",
                )
            )
        else:
            binding = bind_roles(skill, wfile, wfile.db or db, chosen)
            diags += list(binding.diagnostics)
    if wfile is None or has_errors(diags):
        text = render_text(sorted(diags, key=sort_key), read_sources(diags)).rstrip()
        raise EpisodeError(f"`{skill.name}` cannot run in {world}:\n{text}")
    assert wfile.scene is not None  # a world with no scene is a diagnostic above
    return task_for_world(skill, path, wfile.path, wfile.scene, binding.roles)


def live(progress_every: float = 0.5, width: int = 20):
    """A progress line: on a terminal a bar of the simulated time against the task's
    timeout, rewritten in place; a line every 5 s otherwise."""
    tty = sys.stderr.isatty()
    every = progress_every if tty else 5.0
    state = {"last": -1e9}

    def show(info: dict) -> None:
        t = float(info.get("time", 0.0))
        if t - state["last"] < every:
            return
        state["last"] = t
        pct = 100 * float(info.get("progress", 0.0))
        rt = info.get("realtime")
        line = f"  t = {t:6.1f} s   phase {info.get('phase', '?'):<12s}  {pct:5.1f} %"
        limit = info.get("timeout")
        if tty and limit:
            n = min(width, int(width * t / float(limit)))
            line = f"  [{'#' * n}{'.' * (width - n)}] of {float(limit):.0f} s" + line[1:]
        if rt:
            line += f"   {rt:.1f}x real time"
        sys.stderr.write(("\r" + line) if tty else (line + "\n"))
        sys.stderr.flush()

    return show


def run_task(
    task,
    user_spec: str,
    control: str,
    seed: int,
    out: Path,
    viewer: bool,
    video: bool | str,
    max_time: float | None,
    world: str | None,
    pose_error=(0.0, 0.0),
    vary: bool = False,
    rerun: str | None = None,
) -> int:
    from sctc.episode import EpisodeError, run_episode
    from sctc.episode.rerun_log import RerunError
    from sctc.episode.start import StartError
    from sctc.episode.video import VideoError
    from sctc.users import make_user

    try:
        user = make_user(user_spec, seed)
        res = run_episode(
            task,
            user,
            control=control,
            seed=seed,
            out_dir=out,
            max_time_s=max_time,
            viewer=viewer,
            video=video,
            progress=live(),
            world=world,
            pose_error=pose_error,
            vary_seed=seed if vary else None,
            rerun=rerun,
        )
    except (
        EpisodeError,
        StartError,
        ValueError,
        ImportError,
        OSError,
        KeyError,
        VideoError,
        RerunError,
    ) as exc:
        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f"\nsctc run: {msg}", file=sys.stderr)
        return 1
    if sys.stderr.isatty():
        sys.stderr.write("\n")
    report = run_report(task, out)
    m = res.metrics
    print(
        f"{task.name} ({control}, {user_spec}, seed {seed}): "
        f"{'success' if res.success else 'failure'} ({res.reason}) in "
        f"{m.get('completion_time_s', float('nan')):.1f} s"
    )
    keys = (
        "liquid_in_target_fraction",
        "liquid_spilled_fraction",
        "mode_switches",
        "safety_trips",
        "max_constraint_violation",
        "input_effort",
    )
    for k in keys:
        if k in m:
            v = m[k]
            print(f"  {k}: {v:.4g}" if isinstance(v, float) else f"  {k}: {v}")
    print(
        f"  wrote {out}/: log.npz, events.json, metrics.json"
        + (", video" if res.video_path else "")
        + (f", {report.name}" if report else "")
    )
    return 0 if res.success else 1


def run_report(task, out: Path) -> Path | None:
    """The run's report, with the skill's diagram when its source is at hand."""
    from sctc.report import write_report

    skill, source, name = None, "", ""
    path = Path(str(task.skill))
    if not path.is_absolute():
        from sctc.paths import skills_dir

        path = skills_dir() / path
    if path.suffix in (".sct", ".yaml", ".yml") and path.exists():
        from sctc.verify import check_file

        res = check_file(path, run_lint=False)
        skill, source, name = res.skill, res.sources.get(str(path), ""), path.name
    try:
        return write_report(out, skill, task.name.replace("_", " "), source, name)
    except (OSError, KeyError, ValueError) as exc:
        print(f"sctc run: no report ({exc})", file=sys.stderr)
        return None


def add_pose_error(c, help_: str) -> None:
    c.add_argument("--pose-error", type=float, nargs=2, metavar=("CM", "DEG"), help=help_)


def pose_error(args) -> tuple[float, float]:
    """``--pose-error CM DEG`` as (position [m], angle [rad])."""
    if not args.pose_error:
        return (0.0, 0.0)
    return (args.pose_error[0] / 100.0, math.radians(args.pose_error[1]))
