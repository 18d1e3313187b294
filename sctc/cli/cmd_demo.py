"""``sctc demo``: pour water in the kitchen with a simulated user."""

from __future__ import annotations

import sys
from pathlib import Path

from sctc.cli.episodes import run_task


def add_arguments(c) -> None:
    c.add_argument("--out", default="runs/demo", metavar="DIR")
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--video", action="store_true")


def run(args) -> int:
    from sctc.episode import TASKS

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(
        "sctc demo: pour water in the kitchen, shared control, a simulated spacemouse user",
        file=sys.stderr,
    )
    return run_task(
        TASKS["pour_water"], "spacemouse", "shared", args.seed, out, False, args.video, None, None
    )
