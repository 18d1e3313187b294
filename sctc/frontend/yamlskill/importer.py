"""The paper's YAML (Listings 1 and 2) and sctc's whole-skill YAML -> the skill AST.

See docs/yaml.md for the format. Numbers in YAML are SI ([m], [rad], [s], [N]); the
importer attaches those units so that a converted ``.sct`` file reads the same. The two
dialects are :mod:`sctc.frontend.yamlskill.listing` and
:mod:`sctc.frontend.yamlskill.skill_file`; the blocks they share are
:mod:`sctc.frontend.yamlskill.blocks`, the values :mod:`sctc.frontend.yamlskill.values`.
"""

from __future__ import annotations

from sctc.diagnostics import Diagnostic, error
from sctc.frontend.parse import ast as A
from sctc.frontend.yamlskill.listing import ListingImporter, is_listing
from sctc.frontend.yamlskill.skill_file import SkillImporter
from sctc.frontend.yamlskill.values import ImportFailed
from sctc.ir import Span
from sctc.located_yaml import YamlError, load_located
from sctc.objects.db import ObjectDB, load_db


def parse_yaml_text(
    text: str, path: str, db: ObjectDB | None = None
) -> tuple[A.Module | None, list[Diagnostic]]:
    """Import a YAML skill; never raises on bad input."""
    try:
        root = load_located(text, path)
    except YamlError as exc:
        return None, [error(exc.code, exc.message, exc.span, exc.hint)]
    if root is None:
        return None, [
            error(
                "empty-file",
                "the YAML file is empty",
                Span(path, 1, 1),
                "see docs/yaml.md for the format",
            )
        ]
    if not root.is_map:
        return None, [error("yaml-type", "a YAML skill is a mapping at the top level", root.span)]
    try:
        kind = ListingImporter if is_listing(root) else SkillImporter
        return kind(path, db or load_db()).skill(root), []
    except ImportFailed as exc:
        return None, [exc.diag]
    except YamlError as exc:
        return None, [error(exc.code, exc.message, exc.span, exc.hint)]
    except (AttributeError, TypeError, KeyError) as exc:  # malformed shapes we did not foresee
        return None, [
            error(
                "yaml-shape",
                f"unexpected structure in the YAML skill ({exc})",
                root.span,
                "see docs/yaml.md for the format",
            )
        ]
