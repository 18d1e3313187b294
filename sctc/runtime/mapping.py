"""The current phase's input mapping as a matrix: end-effector twist per unit channel."""

from __future__ import annotations

import math
import weakref

import numpy as np

from sctc.geometry.buffers import bind
from sctc.runtime.step import BoundSkill


def twist(H0: np.ndarray, H1: np.ndarray, dt: float) -> np.ndarray:
    """World twist (6: linear [m/s], angular [rad/s]) taking pose H0 to H1 in ``dt`` [s]."""
    R = H1[:3, :3] @ H0[:3, :3].T
    c = min(1.0, max(-1.0, 0.5 * (R[0, 0] + R[1, 1] + R[2, 2] - 1.0)))
    a = math.acos(c)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    w = w * (0.5 * a / math.sin(a)) if a > 1e-9 else 0.5 * w
    out = np.empty(6)
    out[:3] = (H1[:3, 3] - H0[:3, 3]) / dt
    out[3:] = w / dt
    return out


class _Probe:
    """A phase's ``hmap`` bound to buffers once (a CasADi call from numpy costs ~40 us)."""

    def __init__(self, fn, n_p: int) -> None:
        self.H = np.zeros(16)
        self.P = np.zeros(n_p)
        self.out = np.zeros(16)
        self._buf, self._call = bind(fn, (self.H, self.P), (self.out,))

    def __call__(self) -> np.ndarray:
        self._call()
        return self.out.reshape(4, 4, order="F").copy()


_PROBES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def phase_mapping(rt: BoundSkill) -> np.ndarray:
    """6 x n_channels mapping of ``rt``'s current phase at its current target and world,
    by finite differences of the compiled ``hmap`` (one unit of each channel, trigger as is).
    """
    probes = _PROBES.setdefault(rt, {})
    probe = probes.get(rt.phase_index)
    if probe is None:
        fn = rt.skill.phases[rt.phase_index].functions["hmap"]
        probe = probes[rt.phase_index] = _Probe(fn, rt.P.size)
    n = rt.layout.n_channels
    P = probe.P
    P[:] = rt.P
    P[:n] = 0.0
    probe.H[:] = rt.H_prev
    base = probe()
    out = np.zeros((6, n))
    dt = rt.cfg.dt
    for i in range(n):
        P[:n] = 0.0
        P[i] = 1.0
        out[:, i] = twist(base, probe(), dt)
    return out
