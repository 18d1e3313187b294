"""Momentum observer: the compiled one matches the numpy reference and finds a known force."""

import numpy as np

from sctc.control import MomentumObserver
from sctc.ir import ControllerParams


def test_observer_estimates_a_known_wrench(loop):
    lp = loop()
    params = ControllerParams(safety_force=1e9)
    lp.run(lp.H0, params, 300)
    hand = lp.sim.model.body("hand").id
    f = np.array([8.0, -5.0, 12.0])
    # apply the force at the tcp so that the wrench there is pure force
    lp.sim.data.xfrc_applied[hand, :3] = f
    r = lp.sim.tcp_pose()[:3, 3] - lp.sim.data.xipos[hand]
    lp.sim.data.xfrc_applied[hand, 3:] = np.cross(r, f)
    lp.run(lp.H0, params, 400)  # 400 ms = 24 observer time constants
    np.testing.assert_allclose(lp.out.wrench[:3], f, atol=0.3)
    np.testing.assert_allclose(lp.out.wrench[3:], 0.0, atol=0.1)


def test_compiled_observer_matches_numpy_reference(loop, robot_model):
    lp = loop()
    ref = MomentumObserver(robot_model, gain=60.0)
    H = lp.H0.copy()
    H[:3, 3] += (0.1, -0.05, 0.05)
    params = ControllerParams(safety_force=1e9)
    hand = lp.sim.model.body("hand").id
    lp.sim.data.xfrc_applied[hand, :3] = (0.0, 0.0, -10.0)
    ref.reset(lp.sim.state().q, lp.sim.state().v)
    lp.stack._obs_fresh = False  # both start from the same (resting) state
    for _ in range(600):
        s = lp.sim.state()
        out = lp.stack.step(H, params, s)
        r = ref.update(s.q, s.v, s.tau)
        lp.sim.apply(out)
        lp.sim.step()
    np.testing.assert_allclose(lp.stack.external_torque, r[:10], atol=1e-6)
