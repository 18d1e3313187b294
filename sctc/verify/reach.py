"""EDAN's arm for the geometric lint: its reach sphere, its joint limits, and its forward
kinematics in CasADi, all from Pinocchio's model of ``models/edan`` (built here, not through
``sctc.control``, so that `sctc lint` loads neither the controllers nor MuJoCo)."""

from __future__ import annotations

import math
from functools import lru_cache

import casadi as ca
import numpy as np


@lru_cache(maxsize=1)
def arm_reach() -> tuple[tuple[float, float, float], float]:
    """EDAN's shoulder (joint 2) in the wheelchair frame [m] and the palm's distance from it
    with the arm stretched [m], from the robot model (Pinocchio, ``models/edan``). A sphere
    of that radius holds every pose the arm reaches, so a phase found empty inside it is
    empty for the robot."""
    try:
        # the model as sctc.control.dynamics.RobotModel builds it, without importing the
        # controllers and the simulation (MuJoCo): `sctc lint` stays quick
        import pinocchio as pin

        from sctc.paths import models_dir

        xml = models_dir() / "edan" / "edan.xml"  # sctc.robot.edan_xml()
        model = pin.buildModelFromMJCF(str(xml))
        data = model.createData()
        if not model.existFrame("ee.tcp"):  # sctc.robot.TCP_SITE
            raise KeyError("ee.tcp")
        q = np.zeros(model.nq)
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        shoulder = data.oMi[model.getJointId("arm_j2")].translation
        reach = float(np.linalg.norm(data.oMf[model.getFrameId("ee.tcp")].translation - shoulder))
        return (float(shoulder[0]), float(shoulder[1]), float(shoulder[2])), reach
    except Exception:  # noqa: BLE001 - no model: the LWR's numbers (facts.md)
        return (0.1, -0.265, 0.86), 0.40 + 0.39 + 0.078 + 0.075


@lru_cache(maxsize=1)
def _arm_model():
    """Pinocchio's EDAN (``models/edan``) with its arm's joint limits, or None."""
    try:
        import pinocchio as pin

        from sctc.paths import models_dir

        model = pin.buildModelFromMJCF(str(models_dir() / "edan" / "edan.xml"))
        arm = [model.joints[model.getJointId(f"arm_j{i}")].idx_q for i in range(1, 8)]
        return pin, model, model.createData(), model.getFrameId("ee.tcp"), np.array(arm)
    except Exception:  # noqa: BLE001 - no model: the check is skipped
        return None


def joint_reachable(p_chair: np.ndarray, restarts: int = 8, tol: float = 0.01) -> bool:
    """Can the tool frame reach ``p_chair`` [m] (wheelchair frame) within the arm's joint
    limits, in any orientation? (Position-only inverse kinematics from several starts.)"""
    got = _arm_model()
    if got is None:
        return True
    pin, model, data, tcp, arm = got
    lo, hi = model.lowerPositionLimit[arm], model.upperPositionLimit[arm]
    rng = np.random.default_rng(0)
    for k in range(restarts):
        q = np.zeros(model.nq)
        q[arm] = 0.5 * (lo + hi) if k == 0 else rng.uniform(lo, hi)
        for _ in range(150):
            pin.forwardKinematics(model, data, q)
            pin.updateFramePlacement(model, data, tcp)
            e = p_chair - data.oMf[tcp].translation
            if float(np.linalg.norm(e)) < tol:
                return True
            pin.computeJointJacobians(model, data, q)
            J = pin.getFrameJacobian(model, data, tcp, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
            Ja = J[:3, arm]
            dq = Ja.T @ np.linalg.solve(Ja @ Ja.T + 1e-3 * np.eye(3), e)
            q[arm] = np.clip(q[arm] + dq, lo, hi)
    return False


def _rot(axis: np.ndarray, q: ca.SX) -> ca.SX:
    """Rotation by ``q`` [rad] about the unit ``axis`` (Rodrigues)."""
    K = ca.DM([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return ca.DM.eye(3) + ca.sin(q) * K + (1 - ca.cos(q)) * ca.mtimes(K, K)


_AXES_OF = {"RX": (1.0, 0.0, 0.0), "RY": (0.0, 1.0, 0.0), "RZ": (0.0, 0.0, 1.0)}


def arm_fk(q: ca.SX) -> tuple[ca.SX, ca.SX] | None:
    """The tool frame's rotation and position [m] in the wheelchair's frame as CasADi
    expressions of the 7 arm joints ``q`` [rad], from Pinocchio's EDAN; None without it."""
    got = _arm_model()
    if got is None:
        return None
    pin, model, _, tcp, _ = got
    frame = model.frames[tcp]
    chain = []
    j = frame.parentJoint
    while j > 0:
        chain.append(j)
        j = model.parents[j]
    R, p = ca.SX(ca.DM.eye(3)), ca.SX(ca.DM.zeros(3))
    k = 0
    for j in reversed(chain):
        M = model.jointPlacements[j]
        R, p = ca.mtimes(R, ca.DM(M.rotation)), p + ca.mtimes(R, ca.DM(M.translation))
        name = model.names[j]
        if not name.startswith("arm_j"):  # the chair's own joints, at zero
            continue
        short = model.joints[j].shortname()
        if short == "JointModelRevoluteUnaligned":
            axis = np.asarray(model.joints[j].extract().axis, float)
        else:
            axis = np.array(_AXES_OF[short[-2:]])
        R = ca.mtimes(R, _rot(axis, q[k]))
        k += 1
    P = frame.placement
    return ca.mtimes(R, ca.DM(P.rotation)), p + ca.mtimes(R, ca.DM(P.translation))


def _ik_pose(T: np.ndarray, starts: int = 3, iters: int = 150) -> tuple[float, np.ndarray]:
    """Damped least-squares inverse kinematics of the tool to the pose ``T`` (4x4, chair
    frame) within the joint limits: the smallest error found [m, rad / 3] and its arm
    posture [rad]."""
    pin, model, data, tcp, arm = _arm_model()
    lo, hi = model.lowerPositionLimit[arm], model.upperPositionLimit[arm]
    target = pin.SE3(T[:3, :3], T[:3, 3])
    rng = np.random.default_rng(3)
    best, best_q = math.inf, 0.5 * (lo + hi)
    for k in range(starts):
        q = np.zeros(model.nq)
        q[arm] = 0.5 * (lo + hi) if k == 0 else rng.uniform(lo, hi)
        for _ in range(iters):
            pin.forwardKinematics(model, data, q)
            pin.updateFramePlacement(model, data, tcp)
            e = pin.log6(data.oMf[tcp].actInv(target)).vector
            err = float(np.linalg.norm(e[:3]) + np.linalg.norm(e[3:]) / 3.0)
            if err < best:
                best, best_q = err, q[arm].copy()
            if err < 1e-4:
                return best, best_q
            pin.computeJointJacobians(model, data, q)
            J = pin.getFrameJacobian(model, data, tcp, pin.ReferenceFrame.LOCAL)[:, arm]
            dq = J.T @ np.linalg.solve(J @ J.T + 1e-3 * np.eye(6), e)
            q[arm] = np.clip(q[arm] + 0.5 * dq, lo, hi)
    return best, best_q
