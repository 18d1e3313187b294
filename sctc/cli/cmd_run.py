"""``sctc run``: a skill on the simulated EDAN with a (simulated) user."""

from __future__ import annotations

import sys
from pathlib import Path

from sctc.cli.common import add_objects_option
from sctc.cli.episodes import add_pose_error, pose_error, run_task, task_for


def add_arguments(c) -> None:
    c.add_argument("skill", metavar="SKILL", help=".sct, .yaml or .sctc (or a task name)")
    c.add_argument("--task", help="the task (scene, objects, success) to run the skill as")
    c.add_argument("--world", metavar="FILE", help="a world file placing the scene's objects")
    c.add_argument(
        "--bind",
        action="append",
        metavar="ROLE=INSTANCE",
        help="bind a skill parameter to a world object (when its class fits several)",
    )
    add_objects_option(c)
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
    c.add_argument(
        "--video",
        nargs="?",
        const=True,
        default=False,
        metavar="FILE.mp4",
        help="record an H.264 MP4 at real time (default OUT/video.mp4; needs "
        "MUJOCO_GL=egl and pip install 'sctc[video]')",
    )
    c.add_argument(
        "--rerun",
        metavar="FILE.rrd",
        help="record the run for rerun: meshes and poses, the end-effector "
        "poses, the constraints, the phase, inputs and wrenches (pip install "
        "'sctc[rerun]')",
    )
    c.add_argument("--out", metavar="DIR", help="where to write the log, metrics and report")
    c.add_argument("--max-time", type=float, metavar="S", help="simulated time limit [s]")
    add_pose_error(c, "perception error on every object pose")
    c.add_argument(
        "--vary", action="store_true", help="move the task's objects in its ranges (by --seed)"
    )


def run(args) -> int:
    from sctc.episode import EpisodeError

    try:
        task = task_for(args.skill, args.task, args.world, args.bind)
    except (EpisodeError, OSError, ValueError) as exc:
        print(f"sctc run: {exc}", file=sys.stderr)
        return 1
    out = Path(args.out or f"runs/{task.name}-{args.control}-{args.seed}")
    out.mkdir(parents=True, exist_ok=True)
    err = pose_error(args)
    return run_task(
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
