"""Lowering controller settings: impedance, hand, safety, whole-body."""

from __future__ import annotations

import dataclasses
from typing import cast

from sctc import ir
from sctc.diagnostics import did_you_mean, error
from sctc.frontend.parse import ast as A
from sctc.ir import units as U
from sctc.lower.expand import Flat
from sctc.lower.scope import ResolveError
from sctc.lower.state import LoweringState, Vec3

HAND_CONFIGURATIONS = ("open", "ready", "power", "pinch", "hook", "hold", "relax", "keep")
# A phase without a `hand` line keeps the hand as the previous phase left it (an object in
# hand stays grasped until a phase opens the hand): the runtime resolves "keep".
KEEP_HAND = ir.HandCommand("keep")


class ControllerLowering(LoweringState):
    """Mixin of ``SkillLowerer``: per-phase (and skill-level default) controller settings."""

    def _controller(
        self, flat: list[Flat], base: ir.ControllerParams, skill_level: bool = False
    ) -> ir.ControllerParams:
        c = base
        hand = base.hand
        joints = dict(hand.joints)
        jstiff = dict(hand.joint_stiffness)
        for f in flat:
            s = f.stmt
            try:
                if skill_level and not isinstance(s, A.CONTROLLER_STMTS):
                    self.diags.append(
                        error(
                            "misplaced-statement",
                            "only controller settings "
                            "(hand, safety, stiffness, damping, elbow, follow) "
                            "may stand outside a phase",
                            s.span,
                            "move it into a phase",
                        )
                    )
                elif isinstance(s, A.SafetyStmt):
                    v = self.el.constant(s.force, U.FORCE, "the safety threshold")
                    if v <= 0:
                        raise ResolveError(
                            error("bad-force", "the safety threshold is positive", s.span)
                        )
                    c = dataclasses.replace(c, safety_force=v)
                elif isinstance(s, A.StiffnessStmt):
                    tr, rot = list(c.translational_stiffness), list(c.rotational_stiffness)
                    for key, e in s.items:
                        if key in ("translation", "x", "y", "z"):
                            v = self.el.constant(e, U.LIN_STIFFNESS, f"the {key} stiffness")
                            idx = [0, 1, 2] if key == "translation" else ["x", "y", "z"].index(key)
                            for i in idx if isinstance(idx, list) else [idx]:
                                tr[i] = v
                        elif key in ("rotation", "roll", "pitch", "yaw"):
                            v = self.el.constant(e, U.ROT_STIFFNESS, f"the {key} stiffness")
                            idx = (
                                [0, 1, 2]
                                if key == "rotation"
                                else ["roll", "pitch", "yaw"].index(key)
                            )
                            for i in idx if isinstance(idx, list) else [idx]:
                                rot[i] = v
                        elif key == "nullspace":
                            c = dataclasses.replace(
                                c,
                                nullspace_stiffness=self.el.constant(
                                    e, U.ROT_STIFFNESS, "the null-space stiffness"
                                ),
                            )
                        else:
                            raise ResolveError(
                                error(
                                    "unknown-stiffness",
                                    f"unknown stiffness `{key}`",
                                    s.span,
                                    "use translation, rotation, x, y, z, roll, pitch, yaw "
                                    "or nullspace",
                                )
                            )
                        if v < 0:
                            raise ResolveError(
                                error("bad-stiffness", "stiffness is not negative", s.span)
                            )
                    c = dataclasses.replace(
                        c,
                        translational_stiffness=cast(Vec3, tuple(tr)),
                        rotational_stiffness=cast(Vec3, tuple(rot)),
                    )
                elif isinstance(s, A.DampingStmt):
                    v = self.el.constant(s.ratio, U.NONE, "the damping ratio")
                    if not 0 < v <= 2:
                        raise ResolveError(
                            error(
                                "bad-damping",
                                "a damping ratio is in (0, 2]",
                                s.span,
                                "0.7 is a good start",
                            )
                        )
                    c = dataclasses.replace(c, damping_ratio=v)
                elif isinstance(s, A.ElbowStmt):
                    q = self._vector(s.joints, U.ANGLE, "the elbow configuration")
                    if len(q) != 7:
                        raise ResolveError(error("bad-vector", "the arm has 7 joints", s.span))
                    c = dataclasses.replace(c, elbow=tuple(q))
                    if s.stiffness is not None:
                        c = dataclasses.replace(
                            c,
                            nullspace_stiffness=self.el.constant(
                                s.stiffness, U.ROT_STIFFNESS, "the null-space stiffness"
                            ),
                        )
                elif isinstance(s, A.FollowStmt):
                    lo = self._vector(s.lo, U.LENGTH, "the box's lower corner")
                    hi = self._vector(s.hi, U.LENGTH, "the box's upper corner")
                    if len(lo) != 3 or len(hi) != 3:
                        raise ResolveError(
                            error("bad-vector", "box corners have three numbers", s.span)
                        )
                    if any(a >= b for a, b in zip(lo, hi)):
                        raise ResolveError(error("empty-range", "the box is empty", s.span))
                    c = dataclasses.replace(
                        c,
                        whole_body=ir.WholeBodyBounds(
                            cast(Vec3, tuple(lo)), cast(Vec3, tuple(hi)), s.hold_heading, True
                        ),
                    )
                elif isinstance(s, A.HandStmt):
                    stiff = hand.stiffness
                    if s.stiffness is not None:
                        stiff = self.el.constant(s.stiffness, U.ROT_STIFFNESS, "the hand stiffness")
                    if s.joint is not None:
                        assert s.value is not None  # a `hand joint` line has its value
                        joints[s.joint] = self.el.constant(s.value, U.ANGLE, "a joint angle")
                        if s.stiffness is not None:
                            jstiff[s.joint] = stiff
                        hand = dataclasses.replace(
                            hand,
                            configuration="custom"
                            if hand.configuration in ("open", "keep")
                            else hand.configuration,
                        )
                    else:
                        if s.configuration not in HAND_CONFIGURATIONS:
                            raise ResolveError(
                                error(
                                    "unknown-hand-configuration",
                                    f"unknown hand configuration `{s.configuration}`",
                                    s.span,
                                    did_you_mean(s.configuration, HAND_CONFIGURATIONS)
                                    or f"use one of {', '.join(HAND_CONFIGURATIONS)}",
                                )
                            )
                        if s.grasp is not None and s.grasp not in self.scope.roles:
                            raise ResolveError(
                                error(
                                    "undefined-name",
                                    f"`{s.grasp}` is not a parameter",
                                    s.span,
                                    did_you_mean(s.grasp, self.scope.roles),
                                )
                            )
                        hand = dataclasses.replace(
                            hand, configuration=s.configuration, stiffness=stiff, grasp=s.grasp
                        )
            except ResolveError as exc:
                self.diags.append(exc.diag)
        hand = dataclasses.replace(
            hand, joints=tuple(joints.items()), joint_stiffness=tuple(jstiff.items())
        )
        return dataclasses.replace(c, hand=hand)
