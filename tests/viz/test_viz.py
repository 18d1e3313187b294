"""`sctc viz`: DOT (checked by Graphviz itself), SVG, Mermaid and self-contained HTML."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from sctc.paths import skills_dir
from sctc.verify import check_file
from sctc.viz import build_graph, to_dot, to_html, to_mermaid, to_svg_builtin

SKILLS = sorted(skills_dir().glob("*.sct"))


def graph(path: Path):
    res = check_file(path)
    assert res.ok
    return build_graph(res.skill), res


def sctc(*args, env=None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "sctc.cli", *args],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )


@pytest.mark.parametrize("path", SKILLS, ids=lambda p: p.stem)
def test_every_phase_and_transition_is_drawn(path):
    g, res = graph(path)
    dot = to_dot(g)
    mer = to_mermaid(g)
    for p in res.skill.phases:
        assert f'"{p.name}" [label=' in dot
        assert f" as {p.name}" in mer
        for t in p.transitions:
            assert f'"{p.name}" -> "{t.target}"' in dot
            assert f"{p.name} --> {t.target} : " in mer
    initial = res.skill.initial.name
    assert f"[*] --> {initial}" in mer
    assert 'border="3"' in dot  # the initial phase is marked


def test_graphviz_accepts_dot_and_svg_is_xml():
    assert shutil.which("dot"), "bash .ci/test installs Graphviz so that this path is tested"
    g, _ = graph(skills_dir() / "open_door.sct")
    svg = subprocess.run(
        ["dot", "-Tsvg"], input=to_dot(g), capture_output=True, text=True, check=True
    ).stdout
    root = ET.fromstring(svg[svg.index("<svg") :])
    assert root.tag.endswith("svg")
    r = sctc("viz", str(skills_dir() / "open_door.sct"), "--format", "svg")
    assert r.returncode == 0 and "<svg" in r.stdout and "push" in r.stdout


def test_svg_without_graphviz_says_how_to_install(tmp_path):
    env = {**os.environ, "PATH": str(tmp_path)}  # no `dot` on this PATH
    r = sctc("viz", str(skills_dir() / "pour_water.sct"), "--format", "svg", env=env)
    assert r.returncode == 1
    assert "apt-get install graphviz" in r.stderr
    r = sctc("viz", str(skills_dir() / "pour_water.sct"), "--format", "html", env=env)
    assert r.returncode == 0 and "<svg" in r.stdout  # html falls back to the built-in layout


def test_builtin_svg_is_well_formed():
    g, _ = graph(skills_dir() / "pour_water.sct")
    root = ET.fromstring(to_svg_builtin(g))
    names = {el.get("id") for el in root.iter() if el.get("id", "").startswith("phase-")}
    assert names == {f"phase-{n.name}" for n in g.nodes}


def test_html_is_self_contained(tmp_path):
    path = skills_dir() / "pour_water.sct"
    out = tmp_path / "pour.html"
    r = sctc("viz", str(path), "--format", "html", "-o", str(out))
    assert r.returncode == 0, r.stderr
    text = out.read_text()
    assert "<svg" in text
    assert not re.search(r'(src|href)="(https?:)?//', text)  # nothing fetched from the net
    assert "normalized_scalar(x1, x2, along = tip_goal.x, scale = 2)" in text  # the source
    for phase in ("lift", "carry", "tilt", "pour", "done"):
        assert f'id="table-{phase}"' in text
    assert "tip_goal.pitch ≤ 22.9 deg" in text  # Listing 2, in words


def test_run_overlay_marks_visited_phases():
    _, res = graph(skills_dir() / "pour_water.sct")
    g = build_graph(res.skill, {"lift": 2.0, "carry": 11.5})
    html = to_html(g)
    assert "carry — 11.5 s" in html
    assert "not visited" in html
    assert "class pour" not in to_mermaid(g) and "class carry visited" in to_mermaid(g)


EXTENDS = """\
skill bring(cup: mug in hand)
  interface: x1, x2, x3, trigger
  phase carry initial
    map x1 -> wheelchair.origin.x
    map x2 -> wheelchair.origin.y
    -> near when distance(cup.opening, wheelchair.mouth) < 15 cm
  phase near extends carry
    map x1 -> wheelchair.origin.x scale 0.3
    map x3 -> wheelchair.origin.z scale 0.3
    -> carry when distance(cup.opening, wheelchair.mouth) > 20 cm
    -> done success when trigger
"""


def test_an_extending_phase_says_which_mapping_applies(tmp_path):
    p = tmp_path / "bring.sct"
    p.write_text(EXTENDS)
    g, _ = graph(p)
    near = next(n for n in g.nodes if n.name == "near")
    assert "x1 moves wheelchair.origin along x (×0.3) (replaces `carry`'s)" in near.lines
    assert "x2 moves wheelchair.origin along y (from `carry`)" in near.lines
    assert "x3 moves wheelchair.origin along z (×0.3) (own)" in near.lines
    carry = next(n for n in g.nodes if n.name == "carry")
    assert all("(from" not in line and "replaces" not in line for line in carry.lines)
