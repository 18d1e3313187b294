"""Every invalid fixture yields its declared diagnostic code at its declared line."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from sctc.verify import check_file

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"
EXPECT = re.compile(rb"#\s*expect:\s*([a-z0-9-]+)\s+at\s+(\d+|any)")


def _expectations(path: Path) -> list[tuple[str, int | None]]:
    out = []
    for m in EXPECT.finditer(path.read_bytes()):
        line = m.group(2).decode()
        out.append((m.group(1).decode(), None if line == "any" else int(line)))
    return out


INVALID = sorted(p for p in (FIXTURES / "invalid").iterdir() if p.is_file())
VALID = sorted(p for p in (FIXTURES / "valid").iterdir() if p.is_file())


def test_corpus_is_populated():
    assert len(INVALID) >= 30
    assert len(VALID) >= 3


@pytest.mark.parametrize("path", INVALID, ids=lambda p: p.name)
def test_invalid_fixture(path: Path):
    expected = _expectations(path)
    assert expected, f"{path.name} declares no `# expect: CODE at LINE`"
    res = check_file(path)
    got = [(d.code, d.span.line if d.span else None) for d in res.diagnostics]
    for code, line in expected:
        matches = [g for g in got if g[0] == code and (line is None or g[1] == line)]
        assert matches, f"{path.name}: expected {code} at line {line}, got {got}"
    if any(d.severity == "error" for d in res.diagnostics):
        assert res.skill is None


@pytest.mark.parametrize("path", VALID, ids=lambda p: p.name)
def test_valid_fixture(path: Path):
    res = check_file(path)
    assert res.ok, [
        f"{d.code}@{d.span.line if d.span else '?'}: {d.message}" for d in res.diagnostics
    ]
    assert not [d for d in res.diagnostics if d.severity == "warning"]
