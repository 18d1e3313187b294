"""Each phase's exits as a user reads them on the tablet: where each transition leads, how far
that is from the skill's success, and its guard as plain conditions on what a person sees.

The result is JSON (stored in artifacts) and is what the generic simulated user pursues
(``sctc.users.goal``). A guard becomes its alternatives (disjunctive normal form, at most
``MAX_ALTERNATIVES``), each a list of conditions:

- ``{"kind": "compare", "expr": E, "op": "<", "value": v}`` and
  ``{"kind": "range", "expr": E, "lo": a, "hi": b}``, E an expression (below);
- ``{"kind": "trigger"}``, ``{"kind": "grasped", "role": r, "grasped": bool}``,
  ``{"kind": "auto_done"}``; ``negated: true`` on a condition that must not hold.

Expressions: ``{"kind": "distance", "a": F, "b": F, "dofs": [...], "weights": [...], "in": F}``,
``{"kind": "angle", "a": F, "axis_a": "x", "b": F, "axis_b": "x"}``, ``{"kind": "time"}``,
``{"kind": "force"}``, ``{"kind": "dof", "subject": F, "dof": "z", "ref": F}``, or
``{"kind": "opaque"}`` (anything else: the user cannot read it). Frames F:
``{"kind": "world", "role", "frame", "offset": [xyz, rpy]}``, ``{"kind": "ee", "frame",
"via", "offset"}``, ``{"kind": "offset", "base": F, "offset"}``, ``{"kind": "facing",
"body": F, "toward": F, "up": F, "origin": F | None}``.
"""

from __future__ import annotations

import itertools
import math
from collections import deque

from sctc import ir

MAX_ALTERNATIVES = 8


def _pose(p: ir.Pose) -> list:
    return [list(p.xyz), list(p.rpy)]


def frame_json(f) -> dict | None:
    if f is None:
        return None
    if isinstance(f, ir.WorldFrame):
        return {"kind": "world", "role": f.role, "frame": f.frame, "offset": _pose(f.offset)}
    if isinstance(f, ir.EEFrame):
        return {"kind": "ee", "frame": f.frame, "via": f.via, "offset": _pose(f.offset)}
    if isinstance(f, ir.OffsetFrame):
        return {"kind": "offset", "base": frame_json(f.base), "offset": _pose(f.offset)}
    if isinstance(f, ir.FacingFrame):
        return {
            "kind": "facing",
            "body": frame_json(f.body),
            "toward": frame_json(f.toward),
            "up": frame_json(f.up),
            "origin": frame_json(f.origin),
        }
    return {"kind": "unknown"}


def expr_json(e) -> dict:
    if isinstance(e, ir.Distance):
        return {
            "kind": "distance",
            "a": frame_json(e.a),
            "b": frame_json(e.b),
            "dofs": list(e.dofs),
            "weights": list(e.weights),
            "in": frame_json(e.frame),
        }
    if isinstance(e, ir.AxisAngle):
        return {
            "kind": "angle",
            "a": frame_json(e.a),
            "axis_a": e.axis_a,
            "b": frame_json(e.b),
            "axis_b": e.axis_b,
        }
    if isinstance(e, ir.TimeInPhase):
        return {"kind": "time"}
    if isinstance(e, ir.Force) and e.direction is None:
        return {"kind": "force"}
    if isinstance(e, ir.Dof):
        return {
            "kind": "dof",
            "subject": frame_json(e.subject),
            "dof": e.dof,
            "ref": frame_json(e.ref),
        }
    return {"kind": "opaque"}


def _dnf(g, negated: bool = False) -> list[list[dict]]:
    """Alternatives (lists of conditions, all of which must hold) of guard ``g``."""
    if isinstance(g, ir.Not):
        return _dnf(g.arg, not negated)
    if isinstance(g, (ir.And, ir.Or)):
        parts = [_dnf(a, negated) for a in g.args]
        conj = isinstance(g, ir.And) != negated  # De Morgan
        if conj:
            out = [sum(combo, []) for combo in itertools.product(*parts)]
        else:
            out = [alt for p in parts for alt in p]
        return out[:MAX_ALTERNATIVES]
    if isinstance(g, ir.Compare):
        c = {"kind": "compare", "expr": expr_json(g.expr), "op": g.op, "value": g.value}
    elif isinstance(g, ir.InRange):
        c = {"kind": "range", "expr": expr_json(g.expr), "lo": g.lo, "hi": g.hi}
    elif isinstance(g, ir.Trigger):
        c = {"kind": "trigger"}
    elif isinstance(g, ir.GraspState):
        c = {"kind": "grasped", "role": g.role, "grasped": g.grasped}
    elif isinstance(g, ir.AutoDone):
        c = {"kind": "auto_done"}
    else:
        c = {"kind": "opaque"}
    if negated:
        c = {**c, "negated": True}
    return [[c]]


def steps_to_success(skill: ir.Skill) -> dict[str, int]:
    """Each phase's fewest transitions to a success terminal (phases that cannot reach one
    are left out)."""
    into: dict[str, list[str]] = {p.name: [] for p in skill.phases}
    for p in skill.phases:
        for t in p.transitions:
            into[t.target].append(p.name)
    dist = {p.name: 0 for p in skill.phases if p.terminal == "success"}
    todo = deque(dist)
    while todo:
        n = todo.popleft()
        for src in into[n]:
            if src not in dist:
                dist[src] = dist[n] + 1
                todo.append(src)
    return dist


def phase_exits(skill: ir.Skill) -> tuple[tuple[dict, ...], ...]:
    """Per phase (in order): its exits, ``{"target", "steps", "alternatives"}``, where
    ``steps`` is the target's distance to success (None: it cannot reach success)."""
    dist = steps_to_success(skill)
    return tuple(
        tuple(
            {"target": t.target, "steps": dist.get(t.target), "alternatives": _dnf(t.guard)}
            for t in p.transitions
        )
        for p in skill.phases
    )


def _plain(v):
    if isinstance(v, tuple):
        return [_plain(x) for x in v]
    if isinstance(v, float) and not math.isfinite(v):
        return "inf" if v > 0 else "-inf"
    return v


def phase_shapes(p: ir.Phase) -> tuple[dict, ...]:
    """The phase's geometric constraints as drawable shapes (JSON): ``kind`` (cone,
    cylinder, plane, sphere, box), the constraint's ``name``, its reference frame ``ref``
    (:func:`frame_json`) and ``params`` in SI units, as ``ir.Manifold`` documents them."""
    out = []
    for c in p.constraints:
        if isinstance(c, ir.Manifold):
            out.append(
                {
                    "kind": c.kind,
                    "name": c.name,
                    "ref": frame_json(c.ref),
                    "params": {k: _plain(v) for k, v in c.params},
                }
            )
    return tuple(out)
