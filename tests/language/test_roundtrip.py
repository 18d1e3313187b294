"""The formatter round-trips, and `sctc convert` preserves meaning (same lowered IR)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from sctc import ir
from sctc.frontend.analyze.program import load_module
from sctc.frontend.fmt import format_module, strip_spans
from sctc.frontend.parse import parse_text
from sctc.frontend.yamlskill import parse_yaml_text
from sctc.frontend.yamlskill.exporter import to_yaml
from sctc.paths import skills_dir
from sctc.verify import check_file

ROOT = Path(__file__).resolve().parents[2]
SCT_FILES = sorted(skills_dir().rglob("*.sct")) + sorted(
    (ROOT / "tests/fixtures/valid").glob("*.sct")
)
SKILL_FILES = (
    [p for p in sorted(skills_dir().glob("*.sct"))]
    + sorted((ROOT / "tests/fixtures/valid").glob("*.yaml"))
    + sorted((skills_dir() / "paper").glob("*.yaml"))
)


def normalized(x):
    """IR without names, spans, paths and hashes: what the skill means."""
    if isinstance(x, tuple):
        return tuple(normalized(v) for v in x)
    if isinstance(x, ir.Span):
        return None
    if dataclasses.is_dataclass(x) and not isinstance(x, type):
        out = []
        for f in dataclasses.fields(x):
            if f.name in ("span", "name", "source_path", "source_hash") and not isinstance(
                x, (ir.Phase, ir.Parameter, ir.Skill)
            ):
                continue
            if f.name in ("span", "source_path", "source_hash"):
                continue
            v = getattr(x, f.name)
            if isinstance(v, float):
                v = round(v, 12)
            out.append((f.name, normalized(v)))
        return (type(x).__name__, tuple(out))
    if isinstance(x, float):
        return round(x, 12)
    return x


@pytest.mark.parametrize("path", SCT_FILES, ids=lambda p: p.name)
def test_format_round_trips(path: Path):
    text = path.read_text()
    m1, d1 = parse_text(text, str(path))
    assert m1 is not None, d1
    out = format_module(m1, text)
    m2, d2 = parse_text(out, str(path))
    assert m2 is not None, (d2, out)
    assert strip_spans(m1) == strip_spans(m2)
    assert format_module(m2, out) == out  # idempotent
    # comments survive
    assert text.count("#") == out.count("#")


@pytest.mark.parametrize("path", SKILL_FILES, ids=lambda p: p.name)
def test_convert_preserves_meaning(path: Path, tmp_path: Path):
    original = check_file(path)
    assert original.ok, original.diagnostics
    module, text, diags = load_module(path)
    assert module is not None
    if module.kind == "sct":
        yaml_text = to_yaml(module)
        conv = tmp_path / (path.stem + ".yaml")
        conv.write_text(yaml_text)
        back, _ = parse_yaml_text(yaml_text, str(conv))
        assert back is not None
        sct_again = tmp_path / (path.stem + "_again.sct")
        sct_again.write_text(format_module(back))
        files = [conv, sct_again]
    else:
        sct = tmp_path / (path.stem + ".sct")
        sct.write_text(format_module(module))
        m2, _ = parse_text(sct.read_text(), str(sct))
        yaml_again = tmp_path / (path.stem + "_again.yaml")
        yaml_again.write_text(to_yaml(m2))
        files = [sct, yaml_again]
    for f in files:
        res = check_file(f, extra_roots=(str(path.parent),))
        assert res.ok, (f.read_text(), res.diagnostics)
        assert normalized(res.skill) == normalized(original.skill), f.read_text()


def test_listings_compile_verbatim():
    for name in ("listing1.yaml", "listing2.yaml"):
        res = check_file(skills_dir() / "paper" / name)
        assert res.ok, res.diagnostics
        (phase, done) = res.skill.phases
        assert phase.initial and done.terminal == "success"
    l1 = check_file(skills_dir() / "paper" / "listing1.yaml").skill
    m0, m1 = l1.phases[0].mappings
    assert isinstance(m0.ref, ir.WorldFrame) and m0.ref.role == "wheelchair"
    assert m0.components[2] == ir.Input("x3") and m0.scaling[2] == 1.0
    assert isinstance(m1.ref, ir.FacingFrame) and m1.ref.name == "bottle.tip_goal"
    ns = m1.components[4]
    assert isinstance(ns, ir.NormalizedScalar)
    assert ns.channels[:2] == ("x1", "x2") and ns.scaling[:2] == (2.0, 2.0) and ns.axis == "x"
    l2 = check_file(skills_dir() / "paper" / "listing2.yaml").skill
    (c,) = l2.phases[0].constraints
    assert isinstance(c, ir.Bound) and c.expr.dof == "pitch"
    assert c.lo == float("-inf") and c.hi == pytest.approx(0.4)
    assert isinstance(c.expr.subject, ir.FacingFrame)
