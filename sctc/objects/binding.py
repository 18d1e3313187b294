"""Binding a skill's roles to a world's objects by class, not by name.

Each parameter ``role: class`` takes an instance whose class is that class or derives from
it; an ``in hand`` parameter prefers the instance the world puts in the hand. Explicit
choices (``--bind role=instance``) come first. Two instances never share a role, an
ambiguous choice is a diagnostic naming the candidates and how to choose, never a guess.
:func:`bindings` lists every assignment (the tablet's task list, the geometric lint's worlds).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from typing import NamedTuple

from sctc import ir
from sctc.diagnostics import Diagnostic, did_you_mean, error
from sctc.objects.db import ObjectDB
from sctc.objects.world import World


class Binding(NamedTuple):
    roles: tuple[tuple[str, str], ...]  # (role, instance) in parameter order
    diagnostics: tuple[Diagnostic, ...]

    @property
    def ok(self) -> bool:
        return not any(d.is_error for d in self.diagnostics)

    def instance(self, role: str) -> str:
        return dict(self.roles)[role]


def parse_binds(items: Sequence[str]) -> tuple[dict[str, str], list[Diagnostic]]:
    """``["cup=blue_cup"]`` -> ``{"cup": "blue_cup"}``; malformed items are diagnostics."""
    out: dict[str, str] = {}
    diags = []
    for item in items:
        role, sep, inst = item.partition("=")
        if not sep or not role.strip() or not inst.strip():
            diags.append(
                error(
                    "bad-bind",
                    f"--bind {item!r}: expected ROLE=INSTANCE",
                    None,
                    "for example --bind cup=blue_cup",
                )
            )
            continue
        out[role.strip()] = inst.strip()
    return out, diags


def bind_roles(
    skill: ir.Skill, world: World, db: ObjectDB, chosen: Mapping[str, str] | None = None
) -> Binding:
    """Bind every parameter of ``skill`` to a distinct instance of ``world``."""
    chosen = dict(chosen or {})
    diags: list[Diagnostic] = []
    params = {p.name: p for p in skill.parameters}
    names = [i.name for i in world.instances]
    insts = {i.name: i for i in world.instances}
    where = ir.Span(world.path, 1, 1)
    taken: dict[str, str] = {}  # instance -> role
    out: dict[str, str] = {}
    for role, inst in chosen.items():
        p = params.get(role)
        if p is None:
            diags.append(
                error(
                    "bad-bind",
                    f"--bind {role}={inst}: the skill has no parameter `{role}`",
                    None,
                    did_you_mean(role, params) or f"its parameters: {', '.join(params)}",
                )
            )
            continue
        if inst not in insts:
            diags.append(
                error(
                    "bad-bind",
                    f"--bind {role}={inst}: the world has no object `{inst}`",
                    where,
                    did_you_mean(inst, names) or f"its objects: {', '.join(names) or 'none'}",
                )
            )
            continue
        if not db.is_a(insts[inst].cls, p.cls):
            diags.append(
                error(
                    "bad-bind",
                    f"--bind {role}={inst}: `{inst}` is a `{insts[inst].cls}`, not a `{p.cls}`",
                    where,
                )
            )
            continue
        out[role] = inst
        taken[inst] = role
    for p in skill.parameters:
        if p.name in out or p.name in chosen:
            continue
        fits = [i for i in world.instances if db.is_a(i.cls, p.cls) and i.name not in taken]
        if p.in_hand and any(i.in_hand for i in fits):
            fits = [i for i in fits if i.in_hand]
        elif not p.in_hand:
            fits = [i for i in fits if not i.in_hand] or fits
        if not fits:
            have = ", ".join(f"{i.name} ({i.cls})" for i in world.instances) or "none"
            diags.append(
                error(
                    "unbound-role",
                    f"no object of the world is a `{p.cls}` for parameter `{p.name}`",
                    p.span or where,
                    f"the world's objects: {have}",
                )
            )
            continue
        if len(fits) > 1:
            cands = ", ".join(i.name for i in fits)
            diags.append(
                error(
                    "ambiguous-binding",
                    f"parameter `{p.name}` (a `{p.cls}`) could be any of: {cands} in {world.path}",
                    p.span or where,
                    f"choose one with --bind {p.name}={fits[0].name}",
                )
            )
            continue
        out[p.name] = fits[0].name
        taken[fits[0].name] = p.name
    roles = tuple((p.name, out[p.name]) for p in skill.parameters if p.name in out)
    return Binding(roles, tuple(diags))


class Task(NamedTuple):
    skill: str
    path: str
    binding: tuple[tuple[str, str], ...]  # (role, instance)
    needs_in_hand: tuple[str, ...]  # instances that must be grasped first

    def label(self) -> str:
        args = ", ".join(f"{r}={i}" for r, i in self.binding)
        out = f"{self.skill}({args})"
        if self.needs_in_hand:
            out += f"  [after grasping {', '.join(self.needs_in_hand)}]"
        return out


def bindings(skill: ir.Skill, world: World, db: ObjectDB) -> list[Task]:
    """Every assignment of distinct world instances to the skill's parameters."""
    options = []
    for p in skill.parameters:
        options.append([i for i in world.instances if db.is_a(i.cls, p.cls)])
    tasks = []
    for combo in itertools.product(*options):
        if len({i.name for i in combo}) != len(combo):
            continue
        need = tuple(i.name for p, i in zip(skill.parameters, combo) if p.in_hand and not i.in_hand)
        binding = tuple((p.name, i.name) for p, i in zip(skill.parameters, combo))
        tasks.append(Task(skill.name, skill.source_path, binding, need))
    return tasks
