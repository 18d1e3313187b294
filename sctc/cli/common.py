"""What several commands share: diagnostics printed, skill files checked, ``--objects``."""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from sctc import __version__

if TYPE_CHECKING:
    from sctc.diagnostics import Diagnostic


def print_diags(
    diags: list[Diagnostic], sources: dict[str, str], fmt: str, stream=sys.stderr
) -> None:
    from sctc.diagnostics import render_json, render_sarif, render_text

    if fmt == "json":
        print(render_json(diags), file=sys.stdout)
    elif fmt == "sarif":
        print(render_sarif(diags, __version__), file=sys.stdout)
    elif diags:
        print(render_text(diags, sources), file=stream)


def check_files(args, run_lint: bool) -> tuple[int, list]:
    from sctc.verify import check_file

    results = []
    all_diags: list[Diagnostic] = []
    sources: dict[str, str] = {}
    worst = 0
    for f in args.files:
        res = check_file(
            f,
            run_lint=run_lint,
            extra_roots=tuple(args.path or ()),
            geometry=run_lint and not getattr(args, "fast", False),
        )
        results.append((f, res))
        all_diags += res.diagnostics
        sources.update(res.sources)
        if not res.ok:
            worst = 1
    print_diags(all_diags, sources, args.format)
    return worst, results


def add_files_arguments(c) -> None:
    """The arguments of the commands that check skill files (compile, lint)."""
    c.add_argument("files", nargs="+", metavar="SKILL", help=".sct or .yaml skill files")
    c.add_argument("--format", choices=("text", "json", "sarif"), default="text")
    c.add_argument(
        "--path",
        action="append",
        metavar="DIR",
        help="add a folder to the skill search path (imports)",
    )
    add_objects_option(c)


def add_objects_option(c) -> None:
    """``--objects DIR``: a folder of object class files (``*.yaml``), for any command."""
    c.add_argument(
        "--objects",
        action="append",
        metavar="DIR",
        help="add a folder of object class files (*.yaml) to the object database",
    )


def use_objects(args) -> None:
    """Put ``--objects`` folders on ``$SCTC_OBJECTS``, where every loader of classes (and
    the study's worker processes) finds them."""
    dirs = [str(Path(d).resolve()) for d in getattr(args, "objects", None) or ()]
    if dirs:
        old = os.environ.get("SCTC_OBJECTS", "")
        os.environ["SCTC_OBJECTS"] = os.pathsep.join(dirs + ([old] if old else []))
