"""The paper's algorithms written plainly in numpy: the benchmark baseline.

Interprets the IR directly every cycle: phase estimation (guards re-evaluated after a
transition), Algorithm 1 (each mapping applied in its reference frame) and Algorithm 2
(each constraint applied in turn to its reference frame, ignoring the others):

* ``Bound`` whose expression contains a ``Dof``: that Euler component of the subject
  frame (in its reference) is moved, the end-effector following rigidly, until the
  expression is inside ``[lo, hi]`` (secant iterations; plain clamping for a bare Dof).
* ``Bound`` on a ``Distance``: the first frame is moved along the line between them.
* ``Manifold``: the subject point is projected onto the set, the end-effector translated.
* Anything else is listed in ``Baseline.unsupported`` and skipped.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TypeVar, cast

import numpy as np

from sctc import ir
from sctc.codegen.lower import FACING_BLEND  # [m] the same facing-frame definition
from sctc.geometry import spatial
from sctc.geometry.pose import AXES

NORM_EPS = 1e-12
_T = TypeVar("_T")


def _pose(p: ir.Pose) -> np.ndarray:
    return spatial.euler_pose(p.xyz, p.rpy)


def _norm(v: np.ndarray) -> float:
    return float(np.sqrt(v @ v + NORM_EPS))


_AX = AXES  # axis name -> (index, sign), shared with the CasADi layer


def _axis(F: np.ndarray, name: str) -> np.ndarray:
    i, s = _AX[name]
    return s * F[:3, i]


def _unit(name: str) -> np.ndarray:
    i, s = _AX[name]
    e = np.zeros(3)
    e[i] = s
    return e


class NpScope:
    """Numpy evaluation of IR frames and expressions at one end-effector pose."""

    def __init__(self, H: np.ndarray, world: Baseline):
        self.H = H
        self.w = world
        self.cache: dict = {}

    def frame(self, f: ir.FrameExpr) -> np.ndarray:
        hit = self.cache.get(f)
        if hit is not None:
            return hit
        if isinstance(f, ir.WorldFrame):
            out = self.w.role_pose(f.role) @ _pose(f.offset)
        elif isinstance(f, ir.EEFrame):
            H = self.H if f.via is None else self.H @ self.w.grasps.get(f.via, np.eye(4))
            out = H @ _pose(f.offset)
        elif isinstance(f, ir.OffsetFrame):
            out = self.frame(f.base) @ _pose(f.offset)
        elif isinstance(f, ir.FacingFrame):
            body = self.frame(f.body)
            z = self.frame(f.up)[:3, 2]
            start = body[:3, 3] if f.origin is None else self.frame(f.origin)[:3, 3]
            d = self.frame(f.toward)[:3, 3] - start
            d = d - (d @ z) * z
            bx = body[:3, 0] - (body[:3, 0] @ z) * z
            x = d + FACING_BLEND**2 / (FACING_BLEND + _norm(d)) * bx
            x = x / _norm(x)
            out = np.eye(4)
            out[:3, :3] = np.column_stack([x, np.cross(z, x), z])
            out[:3, 3] = body[:3, 3]
        else:
            raise TypeError(f"unknown frame {type(f).__name__}")
        self.cache[f] = out
        return out

    def dof_pose(self, subject: ir.FrameExpr, ref: ir.FrameExpr | None) -> np.ndarray:
        if ref is None and isinstance(subject, ir.FacingFrame):
            return spatial.inv(self.frame(subject)) @ self.frame(subject.body)
        s = self.frame(subject)
        return s if ref is None else spatial.inv(self.frame(ref)) @ s

    def expr(self, e: ir.Expr) -> float:
        if isinstance(e, ir.Const):
            return float(e.value)
        if isinstance(e, ir.Dof):
            return float(spatial.euler_of(self.dof_pose(e.subject, e.ref))[ir.DOFS.index(e.dof)])
        if isinstance(e, ir.Distance):
            a, b = self.frame(e.a), self.frame(e.b)
            ref = b if e.frame is None else self.frame(e.frame)
            dp = ref[:3, :3].T @ (a[:3, 3] - b[:3, 3])
            rel = spatial.euler_of(spatial.inv(b) @ a)
            c = np.array([dp[i] if i < 3 else rel[i] for i in map(ir.DOFS.index, e.dofs)])
            return float(np.sqrt(np.sum(np.asarray(e.weights) * c**2) + NORM_EPS))
        if isinstance(e, ir.AxisAngle):
            u, v = _axis(self.frame(e.a), e.axis_a), _axis(self.frame(e.b), e.axis_b)
            return float(np.arctan2(_norm(np.cross(u, v)), u @ v))
        if isinstance(e, ir.Dot):
            return float(_axis(self.frame(e.a), e.axis_a) @ _axis(self.frame(e.b), e.axis_b))
        if isinstance(e, ir.TimeInPhase):
            return self.w.t_phase
        if isinstance(e, ir.Force):
            f = self.w.wrench[:3]
            if e.direction is None:
                return _norm(f)
            d = np.asarray(e.direction, dtype=float)
            if e.frame is not None:
                d = self.frame(e.frame)[:3, :3] @ d
            return float(f @ d)
        if isinstance(e, ir.Input):
            return self.w.channel(e.channel)
        if isinstance(e, ir.Unary):
            x = self.expr(e.arg)
            ops = {"neg": -x, "abs": abs(x), "sin": np.sin(x), "cos": np.cos(x)}
            return float(ops[e.op] if e.op in ops else np.sqrt(abs(x)))
        if isinstance(e, ir.Binary):
            x, y = self.expr(e.left), self.expr(e.right)
            return {"+": x + y, "-": x - y, "*": x * y}.get(e.op, x / y if y else np.inf)
        if isinstance(e, ir.Polynomial):
            x = self.expr(e.arg)
            return float(sum(k * x**i for i, k in enumerate(e.coeffs)))
        if isinstance(e, ir.Clamp):
            return min(max(self.expr(e.arg), e.lo), e.hi)
        if isinstance(e, ir.Ramp):
            s = min(max((self.expr(e.arg) - e.x0) / (e.x1 - e.x0), 0.0), 1.0)
            return e.y0 + s * (e.y1 - e.y0)
        raise TypeError(f"unknown expression {type(e).__name__}")

    def guard(self, g: ir.Guard) -> bool:
        if isinstance(g, ir.Compare):
            v = self.expr(g.expr)
            return {
                "<": v < g.value,
                "<=": v <= g.value,
                ">": v > g.value,
                ">=": v >= g.value,
                "==": v == g.value,
            }[g.op]
        if isinstance(g, ir.InRange):
            return g.lo <= self.expr(g.expr) <= g.hi
        if isinstance(g, ir.Trigger):
            return self.w.trigger_edge
        if isinstance(g, ir.GraspState):
            return self.w.grasped.get(g.role, False) == g.grasped
        if isinstance(g, ir.AutoDone):
            return self.w.auto_done
        if isinstance(g, ir.And):
            return all(self.guard(a) for a in g.args)
        if isinstance(g, ir.Or):
            return any(self.guard(a) for a in g.args)
        if isinstance(g, ir.Not):
            return not self.guard(g.arg)
        raise TypeError(f"unknown guard {type(g).__name__}")

    def map_term(self, t: ir.MapTerm) -> float:
        if isinstance(t, ir.Input):
            return self.w.channel(t.channel)
        if isinstance(t, ir.Const):
            return float(t.value)
        if isinstance(t, ir.Binary):
            # a mapping's binary terms hold mapping terms (sctc.lower.mappings)
            x = self.map_term(cast(ir.MapTerm, t.left))
            y = self.map_term(cast(ir.MapTerm, t.right))
            return {"+": x + y, "-": x - y, "*": x * y}.get(t.op, x / y if y else 0.0)
        if isinstance(t, ir.NormalizedScalar):
            v = np.array(
                [0.0 if c is None else self.w.channel(c) * s for c, s in zip(t.channels, t.scaling)]
            )
            a = self.frame(t.input_frame)[:3, :3].T @ _axis(self.frame(t.target_frame), t.axis)
            a = np.array([a[0], a[1], 0.0])
            return float(v @ (a / _norm(a)))
        raise TypeError(f"unknown mapping term {type(t).__name__}")


def _orthonormalize(H: np.ndarray) -> np.ndarray:
    """Gram-Schmidt on the rotation, as the compiled runtime does every cycle."""
    R = H[:3, :3]
    x = R[:, 0] / np.linalg.norm(R[:, 0])
    y = R[:, 1] - (x @ R[:, 1]) * x
    y /= np.linalg.norm(y)
    out = H.copy()
    out[:3, :3] = np.column_stack([x, y, np.cross(x, y)])
    return out


def _first(e: ir.Expr, kind: type[_T]) -> _T | None:
    if isinstance(e, kind):
        return e
    for name in ("arg", "left", "right"):
        sub = getattr(e, name, None)
        if sub is not None and not isinstance(sub, (float, int, str)):
            hit = _first(sub, kind)
            if hit is not None:
                return hit
    return None


class Baseline:
    """The paper's sequential pipeline in numpy; ``step`` returns the 4x4 target pose."""

    def __init__(
        self,
        skill: ir.Skill,
        objects: Mapping[str, np.ndarray],
        ee_pose: np.ndarray,
        grasps: Mapping[str, np.ndarray] | None = None,
        wheelchair: np.ndarray | None = None,
        dt: float = 0.001,
        max_transitions: int = 8,
    ):
        self.skill = skill
        self.objects = {k: np.asarray(v, dtype=float) for k, v in objects.items()}
        self.grasps = {k: np.asarray(v, dtype=float) for k, v in (grasps or {}).items()}
        self.grasped = {k: True for k in self.grasps}
        self.wheelchair = np.eye(4) if wheelchair is None else np.asarray(wheelchair, dtype=float)
        self.H = np.asarray(ee_pose, dtype=float).copy()
        self.dt = dt
        self.max_transitions = max_transitions
        self.phase = skill.initial
        self.t_phase = 0.0
        self.wrench = np.zeros(6)
        self.inputs: dict[str, float] = {}
        self.trigger_prev = False
        self.trigger_edge = False
        self.auto_done = True
        self.unsupported: set[str] = set()

    def role_pose(self, role: str) -> np.ndarray:
        if role == "world":
            return np.eye(4)
        if role == "wheelchair":
            return self.wheelchair
        return self.objects[role]

    def channel(self, name: str) -> float:
        return self.inputs.get(name, 0.0)

    # ------------------------------------------------------------------ one cycle
    def step(self, channels: np.ndarray, trigger: bool = False) -> np.ndarray:
        names = self.skill.interface.channels
        x = np.asarray(channels, dtype=float)
        if x.shape != (len(names),) or not np.isfinite(x).all() or np.abs(x).max(initial=0) > 1:
            return self.H.copy()
        self.inputs = dict(zip(names, x.tolist()))
        self.inputs["trigger"] = 1.0 if trigger else 0.0
        self.trigger_edge = bool(trigger) and not self.trigger_prev
        self.trigger_prev = bool(trigger)
        self._estimate()
        H = self._map(_orthonormalize(self.H))
        for c in self.phase.constraints:
            H = self._constrain(H, c)
        self.H = H
        self.t_phase += self.dt
        return H.copy()

    def _autos_done(self, t: float) -> bool:
        return all(t >= a.duration for a in self.phase.auto)

    def _estimate(self) -> None:
        for _ in range(self.max_transitions):
            self.auto_done = self._autos_done(self.t_phase)
            scope = NpScope(self.H, self)
            for t in self.phase.transitions:
                if scope.guard(t.guard):
                    self.phase = self.skill.phase(t.target)
                    self.t_phase = 0.0
                    self.trigger_edge = False
                    break
            else:
                return

    def _map(self, H: np.ndarray) -> np.ndarray:
        """Algorithm 1."""
        iface = self.skill.interface
        rates = [iface.linear_rate] * 3 + [iface.angular_rate] * 3
        running = bool(self.phase.auto) and not self._autos_done(self.t_phase)
        if not running:
            for m in self.phase.mappings:
                scope = NpScope(H, self)
                F = scope.frame(m.ref)
                d = np.array(
                    [
                        0.0
                        if c is None or m.scaling[i] == 0
                        else scope.map_term(c) * m.scaling[i] * rates[i] * self.dt
                        for i, c in enumerate(m.components)
                    ]
                )
                H = F @ spatial.euler_pose(d[:3], d[3:]) @ spatial.inv(F) @ H
        for a in self.phase.auto:
            # smooth-step progress (the baseline needs no time-optimal profile)
            def s(t: float, T: float = a.duration) -> float:
                u = min(max(t / T, 0.0), 1.0)
                return u * u * (3 - 2 * u)

            ds = s(self.t_phase + self.dt) - s(self.t_phase)
            F = NpScope(H, self).frame(a.ref)
            d = np.zeros(6)
            d[ir.DOFS.index(a.dof)] = a.amount * ds
            H = F @ spatial.euler_pose(d[:3], d[3:]) @ spatial.inv(F) @ H
        return H

    # ------------------------------------------------------------------ Algorithm 2
    def _constrain(self, H: np.ndarray, c: ir.Constraint) -> np.ndarray:
        if isinstance(c, ir.Manifold):
            return self._manifold(H, c)
        dof = _first(c.expr, ir.Dof)
        if dof is not None:
            return self._bound_dof(H, c, dof)
        dist = _first(c.expr, ir.Distance)
        if dist is not None:
            return self._bound_distance(H, c, dist)
        self.unsupported.add(c.name)
        return H

    def _solve_1d(self, c: ir.Bound, family, v0: float, max_step: float = 0.2) -> float:
        """Damped Newton (finite-difference slope) for v with c.expr(family(v)) in range.

        Each step is at most ``max_step`` [m or rad]; the best point found is returned.
        """

        def f(v: float) -> float:
            return NpScope(family(v), self).expr(c.expr)

        y = f(v0)
        if c.lo <= y <= c.hi:
            return v0
        goal = c.lo if y < c.lo else c.hi
        v, fv, h = v0, y - goal, 1e-7
        best, best_f = v0, abs(fv)
        for _ in range(12):
            slope = (f(v + h) - goal - fv) / h
            if slope == 0.0 or not np.isfinite(slope):
                break
            v = v - min(max(fv / slope, -max_step), max_step)
            fv = f(v) - goal
            if not np.isfinite(fv):
                break
            if abs(fv) < best_f:
                best, best_f = v, abs(fv)
            if best_f < 1e-12:
                break
        return best

    def _bound_dof(self, H: np.ndarray, c: ir.Bound, dof: ir.Dof) -> np.ndarray:
        scope = NpScope(H, self)
        if dof.ref is None and isinstance(dof.subject, ir.FacingFrame):
            S, R = scope.frame(dof.subject.body), scope.frame(dof.subject)
        else:
            S = scope.frame(dof.subject)
            R = np.eye(4) if dof.ref is None else scope.frame(dof.ref)
        T = np.linalg.inv(S) @ H  # Algorithm 2 line 4
        e = spatial.euler_of(spatial.inv(R) @ S)
        i = ir.DOFS.index(dof.dof)

        def family(v: float) -> np.ndarray:
            ee = e.copy()
            ee[i] = v
            return R @ spatial.euler_pose(ee[:3], ee[3:]) @ T  # F_c @ T

        if c.expr is dof:
            v = min(max(e[i], c.lo), c.hi)
        else:
            v = self._solve_1d(c, family, e[i])
        return family(v)

    def _bound_distance(self, H: np.ndarray, c: ir.Bound, dist: ir.Distance) -> np.ndarray:
        scope = NpScope(H, self)
        d = scope.frame(dist.a)[:3, 3] - scope.frame(dist.b)[:3, 3]
        u = d / _norm(d)

        def family(v: float) -> np.ndarray:
            out = H.copy()
            out[:3, 3] += v * u
            return out

        return family(self._solve_1d(c, family, 0.0))

    def _manifold(self, H: np.ndarray, c: ir.Manifold) -> np.ndarray:
        scope = NpScope(H, self)
        R = scope.frame(c.ref)
        q = (spatial.inv(R) @ scope.frame(c.subject))[:3, 3]
        P = c.param
        qc = q.copy()
        if c.kind == "cone":
            a = _unit(str(P("axis", "z")))
            h = float(P("half_angle"))
            t = q @ a
            perp = q - t * a
            r = np.linalg.norm(perp)
            if r > np.tan(h) * t:
                u = perp / r if r > 0 else np.zeros(3)
                g = np.cos(h) * a + np.sin(h) * u
                qc = max(q @ g, 0.0) * g
        elif c.kind == "cylinder":
            a = _unit(str(P("axis", "z")))
            t = q @ a
            perp = q - t * a
            r = np.linalg.norm(perp)
            rad, tol = float(P("radius")), float(P("radius_tolerance", 0.0))
            rc = min(max(r, rad - tol), rad + tol)
            tc = min(max(t, float(P("min_height", -np.inf))), float(P("max_height", np.inf)))
            qc = tc * a + (perp / r * rc if r > 0 else perp)
        elif c.kind == "plane":
            n = _unit(str(P("axis", "z")))
            s = q @ n - float(P("offset", 0.0))
            side = str(P("side", "above"))
            sc = {"above": max(s, 0.0), "below": min(s, 0.0), "on": 0.0}[side]
            qc = q + (sc - s) * n
        elif c.kind == "sphere":
            rq = float(np.linalg.norm(q))
            rad, side = float(P("radius")), str(P("side", "inside"))
            rc = {"inside": min(rq, rad), "outside": max(rq, rad), "on": rad}[side]
            qc = q * (rc / rq) if rq > 0 else q
        elif c.kind == "box":
            qc = np.clip(q, np.asarray(P("lo")), np.asarray(P("hi")))
        else:
            self.unsupported.add(c.name)
            return H
        out = H.copy()
        out[:3, 3] += R[:3, :3] @ (qc - q)
        return out
