"""Geometric lint: questions about the set of poses a phase's hard constraints allow.

Solved over the constraint set with CasADi (``sqpmethod``, whose subproblems are QPs solved
by ``qrqp``), for a set of worlds sampled around the scene's object poses:

* ``impossible-transition``: no allowed pose satisfies the transition's pose conditions
  (a distance the constraints forbid reaching);
* ``empty-phase``: no pose satisfies the hard constraints (within the arm's reach, when
  they are written relative to the wheelchair and it does not follow);
* ``dead-axis``: an input channel whose motion the constraints cancel, and translations
  the constraints leave free that no channel drives.

A check is reported only when it holds in every sampled world, and every solve is
started from several poses, so a report is not an artefact of one local minimum.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from sctc import describe, ir
from sctc.diagnostics import Diagnostic, error, warning
from sctc.frontend.analyze.guards import dnf
from sctc.verify.axes import dead_axes
from sctc.verify.reach import _arm_model, _ik_pose, arm_fk, arm_reach, joint_reachable

TOL = 1e-4  # [m or rad] a residual this small counts as satisfied


@dataclass(frozen=True)
class Sample:
    P: np.ndarray
    ee: np.ndarray  # 4x4 nominal end-effector pose
    wheelchair: np.ndarray


def _pose_expr(e: ir.Expr) -> bool:
    """Does the expression depend on the end-effector pose (what the QP can move)?

    Quantities between world frames (a door's opening angle, the wheelchair's distance to a
    doorway) change with the world, not with the target pose: they are left out."""
    from sctc.lower.scope import moves_with_ee

    if isinstance(e, ir.Dof):
        return moves_with_ee(e.subject) or (e.ref is not None and moves_with_ee(e.ref))
    if isinstance(e, ir.Distance):
        return moves_with_ee(e.a) or moves_with_ee(e.b)
    if isinstance(e, (ir.AxisAngle, ir.Dot)):
        return moves_with_ee(e.a) or moves_with_ee(e.b)
    if isinstance(e, (ir.Unary, ir.Ramp, ir.Clamp, ir.Polynomial)):
        return _pose_expr(e.arg)
    if isinstance(e, ir.Binary):
        return _pose_expr(e.left) or _pose_expr(e.right)
    return False


def world_for(skill: ir.Skill) -> tuple[dict, dict[str, str]]:
    """The skill's scene and the classes of the objects its roles bind to there."""
    base = _base_world(skill)
    return base, dict(base.get("classes", {}))


def _base_world(skill: ir.Skill) -> dict:
    """Object poses from the first bundled world the skill applies to (its scene), else the
    runtime bench's generic world. Objects held in the hand sit 5 cm below the palm."""
    from sctc.objects import load_db, load_world
    from sctc.objects.binding import bindings
    from sctc.objects.nominal import default_world
    from sctc.paths import models_dir

    base = default_world(skill)
    db = load_db()
    for path in sorted((models_dir() / "worlds").glob("*.yaml")):
        world, diags = load_world(str(path), db, models=False)  # poses only: no MuJoCo
        if world is None:
            continue
        tasks = bindings(skill, world, world.db or db)
        if not tasks:
            continue
        held = {p.name for p in skill.parameters if p.in_hand}
        chair = _pose_matrix(world.wheelchair)
        objects = dict(base["objects"])
        for role, inst in tasks[0].binding:
            if role not in held:
                objects[role] = _pose_matrix(world.instance(inst).pose)
        ee = chair @ _pose_matrix(ir.Pose((0.55, -0.30, 0.85)))  # in front, on the arm's side
        grasps = {}
        for role in held:
            T = ee.copy()
            T[2, 3] -= 0.05
            objects[role] = T
            grasps[role] = np.linalg.inv(ee) @ T
        # the classes as written: an instance's own sizes would need the world's database
        classes = {role: world.instance(inst).written_cls for role, inst in tasks[0].binding}
        return {
            "ee": ee,
            "objects": objects,
            "grasps": grasps,
            "wheelchair": chair,
            "world": str(path),
            "classes": classes,
        }
    return base


def _pose_matrix(p: ir.Pose) -> np.ndarray:
    cr, sr = math.cos(p.rpy[0]), math.sin(p.rpy[0])
    cp, sp = math.cos(p.rpy[1]), math.sin(p.rpy[1])
    cy, sy = math.cos(p.rpy[2]), math.sin(p.rpy[2])
    R = (
        np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
        @ np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
        @ np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    )
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p.xyz
    return T


