"""Cartesian impedance: step responses settle, stiffness shows, compiled law = numpy law."""

import numpy as np
import pytest

from sctc.control.compiled import Buffered, build_law
from sctc.control.impedance import ImpedanceConfig, ImpedanceGains, impedance_torque
from sctc.geometry.spatial import exp3
from sctc.ir import ControllerParams


@pytest.mark.parametrize(
    "offset, rot",
    [((0.10, 0.0, 0.0), (0, 0, 0)), ((0.0, 0.08, -0.06), (0, 0, 0)), ((0, 0, 0), (0.3, 0, -0.2))],
)
def test_step_response_settles(loop, offset, rot):
    lp = loop()
    H_tar = lp.H0.copy()
    H_tar[:3, 3] += offset
    H_tar[:3, :3] = exp3(np.array(rot, dtype=float)) @ H_tar[:3, :3]
    trace = lp.run(H_tar, ControllerParams(), 2500, record=True)
    err = np.linalg.norm(trace - H_tar[:3, 3], axis=1)
    H = lp.sim.tcp_pose()
    assert err[-1] < 2e-3  # within 2 mm after 2.5 s
    assert np.all(err[-500:] < 4e-3)  # and stays there
    rot_err = np.linalg.norm(np.linalg.norm(H[:3, :3] - H_tar[:3, :3]))
    assert rot_err < 0.01
    overshoot = np.max(np.dot(trace - lp.H0[:3, 3], np.asarray(offset)))
    if np.any(offset):
        assert overshoot <= np.dot(offset, offset) * 1.2  # overshoot < 20 %
    assert not lp.out.tripped


def test_stiffness_is_what_the_phase_asks(loop):
    """A constant force on the hand deflects the tcp by about F / k."""
    lp = loop()
    soft = ControllerParams(translational_stiffness=(300.0, 300.0, 300.0), safety_force=1e9)
    lp.run(lp.H0, soft, 500)
    body = lp.sim.model.body("hand").id
    lp.sim.data.xfrc_applied[body, :3] = (0.0, 0.0, -15.0)
    lp.run(lp.H0, soft, 3000)
    dz = lp.sim.tcp_pose()[2, 3] - lp.H0[2, 3]
    assert dz == pytest.approx(-15.0 / 300.0, rel=0.25)


def test_compiled_law_matches_numpy_reference(robot_model):
    rng = np.random.default_rng(3)
    cfg = ImpedanceConfig()
    params = ControllerParams(translational_stiffness=(500, 700, 900), nullspace_stiffness=8.0)
    gains = ImpedanceGains(params, cfg)
    law = Buffered(build_law(1e-3, cfg.regularization, 0.02, robot_model.nv))
    a = law.args
    q = rng.uniform(-1, 1, robot_model.nv)
    v = rng.uniform(-0.5, 0.5, robot_model.nv)
    robot_model.update(q, v)
    H = robot_model.pose(robot_model.tcp)
    J = robot_model.jacobian(robot_model.tcp)
    # interpolator at the target already and at rest: the law sees H_d = target, twist 0
    H_d = H.copy()
    H_d[:3, 3] += (0.01, -0.02, 0.015)
    H_d[:3, :3] = exp3(np.array([0.05, -0.03, 0.02])) @ H[:3, :3]
    np.copyto(a[0], H)
    np.copyto(a[1], J[:, :10])
    np.copyto(a[2], v)
    np.copyto(a[3], H_d)
    a[4][:] = 0
    np.copyto(a[5], H_d)
    a[6][:6], a[6][6:12], a[6][12], a[6][13] = gains.k, gains.d, gains.kn, gains.dn
    q_null = rng.uniform(-1, 1, 7)
    a[7][:], a[8][:], a[9][:] = q, q_null, 0.0
    a[10][:5] = (0.5, 2.0, 1.5, 6.0, 15.0)
    a[10][5:] = 1e6
    np.copyto(a[11], np.eye(4))
    a[14][:] = 1e6
    tau, *_ = law()
    ref, _ = impedance_torque(
        H,
        J[:, :10],
        v[:10],
        H_d,
        np.zeros(6),
        gains,
        q[3:10],
        v[3:10],
        q_null,
        slice(3, 10),
        cfg,
    )
    np.testing.assert_allclose(tau, ref, rtol=1e-9, atol=1e-9)
