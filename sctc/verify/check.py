"""A skill file checked in one call: the front end (``sctc.frontend.check``), lowering to
the IR, the lint, the deep lint and, on request, the geometric lint."""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

from sctc import ir
from sctc.diagnostics import Diagnostic, error, sort_key
from sctc.frontend import check as front_end
from sctc.frontend.analyze.lint import check_block_names, lint
from sctc.frontend.analyze.plausible import check_plausible
from sctc.frontend.analyze.program import Program
from sctc.ir import units as U
from sctc.lower.skill import lower_skill
from sctc.objects.db import ObjectDB, load_db_checked
from sctc.verify.deep import deep_lint


class CheckResult(NamedTuple):
    """What the checks made of a file: the IR (None on errors), diagnostics, sources."""

    skill: ir.Skill | None
    diagnostics: list[Diagnostic]
    sources: dict[str, str]
    program: Program | None

    @property
    def ok(self) -> bool:
        """No errors (a library file, holding blocks only, has no skill and can be ok)."""
        if any(d.is_error for d in self.diagnostics):
            return False
        return self.skill is not None or bool(self.program and self.program.root.blocks)


def _geometry(path, db, skill: ir.Skill, extra_roots) -> list[Diagnostic]:
    """The geometric checks, in the skill's scene, with frames from the bound objects."""
    from sctc.verify.geometric import check_geometry, world_for

    base, classes = world_for(skill)
    if classes:
        again = check_file(
            path, db, run_lint=False, extra_roots=extra_roots, instance_classes=classes
        )
        skill = again.skill or skill
    return check_geometry(skill, base)


def _dedupe(diags: list[Diagnostic]) -> list[Diagnostic]:
    seen, out = set(), []
    for d in diags:
        key = (d.code, d.message, d.span)
        if key not in seen:
            seen.add(key)
            out.append(d)
    return sorted(out, key=sort_key)


def _masses(
    skill: ir.Skill, db: ObjectDB, instance_classes: dict[str, str] | None
) -> dict[str, float]:
    """Each role's class ``mass`` [kg], where the class (or the bound instance's) has one."""
    out = {}
    for p in skill.parameters:
        cls = (instance_classes or {}).get(p.name, p.cls)
        if not db.has(cls):
            continue
        m = db.properties(cls).get("mass")
        if m is not None and m.dim == U.MASS:
            out[p.name] = m.value
    return out


def check_file(
    path: str | Path,
    db: ObjectDB | None = None,
    skill_name: str | None = None,
    run_lint: bool = True,
    extra_roots: tuple[str, ...] = (),
    instance_classes: dict[str, str] | None = None,
    geometry: bool = False,
    overrides: dict[str, str] | None = None,
) -> CheckResult:
    """Compile a skill file to IR; never raises on bad input.

    Args:
        path: the skill file (``.sct`` or the paper's YAML).
        db: the object classes (default: the bundled ones and the search path's).
        skill_name: which skill of the file (default: its only one).
        run_lint: run the lint (the structural checks always run).
        extra_roots: more folders to resolve ``import`` in.
        instance_classes: roles -> the classes of the world objects they will be bound to,
            so that frames come from those objects (a thermos's tip, not a generic bottle's).
        geometry: run the geometric lint too (``sctc.verify.geometric``, about 0.5 s).
        overrides: file texts by resolved path that win over the disk (an editor's buffers).

    Returns:
        A ``CheckResult``: the skill as ``sctc.ir.Skill`` (None if it has errors), its
        diagnostics (code, message, span, hint) and the source texts they point into.
    """
    db_diags: list[Diagnostic] = []
    if db is None:  # the classes on the search path; a broken class file is a diagnostic
        db, db_diags = load_db_checked()
    fe = front_end(path, extra_roots, overrides)
    program, diags = fe.program, db_diags + fe.diagnostics
    if program is None:
        return CheckResult(None, _dedupe(diags), fe.sources, None)
    sources = fe.sources
    root = program.root
    if not root.skills:
        if root.blocks and run_lint:
            diags += check_block_names(root)
        if not root.blocks and not any(d.is_error for d in diags):
            diags.append(
                error(
                    "no-skill",
                    "the file defines no skill",
                    ir.Span(str(path), 1, 1),
                    "start with `skill NAME(param: class)`",
                )
            )
        return CheckResult(None, _dedupe(diags), sources, program)
    skills = root.skills
    if skill_name is not None:
        skills = tuple(s for s in skills if s.name == skill_name)
        if not skills:
            diags.append(
                error(
                    "unknown-skill",
                    f"the file has no skill `{skill_name}`",
                    ir.Span(str(path), 1, 1),
                )
            )
            return CheckResult(None, _dedupe(diags), sources, program)
    elif len(skills) > 1:
        diags.append(
            error(
                "several-skills",
                "a file holds one skill",
                skills[1].span,
                "move the others to their own files",
            )
        )
        return CheckResult(None, _dedupe(diags), sources, program)
    skill_ast = skills[0]
    if any(d.is_error for d in diags):
        return CheckResult(None, _dedupe(diags), sources, program)
    try:
        skill, d2, used = lower_skill(
            skill_ast, program.blocks(), db, root.kind, sources, instance_classes
        )
        diags += d2
        if skill is not None and run_lint:
            diags += lint(skill, root, used)
            diags += deep_lint(skill)
            diags += check_plausible(skill, _masses(skill, db, instance_classes))
            if geometry and not any(d.is_error for d in diags):
                diags += _geometry(path, db, skill, extra_roots)
    except Exception as exc:  # noqa: BLE001 - a bug in sctc is reported, never a traceback
        skill = None
        diags.append(
            error(
                "internal",
                f"sctc failed on this skill ({type(exc).__name__}: {exc}); please report it",
                skill_ast.span,
            )
        )
    if any(d.is_error for d in diags):
        skill = None
    return CheckResult(skill, _dedupe(diags), sources, program)
