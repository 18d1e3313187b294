"""The MJCF model of EDAN: numbers, and MuJoCo vs Pinocchio agreement."""

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from sctc.control.dynamics import RobotModel
from sctc.robot import ARM_JOINTS, HAND_ACTUATED, ROBOT_JOINTS, edan_xml
from sctc.sim.robot import robot_index

TOL = 1e-8


@pytest.fixture(scope="module")
def models():
    m = mujoco.MjModel.from_xml_path(str(edan_xml()))
    return m, mujoco.MjData(m), RobotModel()


def _body_subtree_mass(m, name):
    root = m.body(name).id
    return sum(m.body_mass[i] for i in range(m.nbody) if _descends(m, i, root))


def _descends(m, i, root):
    while i > 0:
        if i == root:
            return True
        i = m.body_parentid[i]
    return False


def test_numbers_from_the_issue(models):
    m, d, _ = models
    arm = _body_subtree_mass(m, "arm_link1") - _body_subtree_mass(m, "hand")
    assert arm == pytest.approx(14.0, abs=0.5)
    assert _body_subtree_mass(m, "hand") == pytest.approx(1.5, abs=0.1)
    chair = m.body_mass[m.body("wheelchair").id] + m.body_mass[1] + m.body_mass[2]
    assert chair == pytest.approx(150.0, abs=5.0)
    chassis = m.geom("chassis")
    assert 2 * chassis.size[0] == pytest.approx(1.1) and 2 * chassis.size[1] == pytest.approx(0.65)
    lim = [m.actuator(n).ctrlrange[1] for n in ARM_JOINTS]
    assert lim == [176, 176, 100, 100, 100, 38, 38]
    deg = np.degrees([m.joint(n).range[1] for n in ARM_JOINTS])
    np.testing.assert_allclose(deg, [170, 120, 170, 120, 170, 120, 170])
    # link lengths: shoulder 0.31, elbow 0.40 above it, wrist 0.39 above that, flange 0.078
    d.qpos[:] = 0
    mujoco.mj_forward(m, d)
    z = [d.xanchor[m.joint(n).id][2] for n in ("arm_j1", "arm_j2", "arm_j4", "arm_j6")]
    np.testing.assert_allclose(np.diff(z), [0.31, 0.40, 0.39], atol=1e-12)
    flange = d.site("ee.flange").xpos[2] - z[-1]
    assert flange == pytest.approx(0.078)
    # 3 actuated joints per finger, distal coupled 1:1 by an equality
    assert len(HAND_ACTUATED) == 15
    assert m.neq == 5 and all(m.eq_data[i][1] == 1.0 for i in range(5))
    robot_index(m)  # every sensor and actuator the simulation uses is there


def test_pinocchio_loads_the_same_tree(models):
    m, _, rm = models
    assert rm.model.nq == rm.model.nv == m.nv == len(ROBOT_JOINTS)
    assert pin.computeTotalMass(rm.model) == pytest.approx(sum(m.body_mass), abs=1e-12)
    np.testing.assert_allclose(rm.model.armature, m.dof_armature, atol=1e-15)
    np.testing.assert_allclose(rm.model.damping, m.dof_damping, atol=1e-15)


@pytest.mark.parametrize("seed", range(5))
def test_mujoco_and_pinocchio_agree(models, seed):
    m, d, rm = models
    rng = np.random.default_rng(seed)
    lo, hi = m.jnt_range[:, 0].copy(), m.jnt_range[:, 1].copy()
    free = ~m.jnt_limited.astype(bool)
    lo[free], hi[free] = -3.0, 3.0
    q = rng.uniform(lo, hi)
    v = rng.uniform(-1.0, 1.0, m.nv)
    d.qpos[:], d.qvel[:] = q, v
    mujoco.mj_forward(m, d)
    rm.update(q, v)
    for site in ("ee.tcp", "ee.flange", "wheelchair.origin", "index_tip", "thumb_tip"):
        sid = m.site(site).id
        H = rm.pose(rm.frame(site))
        np.testing.assert_allclose(H[:3, 3], d.site_xpos[sid], atol=TOL)
        np.testing.assert_allclose(H[:3, :3], d.site_xmat[sid].reshape(3, 3), atol=TOL)
        jp, jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        mujoco.mj_jacSite(m, d, jp, jr, sid)
        J = rm.jacobian(rm.frame(site))
        np.testing.assert_allclose(J[:3], jp, atol=TOL)
        np.testing.assert_allclose(J[3:], jr, atol=TOL)
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, M)
    Mp = np.triu(rm.data.M) + np.triu(rm.data.M, 1).T
    np.testing.assert_allclose(Mp, M, atol=TOL)
    np.testing.assert_allclose(rm.data.nle, d.qfrc_bias, atol=TOL)  # Coriolis + gravity
    d.qvel[:] = 0
    mujoco.mj_forward(m, d)
    np.testing.assert_allclose(rm.gravity(q), d.qfrc_bias, atol=TOL)
