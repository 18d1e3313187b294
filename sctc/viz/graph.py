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


def phase_lines(p: ir.Phase) -> list[str]:
    out: list[str] = []
    for a in p.auto:
        out.append(describe.auto_line(a))
    if p.drive is not None:
        out.append(f"auto: the chair parks at {describe.frame_name(p.drive.goal)}")
    for m in p.mappings:
        out += describe.mapping_lines(m)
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
        nodes.append(Node(p.name, kind, tuple(phase_lines(p)), p.blocks, visited, t))
    edges = []
    for p in skill.phases:
        for tr in p.transitions:
            edges.append(Edge(p.name, tr.target, describe.guard(tr.guard)))
    return Graph(skill.name, tuple(nodes), tuple(edges))
