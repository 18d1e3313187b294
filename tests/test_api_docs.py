"""The public API that docs/api.md shows has Google-style docstrings: what each argument
is, what comes back, and what it raises where it raises."""

from __future__ import annotations

import inspect
from pathlib import Path

import pytest

from sctc import artifact
from sctc.codegen import compile_skill
from sctc.episode import run_episode
from sctc.frontend import check
from sctc.native.loop import run_closed_loop
from sctc.runtime import BoundSkill, bind
from sctc.verify import check_file

PUBLIC = [
    check,
    check_file,
    compile_skill,
    artifact.write,
    artifact.load,
    artifact.read_manifest,
    artifact.build,
    bind,
    BoundSkill.step,
    run_closed_loop,
    run_episode,
]


@pytest.mark.parametrize("fn", PUBLIC, ids=lambda f: f.__qualname__)
def test_public_functions_say_their_args_and_returns(fn):
    doc = inspect.getdoc(fn) or ""
    assert "Args:" in doc and "Returns:" in doc, fn.__qualname__
    for name, param in inspect.signature(fn).parameters.items():
        if name == "self":
            continue
        key = f"**{name}" if param.kind is inspect.Parameter.VAR_KEYWORD else name
        assert f"{key}:" in doc, (fn.__qualname__, key)  # every argument is described


def test_api_doc_shows_these_functions():
    text = (Path(__file__).resolve().parents[1] / "docs" / "api.md").read_text()
    for name in (
        "frontend import check",
        "check_file",
        "compile_skill",
        "artifact.write",
        "artifact.load",
        "bind(",
    ):
        assert name in text, name
