"""What the language server knows about a document, without any LSP types: diagnostics (the
CLI's, same codes and spans), symbols, hover text, definitions and completions. Positions
are 1-based (line, column) as in :class:`sctc.ir.Span`; the server converts."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from sctc.diagnostics import Diagnostic
from sctc.frontend.parse import ast as A
from sctc.ir import units as U

_WORD = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*)*")
_QUANTITY = re.compile(r"(-?\d+(?:\.\d+)?(?:[eE]-?\d+)?)\s*([A-Za-z]+(?:\*[A-Za-z]+|/[A-Za-z]+)*)")
KEYWORDS = (
    "skill",
    "phase",
    "initial",
    "success",
    "abort",
    "extends",
    "use",
    "map",
    "constrain",
    "frame",
    "hand",
    "grasp",
    "stiffness",
    "damping",
    "safety",
    "force",
    "auto",
    "move",
    "drive",
    "to",
    "within",
    "when",
    "and",
    "or",
    "not",
    "trigger",
    "time_in_phase",
    "grasped",
    "released",
    "follow",
    "outside",
    "box",
    "hold",
    "heading",
    "elbow",
    "import",
    "block",
    "interface",
    "rates",
    "relative",
    "in",
    "on",
    "soft",
    "weight",
    "scale",
    "by",
    "offset",
    "rotated",
    "facing",
    "from",
    "distance",
    "angle",
)


@dataclass(frozen=True)
class Symbol:
    name: str
    kind: str  # "skill", "phase", "block", "frame"
    span: A.Span
    detail: str = ""


@dataclass(frozen=True)
class Document:
    """One open document, analysed: its path, text, diagnostics and what it defines."""

    path: str
    text: str
    diagnostics: tuple[Diagnostic, ...]
    module: A.Module | None  # the document's own parse
    modules: tuple[A.Module, ...]  # with what it imports
    roles: dict[str, str]  # role -> class

    @property
    def lines(self) -> list[str]:
        return self.text.splitlines()


def analyse(path: str, text: str, extra_roots: tuple[str, ...] = ()) -> Document:
    """Check ``text`` as the contents of ``path`` (unsaved edits win over the disk)."""
    from sctc.verify import check_file

    res = check_file(path, overrides={str(Path(path).resolve()): text}, extra_roots=extra_roots)
    mods = res.program.modules if res.program is not None else ()
    me = next((m for m in mods if Path(m.path).resolve() == Path(path).resolve()), None)
    roles = {}
    if me is not None:
        for s in me.skills:
            roles.update({p.name: p.cls for p in s.params})
    return Document(path, text, tuple(res.diagnostics), me, tuple(mods), roles)


def symbols(doc: Document) -> list[Symbol]:
    """The document's skills, phases, frames and blocks."""
    out: list[Symbol] = []
    m = doc.module
    if m is None:
        return out
    for b in m.blocks:
        out.append(Symbol(b.name, "block", b.span, _block_signature(b)))
    for s in m.skills:
        sig = ", ".join(f"{p.name}: {p.cls}" for p in s.params)
        out.append(Symbol(s.name, "skill", s.span, sig))
        for f in s.frames:
            out.append(Symbol(f.name, "frame", f.span, f"frame {f.name}"))
        for p in s.phases:
            flags = " ".join(p.flags)
            out.append(Symbol(p.name, "phase", p.span, f"phase {p.name} {flags}".strip()))
    return out


def _block_signature(b: A.BlockDef) -> str:
    return f"{b.name}(" + ", ".join(f"{p.name}: {p.type}" for p in b.params) + ")"


def word_at(doc: Document, line: int, column: int) -> str | None:
    """The dotted word under (line, column), 1-based."""
    lines = doc.lines
    if not 1 <= line <= len(lines):
        return None
    text = lines[line - 1]
    for m in _WORD.finditer(text):
        if m.start() <= column - 1 <= m.end():
            return m.group(0)
    return None


def _all_blocks(doc: Document) -> dict[str, A.BlockDef]:
    return {b.name: b for m in doc.modules for b in m.blocks}


def _db():
    from sctc.objects.db import load_db

    return load_db()


def _class_frames(cls: str) -> dict:
    db = _db()
    return dict(db.frames(cls)) if db.has(cls) else {}


