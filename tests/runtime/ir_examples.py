"""Hand-built IR skills for the runtime tests (no parser in the loop): pour water, open door.

``pour_water``: the paper's Fig. 1.b. Phases ``lift`` (auto motion up 0.1 m), ``translate``
(bottle kept upright), ``tilt`` (tilt towards the mug as a ramp of the distance, Fig. 4 left),
``pour`` (Listing 1 mapping, Listing 2 constraint) and ``done``.

``open_door``: ``approach`` (end-effector within a cone pointing at the handle, Fig. 4
right), then ``push`` (on a cylinder around the hinge with a minimum height).
"""

from __future__ import annotations

import numpy as np

from sctc import ir
from sctc.ir import (
    AutoMotion,
    Bound,
    Compare,
    Const,
    Distance,
    Dof,
    EEFrame,
    FacingFrame,
    Input,
    Manifold,
    Mapping,
    NormalizedScalar,
    Parameter,
    Phase,
    Pose,
    Ramp,
    Skill,
    Softness,
    Transition,
    Trigger,
    WorldFrame,
)

WHEELCHAIR = WorldFrame("wheelchair", "origin")
TIP = EEFrame("tip", via="bottle", offset=Pose((0.0, 0.0, 0.12)))
OPENING = WorldFrame("target", "opening", Pose((0.0, 0.0, 0.10)))
TIP_GOAL = FacingFrame("tip_goal", body=TIP, toward=OPENING, up=WHEELCHAIR)
XYZ = Mapping(WHEELCHAIR, (Input("x1"), Input("x2"), Input("x3"), None, None, None))


def listing1_mappings() -> tuple[Mapping, ...]:
    """The paper's Listing 1: x3 -> wheelchair z; (x1, x2) -> pitch about the bottle tip."""
    bottle_rotation = NormalizedScalar(
        channels=("x1", "x2", None),
        scaling=(2.0, 2.0, 0.0),
        target_frame=TIP,
        axis="x",
        input_frame=WHEELCHAIR,
    )
    return (
        Mapping(WHEELCHAIR, (None, None, Input("x3"), None, None, None), (0, 0, 1, 0, 0, 0)),
        Mapping(TIP_GOAL, (None, None, None, None, bottle_rotation, None), (0, 0, 0, 0, 1, 0)),
    )


def listing2_constraint() -> Bound:
    """The paper's Listing 2: pitch of the tip in ``tip_goal`` stays below 0.4 rad."""
    return Bound("tilt_angle_limit", Dof(TIP_GOAL, "pitch"), -ir.INF, 0.4)


def pour_water() -> Skill:
    xy_dist = Distance(TIP, OPENING, dofs=("x", "y"), weights=(1.0, 1.0), frame=WHEELCHAIR)
    upright = (
        Bound("upright_roll", Dof(TIP, "roll", WHEELCHAIR), 0.0, 0.0),
        Bound("upright_pitch", Dof(TIP, "pitch", WHEELCHAIR), 0.0, 0.0),
    )
    tilt_ramp = Bound(
        "tilt_towards_goal",
        ir.Binary("-", Dof(TIP_GOAL, "pitch"), Ramp(xy_dist, 0.25, 0.0, 0.06, 0.3)),
        0.0,
        0.0,
    )
    no_roll = Bound("perpendicular", Dof(TIP_GOAL, "roll"), 0.0, 0.0)
    above = Bound(
        "above_mug", Dof(TIP, "z", OPENING), 0.03, ir.INF, Softness(True, 1.0, priority=1)
    )
    phases = (
        Phase(
            "lift",
            constraints=upright,
            auto=(AutoMotion(WHEELCHAIR, "z", 0.10, 1.0),),
            transitions=(Transition("translate", ir.AutoDone()),),
            initial=True,
        ),
        Phase(
            "translate",
            mappings=(XYZ,),
            constraints=upright,
            transitions=(Transition("tilt", Compare(xy_dist, "<", 0.25)),),
        ),
        Phase(
            "tilt",
            mappings=(XYZ,),
            constraints=(tilt_ramp, no_roll, above),
            transitions=(
                Transition("pour", Compare(xy_dist, "<", 0.06)),
                Transition("translate", Compare(xy_dist, ">", 0.27)),
            ),
        ),
        Phase(
            "pour",
            mappings=listing1_mappings(),
            constraints=(listing2_constraint(), no_roll, above),
            transitions=(Transition("done", Trigger()),),
        ),
        Phase("done", terminal="success"),
    )
    return Skill(
        name="pour_water",
        parameters=(Parameter("bottle", "bottle"), Parameter("target", "mug")),
        interface=ir.Interface(),
        phases=phases,
        source_hash="hand-built:pour_water:v1",
    )


def pour_water_world() -> dict:
    """A world for :func:`pour_water`: EE start pose, object poses, grasp transform."""
    ee = np.eye(4)
    ee[:3, 3] = (0.55, 0.10, 0.85)
    bottle = ee.copy()
    bottle[:3, 3] += (0.0, 0.0, -0.05)
    target = np.eye(4)
    target[:3, 3] = (0.70, -0.25, 0.75)
    grasp = np.linalg.inv(ee) @ bottle
    return {
        "ee": ee,
        "objects": {"bottle": bottle, "target": target},
        "grasps": {"bottle": grasp},
        "wheelchair": np.eye(4),
    }


def open_door() -> Skill:
    handle = WorldFrame("door", "handle")
    hinge = WorldFrame("door", "hinge", Pose((0.0, -0.80, 0.0)))
    tcp = EEFrame("tcp")
    cone = Manifold(
        "within_cone",
        "cone",
        tcp,
        handle,
        (("axis", "-x"), ("half_angle", 0.35)),
    )
    level = Bound("level_yaw", Dof(tcp, "yaw", handle), 0.0, 0.0, Softness(False, 10.0))
    cyl = Manifold(
        "door_arc",
        "cylinder",
        tcp,
        hinge,
        (("axis", "z"), ("radius", 0.80), ("radius_tolerance", 0.01), ("min_height", -0.05)),
    )
    near = Distance(tcp, handle, dofs=("x", "y", "z"), weights=(1.0, 1.0, 1.0))
    phases = (
        Phase(
            "approach",
            mappings=(
                Mapping(WHEELCHAIR, (Input("x1"), Input("x2"), Input("x3"), None, None, None)),
            ),
            constraints=(cone, level),
            transitions=(Transition("push", Compare(near, "<", 0.02)),),
            initial=True,
        ),
        Phase(
            "push",
            mappings=(
                Mapping(WHEELCHAIR, (Input("x1"), Input("x2"), Input("x3"), None, None, None)),
            ),
            constraints=(cyl,),
            transitions=(Transition("approach", Compare(Const(0.0), ">", 1.0)),),
        ),
    )
    return Skill(
        "open_door",
        (Parameter("door", "door"),),
        ir.Interface(),
        phases,
        source_hash="hand-built:open_door:v1",
    )


def open_door_world() -> dict:
    door = np.eye(4)
    door[:3, 3] = (0.9, 0.0, 1.0)
    ee = np.eye(4)
    ee[:3, 3] = (0.6, 0.05, 1.0)
    return {"ee": ee, "objects": {"door": door}, "grasps": {}, "wheelchair": np.eye(4)}
