"""The paper's YAML skill format: import to the AST and export back (docs/yaml.md)."""

from sctc.frontend.yamlskill.importer import parse_yaml_text

__all__ = ["parse_yaml_text"]