def hover(doc: Document, line: int, column: int) -> str | None:
    """Markdown for what is under the cursor: a quantity in SI units, a role's frame and
    class, a skill frame's definition, a block's parameters with their units, a phase."""
    lines = doc.lines
    if 1 <= line <= len(lines):
        for m in _QUANTITY.finditer(lines[line - 1]):
            if m.start() <= column - 1 <= m.end():
                try:
                    scale, dim = U.parse_unit(m.group(2))
                except (ValueError, KeyError):
                    break
                si = float(m.group(1)) * scale
                name = U.DIM_NAMES.get(dim, "a quantity")
                unit = U.SI_UNIT.get(dim, "")
                return f"`{m.group(0)}` = **{si:g} {unit}** ({name})"
    w = word_at(doc, line, column)
    if w is None:
        return None
    head, _, rest = w.partition(".")
    if head in doc.roles:
        cls = doc.roles[head]
        frame = rest.split(".")[0] if rest else ""
        frames = _class_frames(cls)
        if frame and frame in frames:
            spec = frames[frame]
            off = getattr(spec, "offset", None)
            where = ""
            if off is not None:
                xyz = tuple(round(x, 4) for x in off.xyz)
                where = f" at {xyz} m, rpy {tuple(round(x, 4) for x in off.rpy)} rad"
            return f"`{head}.{frame}`: frame of class `{cls}`{where}"
        return f"`{head}`: role of class `{cls}`; frames: " + ", ".join(sorted(frames))
    for s in symbols(doc):
        if s.name == w:
            if s.kind == "frame":
                src = lines[s.span.line - 1].strip() if s.span.line <= len(lines) else ""
                return f"`{src}`"
            return f"{s.kind} `{s.detail or s.name}`"
    b = _all_blocks(doc).get(w)
    if b is not None:
        params = "\n".join(f"- `{p.name}`: {p.type} ({_type_unit(p.type)})" for p in b.params)
        return f"block `{_block_signature(b)}` ({Path(b.span.path).name}:{b.span.line})\n{params}"
    return None


def _type_unit(t: str) -> str:
    dim = U.TYPE_DIMS.get(t)
    if dim is None:
        return "a frame or value"
    return f"{U.DIM_NAMES.get(dim, t)}, in {U.SI_UNIT.get(dim, '-')}"


def definition(doc: Document, line: int, column: int) -> A.Span | None:
    """Where the word under the cursor is defined: a frame, a phase, a block (across
    imports)."""
    w = word_at(doc, line, column)
    if w is None:
        return None
    for s in symbols(doc):
        if s.name == w and s.kind in ("frame", "phase", "block"):
            return s.span
    b = _all_blocks(doc).get(w)
    return b.span if b is not None else None


def completions(doc: Document, line: int, column: int) -> list[tuple[str, str]]:
    """(label, kind) candidates at the cursor: after ``role.`` the frames of its class,
    else channels, blocks, phases, the skill's frames, roles, units and keywords."""
    lines = doc.lines
    text = lines[line - 1][: column - 1] if 1 <= line <= len(lines) else ""
    m = re.search(r"([A-Za-z_][A-Za-z0-9_]*)\.([A-Za-z_0-9]*)$", text)
    if m and m.group(1) in doc.roles:
        return [(f, "frame") for f in sorted(_class_frames(doc.roles[m.group(1)]))]
    if m and m.group(1) == "ee":
        return [
            ("tcp", "frame"),
            ("position", "field"),
            ("x", "field"),
            ("y", "field"),
            ("z", "field"),
        ]
    out: list[tuple[str, str]] = []
    if re.search(r"\d\s*$", text):
        return [(u, "unit") for u in U._ATOMS]
    me = doc.module
    if me is not None:
        for s in me.skills:
            if s.interface is not None:
                out += [(c, "channel") for c in s.interface.names]
            out += [(p.name, "phase") for p in s.phases]
            out += [(f.name, "frame") for f in s.frames]
            out += [(p.name, "role") for p in s.params]
    out += [(b, "block") for b in sorted(_all_blocks(doc))]
    out += [("ee", "frame"), ("wheelchair", "role")]
    out += [(k, "keyword") for k in KEYWORDS]
    seen, uniq = set(), []
    for label, kind in out:
        if label not in seen:
            seen.add(label)
            uniq.append((label, kind))
    return uniq


def formatted(doc: Document) -> str | None:
    """The document as ``sctc fmt`` writes it, or None if it does not parse."""
    from sctc.frontend.fmt import format_module

    broken = any(d.is_error and d.code.startswith("syntax") for d in doc.diagnostics)
    if doc.module is None or broken:
        return None
    return format_module(doc.module, doc.text)
