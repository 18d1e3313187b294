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
