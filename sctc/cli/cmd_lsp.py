"""``sctc lsp``: the language server, over stdio (the ``lsp`` extra)."""

from __future__ import annotations

import sys


def add_arguments(c) -> None:
    pass


def run(args) -> int:
    try:
        from sctc.lsp.server import main as serve
    except ImportError as exc:
        print(f"sctc lsp: needs the lsp extra: pip install 'sctc[lsp]' ({exc})", file=sys.stderr)
        return 2
    return serve()
