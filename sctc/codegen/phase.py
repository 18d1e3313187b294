"""One phase of a skill lowered to CasADi functions (the runtime's hot path).

Functions (poses are 16-vectors, 4x4 column-major; ``P`` is the :class:`ParamLayout` vector):

* ``start(H_prev, P) -> (H_im, q, C, l, u, viol_hard, viol_all, model_err)``: Algorithm 1,
  then the linearised QP data at ``H_im`` (``model_err`` = 0).
* ``iter(H_k, delta, H_im, P) -> (H_next, q, C, l, u, viol_hard, viol_all, model_err)``:
  ``H_next = retract(H_k, delta)``, the QP data there, and
  ``model_err = max |g(H_next) - g(H_k) - J(H_k) delta|`` (how well the linearisation at
  ``H_k`` predicted the rows).
* ``rows(H, P) -> (g, J)``: row values and dense 6-column Jacobians.
* ``guards(H, P) -> (first, fire, values)``: index + 1 of the first firing transition
  (0: none), one 0/1 per transition and the value of each compared expression
  (depth-first order).
* ``hmap(H_prev, P) -> H_im``: Algorithm 1 alone.
* ``drive_goal(H, P) -> H_goal``: where the chair parks (phases with ``auto drive`` only).

QP (decision ``z = [delta(6), slack(n_soft)]``): ``min 1/2 z'Qz + q'z`` with
``Q = diag(2 w_pose^2, 2 w_slack)`` and ``q = [-2 w_pose^2 * delta_im, 0]``;
rows ``l <= C z <= u`` with ``C = [J, S]`` (``S`` adds a slack to each soft row),
``l = lo - g`` and ``u = hi - g``.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from sctc import ir
from sctc.codegen.layout import ParamLayout
from sctc.codegen.lower import LoweringError, Scope
from sctc.codegen.mapping import apply_mappings
from sctc.geometry import Pose3, log_so3, retract, retract_linear

BIG = 1e20  # stands for an infinite bound in the QP
PRIORITY_GAIN = 100.0  # weight ratio between consecutive priority levels of soft rows


@dataclass(frozen=True)
class RowInfo:
    """Metadata of one QP row: its constraint, bounds and softness."""

    constraint: str
    index: int  # constraint index in the phase
    label: str
    lo: float
    hi: float
    hard: bool
    weight: float  # effective slack weight (soft rows), priority gain included
    priority: int


@dataclass(frozen=True)
class PoseWeights:
    """Projection metric ``W``: position [1/m] and rotation [1/rad] weights."""

    position: float = 1.0
    rotation: float = 0.1


def orthonormalize(H: Pose3) -> Pose3:
    """Gram-Schmidt on the rotation (removes drift accumulated over many cycles)."""
    x = H.R[:, 0] / ca.norm_2(H.R[:, 0])
    y = H.R[:, 1] - ca.dot(x, H.R[:, 1]) * x
    y = y / ca.norm_2(y)
    return Pose3(ca.horzcat(x, y, ca.cross(x, y)), H.p)


def _row_infos(phase: ir.Phase, counts: list[tuple[int, list[str]]]) -> list[RowInfo]:
    soft_levels = sorted({c.softness.priority for c in phase.constraints if not c.softness.hard})
    infos = []
    for ci, (c, (_, labels)) in enumerate(zip(phase.constraints, counts)):
        s = c.softness
        if s.weight <= 0 and not s.hard:
            raise LoweringError("a soft constraint needs weight > 0", c.name, c.span)
        gain = PRIORITY_GAIN ** soft_levels.index(s.priority) if not s.hard else 1.0
        for lab in labels:
            infos.append(RowInfo(c.name, ci, lab, 0.0, 0.0, s.hard, s.weight * gain, s.priority))
    return infos


@dataclass(frozen=True)
class PhaseFunctions:
    name: str
    functions: dict[str, ca.Function]
    rows: tuple[RowInfo, ...]
    n_soft: int
    hessian: tuple[float, ...]  # diagonal of Q


def compile_phase(
    phase: ir.Phase,
    layout: ParamLayout,
    interface: ir.Interface,
    weights: PoseWeights = PoseWeights(),
) -> PhaseFunctions:
    """Lower ``phase`` to its CasADi functions."""
    P = ca.SX.sym("P", layout.size)
    Hs = ca.SX.sym("H", 16)
    H = Pose3.from_matrix(Hs)

    # rows and their Jacobians at a symbolic pose
    d = ca.SX.sym("d", 6)

    def rows_at(Hp: Pose3) -> tuple[ca.SX, list[float], list[float], list[tuple[int, list[str]]]]:
        scope = Scope(Hp, P, layout)
        exprs, lo, hi, counts = [], [], [], []
        for c in phase.constraints:
            try:
                rs = scope.rows(c)
            except LoweringError as e:
                if e.where:
                    raise
                raise LoweringError(
                    str(e), f"phase {phase.name!r}, constraint {c.name!r}", c.span
                ) from None
            exprs += [r.expr for r in rs]
            lo += [r.lo for r in rs]
            hi += [r.hi for r in rs]
            counts.append((len(rs), [r.label for r in rs]))
        return (ca.vertcat(*exprs) if exprs else ca.SX(0, 1)), lo, hi, counts

    g_lin, lo, hi, counts = rows_at(retract_linear(H, d))
    g = ca.substitute(g_lin, d, ca.DM.zeros(6))
    J = ca.densify(ca.substitute(ca.jacobian(g_lin, d), d, ca.DM.zeros(6)))
    infos = _row_infos(phase, counts)
    infos = [
        RowInfo(r.constraint, r.index, r.label, float(a), float(b), r.hard, r.weight, r.priority)
        for r, a, b in zip(infos, lo, hi)
    ]
    m = len(infos)
    soft = [i for i, r in enumerate(infos) if not r.hard]
    n_soft = len(soft)
    S = np.zeros((m, n_soft))
    for k, i in enumerate(soft):
        S[i, k] = 1.0
    lo_c = ca.DM(np.clip(lo, -BIG, BIG)) if m else ca.DM(0, 1)
    hi_c = ca.DM(np.clip(hi, -BIG, BIG)) if m else ca.DM(0, 1)
    hard = np.array([1.0 if r.hard else 0.0 for r in infos])

    w2 = np.array([weights.position**2] * 3 + [weights.rotation**2] * 3)
    hessian = tuple(2.0 * w2) + tuple(2.0 * infos[i].weight for i in soft)

    def qp_data(Hp: Pose3, Hs_p: ca.SX, dim: ca.SX | ca.DM) -> list[ca.SX]:
        gp = ca.substitute(g, Hs, Hs_p)
        Jp = ca.substitute(J, Hs, Hs_p)
        C = ca.densify(ca.horzcat(Jp, ca.DM(S))) if m else ca.SX(0, 6 + n_soft)
        q = ca.vertcat(-2.0 * ca.DM(w2) * dim, ca.DM.zeros(n_soft))
        if m:
            over = ca.fmax(ca.fmax(lo_c - gp, gp - hi_c), 0.0)
            vh = ca.mmax(over * ca.DM(hard)) if hard.any() else ca.SX(0.0)
            va = ca.mmax(over)
        else:
            vh = va = ca.SX(0.0)
        return [q, C, lo_c - gp, hi_c - gp, vh, va]

    Hprev_s = ca.SX.sym("H_prev", 16)
    Hprev = orthonormalize(Pose3.from_matrix(Hprev_s))
    try:
        Him = apply_mappings(Hprev, P, layout, interface, phase.mappings, phase.auto)
    except LoweringError as e:
        raise LoweringError(str(e), f"phase {phase.name!r}", e.span) from None
    Him_s = Him.flat()
    start_out = [Him_s] + qp_data(Him, Him_s, ca.DM.zeros(6))

    Hk_s = ca.SX.sym("H_k", 16)
    delta = ca.SX.sym("delta", 6)
    Himp_s = ca.SX.sym("H_im", 16)
    Hn = retract(Pose3.from_matrix(Hk_s), delta)
    Hn_s = Hn.flat()
    Him_p = Pose3.from_matrix(Himp_s)
    dim = ca.vertcat(Him_p.p - Hn.p, log_so3(ca.mtimes(Him_p.R, Hn.R.T)))
    iter_out = [Hn_s] + qp_data(Hn, Hn_s, dim)
    # how well the linear model of the rows at H_k predicted them at H_next
    if m:
        g_k, J_k = ca.substitute([g, J], [Hs], [Hk_s])
        g_n = ca.substitute(g, Hs, Hn_s)
        model_err = ca.mmax(ca.fabs(g_n - g_k - ca.mtimes(J_k, delta)))
    else:
        model_err = ca.SX(0.0)
    iter_out.append(model_err)
    start_out.append(ca.SX(0.0))

    qnames = ["q", "C", "l", "u", "viol_hard", "viol_all", "model_err"]
    gscope = Scope(H, P, layout)
    fires: list[ca.SX] = []
    values: list[ca.SX] = []
    for t in phase.transitions:
        try:
            fires.append(gscope.guard(t.guard))
        except LoweringError as e:
            raise LoweringError(
                str(e), f"phase {phase.name!r}, transition to {t.target!r}", t.span
            ) from None
        _guard_values(gscope, t.guard, values)
    # index + 1 of the first firing transition (0: none), so the runtime reads one number
    first = ca.SX(0.0)
    for k in reversed(range(len(fires))):
        first = ca.if_else(fires[k], float(k + 1), first)
    opts = {"cse": True}
    fns = {
        "start": ca.Function(
            f"{phase.name}_start", [Hprev_s, P], start_out, ["H_prev", "P"], ["H_im"] + qnames, opts
        ),
        "iter": ca.Function(
            f"{phase.name}_iter",
            [Hk_s, delta, Himp_s, P],
            iter_out,
            ["H_k", "delta", "H_im", "P"],
            ["H_next"] + qnames,
            opts,
        ),
        "rows": ca.Function(f"{phase.name}_rows", [Hs, P], [g, J], ["H", "P"], ["g", "J"], opts),
        "guards": ca.Function(
            f"{phase.name}_guards",
            [Hs, P],
            [
                first,
                ca.vertcat(*fires) if fires else ca.SX(0, 1),
                ca.vertcat(*values) if values else ca.SX(0, 1),
            ],
            ["H", "P"],
            ["first", "fire", "values"],
            opts,
        ),
        "hmap": ca.Function(
            f"{phase.name}_hmap", [Hprev_s, P], [Him_s], ["H_prev", "P"], ["H_im"], opts
        ),
    }
    if phase.drive is not None:  # where the chair parks: the goal frame's world pose
        fns["drive_goal"] = ca.Function(
            f"{phase.name}_drive_goal",
            [Hs, P],
            [gscope.frame(phase.drive.goal).flat()],
            ["H", "P"],
            ["H_goal"],
            opts,
        )
    return PhaseFunctions(phase.name, fns, tuple(infos), n_soft, hessian)


def _guard_values(scope: Scope, g: ir.Guard, out: list[ca.SX]) -> None:
    if isinstance(g, (ir.Compare, ir.InRange)):
        out.append(scope.expr(g.expr))
    elif isinstance(g, (ir.And, ir.Or)):
        for a in g.args:
            _guard_values(scope, a, out)
    elif isinstance(g, ir.Not):
        _guard_values(scope, g.arg, out)
