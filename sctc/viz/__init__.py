"""Seeing a skill before it runs: the FSM as DOT, Mermaid, SVG or one self-contained HTML."""

from sctc.viz.graph import Edge, Graph, Node, build_graph
from sctc.viz.render import (
    INSTALL_HINT,
    GraphvizMissing,
    to_dot,
    to_html,
    to_mermaid,
    to_svg,
    to_svg_builtin,
)

__all__ = [
    "Edge",
    "Graph",
    "Node",
    "build_graph",
    "INSTALL_HINT",
    "GraphvizMissing",
    "to_dot",
    "to_html",
    "to_mermaid",
    "to_svg",
    "to_svg_builtin",
]
