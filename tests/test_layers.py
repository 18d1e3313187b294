"""The package graph of sctc's imports has no cycle: every import that runs counts, at
module level or inside a function. Imports under ``TYPE_CHECKING`` never run and are not
counted (they name types for the checker)."""

import ast
import subprocess
import sys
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
    """The unit of layering: ``sctc.<package>``, and the front end's stages one by one."""
    parts = name.split(".")
    return ".".join(parts[: 3 if parts[1:2] == ["frontend"] else 2])


def _type_only(tree: ast.AST) -> set[int]:
    """The nodes under ``if TYPE_CHECKING:``."""
    out: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If):
            t = node.test
            name = t.id if isinstance(t, ast.Name) else getattr(t, "attr", None)
            if name == "TYPE_CHECKING":
                out.update(id(n) for sub in node.body for n in ast.walk(sub))
    return out


def _edges(mods: dict[str, Path], module_level: bool = False) -> dict[str, set[str]]:
    g: dict[str, set[str]] = defaultdict(set)
    for name, path in mods.items():
        tree = ast.parse(path.read_text())
        skip = _type_only(tree)
        nodes = tree.body if module_level else ast.walk(tree)
        for node in nodes:
            if id(node) in skip:
                continue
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


def test_imports_form_no_cycle_of_packages():
    """Function-level imports included: a lazy import still ties the packages together."""
    g = _edges(_modules())
    assert g, "no imports found: the walk is broken"
    top = _edges(_modules(), module_level=True)
    # the lazy imports are seen: they add edges the module level does not have
    assert sum(map(len, g.values())) > sum(map(len, top.values()))
    cycle = _cycle(g)
    assert cycle is None, " -> ".join(cycle)


def test_the_pipeline_runs_one_way():
    """Each stage imports only the stages before it (and the shared data): the front end
    never reaches into code generation or the runtime, the runtime never into the episode."""
    g = _edges(_modules())
    later = {
        "sctc.frontend.parse": {
            "sctc.frontend.analyze",
            "sctc.lower",
            "sctc.verify",
            "sctc.codegen",
        },
        "sctc.frontend.analyze": {"sctc.lower", "sctc.verify", "sctc.codegen", "sctc.runtime"},
        "sctc.lower": {"sctc.verify", "sctc.codegen", "sctc.runtime"},
        "sctc.codegen": {"sctc.runtime", "sctc.native", "sctc.episode"},
        "sctc.runtime": {"sctc.episode", "sctc.users", "sctc.study"},
        "sctc.control": {"sctc.sim", "sctc.native", "sctc.runtime", "sctc.episode"},
        "sctc.ir": {
            "sctc.frontend",
            "sctc.frontend.parse",
            "sctc.frontend.analyze",
            "sctc.lower",
            "sctc.codegen",
            "sctc.runtime",
        },
    }
    for stage, ahead in later.items():
        assert not (g.get(stage, set()) & ahead), (stage, sorted(g[stage] & ahead))


def test_the_controllers_and_the_simulation_share_the_robot_not_each_other():
    g = _edges(_modules())
    assert "sctc.sim" not in g["sctc.control"] or "sctc.control" not in g["sctc.sim"]
    assert "sctc.control" not in g["sctc.sim"]  # the simulation needs no controller
    assert "sctc.robot" in g["sctc.control"] and "sctc.robot" in g["sctc.sim"]


def test_no_module_is_over_500_lines():
    """A module over 500 lines holds more than one thing: split it by what it holds."""
    long = {n: c for n, p in _modules().items() if (c := len(p.read_text().splitlines())) > 500}
    assert not long, long


def test_the_import_linter_contracts_hold():
    """The layers of pyproject.toml's [tool.importlinter], checked by import-linter."""
    exe = Path(sys.executable).with_name("lint-imports")
    assert exe.exists(), f"import-linter is not installed beside {sys.executable}"
    r = subprocess.run(
        [str(exe), "pyproject.toml"],
        cwd=ROOT.parent,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]
    assert "0 broken" in r.stdout


def test_the_readme_names_each_stage_s_entry_point():
    """The pipeline table of README.md: each stage's folder exists and its entry point
    imports."""
    import importlib
    import re

    text = (ROOT.parent / "README.md").read_text()
    table = text[text.index("## The pipeline") :].split("\n\n")[2]
    rows = [r for r in table.splitlines()[2:] if r.startswith("|")]
    assert len(rows) >= 8, table
    for row in rows:
        _, _, folder, entry, _ = row.split("|")
        for f in re.findall(r"`(sctc/[\w/]+)/`", folder)[:1]:
            assert (ROOT.parent / f).is_dir(), f
        name = re.findall(r"`(sctc[\w.]+)", entry)[0]
        mod, attr = name.rsplit(".", 1)
        assert hasattr(importlib.import_module(mod), attr), name


def test_no_module_imports_itself_back():
    """The module graph (grimp's, as import-linter reads it) has no cycle either: no module
    reaches itself through its imports, inside functions included."""
    import grimp

    g = grimp.build_graph("sctc", exclude_type_checking_imports=True)
    edges = {m: set(g.find_modules_directly_imported_by(m)) for m in g.modules}
    assert len(edges) > 150
    cycle = _cycle(edges)
    assert cycle is None, " -> ".join(cycle)
