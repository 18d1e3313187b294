"""Every ```sct and ```yaml example in the docs compiles (the reference stays true)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from sctc.frontend import check_file

DOCS = Path(__file__).resolve().parents[2] / "docs"


def _examples(lang: str, docs: list[Path]):
    block = re.compile(rf"```{lang}\n(.*?)```", re.S)
    for doc in docs:
        for i, m in enumerate(block.finditer(doc.read_text())):
            yield pytest.param(m.group(1), id=f"{doc.stem}-{i}")


def _errors(text: str, path: Path) -> list[str]:
    path.write_text(text)
    res = check_file(path)
    return [
        f"{d.span.line if d.span else '?'}: {d.code}: {d.message}"
        for d in res.diagnostics
        if d.severity == "error"
    ]


@pytest.mark.parametrize("text", list(_examples("sct", sorted(DOCS.glob("*.md")))))
def test_doc_example_compiles(text: str, tmp_path: Path):
    assert not _errors(text, tmp_path / "example.sct")


@pytest.mark.parametrize("text", list(_examples("yaml", [DOCS / "yaml.md"])))
def test_yaml_doc_example_compiles(text: str, tmp_path: Path):
    assert not _errors(text, tmp_path / "example.yaml")
