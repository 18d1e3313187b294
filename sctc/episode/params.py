"""The runtime reports a phase's controller parameters as a dict; the stack takes the IR type."""

from __future__ import annotations

import math

from sctc.ir import ControllerParams, HandCommand, WholeBodyBounds


def _num(v: object) -> float:
    if v == "inf":
        return math.inf
    if v == "-inf":
        return -math.inf
    return float(v)  # type: ignore[arg-type]


def _pairs(v) -> tuple[tuple[str, float], ...]:
    return tuple((str(a), float(b)) for a, b in (v or ()))


def controller_params(d: dict) -> ControllerParams:
    """``StepResult.controller`` (``dataclasses.asdict`` of ``ControllerParams``, infinities
    as ``"inf"``) back to ``sctc.ir.ControllerParams``."""
    if not d:
        return ControllerParams()
    h = d.get("hand") or {}
    hand = HandCommand(
        configuration=str(h.get("configuration", "open")),
        joints=_pairs(h.get("joints")),
        stiffness=float(h.get("stiffness", 0.5)),
        joint_stiffness=_pairs(h.get("joint_stiffness")),
        grasp=h.get("grasp"),
    )
    w = d.get("whole_body") or {}
    wb = WholeBodyBounds(
        lo=tuple(_num(x) for x in w.get("lo", (-math.inf,) * 3)),  # type: ignore[arg-type]
        hi=tuple(_num(x) for x in w.get("hi", (math.inf,) * 3)),  # type: ignore[arg-type]
        hold_heading=bool(w.get("hold_heading", False)),
        enabled=bool(w.get("enabled", False)),
    )
    elbow = d.get("elbow")
    return ControllerParams(
        translational_stiffness=tuple(_num(x) for x in d["translational_stiffness"]),  # type: ignore[arg-type]
        rotational_stiffness=tuple(_num(x) for x in d["rotational_stiffness"]),  # type: ignore[arg-type]
        damping_ratio=float(d.get("damping_ratio", 0.7)),
        nullspace_stiffness=float(d.get("nullspace_stiffness", 5.0)),
        elbow=tuple(float(x) for x in elbow) if elbow is not None else None,
        hand=hand,
        safety_force=_num(d.get("safety_force", 30.0)),
        whole_body=wb,
    )
