"""Manual control's compiled law (``sctc_manual``) against the rigid-body algebra it stands
for: the target rides with the chair, then translates or turns in the chair's axes; the
chair's command in the wheelchair mode; nothing moves while the mode is not live."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sctc.control.compiled import Buffered
from sctc.control.manual_law import MANUAL_CFG
from sctc.episode.manual import ManualConfig, ManualControl, manual_law


def _pose(rng) -> np.ndarray:
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w, x, y, z = q
    H = np.eye(4)
    H[:3, :3] = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ]
    H[:3, 3] = rng.normal(size=3)
    return H


def _rodrigues(w: np.ndarray) -> np.ndarray:
    a = float(np.linalg.norm(w))
    if a == 0.0:
        return np.eye(3)
    k = w / a
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K


@pytest.mark.parametrize("mode", ["translation", "rotation", "fingers", "wheelchair"])
@pytest.mark.parametrize("compiled", [True, False])
def test_manual_law_is_the_rigid_algebra(mode, compiled):
    rng = np.random.default_rng(7)
    cfg = ManualConfig()
    law = Buffered(manual_law(compiled)[0])
    c = law.args[4]
    rates = dict(
        linear_rate=cfg.linear_rate,
        angular_rate=cfg.angular_rate,
        drive_rate=cfg.drive_rate,
        yaw_rate=cfg.yaw_rate,
    )
    for _ in range(20):
        H, HC, HCp = _pose(rng), _pose(rng), _pose(rng)
        u = rng.uniform(-1.5, 1.5, size=3)  # beyond [-1, 1]: clipped
        dt = 1e-3 * rng.uniform(0.5, 20.0)
        for live in (0.0, 1.0):
            law.args[0][:] = H
            law.args[1][:] = HC
            law.args[2][:] = HCp
            law.args[3][:] = u
            c[:] = 0.0
            for k, v in rates.items():
                c[MANUAL_CFG.index(k)] = v
            if mode != "fingers":
                c[MANUAL_CFG.index(mode)] = 1.0
            c[MANUAL_CFG.index("live")] = live
            c[MANUAL_CFG.index("ride")] = 1.0
            c[MANUAL_CFG.index("dt")] = dt
            Hn, base = law()
            want = HC @ np.linalg.inv(HCp) @ H  # the ride
            uc = np.clip(u, -1.0, 1.0)
            R = HC[:3, :3]
            drive = (0.0, 0.0)
            if live and mode == "translation":
                want[:3, 3] += R @ uc * (cfg.linear_rate * dt)
            elif live and mode == "rotation":
                want[:3, :3] = _rodrigues(R @ uc * (cfg.angular_rate * dt)) @ want[:3, :3]
            elif live and mode == "wheelchair":
                drive = (uc[0] * cfg.drive_rate, uc[1] * cfg.yaw_rate)
            np.testing.assert_allclose(Hn, want, atol=1e-12)
            np.testing.assert_allclose(base, drive, atol=1e-15)


def test_manual_control_without_a_ride_keeps_the_target_bitwise():
    """No chair motion given: the target stays exactly where it was while not live."""
    H0 = _pose(np.random.default_rng(3))
    mc = ManualControl(H0)
    for k in range(5):  # switching: dead time, the target must not creep
        mc.step((0.7, 0.2, -0.4), k == 0, 0.001 * k, np.eye(4), 1e-3)
    assert mc.switches == 1 and mc.mode == "rotation"
    assert np.array_equal(mc.H, H0)
