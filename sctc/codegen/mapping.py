"""Algorithm 1 (input mapping) lowered to CasADi.

Each mapping displaces its reference frame ``F`` along ``F``'s own DoFs by
``term * scaling * rate * dt`` (``rate`` = linear rate [m/s] for x, y, z and angular rate
[rad/s] for roll, pitch, yaw), i.e. ``F_d = F @ EulerPose(delta)``; the end-effector pose
follows rigidly: ``H <- F_d @ (F^-1 @ H)``. ``F`` is evaluated at the current ``H_im``, so a
frame attached to the end-effector (the bottle tip) moves with the previous mappings.
"""

from __future__ import annotations

from typing import cast

import casadi as ca

from sctc import ir
from sctc.codegen.layout import ParamLayout
from sctc.codegen.lower import LoweringError, Scope
from sctc.geometry import Pose3, smooth_norm


def map_term(scope: Scope, t: ir.MapTerm) -> ca.SX:
    """Value of one mapping component (dimensionless, about [-1, 1] times scalings)."""
    if isinstance(t, ir.Input):
        return scope.channel(t.channel)
    if isinstance(t, ir.Const):
        return ca.SX(float(t.value))
    if isinstance(t, ir.Binary):
        # a mapping's binary terms are built of mapping terms (sctc.lower.mappings)
        left, right = cast(ir.MapTerm, t.left), cast(ir.MapTerm, t.right)
        a, b = map_term(scope, left), map_term(scope, right)
        ops = {"+": a + b, "-": a - b, "*": a * b}
        if t.op == "/":
            return a / b
        if t.op not in ops:
            raise LoweringError(f"unknown binary op {t.op!r} in a mapping; use + - * /")
        return ops[t.op]
    if isinstance(t, ir.NormalizedScalar):
        if len(t.channels) != 3:
            raise LoweringError("normalized_scalar needs three channel entries (None for none)")
        v = ca.vertcat(
            *[
                ca.SX(0.0) if ch is None else scope.channel(ch) * float(s)
                for ch, s in zip(t.channels, t.scaling)
            ]
        )
        a = ca.mtimes(scope.frame(t.input_frame).R.T, scope.frame(t.target_frame).axis(t.axis))
        a = ca.vertcat(a[0], a[1], 0.0)
        return ca.dot(v, a / smooth_norm(a))
    raise LoweringError(f"unknown mapping term {type(t).__name__}")


def displace(H: Pose3, F: Pose3, delta: list[ca.SX]) -> Pose3:
    """Algorithm 1 lines 7-11: ``F_d @ (F^-1 @ H)`` with ``F_d = F @ EulerPose(delta)``."""
    Fd = F @ Pose3.from_euler(delta[:3], delta[3:])
    return Fd @ (F.inv() @ H)


def apply_mappings(
    H: Pose3,
    P: ca.SX,
    layout: ParamLayout,
    interface: ir.Interface,
    mappings: tuple[ir.Mapping, ...],
    autos: tuple[ir.AutoMotion, ...],
) -> Pose3:
    """``H_im`` from ``H_tar,t-1``: user mappings (muted while an auto motion runs), then autos."""
    dt = P[layout.scalar("dt")]
    mute = 1 - P[layout.scalar("auto_active")] if autos else ca.SX(1.0)
    rates = [interface.linear_rate] * 3 + [interface.angular_rate] * 3
    for m in mappings:
        if len(m.components) != 6 or len(m.scaling) != 6:
            raise LoweringError("a mapping needs 6 components and 6 scalings", span=m.span)
        scope = Scope(H, P, layout)
        F = scope.frame(m.ref)
        delta = [
            ca.SX(0.0)
            if c is None or m.scaling[i] == 0.0
            else map_term(scope, c) * (float(m.scaling[i]) * rates[i]) * dt * mute
            for i, c in enumerate(m.components)
        ]
        H = displace(H, F, delta)
    for k, a in enumerate(autos):
        scope = Scope(H, P, layout)
        F = scope.frame(a.ref)
        try:
            i = ir.DOFS.index(a.dof)
        except ValueError:
            raise LoweringError(
                f"auto motion dof {a.dof!r}; use one of {ir.DOFS}", span=a.span
            ) from None
        delta = [ca.SX(0.0)] * 6
        delta[i] = float(a.amount) * P[layout.auto_ds + k]
        H = displace(H, F, delta)
    return H
