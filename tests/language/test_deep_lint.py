"""Deep lint: each check has a file that triggers it and one that does not."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from sctc.paths import skills_dir
from sctc.verify import check_file

DEEP = Path(__file__).resolve().parents[1] / "fixtures" / "deep"
FILES = sorted(DEEP.glob("*.sct"))


def _codes(path: Path):
    res = check_file(path, geometry=True)
    return [(d.code, d.span.line if d.span else None, d.severity) for d in res.diagnostics]


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_deep_fixture(path: Path):
    text = path.read_text()
    got = _codes(path)
    for code, line in re.findall(r"# expect: ([a-z-]+) at (\d+)", text):
        assert (code, int(line)) in [(c, n) for c, n, _ in got], (path.name, got)
    for names in re.findall(r"# expect-none: ([a-z -]+)", text):
        for code in names.split():
            assert code not in [c for c, _, _ in got], (path.name, got)


def test_every_check_has_a_trigger_and_a_clean_file():
    text = {p.name: p.read_text() for p in FILES}
    for code in (
        "chatter",
        "livelock",
        "impossible-transition",
        "empty-phase",
        "dead-axis",
        "sign-slip",
        "unit-slip",
    ):
        assert any(f"# expect: {code} " in t for t in text.values()), code
        assert any(re.search(rf"# expect-none:.*\b{code}\b", t) for t in text.values()), code


def test_geometric_checks_find_what_intervals_cannot():
    for name, code in (
        ("geo_impossible.sct", "impossible-transition"),
        ("geo_empty.sct", "empty-phase"),
        ("geo_dead_axis.sct", "dead-axis"),
    ):
        fast = [d.code for d in check_file(DEEP / name).diagnostics]
        deep = [d.code for d in check_file(DEEP / name, geometry=True).diagnostics]
        assert code not in fast and code in deep, (name, fast, deep)


def test_chatter_overlap_is_an_error_and_livelocks():
    res = check_file(DEEP / "chatter_overlap.sct")
    (d,) = [d for d in res.diagnostics if d.code == "chatter"]
    assert d.severity == "error" and "again and again" in d.message
    (w,) = [
        d for d in check_file(DEEP / "chatter_no_deadband.sct").diagnostics if d.code == "chatter"
    ]
    assert w.severity == "warning" and "dead band" in w.message


def test_bundled_skills_pass_deep_lint():
    for p in sorted(skills_dir().rglob("*")):
        if p.suffix in (".sct", ".yaml") and "lib" not in p.parts:
            res = check_file(p, geometry=True)
            assert res.ok and not res.diagnostics, (p.name, res.diagnostics)


def test_sarif_output():
    import json
    import subprocess
    import sys
    import urllib.parse

    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "sctc.cli",
            "lint",
            "--format",
            "sarif",
            str(DEEP / "chatter_overlap.sct"),
        ],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 1
    sarif = json.loads(r.stdout)
    assert sarif["version"] == "2.1.0" and sarif["$schema"].endswith("sarif-2.1.0.json")
    run = sarif["runs"][0]
    assert run["tool"]["driver"]["name"] == "sctc"
    info = run["tool"]["driver"]["informationUri"]  # the diagnostics list of sctc's own docs
    doc = Path(urllib.parse.urlparse(info).path)
    assert info.startswith("file://") and info.endswith("#diagnostics") and doc.is_file()
    assert "## Diagnostics" in doc.read_text()
    rule_ids = {r["id"] for r in run["tool"]["driver"]["rules"]}
    (res,) = [x for x in run["results"] if x["ruleId"] == "chatter"]
    assert res["level"] == "error" and res["ruleId"] in rule_ids
    loc = res["locations"][0]["physicalLocation"]
    assert loc["artifactLocation"]["uri"].endswith("chatter_overlap.sct")
    assert loc["region"]["startLine"] == 7
