"""Grasping through contact physics: EDAN lifts and tilts the full thermos without dropping it.

No weld, attachment or equality toggle: the only equalities are the finger couplings. The
arm approaches with the controller stack, the hand closes in its power configuration, the
tcp lifts 10 cm (toppra profile) and tilts 45 deg, and the thermos's grasp frame must stay
within 5 mm of where it sat in the hand, over 10 s.
"""

import math

import mujoco
import numpy as np
import pytest

from sctc.control import ControllerStack, RobotModel, auto_motion_profile
from sctc.control.ik import solve_ik
from sctc.geometry.spatial import exp3
from sctc.ir import ControllerParams, HandCommand
from sctc.robot import ARM_HOME
from sctc.sim import Simulation, contacts, load_scene
from sctc.sim.contacts import hand_contacts, is_grasped
from sctc.sim.liquid import liquid_geoms


@pytest.fixture(scope="module")
def grasp_run():
    robot = RobotModel()
    G = Simulation(load_scene("kitchen")).frames()["thermos.grasp"]
    pre = G.copy()
    pre[:3, 3] -= 0.06 * G[:3, 2]  # 6 cm back along the approach axis
    q0 = np.zeros(robot.nv)
    q0[robot.arm] = ARM_HOME
    ik = solve_ik(robot, pre, q0)
    assert ik.converged
    sim = Simulation(load_scene("kitchen", arm_q=ik.q[robot.arm]))
    m, d = sim.model, sim.data
    stack = ControllerStack(robot)
    stack.reset(sim.state())
    free = ControllerParams(safety_force=60.0)
    hold = ControllerParams(safety_force=60.0, hand=HandCommand("power", stiffness=1.0))
    log = {}

    def rel():
        f = sim.frames()
        return np.linalg.inv(f["ee.tcp"]) @ f["thermos.grasp"]

    def run(H, params, seconds):
        for _ in range(int(round(seconds / sim.dt))):
            out = stack.step(H, params, sim.state())
            sim.apply(out)
            sim.step()
        return out

    run(G, free, 1.5)  # approach
    log["approach_error"] = float(np.linalg.norm(sim.tcp_pose()[:3, 3] - G[:3, 3]))
    run(G, hold, 1.5)  # close the hand
    log["parts"] = hand_contacts(m, d, "thermos")
    few, contacts._FEW = contacts._FEW, 0  # the same contacts through the numpy path
    try:
        log["parts_numpy"] = hand_contacts(m, d, "thermos")
    finally:
        contacts._FEW = few
    hand_geoms = {  # what the robot touches of the thermos: its outside, the shell capsule
        m.geom(g).name or m.body(m.geom_bodyid[g]).name
        for c in d.contact[: d.ncon]
        for g in (c.geom1, c.geom2)
        if m.body(m.body_rootid[m.geom_bodyid[g]]).name == "thermos"
        and m.body(m.body_rootid[m.geom_bodyid[c.geom1 + c.geom2 - g]]).name == "base_x"
    }
    log["hand_geoms"] = hand_geoms
    log["grasped"] = is_grasped(m, d, "thermos")
    R0 = rel()
    z0 = sim.frames()["thermos.origin"][2, 3]
    t_start = sim.time
    lift = auto_motion_profile("z", 0.10)
    tilt = auto_motion_profile("roll", math.radians(45.0))
    H = G.copy()
    slip = []
    while sim.time - t_start < 10.0:
        t = sim.time - t_start
        H[:3, 3] = G[:3, 3] + (0.0, 0.0, 0.10 * lift.at(t))
        a = math.radians(45.0) * tilt.at(t - 2.0)
        H[:3, :3] = exp3(G[:3, 2] * a) @ G[:3, :3]  # tilt about the approach axis
        out = run(H, hold, 0.1)
        slip.append(float(np.linalg.norm(rel()[:3, 3] - R0[:3, 3])))
    f = sim.frames()
    log["slip"] = np.array(slip)
    log["lift"] = f["thermos.origin"][2, 3] - z0
    log["tilt"] = math.degrees(math.acos(np.clip(f["thermos.origin"][2, 2], -1, 1)))
    log["held_time"] = sim.time - t_start
    log["tripped"] = out.tripped
    log["force"] = float(np.linalg.norm(out.wrench[:3]))
    log["warnings"] = d.warning.number.copy()
    log["neq"] = (m.neq, set(m.eq_type))
    liquid = liquid_geoms(m, "thermos")
    Ht = f["thermos.origin"]
    local = (d.geom_xpos[liquid] - Ht[:3, 3]) @ Ht[:3, :3]
    inside = (np.hypot(local[:, 0], local[:, 1]) < 0.035) & (local[:, 2] > 0) & (local[:, 2] < 0.25)
    log["liquid"] = (int(inside.sum()), len(liquid))
    return log


def test_hand_closes_on_the_thermos(grasp_run):
    assert grasp_run["parts_numpy"] == grasp_run["parts"]  # the loop and numpy agree
    assert grasp_run["approach_error"] < 3e-3
    assert grasp_run["grasped"], grasp_run["parts"]
    assert {"thumb", "palm"} <= grasp_run["parts"] and len(grasp_run["parts"]) >= 4
    assert grasp_run["hand_geoms"] == {"thermos_shell"}  # not the walls, which hold the liquid


def test_thermos_lifted_and_tilted_without_slipping(grasp_run):
    assert grasp_run["held_time"] >= 10.0
    assert grasp_run["lift"] > 0.08  # lifted (10 cm commanded)
    assert grasp_run["tilt"] > 35.0  # tilted (45 deg commanded)
    assert grasp_run["slip"].max() <= 5e-3  # 5 mm of slip at most while held
    assert not np.any(grasp_run["warnings"])
    assert not grasp_run["tripped"]


def test_full_thermos_and_no_shortcuts(grasp_run):
    inside, total = grasp_run["liquid"]
    assert total >= 50 and inside == total  # the liquid stayed in
    neq, types = grasp_run["neq"]
    assert neq == 5 and types == {int(mujoco.mjtEq.mjEQ_JOINT)}  # finger couplings only
    # the observer sees the thermos's weight (~0.95 kg), well under the 60 N threshold
    assert 6.0 < grasp_run["force"] < 20.0
