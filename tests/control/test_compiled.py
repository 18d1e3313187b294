"""The C-compiled laws give the interpreted CasADi results; whole-body law = numpy reference."""

import numpy as np
import pytest

from sctc.control import ControllerStack, WholeBodyFollower
from sctc.geometry.spatial import pose, rot_z
from sctc.ir import ControllerParams, HandCommand, WholeBodyBounds
from sctc.robot.state import RobotState
from sctc.sim import Simulation, load_scene


@pytest.mark.parametrize("hold", [False, True])
def test_compiled_equals_interpreted_and_numpy_follower(robot_model, hold):
    sim = Simulation(load_scene("edan"))
    fast = ControllerStack(robot_model, compiled=True)
    slow = ControllerStack(robot_model, compiled=False)
    s0 = sim.state()
    H0 = fast.reset(s0)
    slow.reset(s0)
    box = WholeBodyBounds(lo=(0.5, -0.6, 0.5), hi=(0.7, -0.3, 1.0), enabled=True, hold_heading=hold)
    params = ControllerParams(
        hand=HandCommand("power", stiffness=0.8), whole_body=box, safety_force=1e9
    )
    ref = WholeBodyFollower(1e-3, fast.wb_cfg)
    rng = np.random.default_rng(4)
    H_chair = pose(rot_z(0.2), np.array([0.3, -0.1, 0.0]))
    for k in range(300):
        q = s0.q + rng.normal(0, 0.02, s0.q.shape)
        v = rng.normal(0, 0.1, s0.v.shape)
        Hc = H_chair.copy()
        Hc[:3, :3] = rot_z(0.2 + 0.001 * k)
        state = RobotState(k * 1e-3, q, v, rng.normal(0, 1, s0.tau.shape), Hc)
        H = H0.copy()
        H[:3, 3] += (0.3, 0.2, 0.0)
        a = fast.step(H, params, state)
        b = slow.step(H, params, state)
        for x, y in zip(a, b, strict=True):
            np.testing.assert_allclose(np.asarray(x, float), np.asarray(y, float), atol=1e-9)
        c = ref.step(Hc, a.H_cmd[:3, 3], box)
        np.testing.assert_allclose(a.base, c, atol=1e-9)
    assert abs(a.base.forward) > 0.0  # the box was left, so the base was commanded


def test_stacks_share_their_laws_and_a_robots_model_is_its_own():
    from sctc.control.dynamics import RobotModel

    a, b = ControllerStack(), ControllerStack()
    assert a._law.f is b._law.f and a._obs.f is b._obs.f  # built and hashed once
    assert a.law_library == b.law_library is not None
    assert a._law.args[5] is not b._law.args[5]  # each binds buffers of its own
    ra, rb = RobotModel(), RobotModel()
    assert ra.model is not rb.model and ra.model == rb.model
    ra.model.damping[0] += 1.0
    assert RobotModel().model == rb.model != ra.model
    assert rb.text() == rb.model.saveToString() and rb.text() is rb.text()
