"""``sctc bench``: the speed figures (task episodes first; ``--only`` sections)."""

from __future__ import annotations

import sys


def add_arguments(c) -> None:
    c.add_argument("--json", action="store_true", help="print the results as JSON")
    c.add_argument("--quick", action="store_true", help="short runs (a smoke test)")
    c.add_argument(
        "--only",
        metavar="SECTIONS",
        help="comma-separated: episodes, frontend, skills, controller, scenes, tablet, cli",
    )


def run(args) -> int:
    import json

    from sctc import bench

    sections = tuple(args.only.split(",")) if args.only else bench.SECTIONS

    def progress(msg: str) -> None:
        print(f"bench: {msg}", file=sys.stderr, flush=True)

    try:
        report = bench.run(sections, quick=args.quick, progress=progress)
    except ValueError as exc:
        print(f"sctc bench: error: {exc}", file=sys.stderr)
        return 2
    print(json.dumps(report.figures, indent=2) if args.json else report.table())
    return 0
