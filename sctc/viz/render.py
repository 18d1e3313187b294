"""Rendering the FSM graph: Graphviz DOT, Mermaid, SVG (Graphviz or a built-in layout), HTML."""

from __future__ import annotations

import html
import shutil
import subprocess
from collections import deque

from sctc.errors import SctcError
from sctc.viz.graph import Graph, Node

COLORS = {"initial": "#1f6feb", "success": "#1a7f37", "abort": "#cf222e", "phase": "#57606a"}
MAX_LINES = 8  # per node, in diagrams; the HTML tables hold everything


class GraphvizMissing(SctcError, RuntimeError):
    """`dot` is not installed; the message says how to install it."""


INSTALL_HINT = (
    "Graphviz's `dot` is not installed. Install it with `apt-get install graphviz` "
    "(Debian, Ubuntu), `brew install graphviz` (macOS) or from graphviz.org, or use "
    "`--format dot`, `mermaid` or `html` (which needs no Graphviz)."
)


def _lines(n: Node) -> list[str]:
    lines = list(n.lines)
    if len(lines) > MAX_LINES:
        lines = lines[: MAX_LINES - 1] + [f"... and {len(n.lines) - MAX_LINES + 1} more"]
    return lines


def _title(n: Node) -> str:
    t = n.name
    if n.kind in ("initial", "success", "abort"):
        t += f" ({n.kind})"
    if n.time_s is not None:
        t += f" — {n.time_s:.1f} s"
    return t


# --------------------------------------------------------------------------- DOT


def to_dot(g: Graph) -> str:
    e = html.escape
    out = [
        f'digraph "{g.skill}" {{',
        "  rankdir=LR;",
        '  node [shape=plain, fontname="Helvetica"];',
        '  edge [fontname="Helvetica", fontsize=10];',
    ]
    for n in g.nodes:
        color = COLORS[n.kind]
        bg = "#fff8c5" if n.visited else ("#f6f8fa" if n.visited is False else "white")
        rows = "".join(f'<tr><td align="left">{e(x)}</td></tr>' for x in _lines(n))
        blocks = (
            f'<tr><td align="left"><i>uses {e(", ".join(n.blocks))}</i></td></tr>'
            if n.blocks
            else ""
        )
        border = 3 if n.kind == "initial" else 1
        label = (
            f'<<table border="{border}" cellborder="0" cellspacing="2" color="{color}" '
            f'bgcolor="{bg}"><tr><td><b>{e(_title(n))}</b></td></tr>{rows}{blocks}</table>>'
        )
        out.append(f'  "{n.name}" [label={label}];')
    for ed in g.edges:
        out.append(f'  "{ed.source}" -> "{ed.target}" [label="{_dot_str(ed.label)}"];')
    out.append("}")
    return "\n".join(out) + "\n"


def _dot_str(s: str) -> str:
    return s.replace("\\", "\\\\").replace('"', '\\"')


