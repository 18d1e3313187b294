"""The FSM as a graph: nodes (phases in words) and edges (transitions with their guards)."""

from __future__ import annotations

from typing import NamedTuple

from sctc import describe, ir


class Node(NamedTuple):
    name: str
    kind: str  # "initial", "success", "abort" or "phase"
    lines: tuple[str, ...]  # mappings, constraints, auto, controller, in words
    blocks: tuple[str, ...]
    visited: bool | None = None  # None when no run is overlaid
    time_s: float | None = None


class Edge(NamedTuple):
    source: str
    target: str
    label: str


class Graph(NamedTuple):
    skill: str
    nodes: tuple[Node, ...]
    edges: tuple[Edge, ...]


def _inherited(skill: ir.Skill | None, p: ir.Phase) -> dict[object, str]:
    """The spans of ``p``'s mappings that come from the phases it extends, with their phase."""
    out: dict[object, str] = {}
    seen = set()
    parent = p.extends
    while skill is not None and parent and parent not in seen:
        seen.add(parent)
        try:
            q = skill.phase(parent)
        except KeyError:
            break
        for m in q.mappings:
            for i, term in enumerate(m.components):
                if term is not None:
                    out.setdefault(m.span_of(i), q.name)
                    out.setdefault(("term", describe.map_term(term)), q.name)
        parent = q.extends
    return out


def phase_lines(p: ir.Phase, skill: ir.Skill | None = None) -> list[str]:
    """The phase in words. With ``skill``, a phase that extends another says which of its
    mappings it inherits and which of its own replace the parent's for the same channel."""
    out: list[str] = []
    inherited = _inherited(skill, p) if p.extends else {}
    for a in p.auto:
        out.append(describe.auto_line(a))
    if p.drive is not None:
        out.append(f"auto: the chair parks at {describe.frame_name(p.drive.goal)}")
    for m in p.mappings:
        lines = describe.mapping_lines(m)
        if p.extends:  # which phase each line's `map` was written in
            driven = [i for i, (t, k) in enumerate(zip(m.components, m.scaling)) if t and k]
            for j, i in enumerate(driven[: len(lines)]):
                src = inherited.get(m.span_of(i))
                over = inherited.get(("term", describe.map_term(m.components[i])))
                lines[j] += (
                    f" (from `{src}`)" if src else f" (replaces `{over}`'s)" if over else " (own)"
                )
        out += lines
    for c in p.constraints:
        out.append(describe.constraint_line(c))
    return out


def build_graph(skill: ir.Skill, phase_times: dict[str, float] | None = None) -> Graph:
    """The skill's FSM; with ``phase_times`` [s] (from a run), visited phases are marked."""
    nodes = []
    for p in skill.phases:
        kind = p.terminal or ("initial" if p.initial else "phase")
        visited = None if phase_times is None else p.name in phase_times
        t = phase_times.get(p.name) if phase_times else None
        nodes.append(Node(p.name, kind, tuple(phase_lines(p, skill)), p.blocks, visited, t))
    edges = []
    for p in skill.phases:
        for tr in p.transitions:
            edges.append(Edge(p.name, tr.target, describe.guard(tr.guard)))
    return Graph(skill.name, tuple(nodes), tuple(edges))
