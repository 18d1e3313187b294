"""The Lark LALR parser for ``.sct`` files, built from ``grammar/sct.lark``."""

from __future__ import annotations

import hashlib
import os
import sys
from functools import lru_cache
from pathlib import Path

from lark import Lark
from lark.indenter import Indenter

from sctc.paths import grammar_dir


class SctIndenter(Indenter):
    """Turns leading whitespace into INDENT/DEDENT; newlines inside () and [] are ignored."""

    NL_type = "_NL"
    OPEN_PAREN_types = ["LPAR", "LSQB"]
    CLOSE_PAREN_types = ["RPAR", "RSQB"]
    INDENT_type = "_INDENT"
    DEDENT_type = "_DEDENT"
    tab_len = 8


def grammar_text() -> str:
    return (grammar_dir() / "sct.lark").read_text(encoding="utf-8")


def _cache_file(grammar: str) -> str | bool:
    """Where Lark keeps the analysed grammar (its LALR tables) between processes.

    Building the tables takes ~0.3 s, loading them ~30 ms: a command-line ``sctc fmt`` or
    ``sctc lint`` is mostly that. The file is in sctc's cache folder (``$SCTC_CACHE`` or
    ``~/.cache/sctc``, as for the C libraries); Lark checks a hash of the grammar, its
    options and the Lark and Python versions when it loads the file and rebuilds (and
    rewrites it) when they differ. No cache when the folder cannot be made."""
    try:
        base = Path(os.environ.get("SCTC_CACHE") or Path.home() / ".cache" / "sctc")
        base.mkdir(parents=True, exist_ok=True)
    except (OSError, RuntimeError):  # RuntimeError: no home folder
        return False
    from lark import __version__ as lark_version

    key = hashlib.sha256(grammar.encode("utf-8")).hexdigest()[:16]
    py = f"{sys.version_info[0]}{sys.version_info[1]}"
    return str(base / f"sct-parser-{key}-lark{lark_version}-py{py}.lark")


@lru_cache(maxsize=1)
def parser() -> Lark:
    """The parser (built once per process, its tables cached on disk: see _cache_file)."""
    grammar = grammar_text()
    return Lark(
        grammar,
        parser="lalr",
        postlex=SctIndenter(),
        propagate_positions=True,
        maybe_placeholders=True,
        cache=_cache_file(grammar),
    )
