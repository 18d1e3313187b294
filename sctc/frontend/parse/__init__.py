"""Parsing ``.sct`` text into the AST, with located, named syntax errors."""

from __future__ import annotations

from functools import lru_cache

from lark.exceptions import (
    UnexpectedCharacters,
    UnexpectedEOF,
    UnexpectedInput,
    UnexpectedToken,
    VisitError,
)
from lark.indenter import DedentError

from sctc.diagnostics import Diagnostic, error
from sctc.frontend.parse import ast
from sctc.frontend.parse.build import AstBuilder, BuildError
from sctc.frontend.parse.errors import SYNTAX_EXAMPLES
from sctc.frontend.parse.grammar import parser
from sctc.ir import Span

MAX_NESTING = 64  # brackets and `not`s deep; real skills use fewer than 5

_TOKEN_WORDS = {
    "_NL": "end of line",
    "_INDENT": "an indented block",
    "_DEDENT": "end of block",
    "$END": "end of file",
    "NAME": "a name",
    "NUMBER": "a number",
    "UNIT": "a unit",
    "STRING": "a quoted path",
    "CMP": "a comparison",
    "LPAR": "`(`",
    "RPAR": "`)`",
    "LSQB": "`[`",
    "RSQB": "`]`",
    "COMMA": "`,`",
    "COLON": "`:`",
    "DOT": "`.`",
    "MINUS": "`-`",
    "PLUS": "`+`",
    "STAR": "`*`",
    "SLASH": "`/`",
    "EQUAL": "`=`",
    "__ANON_0": "`->`",
}


def _describe_expected(expected: set[str]) -> str:
    words = sorted({_TOKEN_WORDS.get(e, f"`{e.lower()}`") for e in expected})
    if len(words) > 6:
        words = words[:6] + ["..."]
    return ", ".join(words)


def _nesting_check(text: str, path: str) -> Diagnostic | None:
    depth = 0
    line, col = 1, 0
    for ch in text:
        col += 1
        if ch == "\n":
            line, col = line + 1, 0
        elif ch in "([":
            depth += 1
            if depth > MAX_NESTING:
                return error(
                    "nesting-too-deep",
                    f"brackets nested more than {MAX_NESTING} deep",
                    Span(path, line, col),
                    "split the expression, or define a named frame or block",
                )
        elif ch in ")]":
            depth = max(0, depth - 1)
    if text.count(" not ") > 4 * MAX_NESTING:
        return error("nesting-too-deep", "too many `not`s", Span(path, 1, 1))
    return None


@lru_cache(maxsize=1)
def _example_states() -> tuple[tuple[str, int, frozenset, str], ...]:
    """(code, LALR state, accepted tokens, token type) of every example in the table."""
    out = []
    for code, (_, _, examples) in SYNTAX_EXAMPLES.items():
        for text in examples:
            try:
                parser().parse(text)
            except UnexpectedInput as ut:
                st = getattr(ut, "state", None)
                if st is not None:
                    tok = getattr(ut, "token", None)
                    out.append(
                        (
                            code,
                            st.position,
                            frozenset(getattr(ut, "accepts", None) or ()),
                            getattr(tok, "type", ""),
                        )
                    )
    return tuple(out)


def _match_example(exc: UnexpectedInput) -> str | None:
    """Name the error by the examples that fail in the same parser state.

    Like Lark's ``match_examples``, but comparing only the LALR state (not the stack depth),
    so that the text before the error (comments, other phases) does not matter.
    """
    st = getattr(exc, "state", None)
    if st is None:
        return None
    accepts = frozenset(getattr(exc, "accepts", None) or ())
    tok = getattr(getattr(exc, "token", None), "type", "")
    same = [
        (code, t)
        for code, position, acc, t in _example_states()
        if position == st.position and (not acc or not accepts or acc == accepts)
    ]
    for code, t in same:
        if t == tok:
            return code
    return same[0][0] if same else None


def _syntax_error(exc: UnexpectedInput, text: str, path: str) -> Diagnostic:
    line = getattr(exc, "line", 0) or 0
    col = getattr(exc, "column", 0) or 0
    if line <= 0:  # end of file
        lines = text.splitlines() or [""]
        line, col = len(lines), len(lines[-1]) + 1
    span = Span(path, line, col)
    code = _match_example(exc)
    if code:
        msg, hint, _ = SYNTAX_EXAMPLES[code]
        return error(code, msg, span, hint)
    if isinstance(exc, UnexpectedCharacters):
        ch = text.splitlines()[line - 1][col - 1 : col] if line - 1 < len(text.splitlines()) else ""
        return error("unexpected-character", f"unexpected character `{ch}`", span)
    if isinstance(exc, UnexpectedEOF):
        return error(
            "unexpected-eof",
            "the file ends in the middle of a statement",
            span,
            "close every `(` and `[`",
        )
    if isinstance(exc, UnexpectedToken):
        tok = exc.token
        got = (
            "end of line"
            if tok.type == "_NL"
            else ("end of file" if tok.type == "$END" else f"`{tok}`")
        )
        if tok.type == "_INDENT":
            return error(
                "unexpected-indent",
                "this line is indented more than the one before",
                span,
                "align it with the statement above",
            )
        if tok.type == "_DEDENT":
            got = "end of block"
        return error(
            "syntax", f"unexpected {got}; expected {_describe_expected(exc.expected)}", span
        )
    return error("syntax", str(exc).splitlines()[0], span)


def parse_text(text: str, path: str) -> tuple[ast.Module | None, list[Diagnostic]]:
    """Parse ``.sct`` source; never raises on bad input."""
    if not text.endswith("\n"):
        text += "\n"
    deep = _nesting_check(text, path)
    if deep:
        return None, [deep]
    try:
        tree = parser().parse(text)
    except DedentError as exc:
        msg = str(exc)
        line = 0
        # find the offending line: the first whose indentation matches no open block
        stack = [0]
        for i, raw in enumerate(text.splitlines(), 1):
            s = raw.split("#", 1)[0]
            if not s.strip():
                continue
            ind = len(raw) - len(raw.lstrip(" \t"))
            if ind > stack[-1]:
                stack.append(ind)
            else:
                while ind < stack[-1]:
                    stack.pop()
                if ind != stack[-1]:
                    line = i
                    break
        return None, [
            error(
                "bad-dedent",
                "this line's indentation matches no enclosing block",
                Span(path, line or 1, 1),
                msg.split(".")[0],
            )
        ]
    except UnexpectedInput as exc:
        return None, [_syntax_error(exc, text, path)]
    except RecursionError:
        return None, [
            error("nesting-too-deep", "the file is nested too deeply to parse", Span(path, 1, 1))
        ]
    try:
        module = AstBuilder(path, text).transform(tree)
    except VisitError as exc:
        orig = exc.orig_exc
        if isinstance(orig, BuildError):
            return None, [error(orig.code, orig.message, orig.span, orig.hint)]
        if isinstance(orig, RecursionError):
            return None, [
                error("nesting-too-deep", "an expression is nested too deeply", Span(path, 1, 1))
            ]
        # a bug in the AST builder must not become a traceback for the author
        meta = getattr(getattr(exc, "obj", None), "meta", None)
        where = Span(path, getattr(meta, "line", 1) or 1, getattr(meta, "column", 1) or 1)
        return None, [
            error(
                "internal",
                f"sctc could not build this construct ({orig!r}); please report it",
                where,
            )
        ]
    except RecursionError:
        return None, [
            error("nesting-too-deep", "an expression is nested too deeply", Span(path, 1, 1))
        ]
    return module, []
