"""Every ```sct and ```yaml example in the docs compiles (the reference stays true)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from sctc.verify import check_file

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


def test_every_diagnostic_code_is_documented():
    """The diagnostics table cannot drift: each code sctc emits is in it (or its family,
    such as `bad-*`)."""
    from sctc.paths import docs_dir

    root = Path(__file__).resolve().parents[2] / "sctc"
    emitted = set()
    for p in root.rglob("*.py"):
        emitted |= set(re.findall(r'(?:error|warning)\(\s*"([a-z]+(?:-[a-z]+)*)"', p.read_text()))
    doc = (docs_dir() / "language.md").read_text()
    families = set(re.findall(r"`([a-z]+)-\*`", doc))
    missing = sorted(c for c in emitted if f"`{c}`" not in doc and c.split("-")[0] not in families)
    assert len(emitted) > 80 and not missing, missing


def test_every_hand_configuration_and_bundled_class_is_documented():
    from sctc.lower.controller import HAND_CONFIGURATIONS
    from sctc.objects.db import load_db
    from sctc.paths import docs_dir

    lang = (docs_dir() / "language.md").read_text()
    assert [h for h in HAND_CONFIGURATIONS if f"`{h}`" not in lang] == []
    docs = "".join(p.read_text() for p in docs_dir().glob("*.md"))
    missing = [c for c in load_db().names if f"`{c}`" not in docs]
    assert missing == [], f"document these object classes: {missing}"


def test_the_object_reference_is_generated_from_the_code():
    from sctc.objects.db import load_db
    from sctc.objects.reference import classes_markdown
    from sctc.paths import docs_dir

    assert (docs_dir() / "objects.md").read_text() == classes_markdown(load_db()), (
        "docs/objects.md is stale: run `sctc objects --markdown > docs/objects.md`"
    )
