"""Where sctc's bundled data lives: the grammar, the skill library and the models.

In an installed wheel they sit in ``sctc/_data/``; in a source checkout (editable
install) they are the top-level ``grammar/``, ``skills/`` and ``models/`` folders.
"""

from __future__ import annotations

from pathlib import Path

_PKG = Path(__file__).resolve().parent


def data_dir(name: str) -> Path:
    """Return the bundled folder ``name`` (``grammar``, ``skills`` or ``models``)."""
    installed = _PKG / "_data" / name
    if installed.is_dir():
        return installed
    return _PKG.parent / name


def grammar_dir() -> Path:
    return data_dir("grammar")


def skills_dir() -> Path:
    return data_dir("skills")


def models_dir() -> Path:
    return data_dir("models")
