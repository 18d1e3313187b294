"""``sctc fmt``: a .sct file in canonical form."""

from __future__ import annotations

import sys
from pathlib import Path

from sctc.cli.common import print_diags


def add_arguments(c) -> None:
    c.add_argument("files", nargs="+", metavar="SKILL")
    g = c.add_mutually_exclusive_group()
    g.add_argument("-i", "--in-place", action="store_true", help="rewrite the files")
    g.add_argument("--check", action="store_true", help="exit 1 if a file would change")


def run(args) -> int:
    from sctc.frontend.fmt import format_module
    from sctc.frontend.parse import parse_text
    from sctc.frontend.source import read

    worst = 0
    for f in args.files:
        if Path(f).suffix in (".yaml", ".yml"):
            print(
                f"{f}: sctc fmt formats .sct files; `sctc convert {f} -o FILE.sct` turns "
                "YAML into .sct",
                file=sys.stderr,
            )
            worst = 1
            continue
        src, diags = read(f)
        module = None
        if src is not None:
            module, diags = parse_text(src.text, src.path)
        if src is None or module is None:
            print_diags(diags, {src.path: src.text} if src else {}, "text")
            worst = 1
            continue
        out = format_module(module, src.text)
        if args.check:
            if out != src.text:
                print(f"{f}: would reformat", file=sys.stderr)
                worst = 1
        elif args.in_place:
            if out != src.text:
                Path(f).write_text(out, encoding="utf-8")
                print(f"{f}: reformatted")
        else:
            sys.stdout.write(out)
    return worst
