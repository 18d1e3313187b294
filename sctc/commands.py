"""Commands beyond the front end: `sctc run`, `sctc demo`, `sctc study`, `sctc bench`.

`sctc` imports this module to register the commands' arguments, for every command: at module
level it imports the standard library only (and little of it); each command imports the
runtime and the simulation when it runs.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path


def cmd_bench(args) -> int:
    import json

    from sctc.bench import format_table, run_bench

    sections = (
        tuple(args.only.split(","))
        if args.only
        else ("episodes", "frontend", "skills", "controller", "scenes", "tablet", "cli")
    )

    def progress(msg: str) -> None:
        print(f"bench: {msg}", file=sys.stderr, flush=True)

    result = run_bench(quick=args.quick, sections=sections, progress=progress)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(format_table(result))
    return 0


# ------------------------------------------------------------------------------ run


def _task_for(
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
        from sctc.frontend import check_file

        res = check_file(path, run_lint=False)
        if res.skill is None:
            raise EpisodeError(
                f"{path} does not compile:\n" + render_text(res.diagnostics, res.sources)
            )
    if task_name is None:
        if res is not None:
            task_name = res.skill.name
        elif path.suffix == ".sctc" or path.is_dir():
            from sctc import artifact

            task_name = str(artifact.read_manifest(path).get("name", path.stem))
        else:
            task_name = skill
        if task_name not in TASKS and res is not None and (world or binds):
            return _world_task(res.skill, path, world, binds or [])
    if task_name not in TASKS:
        from sctc.episode.tasks import broken_tasks

        if task_name in broken_tasks():
            from sctc.episode.episode import _missing_task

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


def _world_task(skill, path: Path, world: str | None, binds: list[str]):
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
    return task_for_world(skill, path, wfile.path, wfile.scene, binding.roles)


def _live(progress_every: float = 0.5, width: int = 20):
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


def _run(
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
            progress=_live(),
            world=world,
            pose_error=pose_error,
            vary_seed=seed if vary else None,
            rerun=rerun,
        )
    except (EpisodeError, StartError, ValueError, ImportError, OSError, KeyError,
            VideoError, RerunError) as exc:  # fmt: skip
        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f"\nsctc run: {msg}", file=sys.stderr)
        return 1
    if sys.stderr.isatty():
        sys.stderr.write("\n")
    report = _report(task, out)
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


def _report(task, out: Path) -> Path | None:
    """The run's report, with the skill's diagram when its source is at hand."""
    from sctc.report import write_report

    skill, source, name = None, "", ""
    path = Path(str(task.skill))
    if not path.is_absolute():
        from sctc.paths import skills_dir

        path = skills_dir() / path
    if path.suffix in (".sct", ".yaml", ".yml") and path.exists():
        from sctc.frontend import check_file

        res = check_file(path, run_lint=False)
        skill, source, name = res.skill, res.sources.get(str(path), ""), path.name
    try:
        return write_report(out, skill, task.name.replace("_", " "), source, name)
    except (OSError, KeyError, ValueError) as exc:
        print(f"sctc run: no report ({exc})", file=sys.stderr)
        return None


def cmd_run(args) -> int:
    from sctc.episode import EpisodeError

    try:
        task = _task_for(args.skill, args.task, args.world, args.bind)
    except (EpisodeError, OSError, ValueError) as exc:
        print(f"sctc run: {exc}", file=sys.stderr)
        return 1
    out = Path(args.out or f"runs/{task.name}-{args.control}-{args.seed}")
    out.mkdir(parents=True, exist_ok=True)
    err = _pose_error(args)
    return _run(
        task,
        args.user,
        args.control,
        args.seed,
        out,
        args.viewer,
        args.video,
        args.max_time,
        args.world,
        err,
        args.vary,
        args.rerun,
    )


def cmd_demo(args) -> int:
    from sctc.episode import TASKS

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(
        "sctc demo: pour water in the kitchen, shared control, a simulated spacemouse user",
        file=sys.stderr,
    )
    return _run(
        TASKS["pour_water"], "spacemouse", "shared", args.seed, out, False, args.video, None, None
    )


def cmd_study(args) -> int:
    import json
    import sys

    from sctc.study import ProgressBar, format_table, parse_shard, run_study

    tasks = (
        tuple(args.tasks.split(",")) if args.tasks else ("pour_water", "open_drawer", "open_door")
    )
    try:
        shard_of = parse_shard(args.shard) if args.shard else None
        result = run_study(
            tasks=tasks,
            trials=args.trials,
            profiles=tuple(args.profiles.split(",")),
            workers=args.workers,
            seed=args.seed,
            controls=tuple(args.controls.split(",")),
            progress=ProgressBar(),
            max_time_s=args.max_time,
            out_dir=args.out,
            pose_error=_pose_error(args),
            vary=args.vary,
            backend=args.backend,
            address=args.address,
            results=args.results,
            shard_of=shard_of,
        )
    except (ValueError, RuntimeError) as exc:
        print(f"sctc study: error: {exc}", file=sys.stderr)
        return 2
    if args.report:
        from sctc.study.report import write_report

        path = write_report(result, args.report)
        print(f"report: {path}", file=sys.stderr)
    if args.json:
        print(
            json.dumps({k: v for k, v in result.items() if k != "trials"}, indent=2, default=float)
        )
    else:
        print(format_table(result))
    return 0


def _add_pose_error(c, help_: str) -> None:
    c.add_argument("--pose-error", type=float, nargs=2, metavar=("CM", "DEG"), help=help_)


def _pose_error(args) -> tuple[float, float]:
    """``--pose-error CM DEG`` as (position [m], angle [rad])."""
    if not args.pose_error:
        return (0.0, 0.0)
    return (args.pose_error[0] / 100.0, math.radians(args.pose_error[1]))


def _objects_option(c) -> None:
    from sctc.cli import add_objects_option

    add_objects_option(c)


def register(sub) -> None:
    c = sub.add_parser("run", help="run a skill on the simulated EDAN with a user")
    c.add_argument("skill", metavar="SKILL", help=".sct, .yaml or .sctc (or a task name)")
    c.add_argument("--task", help="the task (scene, objects, success) to run the skill as")
    c.add_argument("--world", metavar="FILE", help="a world file placing the scene's objects")
    c.add_argument(
        "--bind",
        action="append",
        metavar="ROLE=INSTANCE",
        help="bind a skill parameter to a world object (when its class fits several)",
    )
    _objects_option(c)
    c.add_argument(
        "--user",
        default="spacemouse",
        help="spacemouse or semg (a simulated user: the generic one under shared control), "
        "generic:spacemouse, generic:semg, replay:FILE, device:spacemouse or device:gamepad; "
        "a simulated user takes @novice, @regular (the default) or @expert",
    )
    c.add_argument("--control", choices=("shared", "manual"), default="shared")
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--viewer", action="store_true", help="open MuJoCo's interactive viewer")
    c.add_argument("--video", nargs="?", const=True, default=False, metavar="FILE.mp4",
                   help="record an H.264 MP4 at real time (default OUT/video.mp4; needs "
                   "MUJOCO_GL=egl and pip install 'sctc[video]')")  # fmt: skip
    c.add_argument("--rerun", metavar="FILE.rrd",
                   help="record the run for rerun: meshes and poses, the end-effector "
                   "poses, the constraints, the phase, inputs and wrenches (pip install "
                   "'sctc[rerun]')")  # fmt: skip
    c.add_argument("--out", metavar="DIR", help="where to write the log, metrics and report")
    c.add_argument("--max-time", type=float, metavar="S", help="simulated time limit [s]")
    _add_pose_error(c, "perception error on every object pose")
    c.add_argument(
        "--vary", action="store_true", help="move the task's objects in its ranges (by --seed)"
    )
    c.set_defaults(fn=cmd_run)

    c = sub.add_parser("demo", help="pour water in the kitchen with a simulated user")
    c.add_argument("--out", default="runs/demo", metavar="DIR")
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--video", action="store_true")
    c.set_defaults(fn=cmd_demo)

    c = sub.add_parser("study", help="the pilot study in simulation: shared vs manual control")
    c.add_argument("--trials", type=int, default=3)
    c.add_argument("--profiles", default="spacemouse",
                   help="comma-separated: spacemouse,semg (PROFILE@novice, @regular or "
                   "@expert: the user's experience)")  # fmt: skip
    c.add_argument("--tasks", help="comma-separated (default: the paper's three)")
    c.add_argument("--controls", default="shared,manual")
    c.add_argument("--workers", type=int, default=2)
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--max-time", type=float, metavar="S")
    c.add_argument("--out", metavar="DIR", help="keep every trial's files here")
    _add_pose_error(c, "perception error on every object pose, in every trial")
    c.add_argument(
        "--vary", action="store_true", help="move each task's objects in its ranges, per seed"
    )
    c.add_argument("--backend", choices=("local", "ray"), default="local",
                   help="where trials run: local processes, or Ray tasks (pip install "
                   "'sctc[ray]')")  # fmt: skip
    c.add_argument("--address", metavar="ADDR",
                   help="the Ray cluster to run on (auto, or ray://HEAD:10001); default: a "
                   "local Ray of --workers CPUs")  # fmt: skip
    c.add_argument("--results", metavar="FILE.jsonl",
                   help="append each trial's record here as it finishes; a rerun skips the "
                   "trials the file holds (resume)")  # fmt: skip
    c.add_argument("--shard", metavar="K/N", help="run only the K-th of N interleaved shards")
    c.add_argument("--report", metavar="DIR",
                   help="write an HTML report with plots and the paper's Table I here")  # fmt: skip
    c.add_argument("--json", action="store_true")
    c.set_defaults(fn=cmd_study)

    c = sub.add_parser("bench", help="measure parse, compile, step, controller and scene speed")
    c.add_argument("--json", action="store_true", help="print the results as JSON")
    c.add_argument("--quick", action="store_true", help="short runs (a smoke test)")
    c.add_argument(
        "--only",
        metavar="SECTIONS",
        help="comma-separated: episodes, frontend, skills, controller, scenes, tablet, cli",
    )
    c.set_defaults(fn=cmd_bench)
