"""Where sctc's bundled data lives: the grammar, the skill library, the models and the docs.

In an installed wheel they sit in ``sctc/_data/``; in a source checkout (editable
install) they are the top-level ``grammar/``, ``skills/``, ``models/`` and ``docs/`` folders.
"""

from __future__ import annotations

from pathlib import Path

_PKG = Path(__file__).resolve().parent


def data_dir(name: str) -> Path:
    """Return the bundled folder ``name`` (``grammar``, ``skills``, ``models`` or ``docs``)."""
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


def docs_dir() -> Path:
    return data_dir("docs")


def diagnostics_doc_uri() -> str:
    """``file:`` URI of the language reference's list of diagnostic codes, as installed."""
    return (docs_dir() / "language.md").as_uri() + "#diagnostics"


SCENES: tuple[str, ...] = ("edan", "kitchen", "drawer", "door")


def scene_path(name: str) -> Path:
    """MJCF file of scene ``name`` (``edan`` is the robot alone on a floor), or ``name``
    itself when it is the path of an MJCF file (a world's own base scene, which includes
    ``edan/scene.xml``)."""
    if name not in SCENES:
        if name.endswith(".xml") and Path(name).is_file():
            return Path(name)
        raise KeyError(f"unknown scene {name!r}: use one of {SCENES} or an MJCF file")
    if name == "edan":
        return models_dir() / "edan" / "scene.xml"
    return models_dir() / "scenes" / f"{name}.xml"
