"""`facing R from F` stays continuous when the body passes straight over R; plain `facing R`
turns by half a turn there (the direction "towards R" reverses): the bottle's yaw measured in
it jumps by pi, and a constraint on it would throw the target around."""

from __future__ import annotations

import numpy as np

from sctc.codegen import compile_skill
from sctc.objects.nominal import default_world
from sctc.runtime import World, bind
from sctc.verify import check_file

SKILL = """skill s(grasped: bottle in hand, target: container)
  frame tip_goal = grasped.tip facing target.opening{suffix}
  phase pour initial
    map x1 -> wheelchair.origin.x
    constrain tip_goal.yaw in [-5 deg, 5 deg]
    -> done success when trigger
"""


def _yaw_along_crossing(tmp_path, suffix: str) -> np.ndarray:
    p = tmp_path / f"s{len(suffix)}.sct"
    p.write_text(SKILL.format(suffix=suffix))
    skill = check_file(p).skill
    compiled = compile_skill(skill)
    w = default_world(skill)
    rt = bind(compiled, World(w["objects"], w["grasps"], w["wheelchair"]), w["ee"])
    rows = compiled.phases[0].functions["rows"]
    opening = w["objects"]["target"][:3, 3] + np.array([0.0, 0.0, 0.1])
    c, s = np.cos(0.3), np.sin(0.3)
    tilt = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])  # the bottle tilted 0.3 rad about y
    out = []
    for dx in np.linspace(-0.04, 0.04, 161):  # the tip passes over the opening along x
        H = np.array(w["ee"], dtype=float)
        H[:3, :3] = tilt @ H[:3, :3]
        tip = (H @ w["grasps"]["grasped"] @ np.array([0.0, 0.0, 0.25, 1.0]))[:3]  # bottle.tip
        H[:3, 3] += opening + np.array([dx, 0.0, 0.05]) - tip
        out.append(float(np.array(rows(H.ravel(order="F"), rt.P)[0]).ravel()[0]))
    return np.array(out)


def test_facing_from_a_fixed_frame_is_continuous_over_the_target(tmp_path):
    fixed = _yaw_along_crossing(tmp_path, " from wheelchair.origin")
    assert np.isfinite(fixed).all()
    assert fixed.max() - fixed.min() < 1e-3  # measured the same way all along


def test_facing_from_the_body_flips_over_the_target(tmp_path):
    body = _yaw_along_crossing(tmp_path, "")
    assert np.isfinite(body).all()
    assert abs(body[0]) < 0.05 and abs(abs(body[-1]) - np.pi) < 0.05  # yaw 0, then pi