def samples(
    skill: ir.Skill, compiled, n: int = 4, seed: int = 0, base: dict | None = None
) -> list[Sample]:
    """The skill's scene (or a generic world), and ``n - 1`` copies with the objects moved
    by up to 5 cm and turned by up to 10 deg: the perception error a skill must tolerate."""
    from sctc.runtime import World, bind

    base = base or _base_world(skill)
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        objects = {}
        for r, T in base["objects"].items():
            T = np.array(T, dtype=float)
            if k > 0 and r not in base["grasps"]:
                T[:3, 3] += rng.uniform(-0.05, 0.05, 3)
                a = rng.uniform(-math.radians(10), math.radians(10))
                Rz = np.array(
                    [[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]]
                )
                T[:3, :3] = Rz @ T[:3, :3]
            objects[r] = T
        w = World(objects, base["grasps"], base["wheelchair"])
        b = bind(compiled, w, base["ee"])
        out.append(Sample(np.array(b.P), np.array(base["ee"]), np.array(base["wheelchair"])))
    return out


def _uses_role(node: object, role: str) -> bool:
    """Does an IR node refer to a frame of the world object ``role``?"""
    import dataclasses

    if isinstance(node, ir.WorldFrame):
        return node.role == role
    if isinstance(node, tuple):
        return any(_uses_role(x, role) for x in node)
    if dataclasses.is_dataclass(node) and not isinstance(node, type):
        return any(_uses_role(getattr(node, f.name), role) for f in dataclasses.fields(node))
    return False


def _exp_so3(w: ca.SX) -> ca.SX:
    """Rodrigues' formula with a smoothed angle: finite derivatives at w = 0."""
    th = ca.sqrt(ca.dot(w, w) + 1e-12)
    K = ca.skew(w)
    return ca.SX.eye(3) + ca.sin(th) / th * K + (1 - ca.cos(th)) / th**2 * ca.mtimes(K, K)


_SQP: dict[str, Any] = {
    "qpsol": "qrqp",
    "print_header": False,
    "print_iteration": False,
    "print_time": False,
    "print_status": False,
    "max_iter": 60,
    "error_on_fail": False,
    "show_eval_warnings": False,  # a NaN at an Euler angle's pole: that start is dropped
    "qpsol_options": {"print_iter": False, "print_header": False, "error_on_fail": False},
}


