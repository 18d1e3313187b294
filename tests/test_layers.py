"""The package graph of sctc's module-level imports has no cycle. Imports inside functions
and under ``TYPE_CHECKING`` are not counted: some of them still close cycles."""

import ast
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "sctc"


def _modules() -> dict[str, Path]:
    out = {}
    for p in ROOT.rglob("*.py"):
        parts = p.relative_to(ROOT.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = p
    return out


def _package(name: str) -> str:
    return ".".join(name.split(".")[:2])


def _edges(mods: dict[str, Path]) -> dict[str, set[str]]:
    g: dict[str, set[str]] = defaultdict(set)
    for name, path in mods.items():
        for node in ast.parse(path.read_text()).body:  # module level only
            targets = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
                subs = [f"{node.module}.{a.name}" for a in node.names]
                targets = [t for t in subs if t in mods] or [node.module]
            for t in targets:
                while t not in mods and "." in t:
                    t = t.rsplit(".", 1)[0]
                if t.startswith("sctc.") and _package(t) != _package(name):
                    g[_package(name)].add(_package(t))
    return g


def _cycle(g: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(v: str) -> list[str] | None:
        state[v] = 1
        stack.append(v)
        for w in sorted(g.get(v, ())):
            if state.get(w) == 1:
                return stack[stack.index(w) :] + [w]
            if w not in state and (found := visit(w)):
                return found
        stack.pop()
        state[v] = 2
        return None

    for v in sorted(g):
        if v not in state and (found := visit(v)):
            return found
    return None


def test_the_cycle_finder_finds_one():
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": {"c"}}) is None


def test_module_level_imports_form_no_cycle_of_packages():
    g = _edges(_modules())
    assert g, "no imports found: the walk is broken"
    cycle = _cycle(g)
    assert cycle is None, " -> ".join(cycle)


def test_the_controllers_and_the_simulation_share_the_robot_not_each_other():
    g = _edges(_modules())
    assert "sctc.sim" not in g["sctc.control"] or "sctc.control" not in g["sctc.sim"]
    assert "sctc.control" not in g["sctc.sim"]  # the simulation needs no controller
    assert "sctc.robot" in g["sctc.control"] and "sctc.robot" in g["sctc.sim"]
