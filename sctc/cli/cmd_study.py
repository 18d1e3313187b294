"""``sctc study``: the pilot study in simulation, shared against manual control."""

from __future__ import annotations

from sctc.cli.episodes import add_pose_error, pose_error


def add_arguments(c) -> None:
    c.add_argument("--trials", type=int, default=3)
    c.add_argument(
        "--profiles",
        default="spacemouse",
        help="comma-separated: spacemouse,semg (PROFILE@novice, @regular or "
        "@expert: the user's experience)",
    )
    c.add_argument("--tasks", help="comma-separated (default: the paper's three)")
    c.add_argument("--controls", default="shared,manual")
    c.add_argument("--workers", type=int, default=2)
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--max-time", type=float, metavar="S")
    c.add_argument("--out", metavar="DIR", help="keep every trial's files here")
    add_pose_error(c, "perception error on every object pose, in every trial")
    c.add_argument(
        "--vary", action="store_true", help="move each task's objects in its ranges, per seed"
    )
    c.add_argument(
        "--backend",
        choices=("local", "ray"),
        default="local",
        help="where trials run: local processes, or Ray tasks (pip install 'sctc[ray]')",
    )
    c.add_argument(
        "--address",
        metavar="ADDR",
        help="the Ray cluster to run on (auto, or ray://HEAD:10001); default: a "
        "local Ray of --workers CPUs",
    )
    c.add_argument(
        "--results",
        metavar="FILE.jsonl",
        help="append each trial's record here as it finishes; a rerun skips the "
        "trials the file holds (resume)",
    )
    c.add_argument("--shard", metavar="K/N", help="run only the K-th of N interleaved shards")
    c.add_argument(
        "--report",
        metavar="DIR",
        help="write an HTML report with plots and the paper's Table I here",
    )
    c.add_argument("--json", action="store_true")


def run(args) -> int:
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
            pose_error=pose_error(args),
            vary=args.vary,
            backend=args.backend,
            address=args.address,
            results=args.results,
            shard_of=shard_of,
        )
    except (ValueError, RuntimeError) as exc:
        print(f"sctc study: error: {exc}", file=sys.stderr)
        return 2
    tm = result["timing"]
    print(
        f"study: {tm['trials_run']} trials run in {tm['wall_time_s'] / 60:.1f} min of wall time, "
        f"{tm['cpu_time_s']:.0f} s of CPU, the episodes {tm['episodes_wall_time_s']:.0f} s",
        file=sys.stderr,
    )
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
