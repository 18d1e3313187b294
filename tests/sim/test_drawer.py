"""Opening the drawer through contact: hook grasp on the handle, pull along the slide."""

import numpy as np

from sctc.control import ControllerStack, RobotModel
from sctc.control.ik import solve_ik
from sctc.ir import ControllerParams, HandCommand
from sctc.robot import ARM_HOME
from sctc.sim import Simulation, load_scene
from sctc.sim.contacts import hand_contacts


def test_pull_drawer_open_by_its_handle():
    robot = RobotModel()
    frames = Simulation(load_scene("drawer")).frames()
    G = frames["drawer.grasp"]
    pre = G.copy()
    pre[:3, 3] -= 0.06 * G[:3, 2]
    q0 = np.zeros(robot.nv)
    q0[robot.arm] = ARM_HOME
    ik = solve_ik(robot, pre, q0, restarts=40)
    assert ik.converged
    sim = Simulation(load_scene("drawer", arm_q=ik.q[robot.arm]))
    stack = ControllerStack(robot)
    stack.reset(sim.state())
    ready = ControllerParams(safety_force=60.0, hand=HandCommand("ready", stiffness=1.0))
    hook = ControllerParams(safety_force=60.0, hand=HandCommand("hook", stiffness=1.0))

    def run(H, params, seconds):
        for _ in range(int(seconds * 1000)):
            out = stack.step(H, params, sim.state())
            sim.apply(out)
            sim.step()
        return out

    run(pre, ready, 0.8)  # tuck the thumb
    run(G, ready, 1.5)  # approach the handle
    assert np.linalg.norm(sim.tcp_pose()[:3, 3] - G[:3, 3]) < 3e-3
    run(G, hook, 1.0)
    parts = hand_contacts(sim.model, sim.data, "drawer_box")
    assert len(parts - {"thumb", "palm"}) >= 3, parts
    out_axis = frames["drawer.origin"][:3, 0]
    H = G.copy()
    peak = 0.0
    for i in range(3000):
        H[:3, 3] = G[:3, 3] + out_axis * 0.25 * min(1.0, i / 2000)
        out = run(H, hook, 0.001)
        peak = max(peak, float(np.linalg.norm(out.wrench[:3])))
    slide = sim.model.joint("drawer_slide").qposadr[0]
    assert sim.data.qpos[slide] > 0.18  # 0.25 m commanded; impedance lags against friction
    assert not out.tripped and 4.0 < peak < 60.0  # the pull is felt, under the threshold
    moved = sim.frames()["drawer.handle"][:3, 3] - frames["drawer.handle"][:3, 3]
    np.testing.assert_allclose(moved / np.linalg.norm(moved), out_axis, atol=1e-3)
    assert not np.any(sim.data.warning.number)
