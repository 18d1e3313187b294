"""The current phase's input mapping as a matrix: end-effector twist per unit channel."""

from __future__ import annotations

import numpy as np

from sctc.runtime.step import BoundSkill


def twist(H0: np.ndarray, H1: np.ndarray, dt: float) -> np.ndarray:
    """World twist (6: linear [m/s], angular [rad/s]) taking pose H0 to H1 in ``dt`` [s]."""
    R = H1[:3, :3] @ H0[:3, :3].T
    c = float(np.clip(0.5 * (np.trace(R) - 1.0), -1.0, 1.0))
    a = np.arccos(c)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    w = w * (0.5 * a / np.sin(a)) if a > 1e-9 else 0.5 * w
    return np.concatenate([(H1[:3, 3] - H0[:3, 3]) / dt, w / dt])


def phase_mapping(rt: BoundSkill) -> np.ndarray:
    """6 x n_channels mapping of ``rt``'s current phase at its current target and world,
    by finite differences of the compiled ``hmap`` (one unit of each channel, trigger as is).
    """
    fn = rt.skill.phases[rt.phase_index].functions["hmap"]
    L = rt.layout
    n = L.n_channels
    P = rt.P.copy()
    P[:n] = 0.0
    H = rt.H_prev
    base = np.asarray(fn(H, P)).reshape(4, 4, order="F")
    out = np.zeros((6, n))
    dt = rt.cfg.dt
    for i in range(n):
        P[:n] = 0.0
        P[i] = 1.0
        Hi = np.asarray(fn(H, P)).reshape(4, 4, order="F")
        out[:, i] = twist(base, Hi, dt)
    return out
