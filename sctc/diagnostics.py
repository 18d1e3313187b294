"""Diagnostics: located errors and warnings, rendered mypy-style or as JSON.

``path:line:col: error: message [code]`` followed by the source line and a caret, and a
``hint:`` line when there is a suggestion.
"""

from __future__ import annotations

import difflib
import json
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass

from sctc.ir import Span
from sctc.paths import diagnostics_doc_uri

ERROR = "error"
WARNING = "warning"
NOTE = "note"


@dataclass(frozen=True)
class Diagnostic:
    severity: str
    code: str
    message: str
    span: Span | None = None
    hint: str | None = None

    @property
    def is_error(self) -> bool:
        return self.severity == ERROR


def error(code: str, message: str, span: Span | None, hint: str | None = None) -> Diagnostic:
    return Diagnostic(ERROR, code, message, span, hint)


def warning(code: str, message: str, span: Span | None, hint: str | None = None) -> Diagnostic:
    return Diagnostic(WARNING, code, message, span, hint)


def did_you_mean(name: str, candidates: Iterable[str]) -> str | None:
    """A hint naming the closest candidate, or None."""
    close = difflib.get_close_matches(name, sorted(set(candidates)), n=1, cutoff=0.6)
    return f"did you mean `{close[0]}`?" if close else None


def has_errors(diags: Iterable[Diagnostic]) -> bool:
    return any(d.is_error for d in diags)


def sort_key(d: Diagnostic) -> tuple:
    s = d.span
    return (s.path, s.line, s.column) if s else ("", 0, 0)


def render_text(diags: Sequence[Diagnostic], sources: dict[str, str] | None = None) -> str:
    """Render diagnostics as text; ``sources`` maps a path to its text for the caret line."""
    sources = sources or {}
    out: list[str] = []
    for d in diags:
        s = d.span
        if s is None:
            loc = ""
        elif s.line <= 0:
            loc = f"{s.path}: "
        else:
            loc = f"{s.path}:{s.line}:{s.column}: "
        out.append(f"{loc}{d.severity}: {d.message} [{d.code}]")
        if s and s.path in sources and s.line > 0:
            lines = sources[s.path].splitlines()
            if s.line <= len(lines):
                src = lines[s.line - 1].expandtabs(1)
                if len(src) > 200:
                    start = max(0, s.column - 100)
                    src = src[start : start + 200]
                    col = s.column - start
                else:
                    col = s.column
                width = 1
                rest = max(1, len(src.rstrip()) - col + 1)
                if s.end_line == s.line and s.end_column > s.column:
                    width = min(s.end_column - s.column, rest)
                elif s.end_line > s.line:
                    width = rest  # the statement runs to the end of the line (or beyond)
                out.append(f"    {src}")
                out.append("    " + " " * max(0, col - 1) + "^" * max(1, width))
        if d.hint:
            out.append(f"    hint: {d.hint}")
    return "\n".join(out)


def read_sources(diags: Iterable[Diagnostic]) -> dict[str, str]:
    """The text of each file the diagnostics point into, for their caret lines."""
    out: dict[str, str] = {}
    for d in diags:
        if d.span is not None and d.span.path and d.span.path not in out:
            try:
                with open(d.span.path, encoding="utf-8") as f:
                    out[d.span.path] = f.read()
            except (OSError, UnicodeDecodeError):
                pass
    return out


def render_json(diags: Sequence[Diagnostic]) -> str:
    items = []
    for d in diags:
        item = asdict(d)
        if d.span is None:
            item["span"] = None
        items.append(item)
    return json.dumps({"diagnostics": items}, indent=2)


def render_sarif(diags: Sequence[Diagnostic], tool_version: str = "") -> str:
    """SARIF 2.1.0, the format code-scanning tools read."""
    rules: dict[str, dict] = {}
    results = []
    for d in diags:
        rules.setdefault(
            d.code,
            {
                "id": d.code,
                "name": d.code,
                "shortDescription": {"text": d.code.replace("-", " ")},
                "defaultConfiguration": {"level": _sarif_level(d.severity)},
            },
        )
        text = d.message + (f" (hint: {d.hint})" if d.hint else "")
        res: dict = {"ruleId": d.code, "level": _sarif_level(d.severity), "message": {"text": text}}
        if d.span is not None:
            region: dict = {}
            if d.span.line > 0:
                region = {"startLine": d.span.line, "startColumn": max(1, d.span.column)}
                if d.span.end_line >= d.span.line and d.span.end_line > 0:
                    region["endLine"] = d.span.end_line
            loc: dict = {"artifactLocation": {"uri": _uri(d.span.path)}}
            if region:
                loc["region"] = region
            res["locations"] = [{"physicalLocation": loc}]
        results.append(res)
    sarif = {
        "$schema": "https://json.schemastore.org/sarif-2.1.0.json",
        "version": "2.1.0",
        "runs": [
            {
                "tool": {
                    "driver": {
                        "name": "sctc",
                        "version": tool_version,
                        "informationUri": diagnostics_doc_uri(),
                        "rules": list(rules.values()),
                    }
                },
                "results": results,
            }
        ],
    }
    return json.dumps(sarif, indent=2)


def _sarif_level(severity: str) -> str:
    return {"error": "error", "warning": "warning"}.get(severity, "note")


def _uri(path: str) -> str:
    from pathlib import Path

    try:
        return Path(path).resolve().relative_to(Path.cwd()).as_posix()
    except ValueError:
        return Path(path).resolve().as_uri()


def summary(diags: Sequence[Diagnostic]) -> str:
    n_err = sum(1 for d in diags if d.severity == ERROR)
    n_warn = sum(1 for d in diags if d.severity == WARNING)
    if not n_err and not n_warn:
        return "no issues found"
    return f"{n_err} error{'s' if n_err != 1 else ''}, {n_warn} warning{'s' if n_warn != 1 else ''}"