def dot_to_svg(dot: str) -> str:
    exe = shutil.which("dot")
    if exe is None:
        raise GraphvizMissing(INSTALL_HINT)
    r = subprocess.run([exe, "-Tsvg"], input=dot, capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        raise RuntimeError(f"dot failed: {r.stderr.strip()}")
    return r.stdout


# --------------------------------------------------------------------------- Mermaid


def to_mermaid(g: Graph) -> str:
    def clean(s: str) -> str:
        return s.replace('"', "'").replace(";", ",").replace("#", "no.").replace("\n", " ")

    out = ["stateDiagram-v2"]
    for n in g.nodes:
        desc = "<br/>".join(clean(x) for x in [_title(n)] + _lines(n))
        out.append(f'    state "{desc}" as {n.name}')
    for n in g.nodes:
        if n.kind == "initial":
            out.append(f"    [*] --> {n.name}")
        if n.kind in ("success", "abort"):
            out.append(f"    {n.name} --> [*]")
    for ed in g.edges:
        out.append(f"    {ed.source} --> {ed.target} : {clean(ed.label)}")
    for n in g.nodes:
        if n.visited:
            out.append(f"    class {n.name} visited")
    if any(n.visited for n in g.nodes):
        out.append("    classDef visited fill:#fff8c5")
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- built-in SVG

NODE_W = 300
LINE_H = 15
GAP_X = 140
GAP_Y = 40


def _ranks(g: Graph) -> dict[str, int]:
    start = next(
        (n.name for n in g.nodes if n.kind == "initial"), g.nodes[0].name if g.nodes else ""
    )
    rank = {start: 0}
    q = deque([start])
    adj: dict[str, list[str]] = {}
    for e in g.edges:
        adj.setdefault(e.source, []).append(e.target)
    while q:
        u = q.popleft()
        for v in adj.get(u, []):
            if v not in rank:
                rank[v] = rank[u] + 1
                q.append(v)
    last = max(rank.values(), default=0) + 1
    for n in g.nodes:
        rank.setdefault(n.name, last)
    return rank


def to_svg_builtin(g: Graph) -> str:
    """A layered layout needing no Graphviz: phases in columns by distance from the start."""
    e = html.escape
    rank = _ranks(g)
    cols: dict[int, list[Node]] = {}
    for n in g.nodes:
        cols.setdefault(rank[n.name], []).append(n)
    box: dict[str, tuple[float, float, float, float]] = {}
    height = 0.0
    for r, nodes in sorted(cols.items()):
        y = 30.0
        for n in nodes:
            h = float(LINE_H * (len(_lines(n)) + 1 + (1 if n.blocks else 0)) + 16)
            box[n.name] = (40 + r * (NODE_W + GAP_X), y, NODE_W, h)
            y += h + GAP_Y
        height = max(height, y)
    width = 40 + (max(cols, default=0) + 1) * (NODE_W + GAP_X)
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{height + 20:.0f}" '
        'font-family="Helvetica, Arial, sans-serif" font-size="11">',
        '<defs><marker id="arrow" viewBox="0 0 10 10" refX="10" refY="5" markerWidth="7" '
        'markerHeight="7" orient="auto-start-reverse"><path d="M 0 0 L 10 5 L 0 10 z" '
        'fill="#444"/></marker></defs>',
    ]
    for i, ed in enumerate(g.edges):
        if ed.source not in box or ed.target not in box:
            continue
        sx, sy, sw, sh = box[ed.source]
        tx, ty, tw, th = box[ed.target]
        forward = rank[ed.target] > rank[ed.source]
        if forward:
            x1, y1, x2, y2 = sx + sw, sy + sh / 2, tx, ty + th / 2
            cx, cy = (x1 + x2) / 2, (y1 + y2) / 2 - 10 * (i % 3)
        else:  # back or self edge: arc below the boxes
            x1, y1, x2, y2 = sx + sw * 0.7, sy + sh, tx + tw * 0.3, ty + th
            cx, cy = (x1 + x2) / 2, max(y1, y2) + 50 + 12 * (i % 3)
        parts.append(
            f'<path d="M {x1:.0f} {y1:.0f} Q {cx:.0f} {cy:.0f} {x2:.0f} {y2:.0f}" '
            'fill="none" stroke="#444" marker-end="url(#arrow)"/>'
        )
        lx, ly = (x1 + 2 * cx + x2) / 4, (y1 + 2 * cy + y2) / 4
        parts.append(
            f'<text x="{lx:.0f}" y="{ly - 3:.0f}" text-anchor="middle" fill="#333" '
            f'font-size="10">{e(ed.label[:70])}</text>'
        )
    for n in g.nodes:
        x, y, w, h = box[n.name]
        color = COLORS[n.kind]
        fill = "#fff8c5" if n.visited else ("#f6f8fa" if n.visited is False else "#ffffff")
        sw = 3 if n.kind == "initial" else 1.5
        parts.append(
            f'<g class="phase" id="phase-{e(n.name)}"><rect x="{x:.0f}" y="{y:.0f}" '
            f'width="{w:.0f}" height="{h:.0f}" rx="8" fill="{fill}" stroke="{color}" '
            f'stroke-width="{sw}"/>'
        )
        parts.append(
            f'<text x="{x + 10:.0f}" y="{y + 18:.0f}" font-weight="bold" '
            f'font-size="12" fill="{color}">{e(_title(n))}</text>'
        )
        ty = y + 18
        for line in _lines(n):
            ty += LINE_H
            parts.append(f'<text x="{x + 10:.0f}" y="{ty:.0f}">{e(line[:52])}</text>')
        if n.blocks:
            ty += LINE_H
            parts.append(
                f'<text x="{x + 10:.0f}" y="{ty:.0f}" font-style="italic">uses '
                f"{e(', '.join(n.blocks))}</text>"
            )
        parts.append("</g>")
    parts.append("</svg>")
    return "\n".join(parts) + "\n"


def to_svg(g: Graph, builtin_fallback: bool = False) -> str:
    """SVG through Graphviz; without it, raise GraphvizMissing (or use the built-in layout)."""
    try:
        return dot_to_svg(to_dot(g))
    except GraphvizMissing:
        if builtin_fallback:
            return to_svg_builtin(g)
        raise


# --------------------------------------------------------------------------- HTML


def to_html(
    g: Graph, source: str = "", source_name: str = "", tables: list | None = None, extra: str = ""
) -> str:
    """One self-contained file: the diagram (inline SVG), a table per phase, the source."""
    from sctc.viz.tables import phase_tables_html

    e = html.escape
    svg = to_svg(g, builtin_fallback=True)
    if svg.startswith("<?xml"):
        svg = svg[svg.index("<svg") :]
    legend = " ".join(f'<span style="color:{c}">■ {k}</span>' for k, c in COLORS.items())
    body = [
        "<!doctype html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>{e(g.skill)} — sctc</title>",
        "<style>body{font-family:Helvetica,Arial,sans-serif;margin:2em;color:#1f2328}"
        "table{border-collapse:collapse;margin:.5em 0 1.5em}td,th{border:1px solid #d0d7de;"
        "padding:4px 8px;text-align:left;vertical-align:top}th{background:#f6f8fa}"
        "pre{background:#f6f8fa;padding:1em;overflow:auto}.diagram{overflow:auto;"
        "border:1px solid #d0d7de;padding:1em}</style></head><body>",
        f"<h1>Skill <code>{e(g.skill)}</code></h1>",
        f"<p>{legend}</p>",
        f'<div class="diagram">{svg}</div>',
        extra,
        "<h2>Phases</h2>",
        phase_tables_html(g),
    ]
    if source:
        body += [f"<h2>Source <code>{e(source_name)}</code></h2>", f"<pre>{e(source)}</pre>"]
    body.append("</body></html>")
    return "\n".join(body) + "\n"
