"""Safe YAML with positions (skills, object classes, worlds): every value knows its line and
column.

Only YAML's core scalar types are constructed (PyYAML's SafeConstructor for str, int,
float, bool, null); any other tag (``!!python/object``...) is an error. Aliases are
followed with a budget, so an anchor bomb ends in a diagnostic, not in memory exhaustion.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import yaml
from yaml.constructor import SafeConstructor

from sctc.errors import SctcError
from sctc.ir import Span

MAX_NODES = 200_000
MAX_DEPTH = 200

_SCALAR_TAGS = {
    "tag:yaml.org,2002:str",
    "tag:yaml.org,2002:int",
    "tag:yaml.org,2002:float",
    "tag:yaml.org,2002:bool",
    "tag:yaml.org,2002:null",
}


class YamlError(SctcError):
    def __init__(self, code: str, message: str, span: Span, hint: str | None = None):
        super().__init__(message)
        self.code, self.message, self.span, self.hint = code, message, span, hint


@dataclass(frozen=True)
class LV:
    """A located YAML value: ``value`` is a scalar, a list of LV, or a dict str -> LV."""

    # a scalar, a list of LV or a dict str -> LV: callers test is_map / is_list first, which
    # the type checker cannot follow, hence Any
    value: Any
    span: Span
    keys: tuple[tuple[str, Span], ...] = ()  # for mappings: where each key is written

    def key_span(self, key: str) -> Span:
        for k, s in self.keys:
            if k == key:
                return s
        return self.span

    def get(self, key: str, default: LV | None = None) -> LV | None:
        if isinstance(self.value, dict):
            return self.value.get(key, default)
        return default

    @property
    def is_map(self) -> bool:
        return isinstance(self.value, dict)

    @property
    def is_list(self) -> bool:
        return isinstance(self.value, list)

    def plain(self) -> object:
        if isinstance(self.value, dict):
            return {k: v.plain() for k, v in self.value.items()}
        if isinstance(self.value, list):
            return [v.plain() for v in self.value]
        return self.value


class _Builder:
    def __init__(self, path: str):
        self.path = path
        self.count = 0
        self.constructor = SafeConstructor()

    def span(self, node: yaml.Node) -> Span:
        m, e = node.start_mark, node.end_mark
        return Span(self.path, m.line + 1, m.column + 1, e.line + 1, e.column + 1)

    def build(self, node: yaml.Node, depth: int = 0) -> LV:
        self.count += 1
        if self.count > MAX_NODES:
            raise YamlError(
                "yaml-too-large",
                f"the YAML expands to more than {MAX_NODES} values (an alias bomb?)",
                self.span(node),
                "do not nest aliases",
            )
        if depth > MAX_DEPTH:
            raise YamlError(
                "nesting-too-deep", f"YAML nested more than {MAX_DEPTH} deep", self.span(node)
            )
        if isinstance(node, yaml.ScalarNode):
            if node.tag not in _SCALAR_TAGS:
                raise YamlError(
                    "yaml-tag",
                    f"YAML tag `{node.tag}` is not allowed here",
                    self.span(node),
                    "sctc files hold plain data: numbers, strings, lists",
                )
            ctor = SafeConstructor.yaml_constructors[node.tag]
            try:
                value = ctor(self.constructor, node)
            except (ValueError, yaml.YAMLError) as exc:
                raise YamlError("yaml-value", f"bad value: {exc}", self.span(node)) from None
            return LV(value, self.span(node))
        if isinstance(node, yaml.SequenceNode):
            if node.tag not in ("tag:yaml.org,2002:seq",):
                raise YamlError(
                    "yaml-tag", f"YAML tag `{node.tag}` is not allowed here", self.span(node)
                )
            return LV([self.build(n, depth + 1) for n in node.value], self.span(node))
        if isinstance(node, yaml.MappingNode):
            if node.tag not in ("tag:yaml.org,2002:map",):
                raise YamlError(
                    "yaml-tag", f"YAML tag `{node.tag}` is not allowed here", self.span(node)
                )
            out: dict[str, LV] = {}
            keys: list[tuple[str, Span]] = []
            for k, v in node.value:
                if not isinstance(k, yaml.ScalarNode) or k.tag == "tag:yaml.org,2002:merge":
                    raise YamlError(
                        "yaml-key", "keys must be plain names (no merge keys)", self.span(k)
                    )
                key = str(self.build(k, depth + 1).value)
                if key in out:
                    raise YamlError("duplicate-key", f"key `{key}` appears twice", self.span(k))
                out[key] = self.build(v, depth + 1)
                keys.append((key, self.span(k)))
            return LV(out, self.span(node), tuple(keys))
        raise YamlError("yaml-node", "unsupported YAML node", self.span(node))


# libyaml's parser where the wheel has it: the same nodes and marks, a tenth of the time
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_located(text: str, path: str) -> LV | None:
    """Parse YAML text into located values; raises YamlError with a position. A text parsed
    before in this process (the same text, from the same path) gives the same values again:
    nothing changes them once built, and a study's trials each read the same task, world and
    object files (about 5 ms a trial)."""
    key = (text, path)
    if key in _PARSED:
        return _PARSED[key]
    got = _parse(text, path)
    if len(_PARSED) >= _MAX_PARSED:
        _PARSED.clear()
    _PARSED[key] = got
    return got


# the texts ``load_located`` parsed in this process, by (text, path); bounded
_PARSED: dict[tuple[str, str], LV | None] = {}
_MAX_PARSED = 64


def _parse(text: str, path: str) -> LV | None:
    try:
        node = yaml.compose(text, Loader=_LOADER)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        raise YamlError(
            "yaml-syntax", f"not valid YAML: {exc.problem or exc.context}", Span(path, line, col)
        ) from None
    except yaml.YAMLError as exc:
        raise YamlError("yaml-syntax", f"not valid YAML: {exc}", Span(path, 1, 1)) from None
    except RecursionError:
        raise YamlError(
            "nesting-too-deep", "the YAML is nested too deeply", Span(path, 1, 1)
        ) from None
    if node is None:
        return None
    try:
        return _Builder(path).build(node)
    except RecursionError:
        raise YamlError(
            "nesting-too-deep", "the YAML is nested too deeply", Span(path, 1, 1)
        ) from None


def numbers(
    v: LV | None, n: int, where: str, code: str, diags: list, default: float = 0.0
) -> tuple[float, ...]:
    """A list of ``n`` plain numbers (no booleans); else a diagnostic ``code`` at ``v`` and
    ``n`` times ``default``. ``None`` (the key is absent) is the default silently."""
    from sctc.diagnostics import error

    if v is None:
        return (default,) * n
    items = v.value if isinstance(v.value, list) else None
    if not (
        items is not None
        and len(items) == n
        and all(isinstance(x.value, (int, float)) and not isinstance(x.value, bool) for x in items)
    ):
        diags.append(error(code, f"{where}: expected {n} numbers, got {v.plain()!r}", v.span))
        return (default,) * n
    return tuple(float(x.value) for x in items)


def unknown_keys(v: LV, allowed: tuple[str, ...], what: str, code: str, diags: list) -> None:
    """A diagnostic ``code`` at each key of the mapping ``v`` that is not in ``allowed``."""
    from sctc.diagnostics import did_you_mean, error

    for k, ks in v.keys:
        if k not in allowed:
            hint = did_you_mean(k, allowed) or f"use {', '.join(allowed)}"
            diags.append(error(code, f"{what}: unknown key `{k}`", ks, hint))
