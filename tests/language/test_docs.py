"""Every ```sct example in the docs compiles (the reference stays true)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from sctc.frontend import check_file

DOCS = Path(__file__).resolve().parents[2] / "docs"
BLOCK = re.compile(r"```sct\n(.*?)```", re.S)


def _examples():
    for doc in sorted(DOCS.glob("*.md")):
        for i, m in enumerate(BLOCK.finditer(doc.read_text())):
            yield pytest.param(m.group(1), id=f"{doc.stem}-{i}")


@pytest.mark.parametrize("text", list(_examples()))
def test_doc_example_compiles(text: str, tmp_path: Path):
    p = tmp_path / "example.sct"
    p.write_text(text)
    res = check_file(p)
    errors = [
        f"{d.span.line if d.span else '?'}: {d.code}: {d.message}"
        for d in res.diagnostics
        if d.severity == "error"
    ]
    assert not errors, errors


YAML_BLOCK = re.compile(r"```yaml\n(.*?)```", re.S)


@pytest.mark.parametrize(
    "text", [m.group(1) for m in YAML_BLOCK.finditer((DOCS / "yaml.md").read_text())]
)
def test_yaml_doc_example_compiles(text: str, tmp_path: Path):
    p = tmp_path / "example.yaml"
    p.write_text(text)
    res = check_file(p)
    errors = [
        f"{d.span.line if d.span else '?'}: {d.code}: {d.message}"
        for d in res.diagnostics
        if d.severity == "error"
    ]
    assert not errors, errors
