"""Per-phase tables for the HTML view: every mapping, constraint and transition in words."""

from __future__ import annotations

import html

from sctc.viz.graph import Graph


def phase_tables_html(g: Graph) -> str:
    e = html.escape
    out = []
    for n in g.nodes:
        head = f'<h3 id="table-{e(n.name)}">{e(n.name)} <small>({e(n.kind)})</small>'
        if n.time_s is not None:
            head += f" — {n.time_s:.2f} s"
        elif n.visited is False:
            head += " — not visited"
        out.append(head + "</h3>")
        rows = [f"<tr><td>does</td><td>{e(line)}</td></tr>" for line in n.lines]
        if n.blocks:
            rows.append(f"<tr><td>blocks</td><td>{e(', '.join(n.blocks))}</td></tr>")
        for ed in g.edges:
            if ed.source == n.name:
                rows.append(f"<tr><td>→ {e(ed.target)}</td><td>when {e(ed.label)}</td></tr>")
        if not rows:
            rows.append(
                "<tr><td colspan=2>holds the target; ends the skill</td></tr>"
                if n.kind in ("success", "abort")
                else "<tr><td colspan=2>empty</td></tr>"
            )
        out.append("<table>" + "".join(rows) + "</table>")
    return "\n".join(out)
