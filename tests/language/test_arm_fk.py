"""The geometric lint's symbolic arm (CasADi, built from Pinocchio's EDAN) is Pinocchio's."""

import casadi as ca
import numpy as np

from sctc.verify.reach import _arm_model, _ik_pose, arm_fk


def test_symbolic_forward_kinematics_matches_pinocchio():
    pin, model, data, tcp, arm = _arm_model()
    q = ca.SX.sym("q", 7)
    fk = ca.Function("fk", [q], list(arm_fk(q)))
    rng = np.random.default_rng(5)
    for _ in range(20):
        qa = rng.uniform(model.lowerPositionLimit[arm], model.upperPositionLimit[arm])
        full = np.zeros(model.nq)
        full[arm] = qa
        pin.forwardKinematics(model, data, full)
        pin.updateFramePlacement(model, data, tcp)
        R, p = fk(qa)
        assert np.allclose(np.array(R), data.oMf[tcp].rotation, atol=1e-12)
        assert np.allclose(np.array(p).ravel(), data.oMf[tcp].translation, atol=1e-12)


def test_inverse_kinematics_finds_a_reachable_pose_and_not_an_unreachable_one():
    pin, model, data, tcp, arm = _arm_model()
    qa = 0.3 * model.lowerPositionLimit[arm] + 0.7 * model.upperPositionLimit[arm]
    full = np.zeros(model.nq)
    full[arm] = qa
    pin.forwardKinematics(model, data, full)
    pin.updateFramePlacement(model, data, tcp)
    err, _ = _ik_pose(data.oMf[tcp].homogeneous)
    assert err < 1e-3
    far = np.eye(4)
    far[:3, 3] = [3.0, 0.0, 1.0]  # 3 m ahead of the chair
    assert _ik_pose(far)[0] > 1.0
