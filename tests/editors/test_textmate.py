"""The TextMate grammar (editors/vscode/syntaxes) tokenizes every bundled skill through
vscode-textmate and Oniguruma, the engine VS Code runs: every non-blank character gets a
scope, and the language's parts get theirs."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

from sctc.paths import skills_dir

ROOT = Path(__file__).resolve().parents[2]
GRAMMAR = ROOT / "editors" / "vscode" / "syntaxes" / "sct.tmLanguage.json"
PACKAGES = ("vscode-textmate@9.4.0", "vscode-oniguruma@2.0.1")


@pytest.fixture(scope="module")
def node_modules() -> Path:
    """The two npm packages, installed once per machine outside the repository."""
    home = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "sctc-test-npm"
    mods = home / "node_modules"
    if not all((mods / p.rsplit("@", 1)[0] / "package.json").exists() for p in PACKAGES):
        home.mkdir(parents=True, exist_ok=True)
        subprocess.run(
            [
                "npm",
                "install",
                "--prefix",
                str(home),
                "--no-save",
                "--no-audit",
                "--no-fund",
                *PACKAGES,
            ],
            check=True,
            capture_output=True,
        )
    return mods


def _tokenize(node_modules: Path, files: list[Path]) -> dict:
    env = dict(os.environ, NODE_PATH=str(node_modules))
    out = subprocess.run(
        ["node", str(ROOT / "editors" / "test" / "tokenize.js"), str(GRAMMAR), *map(str, files)],
        check=True,
        capture_output=True,
        env=env,
        text=True,
    )
    return json.loads(out.stdout)


def test_every_bundled_skill_tokenizes(node_modules):
    files = sorted(skills_dir().rglob("*.sct"))
    assert len(files) >= 8
    result = _tokenize(node_modules, files)
    scopes: dict[str, set[str]] = {}
    for f, lines in result.items():
        for n, (line, tokens) in enumerate(lines, start=1):
            assert "".join(t[0] for t in tokens) == line, (f, n)
            for text, *sc in tokens:
                assert text.isspace() or not text or sc, f"{f}:{n}: {text!r} has no scope"
                for s in sc:
                    scopes.setdefault(s, set()).add(text.strip())
    assert {"skill", "block"} <= scopes["storage.type.sct"]
    assert {"approach", "pour", "pull"} <= scopes["entity.name.section.phase.sct"]
    assert {"initial"} <= scopes["storage.modifier.sct"]
    assert {"cm", "deg", "N", "s"} <= scopes["keyword.other.unit.sct"]
    assert "->" in scopes["keyword.operator.transition.sct"]
    assert {"map", "constrain", "use", "hand"} <= scopes["keyword.other.statement.sct"]
    assert {"trigger"} <= scopes["support.variable.event.sct"]
    assert any(t.startswith("#") for t in scopes["comment.line.number-sign.sct"])
    assert any("." in t for t in scopes["variable.other.member.sct"])


def test_a_line_reads_as_it_should(node_modules, tmp_path):
    f = tmp_path / "x.sct"
    f.write_text("    -> grasp when trigger and distance(ee, drawer.grasp) < 5 cm  # near\n")
    ((line, tokens), _) = _tokenize(node_modules, [f])[str(f)]
    got = {t[0].strip(): t[-1] for t in tokens if t[0].strip()}
    assert got["->"] == "keyword.operator.transition.sct"
    assert got["grasp"] == "entity.name.section.phase.sct"
    assert got["trigger"] == "support.variable.event.sct"
    assert got["distance"] == "support.function.sct"
    assert got["drawer.grasp"] == "variable.other.member.sct"
    assert got["5"] == "constant.numeric.sct" and got["cm"] == "keyword.other.unit.sct"
    assert got["# near"] == "comment.line.number-sign.sct"