class PhaseProblem:
    """The hard constraints of one phase, as functions of a pose displacement ``d`` (6)."""

    def __init__(
        self, phase: ir.Phase, compiled, sample: Sample, reach: bool, omit: int | None = None
    ):
        from sctc.codegen.lower import Scope
        from sctc.geometry import Pose3

        self.phase = phase
        self.d = ca.SX.sym("d", 6)
        H0 = Pose3.from_matrix(ca.SX(ca.DM(sample.ee.ravel(order="F"))))
        self._p0 = sample.ee[:3, 3].copy()
        self.H = Pose3(ca.mtimes(_exp_so3(self.d[3:6]), H0.R), H0.p + self.d[0:3])
        self._R = ca.Function("R", [self.d], [self.H.R])
        self.scope_P, self.layout, self.omit = ca.SX(ca.DM(sample.P)), compiled.layout, omit
        self.scope = Scope(self.H, self.scope_P, self.layout)
        g, lo, hi = [], [], []
        for i, c in enumerate(phase.constraints):
            if not c.softness.hard or i == omit:
                continue
            for row in self.scope.rows(c):
                g.append(row.expr)
                lo.append(row.lo)
                hi.append(row.hi)
        if reach:  # the end-effector stays within the arm's reach from the shoulder
            shoulder, radius = arm_reach()
            W = sample.wheelchair
            s = W[:3, :3] @ np.array(shoulder) + W[:3, 3]
            g.append(ca.sumsqr(self.H.p - ca.DM(s)))
            lo.append(0.0)
            hi.append(radius**2)
        self.g, self.lo, self.hi = g, lo, hi

    def min_violation(
        self, extra: Sequence[tuple[ca.SX, float, float]] = (), starts: int = 4, keep: int = 1
    ) -> float:
        """Smallest total violation [m or rad] of the rows (and ``extra`` rows) over poses."""
        rows = list(zip(self.g, self.lo, self.hi)) + list(extra)
        if not rows:
            return 0.0
        viol = []
        for e, lo, hi in rows:
            if math.isfinite(lo):
                viol.append(ca.fmax(lo - e, 0))
            if math.isfinite(hi):
                viol.append(ca.fmax(e - hi, 0))
        # squared hinge: smooth enough for SQP, zero exactly on the feasible set
        f = ca.sumsqr(ca.vertcat(*viol)) if viol else ca.SX(0)
        nlp = {"x": self.d, "f": f + 1e-8 * ca.sumsqr(self.d)}
        solver = ca.nlpsol(
            "s",
            "sqpmethod",
            nlp,
            _SQP,
        )
        rng = np.random.default_rng(1)
        best = math.inf
        self.solutions: list[np.ndarray] = []  # displacements that satisfy every row
        fv = ca.Function("f", [self.d], [ca.sqrt(f)])
        x0s = [np.zeros(6)] + [
            np.concatenate([rng.uniform(-0.4, 0.4, 3), rng.uniform(-1, 1, 3)])
            for _ in range(starts - 1)
        ]
        for x0 in x0s:
            try:
                sol = solver(x0=x0)
                x = np.array(sol["x"]).ravel()
            except RuntimeError:
                continue
            val = float(fv(x))
            best = min(best, val)
            if val <= TOL:
                self.solutions.append(x)
            if best <= TOL and len(self.solutions) >= keep:
                break
        return best

    def min_violation_joints(self, q, fk, W, lo, hi, restarts: int = 4, seeds=()) -> float:
        """Smallest violation [m or rad] of the hard rows over arm postures ``q`` within
        [``lo``, ``hi``] [rad], the tool pose ``fk`` (R, p in the chair's frame) placed by
        the chair's pose ``W`` (4x4); from ``seeds`` (postures), the middle of the range
        and ``restarts - 1`` random postures."""
        from sctc.codegen.lower import Scope
        from sctc.geometry import Pose3

        Rc, pc = fk
        Wd = ca.DM(W)
        H = Pose3(ca.mtimes(Wd[:3, :3], Rc), ca.mtimes(Wd[:3, :3], pc) + Wd[:3, 3])
        scope = Scope(H, self.scope_P, self.layout)
        viol = []
        for i, c in enumerate(self.phase.constraints):
            if not c.softness.hard or i == self.omit:
                continue
            for row in scope.rows(c):
                if math.isfinite(row.lo):
                    viol.append(ca.fmax(row.lo - row.expr, 0))
                if math.isfinite(row.hi):
                    viol.append(ca.fmax(row.expr - row.hi, 0))
        if not viol:
            return 0.0
        f = ca.sumsqr(ca.vertcat(*viol))
        solver = ca.nlpsol("j", "sqpmethod", {"x": q, "f": f + 1e-8 * ca.sumsqr(q)}, _SQP)
        fv = ca.Function("f", [q], [ca.sqrt(f)])
        rng = np.random.default_rng(2)
        best = math.inf
        starts = [*seeds, 0.5 * (lo + hi)] + [rng.uniform(lo, hi) for _ in range(restarts - 1)]
        for x0 in starts:
            try:
                x = np.array(solver(x0=x0, lbx=lo, ubx=hi)["x"]).ravel()
            except RuntimeError:
                continue
            for cand in (x, x0):  # a failed step (NaN) leaves its start to judge
                if np.all(np.isfinite(cand)):
                    best = min(best, float(fv(np.clip(cand, lo, hi))))
            if best <= TOL:
                break
        return best

    def poses(self) -> list[np.ndarray]:
        """World poses (4x4) of the solutions :meth:`min_violation` found feasible."""
        out = []
        for x in self.solutions:
            H = np.eye(4)
            H[:3, :3] = np.array(self._R(x))
            H[:3, 3] = self._p0 + x[:3]
            out.append(H)
        return out

    def positions(self) -> list[np.ndarray]:
        """World positions [m] of the poses :meth:`min_violation` found feasible."""
        p0 = np.asarray(self._p0, dtype=float)
        return [p0 + x[:3] for x in self.solutions]

    def atom_rows(self, term) -> list[tuple[ca.SX, float, float]]:
        rows = []
        for a in term:
            if a.expr is None or isinstance(a.expr, tuple) or not _pose_expr(a.expr):
                continue
            iv = a.interval
            rows.append((self.scope.expr(a.expr), iv.lo, iv.hi))
        return rows


