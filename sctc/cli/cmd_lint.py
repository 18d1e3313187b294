"""``sctc lint``: check skills for mistakes (``--fast``: without the geometric pass)."""

from __future__ import annotations

import sys

from sctc.cli.common import add_files_arguments, check_files


def add_arguments(c) -> None:
    add_files_arguments(c)
    c.add_argument(
        "--fast",
        action="store_true",
        help="skip the geometric checks (which solve over the constraint set)",
    )


def run(args) -> int:
    from sctc.diagnostics import summary

    code, results = check_files(args, run_lint=True)
    if args.format == "text":
        diags = [d for _, r in results for d in r.diagnostics]
        print(
            summary(diags) if diags else f"{len(results)} file(s): no issues found",
            file=sys.stderr if diags else sys.stdout,
        )
    return code
