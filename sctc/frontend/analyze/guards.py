"""Guards as sets: disjunctive normal form over interval atoms, and satisfiability.

Within one control cycle nothing moves, so the guards a chain of transitions evaluates all
see the same pose and world; what differs is per-phase state: ``time_in_phase`` is 0 on the
cycle a phase is entered, and its autonomous motion has not finished.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

from sctc import ir

MAX_TERMS = 256
EPS = 1e-12


class Interval(NamedTuple):
    lo: float
    hi: float
    lo_open: bool = False
    hi_open: bool = False

    def intersect(self, o: Interval) -> Interval:
        if self.lo > o.lo or (self.lo == o.lo and self.lo_open):
            lo, lo_open = self.lo, self.lo_open
        else:
            lo, lo_open = o.lo, o.lo_open
        if self.hi < o.hi or (self.hi == o.hi and self.hi_open):
            hi, hi_open = self.hi, self.hi_open
        else:
            hi, hi_open = o.hi, o.hi_open
        return Interval(lo, hi, lo_open, hi_open)

    @property
    def empty(self) -> bool:
        if self.lo > self.hi + EPS:
            return True
        return abs(self.lo - self.hi) <= EPS and (self.lo_open or self.hi_open)


FULL = Interval(-math.inf, math.inf, True, True)


def natural_range(e: ir.Expr) -> Interval:
    """Values an expression can take whatever the pose: a distance is never negative..."""
    if isinstance(e, ir.Distance):
        return Interval(0.0, math.inf, False, True)
    if isinstance(e, ir.AxisAngle):
        return Interval(0.0, math.pi)
    if isinstance(e, ir.Dot):
        return Interval(-1.0, 1.0)
    if isinstance(e, ir.TimeInPhase):
        return Interval(0.0, math.inf, False, True)
    if isinstance(e, ir.Force) and e.direction is None:
        return Interval(0.0, math.inf, False, True)
    if isinstance(e, ir.Input):
        return Interval(0.0, 1.0) if e.channel == "trigger" else Interval(-1.0, 1.0)
    if isinstance(e, ir.Dof) and e.dof in ir.ORIENTATION_DOFS:
        half = math.pi / 2 if e.dof == "pitch" else math.pi
        return Interval(-half, half)
    if isinstance(e, ir.Clamp):
        return Interval(e.lo, e.hi)
    if isinstance(e, ir.Ramp):
        return Interval(min(e.y0, e.y1), max(e.y0, e.y1))
    if isinstance(e, ir.Unary) and e.op in ("abs", "sqrt"):
        return Interval(0.0, math.inf, False, True)
    if isinstance(e, ir.Unary) and e.op in ("sin", "cos"):
        return Interval(-1.0, 1.0)
    return FULL


@dataclass(frozen=True)
class Atom:
    """A literal: ``expr`` in ``interval``, or a boolean word (trigger, grasped, auto)."""

    expr: ir.Expr | tuple[str, str] | None  # ("time_in_phase", phase): see ``localize``
    interval: Interval | None
    word: tuple | None = None  # ("trigger", True), ("grasp", role, True), ("auto", True)


def _cmp_interval(op: str, v: float) -> Interval:
    return {
        "<": Interval(-math.inf, v, True, True),
        "<=": Interval(-math.inf, v, True, False),
        ">": Interval(v, math.inf, True, True),
        ">=": Interval(v, math.inf, False, True),
        "==": Interval(v, v),
    }[op]


def _negate_cmp(op: str, v: float) -> list[Interval]:
    return {
        "<": [Interval(v, math.inf, False, True)],
        "<=": [Interval(v, math.inf, True, True)],
        ">": [Interval(-math.inf, v, True, False)],
        ">=": [Interval(-math.inf, v, True, True)],
        "==": [Interval(-math.inf, v, True, True), Interval(v, math.inf, True, True)],
    }[op]


Term = tuple[Atom, ...]  # a conjunction


def dnf(g: ir.Guard, negate: bool = False) -> list[Term]:
    """The guard (or its negation) as a disjunction of conjunctions of atoms."""
    if isinstance(g, ir.Not):
        return dnf(g.arg, not negate)
    if isinstance(g, (ir.And, ir.Or)):
        conj = isinstance(g, ir.And) != negate
        parts = [dnf(a, negate) for a in g.args]
        if conj:
            terms: list[Term] = [()]
            for p in parts:
                terms = [t + u for t in terms for u in p][:MAX_TERMS]
            return terms
        out: list[Term] = []
        for p in parts:
            out += p
        return out[:MAX_TERMS]  # an empty disjunction never holds
    if isinstance(g, ir.Compare):
        if negate:
            return [(Atom(g.expr, iv),) for iv in _negate_cmp(g.op, g.value)]
        return [(Atom(g.expr, _cmp_interval(g.op, g.value)),)]
    if isinstance(g, ir.InRange):
        if negate:
            return [
                (Atom(g.expr, Interval(-math.inf, g.lo, True, True)),),
                (Atom(g.expr, Interval(g.hi, math.inf, True, True)),),
            ]
        return [(Atom(g.expr, Interval(g.lo, g.hi)),)]
    if isinstance(g, ir.Trigger):
        return [(Atom(None, None, ("trigger", not negate)),)]
    if isinstance(g, ir.AutoDone):
        return [(Atom(None, None, ("auto", not negate)),)]
    if isinstance(g, ir.GraspState):
        return [(Atom(None, None, ("grasp", g.role, g.grasped != negate)),)]
    return [()]


def phase_bounds(p: ir.Phase) -> dict:
    """Intervals the phase's hard constraints put on expressions (to intersect with guards)."""
    out: dict = {}
    for c in p.constraints:
        if isinstance(c, ir.Bound) and c.softness.hard:
            iv = Interval(c.lo, c.hi, math.isinf(c.lo), math.isinf(c.hi))
            out[c.expr] = out.get(c.expr, natural_range(c.expr)).intersect(iv)
    return out


def entry_atoms(p: ir.Phase) -> list[Atom]:
    """What holds on the cycle a phase is entered: no time has passed, no auto motion is done."""
    atoms = [Atom(ir.TimeInPhase(), Interval(0.0, 0.0))]
    if p.auto or p.drive is not None:
        atoms.append(Atom(None, None, ("auto", False)))
    return atoms


def localize(term: Term, phase: str) -> Term:
    """Time in phase and auto progress belong to a phase: tag them so phases do not mix."""
    out = []
    for a in term:
        if a.expr is not None and isinstance(a.expr, ir.TimeInPhase):
            out.append(Atom(("time_in_phase", phase), a.interval))
        elif a.word is not None and a.word[0] == "auto":
            out.append(Atom(None, None, ("auto", phase, a.word[-1])))
        else:
            out.append(a)
    return tuple(out)


def term_sat(atoms: list[Atom]) -> bool:
    by_expr: dict = {}
    words: dict = {}
    for a in atoms:
        if a.word is not None:
            key, val = a.word[:-1], a.word[-1]
            if words.get(key, val) != val:
                return False
            words[key] = val
            continue
        assert a.expr is not None  # an atom without a word bounds an expression
        nat = (
            natural_range(a.expr)
            if not isinstance(a.expr, tuple)
            else Interval(0.0, math.inf, False, True)
        )
        iv = by_expr.get(a.expr, nat).intersect(a.interval)
        if iv.empty:
            return False
        by_expr[a.expr] = iv
    return True


def bound_atoms(bounds: dict) -> list[Atom]:
    return [Atom(e, iv) for e, iv in bounds.items()]
