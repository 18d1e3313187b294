"""``sctc viz``: a skill's phases and transitions as DOT, SVG, Mermaid or HTML."""

from __future__ import annotations

import sys
from pathlib import Path

from sctc.cli.common import print_diags


def add_arguments(c) -> None:
    c.add_argument("file", metavar="SKILL")
    c.add_argument("--format", choices=("dot", "svg", "mermaid", "html"), default="html")
    c.add_argument("-o", "--output", metavar="FILE")


def run(args) -> int:
    from sctc.verify import check_file
    from sctc.viz import GraphvizMissing, build_graph, to_dot, to_html, to_mermaid, to_svg

    res = check_file(args.file)
    if res.skill is None:
        print_diags(res.diagnostics, res.sources, "text")
        if res.ok:
            print(f"{args.file}: a library file has no skill to draw", file=sys.stderr)
        return 1
    g = build_graph(res.skill)
    try:
        if args.format == "dot":
            out = to_dot(g)
        elif args.format == "mermaid":
            out = to_mermaid(g)
        elif args.format == "svg":
            out = to_svg(g)
        else:
            out = to_html(g, res.sources.get(str(args.file), ""), str(args.file))
    except GraphvizMissing as exc:
        print(f"sctc viz: {exc}", file=sys.stderr)
        return 1
    if args.output:
        Path(args.output).write_text(out, encoding="utf-8")
        print(f"{args.file} -> {args.output}")
    else:
        sys.stdout.write(out)
    return 0
