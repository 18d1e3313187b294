"""Hand joint impedance: configurations, per-joint stiffness, the distal coupling."""

import numpy as np
import pytest

from sctc.control import CONFIGURATIONS, HandController
from sctc.ir import ControllerParams, HandCommand
from sctc.robot import HAND_ACTUATED, ROBOT_JOINTS

IDX = [ROBOT_JOINTS.index(n) for n in HAND_ACTUATED]
DIST = [ROBOT_JOINTS.index(n.replace("_mid", "_dist")) for n in HAND_ACTUATED if "_mid" in n]
MID = [ROBOT_JOINTS.index(n) for n in HAND_ACTUATED if "_mid" in n]


def test_power_configuration_reached_in_free_air(loop):
    lp = loop()
    cmd = HandCommand("power", stiffness=1.0)
    lp.run(lp.H0, ControllerParams(hand=cmd), 1500)
    q = lp.sim.state().q
    target = np.array([CONFIGURATIONS["power"][n] for n in HAND_ACTUATED])
    np.testing.assert_allclose(q[IDX], target, atol=0.03)
    np.testing.assert_allclose(q[DIST], q[MID], atol=2e-3)  # distal follows middle 1:1
    lp.run(lp.H0, ControllerParams(hand=HandCommand("open", stiffness=1.0)), 1500)
    np.testing.assert_allclose(lp.sim.state().q[IDX], 0.0, atol=0.03)


def test_per_joint_stiffness_and_custom_targets():
    hc = HandController()
    cmd = HandCommand(
        "custom",
        joints=(("index_prox", 0.8),),
        stiffness=0.5,
        joint_stiffness=(("index_prox", 2.0), ("thumb_abd", 0.0)),
    )
    q = np.zeros(len(HAND_ACTUATED))
    tau = hc.torque(cmd, q, np.zeros_like(q), np.zeros_like(q))
    i = HAND_ACTUATED.index("index_prox")
    assert tau[i] == pytest.approx(1.5)  # 2.0 * 0.8, clipped at the 1.5 N*m limit
    assert np.count_nonzero(tau) == 1
    qt, k = hc.targets(cmd, q)
    assert k[HAND_ACTUATED.index("thumb_abd")] == 0.0 and k[0 if i else 1] in (0.5, 0.0)


def test_hold_keeps_the_posture_and_bad_names_are_rejected():
    hc = HandController()
    q = np.linspace(0.0, 0.5, len(HAND_ACTUATED))
    tau = hc.torque(HandCommand("hold", stiffness=1.0), q, np.zeros_like(q), np.zeros_like(q))
    np.testing.assert_allclose(tau, 0.0)
    with pytest.raises(ValueError, match="unknown hand configuration"):
        hc.targets(HandCommand("fist"), q)
    with pytest.raises(ValueError, match="unknown hand joint"):
        hc.targets(HandCommand("custom", joints=(("index_tip", 1.0),)), q)
