"""Commands beyond the front end: `sctc bench` (and, as they land, run, demo, study)."""

from __future__ import annotations

import json
import sys


def cmd_bench(args) -> int:
    from sctc.bench import format_table, run_bench

    sections = (
        tuple(args.only.split(",")) if args.only else ("frontend", "skills", "controller", "scenes")
    )

    def progress(msg: str) -> None:
        print(f"bench: {msg}", file=sys.stderr, flush=True)

    result = run_bench(quick=args.quick, sections=sections, progress=progress)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(format_table(result))
    return 0


def register(sub) -> None:
    c = sub.add_parser("bench", help="measure parse, compile, step, controller and scene speed")
    c.add_argument("--json", action="store_true", help="print the results as JSON")
    c.add_argument("--quick", action="store_true", help="short runs (a smoke test)")
    c.add_argument(
        "--only", metavar="SECTIONS", help="comma-separated: frontend, skills, controller, scenes"
    )
    c.set_defaults(fn=cmd_bench)
