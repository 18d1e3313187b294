"""Whole-body door passage: with the heading held, the chair follows the arm through the
door frame, which leaves it 11 cm of margin, without touching it."""

import mujoco
import numpy as np
import pytest

from sctc.control import ControllerStack
from sctc.geometry.spatial import yaw_of
from sctc.ir import ControllerParams, WholeBodyBounds
from sctc.sim import Simulation, load_scene

TUCKED = np.array([-0.61, -0.18, 0.87, -2.06, 0.67, -0.41, -0.49])  # tcp ahead, within width


def test_chair_follows_through_the_door_holding_its_heading():
    sim = Simulation(load_scene("door", arm_q=TUCKED))
    m, d = sim.model, sim.data
    hinge = m.joint("door_hinge")
    m.jnt_stiffness[hinge.id] = 0.0  # the door is held open (by the skill, in practice)
    d.qpos[hinge.qposadr[0]] = 1.65
    # the open leaf lies along the arm's side, where the skill's hand holds it; this test is
    # about the chair and the frame, so the tucked arm may pass through the leaf
    for g in ("door_leaf", "door_handle"):
        m.geom_conaffinity[m.geom(g).id] = 0
    mujoco.mj_forward(m, d)
    stack = ControllerStack()
    H0 = stack.reset(sim.state())
    p = (np.linalg.inv(sim.state().H_chair) @ H0)[:3, 3]
    box = WholeBodyBounds(lo=tuple(p - 0.05), hi=tuple(p + 0.05), enabled=True, hold_heading=True)
    params = ControllerParams(whole_body=box)
    robot = {i for i in range(m.ngeom) if m.geom_contype[i] == 2}
    frame = {m.geom(n).id for n in ("wall_left", "wall_right", "lintel")}
    touched = set()
    H = H0.copy()
    for k in range(9000):
        H[0, 3] = H0[0, 3] + min(2.0, 0.3 * k * 1e-3)  # 2 m straight ahead at 0.3 m/s
        out = stack.step(H, params, sim.state())
        sim.apply(out)
        sim.step()
        for c in d.contact[: d.ncon]:
            if (c.geom1 in robot and c.geom2 in frame) or (c.geom2 in robot and c.geom1 in frame):
                touched.add(m.geom(c.geom1).name + "/" + m.geom(c.geom2).name)
    chair = sim.state().H_chair
    door_x = sim.frames()["door.passage"][0, 3]
    assert chair[0, 3] - 0.55 > door_x + 0.05  # the chair's rear is past the frame
    assert abs(yaw_of(chair[:3, :3])) < 5e-3 and abs(chair[1, 3]) < 0.02
    assert not touched, touched
    assert not out.tripped and not np.any(d.warning.number)


@pytest.mark.parametrize("scene", ["door", "drawer", "kitchen"])
def test_chair_stands_still_under_the_arms_push_and_still_drives(scene):
    """A real chair's wheels do not slide sideways under a 50 N push: the base holds its pose
    when not commanded (joint friction), and the drive still tracks its commands."""
    sim = Simulation(load_scene(scene))
    m, d, ix = sim.model, sim.data, sim.index
    stack = ControllerStack()
    H0 = stack.reset(sim.state())
    params = ControllerParams()
    body = m.body("wheelchair").id
    q0 = d.qpos[ix.qpos[:3]].copy()
    for _ in range(5000):  # 50 N sideways and 30 N*m about z, as the arm pushing a leaf
        sim.apply(stack.step(H0, params, sim.state()))
        d.xfrc_applied[body] = (0, 50.0, 0, 0, 0, 30.0)
        sim.step()
    drift = d.qpos[ix.qpos[:3]] - q0
    assert abs(drift[0]) < 1e-4 and abs(drift[1]) < 1e-4 and abs(drift[2]) < 1e-4, drift
    d.xfrc_applied[body] = 0.0
    v = -0.1 if scene == "kitchen" else 0.1  # the kitchen's table is 7 cm ahead of the chair
    for cmd, k in (((v, 0.0), 0), ((0.0, 0.1), 2)):  # forward [m/s], yaw rate [rad/s]
        for _ in range(1000):
            sim.drive(*cmd)
            sim.step()
        want = cmd[k // 2]
        assert abs(d.qvel[ix.dof[k]] - want) < 0.02 * abs(want), (cmd, d.qvel[ix.dof[:3]])
