"""The front end: a skill file's text to its analyzed syntax tree, with diagnostics.

Its stages, one folder each: ``source`` (reading files, units in literals), ``parse`` (the
``.sct`` grammar to the AST, with source spans), ``yamlskill`` (the paper's YAML to the
same AST), ``analyze`` (imports on the skill search path, name resolution, the lint) and
``fmt`` (the canonical layout of an AST). Its one entry is :func:`check`. Lowering to the
IR (``sctc.lower``) and the verification of the IR (``sctc.verify``, whose ``check_file``
runs the whole chain) come after it.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

if TYPE_CHECKING:
    from sctc.diagnostics import Diagnostic
    from sctc.frontend.analyze.program import Program


class FrontEnd(NamedTuple):
    """What the front end made of a file."""

    program: Program | None
    """The file and its imports, parsed and resolved (None when the file could not be read
    or parsed)."""
    diagnostics: list[Diagnostic]
    """Errors and warnings, sorted by place."""
    sources: dict[str, str]
    """The texts the diagnostics point into, by path."""

    @property
    def ok(self) -> bool:
        """No errors."""
        return self.program is not None and not any(d.is_error for d in self.diagnostics)


def check(
    path: str | Path,
    extra_roots: tuple[str, ...] = (),
    overrides: dict[str, str] | None = None,
) -> FrontEnd:
    """Read, parse and analyze a skill file; never raises on bad input.

    Args:
        path: the skill file (``.sct`` or the paper's YAML).
        extra_roots: more folders to resolve ``import`` in, after the skill search path.
        overrides: file texts by resolved path that win over the disk (an editor's buffers).

    Returns:
        A ``FrontEnd``: the program, its diagnostics and the source texts.
    """
    from sctc.frontend.analyze.program import load_program

    program, diags = load_program(path, extra_roots, overrides)
    if program is not None:
        return FrontEnd(program, list(diags), program.source_map)
    return FrontEnd(None, list(diags), _raw_sources(path, overrides))


def _raw_sources(path: str | Path, overrides: dict[str, str] | None) -> dict[str, str]:
    """The file's text for showing the caret line, even when it could not be decoded."""
    resolved = str(Path(path).resolve())
    if overrides and resolved in overrides:
        return {str(path): overrides[resolved]}
    try:
        p = Path(path)
        if p.is_file() and p.stat().st_size <= 2_000_000:
            return {str(p): p.read_bytes().decode("utf-8", errors="replace")}
    except OSError:
        pass
    return {}
