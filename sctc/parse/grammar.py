"""The Lark LALR parser for ``.sct`` files, built from ``grammar/sct.lark``."""

from __future__ import annotations

from functools import lru_cache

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


@lru_cache(maxsize=1)
def parser() -> Lark:
    """The parser (built once per process; building takes ~50 ms)."""
    return Lark(
        grammar_text(),
        parser="lalr",
        postlex=SctIndenter(),
        propagate_positions=True,
        maybe_placeholders=True,
    )