def check_geometry(
    skill: ir.Skill, base: dict | None = None, n_worlds: int = 3
) -> list[Diagnostic]:
    """Impossible transitions and empty phases, over sampled worlds; dead axes."""
    from sctc.codegen import compile_skill

    try:
        compiled = compile_skill(skill, profiles=False)  # never stepped: no profiles
        worlds = samples(skill, compiled, n_worlds, base=base)
    except Exception as exc:  # noqa: BLE001 - the analysis must not break lint
        return [
            warning(
                "geometry-skipped",
                f"the geometric checks could not run: {exc}",
                skill.phases[0].span if skill.phases else None,
            )
        ]
    out: list[Diagnostic] = []
    for p in skill.phases:
        if p.terminal:
            continue
        # The user drives the chair to the task: the arm's reach bounds a phase only when its
        # constraints are written relative to the wheelchair and the chair does not follow.
        reach = not p.controller.whole_body.enabled and any(
            _uses_role(c, "wheelchair") for c in p.constraints if c.softness.hard
        )
        problems = [PhaseProblem(p, compiled, w, reach) for w in worlds]
        empty = [pr.min_violation() for pr in problems]
        if min(empty) > TOL:
            out.append(
                error(
                    "empty-phase",
                    f"no pose {'within the arm' + chr(39) + 's reach ' if reach else ''}"
                    f"satisfies the hard constraints "
                    f"of phase `{p.name}` (closest: {min(empty):.3g} off, over {len(worlds)} "
                    "sampled worlds)",
                    _culprit(p, compiled, worlds[0], reach),
                    "make a constraint soft, widen a range, or let the wheelchair follow "
                    "(`follow outside box(...)`)",
                )
            )
            continue
        if reach:
            out += _beyond_joint_limits(p, problems[0], worlds[0])
        for t in p.transitions:
            terms = [term for term in dnf(t.guard)]
            pose_terms = [(term, problems[0].atom_rows(term)) for term in terms]
            if not pose_terms or all(not rows for _, rows in pose_terms):
                continue
            best = math.inf
            for pr in problems:
                for term, _ in pose_terms:
                    best = min(best, pr.min_violation(pr.atom_rows(term)))
                    if best <= TOL:
                        break
                if best <= TOL:
                    break
            if best > TOL:
                out.append(
                    error(
                        "impossible-transition",
                        f"no pose that phase `{p.name}`'s constraints "
                        f"allow satisfies the condition of `-> {t.target}`: "
                        f"{describe.guard(t.guard)} (closest: {best:.3g} off)",
                        t.span,
                        "relax the constraint, or change the threshold",
                    )
                )
        from sctc.verify.deep import phase_dead_axes

        if not phase_dead_axes(p):  # else the structural check already named the channel
            out += dead_axes(p, compiled, worlds[0])
    return out


def pose_reachable(problem: PhaseProblem, sample: Sample, restarts: int = 4) -> bool:
    """Is there an arm posture within the joint limits whose tool pose (position and
    orientation) satisfies every hard row of ``problem``? (The chair stays where
    ``sample`` puts it.) Inverse kinematics to the poses the Cartesian search found first;
    then a search over the joints themselves, seeded with the closest postures."""
    got = _arm_model()
    q = ca.SX.sym("q", 7)
    fk = arm_fk(q)
    if got is None or fk is None:
        return True
    _, model, _, _, arm = got
    lo, hi = model.lowerPositionLimit[arm], model.upperPositionLimit[arm]
    Winv = np.linalg.inv(sample.wheelchair)
    seeds = []
    for H in problem.poses():
        err, qa = _ik_pose(Winv @ H)
        if err < 1e-3:
            return True
        seeds.append(qa)
    v = problem.min_violation_joints(q, fk, sample.wheelchair, lo, hi, restarts, seeds)
    return v <= TOL


def _beyond_joint_limits(p: ir.Phase, problem: PhaseProblem, sample: Sample) -> list:
    """A phase none of whose allowed poses (position and orientation) an arm posture
    within the joint limits reaches: inside the reach sphere, but behind or beside the
    shoulder, say, or in front with the hand turned where the wrist cannot turn it."""
    if problem.min_violation(starts=8, keep=4) > TOL or not problem.solutions:
        return []
    if pose_reachable(problem, sample):
        return []
    W = sample.wheelchair
    Winv = np.linalg.inv(W)
    where = any(joint_reachable((Winv @ np.append(pw, 1.0))[:3]) for pw in problem.positions())
    what = "the orientations" if where else "the poses"
    return [
        warning(
            "beyond-joint-limits",
            f"the hand cannot reach {what} phase `{p.name}` allows: no arm posture within "
            "the joint limits puts it there (at run time the arm stops at a joint limit)",
            _angle_span(p) if where else _culprit_span(p),
            "widen the orientation constraint, or turn it towards the arm"
            if where
            else "move the target region nearer the front of the arm, or let the chair follow",
        )
    ]


def _angle_span(p: ir.Phase) -> ir.Span | None:
    """The first hard constraint of ``p`` on an angle (where the orientation is written)."""
    for c in p.constraints:
        e = getattr(c, "expr", None)
        if c.softness.hard and isinstance(e, ir.Dof) and e.dof in ("roll", "pitch", "yaw"):
            return c.span
    return _culprit_span(p)


def _culprit_span(p: ir.Phase) -> ir.Span | None:
    """The first hard constraint of ``p`` (where its target region is written)."""
    for c in p.constraints:
        if c.softness.hard and getattr(c, "span", None) is not None:
            return c.span
    return p.span


def _culprit(p: ir.Phase, compiled, sample: Sample, reach: bool) -> ir.Span | None:
    """The span of the first hard constraint whose removal alone makes ``p`` feasible (the
    statement at fault), else the phase's."""
    for i, c in enumerate(p.constraints):
        if c.softness.hard and getattr(c, "span", None) is not None:
            if PhaseProblem(p, compiled, sample, reach, omit=i).min_violation() <= TOL:
                return c.span
    return p.span
