"""``sctc convert``: between the paper's YAML and .sct."""

from __future__ import annotations

import sys
from pathlib import Path

from sctc.cli.common import print_diags


def add_arguments(c) -> None:
    c.add_argument("file", metavar="SKILL")
    c.add_argument("-o", "--output", metavar="OUT")
    c.add_argument("--to", choices=("sct", "yaml"))


def run(args) -> int:
    from sctc.frontend.analyze.program import load_module
    from sctc.frontend.fmt import format_module
    from sctc.frontend.yamlskill.exporter import to_yaml

    src = Path(args.file)
    module, text, diags = load_module(src)
    if module is None or any(d.is_error for d in diags):
        print_diags(diags, {str(src): text or ""}, "text")
        return 1
    out = Path(args.output) if args.output else None
    to = args.to or (
        out.suffix.lstrip(".") if out else ("sct" if module.kind == "yaml" else "yaml")
    )
    if to in ("yml",):
        to = "yaml"
    if to not in ("sct", "yaml"):
        print(f"sctc convert: cannot convert to `{to}`; use .sct or .yaml", file=sys.stderr)
        return 2
    result = (
        format_module(module, text if module.kind == "sct" else None)
        if to == "sct"
        else to_yaml(module)
    )
    if out:
        out.write_text(result, encoding="utf-8")
        print(f"{src} -> {out}")
    else:
        sys.stdout.write(result)
    return 0
