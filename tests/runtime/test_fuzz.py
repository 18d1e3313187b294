"""Property test: whatever the inputs and world glitches, step returns a finite pose that
moves at most the configured step, and never raises."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from ir_examples import open_door, open_door_world, pour_water, pour_water_world

from sctc.codegen import compile_skill
from sctc.geometry import spatial
from sctc.runtime import MeasuredState, RuntimeConfig, World, bind

SKILLS = {
    "pour": (compile_skill(pour_water()), pour_water_world()),
    "door": (compile_skill(open_door()), open_door_world()),
}
CFG = RuntimeConfig(max_step_m=0.004, max_step_rad=0.03)
wild = st.one_of(
    st.floats(-1.0, 1.0),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([1.0 + 1e-6, -2.0, 1e308]),
)
cycle = st.tuples(
    st.lists(wild, min_size=3, max_size=3),
    st.sampled_from([0.0, 1.0, 0.5]),
    st.one_of(st.none(), st.tuples(st.floats(-2, 2), st.floats(-2, 2), st.floats(-2, 2))),
    st.booleans(),
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(name=st.sampled_from(sorted(SKILLS)), cycles=st.lists(cycle, min_size=1, max_size=40))
def test_step_is_total_finite_and_bounded(name, cycles):
    skill, w = SKILLS[name]
    b = bind(skill, World(w["objects"], w["grasps"]), w["ee"], CFG)
    role = skill.layout.roles[-1]
    prev = b.target_pose
    for channels, trig, jump, nan_world in cycles:
        state = None
        if jump is not None:
            H = w["objects"][role].copy()
            H[:3, 3] += jump
            if nan_world:
                H[0, 0] = np.nan
            state = MeasuredState(objects={role: H}, wrench=[np.inf] * 6 if nan_world else None)
        r = b.step((*channels, trig), state)
        H = r.target_pose
        assert np.isfinite(H).all()
        np.testing.assert_allclose(H[:3, :3] @ H[:3, :3].T, np.eye(3), atol=1e-9)
        d = spatial.difference(prev, H)
        assert np.linalg.norm(d[:3]) <= CFG.max_step_m + 1e-9
        assert np.linalg.norm(d[3:]) <= CFG.max_step_rad + 1e-9
        prev = H
