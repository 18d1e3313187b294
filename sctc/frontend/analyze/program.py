"""Loading a skill file with its imports, confined to the skill search path."""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from sctc.diagnostics import Diagnostic, did_you_mean, error
from sctc.frontend.parse import ast as A
from sctc.frontend.parse import parse_text
from sctc.frontend.source import decode, read
from sctc.ir import Span
from sctc.paths import skills_dir

MAX_IMPORTS = 200


@dataclass(frozen=True)
class Program:
    """A root module, the modules it imports, and every source text (for diagnostics)."""

    root: A.Module
    modules: tuple[A.Module, ...]
    sources: tuple[tuple[str, str], ...]

    def blocks(self) -> dict[str, A.BlockDef]:
        out: dict[str, A.BlockDef] = {}
        for m in self.modules:
            for b in m.blocks:
                out.setdefault(b.name, b)
        return out

    @property
    def source_map(self) -> dict[str, str]:
        return dict(self.sources)


def search_path(extra: tuple[str, ...] = ()) -> tuple[Path, ...]:
    """Roots imports may come from: ``extra``, ``$SCTC_PATH`` entries, the bundled skills."""
    roots = [Path(p) for p in extra]
    env = os.environ.get("SCTC_PATH", "")
    roots += [Path(p) for p in env.split(os.pathsep) if p]
    roots.append(skills_dir())
    return tuple(r.resolve() for r in roots if r.is_dir())


def _inside(path: Path, roots: tuple[Path, ...]) -> bool:
    return any(path == r or r in path.parents for r in roots)


def resolve_import(
    spec: str, importer: Path, roots: tuple[Path, ...], span: Span
) -> tuple[Path | None, Diagnostic | None]:
    """Find ``spec`` next to the importer, then under each root; never outside the roots."""
    if not spec or spec.startswith(("/", "\\")) or ":" in spec or "\\" in spec:
        return None, error(
            "import-outside-path",
            f"import `{spec}` must be a relative path",
            span,
            "write a path relative to the skill search path",
        )
    if not spec.endswith((".sct", ".yaml", ".yml")):
        return None, error("import-kind", f"import `{spec}` is not a .sct or .yaml file", span)
    allowed = roots + (importer.parent.resolve(),)
    candidates = [importer.parent / spec] + [r / spec for r in roots]
    outside = 0
    for c in candidates:
        rc = c.resolve()
        if not _inside(rc, allowed):
            outside += 1
            continue
        if rc.is_file():
            return rc, None
    if outside == len(candidates):
        return None, error(
            "import-outside-path",
            f"import `{spec}` resolves outside the skill search path",
            span,
            "keep library files under skills/ or a folder in $SCTC_PATH",
        )
    names = []
    for r in roots:
        names += [str(p.relative_to(r)) for p in r.rglob("*.sct")]
    return None, error(
        "import-not-found",
        f"cannot find `{spec}` on the skill search path",
        span,
        did_you_mean(spec, names),
    )


@lru_cache(maxsize=256)
def _parse_cached(text: str, path: str, yaml_kind: bool) -> tuple[A.Module | None, tuple]:
    """Parsing is a pure function of (text, path): library files are parsed once a process."""
    if yaml_kind:
        from sctc.frontend.yamlskill import parse_yaml_text

        module, d = parse_yaml_text(text, path)
    else:
        module, d = parse_text(text, path)
    return module, tuple(d)


def load_module(
    path: Path, overrides: Mapping[str, str] | None = None
) -> tuple[A.Module | None, str | None, list[Diagnostic]]:
    """Read and parse one file (.sct or the paper's YAML). ``overrides``: texts by resolved
    path that win over the disk (an editor's unsaved buffers)."""
    path = Path(path)
    text = (overrides or {}).get(str(path.resolve()))
    if text is not None:
        src, diags = decode(text.encode("utf-8"), str(path))
    else:
        src, diags = read(path)
    if src is None:
        return None, None, diags
    module, d = _parse_cached(src.text, src.path, path.suffix in (".yaml", ".yml"))
    return module, src.text, diags + list(d)


def load_program(
    path: str | Path, extra_roots: tuple[str, ...] = (), overrides: Mapping[str, str] | None = None
) -> tuple[Program | None, list[Diagnostic]]:
    """Load a skill file and, transitively, what it imports (``overrides``: as for
    :func:`load_module`)."""
    p = Path(path)
    root, text, diags = load_module(p, overrides)
    if root is None:
        return None, diags
    sources = [(str(p), text or "")]
    roots = search_path(extra_roots) + (p.parent.resolve(),)
    modules = [root]
    seen = {p.resolve()}
    queue = [(root, p)]
    while queue:
        mod, mpath = queue.pop(0)
        for imp in mod.imports:
            target, d = resolve_import(imp.path, mpath, roots, imp.span)
            if d:
                diags.append(d)
                continue
            assert target is not None
            if target in seen:
                continue
            if len(seen) >= MAX_IMPORTS:
                diags.append(
                    error("too-many-imports", f"more than {MAX_IMPORTS} files imported", imp.span)
                )
                break
            seen.add(target)
            m, t, d2 = load_module(target, overrides)
            diags += d2
            if m is None:
                continue
            sources.append((str(target), t or ""))
            modules.append(m)
            queue.append((m, target))
    return Program(root, tuple(modules), tuple(sources)), diags
