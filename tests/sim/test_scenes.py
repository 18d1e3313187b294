"""Scenes: they step 10 s warning-free with the controller, carry the frames, take placements."""

import math

import mujoco
import numpy as np
import pytest

from sctc.control import ControllerStack
from sctc.geometry.spatial import pose, rot_z
from sctc.ir import ControllerParams
from sctc.native.loop import run_closed_loop
from sctc.sim import Simulation, SimulationWarning, frame_poses, load_scene, wheelchair_pose
from sctc.sim.liquid import liquid_geoms

FRAMES = {
    "kitchen": {
        "thermos.origin",
        "thermos.tip",
        "thermos.opening",
        "thermos.grasp",
        "mug.origin",
        "mug.opening",
        "mug.grasp",
    },
    "drawer": {"drawer.origin", "drawer.handle", "drawer.grasp"},
    "door": {"door.origin", "door.hinge", "door.handle", "door.grasp", "door.passage"},
}
COMMON = {"wheelchair.origin", "ee.tcp", "ee.flange"}


@pytest.mark.parametrize("name", ["kitchen", "drawer", "door"])
def test_scene_steps_10s_without_warnings(name):
    sim = Simulation(load_scene(name))
    stack = ControllerStack()
    H0 = stack.reset(sim.state())
    frames0 = sim.frames()
    res = run_closed_loop(sim, stack, 10.0, ControllerParams(), H0)
    assert res.steps == 10000
    assert not np.any(sim.data.warning.number), sim.data.warning.number
    assert not res.last.tripped
    np.testing.assert_allclose(sim.tcp_pose(), H0, atol=2e-3)  # the arm held its pose
    frames = sim.frames()
    for key, H in frames0.items():
        if not key.startswith("ee."):
            np.testing.assert_allclose(frames[key], H, atol=2e-3, err_msg=key)  # nothing fell


@pytest.mark.parametrize("name", ["kitchen", "drawer", "door"])
def test_scene_frames(name):
    sc = load_scene(name)
    poses = frame_poses(sc.model, sc.data)
    assert FRAMES[name] | COMMON <= set(poses)
    for H in poses.values():
        assert H.shape == (4, 4)
        np.testing.assert_allclose(H[:3, :3] @ H[:3, :3].T, np.eye(3), atol=1e-9)
    for inst in sc.instances:  # every object's origin site sits at its body origin
        sid = sc.model.site(f"{inst}.origin").id
        np.testing.assert_allclose(sc.model.site_pos[sid], 0.0)
        np.testing.assert_allclose(sc.model.site_quat[sid], (1, 0, 0, 0))
    chair = wheelchair_pose(sc.model, sc.data)
    np.testing.assert_allclose(chair, np.eye(4), atol=1e-12)


def test_kitchen_liquid_and_contact_settings():
    sc = load_scene("kitchen")
    m = sc.model
    liquid = liquid_geoms(m, "thermos")
    assert len(liquid) >= 50
    assert np.all(m.geom_size[liquid, 0] <= 0.006)
    # listed along the thermos's y axis, which keeps the fill-in of MuJoCo's sparse Newton
    # factorization (reverse dof order) low: a step of the coupled model (cosim_liquid=False)
    # with the liquid moving costs ~25 % less
    H = frame_poses(m, sc.data)["thermos.origin"]
    y = ((sc.data.geom_xpos[liquid] - H[:3, 3]) @ H[:3, :3])[:, 1]
    assert np.all(np.diff(y) >= 0.0)
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert m.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC and m.opt.impratio >= 5
    assert m.neq == 5  # only the finger couplings: no weld or attachment shortcut


def test_placements_move_objects_with_their_liquid_and_the_chair():
    H_th = pose(rot_z(0.4), np.array([0.7, -0.1, 0.72]))
    H_chair = pose(rot_z(-0.3), np.array([0.2, 0.1, 0.0]))
    sc = load_scene("kitchen", {"thermos": H_th, "wheelchair": H_chair})
    poses = frame_poses(sc.model, sc.data)
    np.testing.assert_allclose(poses["thermos.origin"], H_th, atol=1e-9)
    np.testing.assert_allclose(poses["wheelchair.origin"], H_chair, atol=1e-9)
    d, m = sc.data, sc.model
    liquid = d.geom_xpos[liquid_geoms(m, "thermos")]
    local = (liquid - H_th[:3, 3]) @ H_th[:3, :3]
    assert np.all(np.hypot(local[:, 0], local[:, 1]) < 0.034)  # still inside the thermos
    assert np.all((local[:, 2] > 0.0) & (local[:, 2] < 0.25))
    sim = Simulation(sc)
    sim.step(500)  # the placed scene is consistent (no warning raised)
    with pytest.raises(KeyError, match="no top-level object body"):
        load_scene("kitchen", {"kettle": np.eye(4)})
    with pytest.raises(ValueError, match="4x4"):
        load_scene("kitchen", {"thermos": np.eye(3)})


def test_door_leaves_11cm_and_has_a_closer():
    sc = load_scene("door")
    m = sc.model
    gap = (m.geom("wall_left").pos[1] - m.geom("wall_left").size[1]) - (
        m.geom("wall_right").pos[1] + m.geom("wall_right").size[1]
    )
    chair_width = 2 * m.geom("chassis").size[1]
    assert gap - chair_width == pytest.approx(0.11, abs=1e-9)
    hinge = m.joint("door_hinge")
    assert hinge.stiffness[0] > 0 and hinge.damping[0] > 0
    # opened by hand, the closer brings it back
    sim = Simulation(sc)
    sim.data.qpos[hinge.qposadr[0]] = 1.0
    sim.step(4000)
    assert sim.data.qpos[hinge.qposadr[0]] < 0.3


def test_drawer_slide_has_friction():
    sc = load_scene("drawer")
    j = sc.model.joint("drawer_slide")
    assert j.frictionloss[0] > 0 and sc.model.jnt_type[j.id] == mujoco.mjtJoint.mjJNT_SLIDE
    sim = Simulation(sc)
    body = sc.model.body("drawer_box").id
    x = j.qposadr[0]
    sim.data.xfrc_applied[body, :3] = (0.5 * j.frictionloss[0], 0, 0)  # below friction
    sim.step(1000)
    assert abs(sim.data.qpos[x]) < 1e-3
    ax = sim.data.xmat[sc.model.body("drawer").id].reshape(3, 3)[:, 0]
    sim.data.xfrc_applied[body, :3] = 4 * j.frictionloss[0] * ax  # pull along the slide
    sim.step(1000)
    assert sim.data.qpos[x] > 0.05


def test_warning_raises(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the working directory
    sim = Simulation(load_scene("edan"))
    sim.data.qvel[5] = math.inf
    with pytest.raises(SimulationWarning, match="mjWARN_BADQVEL"):
        sim.step()
