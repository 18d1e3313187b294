"""The current phase's input mapping as a matrix: end-effector twist per unit channel."""

from __future__ import annotations

import functools
import math
import weakref

import casadi as ca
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


def _twist_sx(H0: ca.SX, H1: ca.SX, dt: ca.SX) -> ca.SX:
    """:func:`twist` as a CasADi expression (4x4 poses in, a 6-column out)."""
    R = H1[:3, :3] @ H0[:3, :3].T
    c = ca.fmin(1.0, ca.fmax(-1.0, 0.5 * (R[0, 0] + R[1, 1] + R[2, 2] - 1.0)))
    a = ca.acos(c)
    w = ca.vertcat(R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1])
    k = ca.if_else(a > 1e-9, 0.5 * a / ca.sin(a), 0.5)  # the unused branch's 0/0 is dropped
    return ca.vertcat((H1[:3, 3] - H0[:3, 3]) / dt, w * k / dt)


@functools.cache
def _twist_function() -> ca.Function:
    """``(H0, H1, dt) -> twist`` (poses as 16 column-major values), built once: called on
    symbols it inlines, where building the expression anew costs ~1 ms in Python."""
    H0, H1, dt = ca.SX.sym("H0", 16), ca.SX.sym("H1", 16), ca.SX.sym("dt")
    tw = _twist_sx(ca.reshape(H0, 4, 4), ca.reshape(H1, 4, 4), dt)
    return ca.Function("twist", [H0, H1, dt], [tw])


def mapping_function(hmap: ca.Function, n_channels: int, n_p: int, dt: float) -> ca.Function:
    """One CasADi function ``(H_prev, P) -> M`` (6 x n_channels): the twist [m/s, rad/s] of
    one unit of each channel through ``hmap`` over ``dt`` [s], the other channels at 0 and
    the trigger and the world as ``P`` holds them (the finite differences of
    :func:`phase_mapping`, in one call instead of n + 1 and n twists)."""
    H = ca.SX.sym("H_prev", 16)
    P = ca.SX.sym("P", n_p)
    rest = P[n_channels:]
    tw = _twist_function()

    def pose(i: int | None) -> ca.SX:
        ch = [1.0 if j == i else 0.0 for j in range(n_channels)]
        return hmap(H, ca.vertcat(ca.DM(ch), rest))

    base = pose(None)
    cols = [tw(base, pose(i), dt) for i in range(n_channels)]
    M = ca.horzcat(*cols) if cols else ca.SX(6, 0)
    return ca.Function("phase_mapping", [H, P], [M], ["H_prev", "P"], ["M"], {"cse": True})


class _Probe:
    """A phase's :func:`mapping_function` bound to buffers once (a CasADi call from numpy
    costs ~40 us)."""

    def __init__(self, fn: ca.Function, n_channels: int, n_p: int) -> None:
        self.H = np.zeros(16)
        self.P = np.zeros(n_p)
        self.out = np.zeros(6 * n_channels)
        self.n = n_channels
        self._buf, self._call = bind(fn, (self.H, self.P), (self.out,))

    def __call__(self) -> np.ndarray:
        self._call()
        return self.out.reshape(6, self.n, order="F").copy()


_PROBES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
# the mapping functions built in this process, by the phase's serialized ``hmap`` (a study's
# trials compile the same skill anew; building one takes 2-12 ms, mostly its CSE)
_FUNCTIONS: dict[tuple[str, int, int, float], ca.Function] = {}
_MAX_FUNCTIONS = 256


def _mapping_of(hmap: ca.Function, n_channels: int, n_p: int, dt: float) -> ca.Function:
    key = (hmap.serialize(), n_channels, n_p, dt)
    fn = _FUNCTIONS.get(key)
    if fn is None:
        if len(_FUNCTIONS) >= _MAX_FUNCTIONS:
            _FUNCTIONS.clear()
        fn = _FUNCTIONS[key] = mapping_function(hmap, n_channels, n_p, dt)
    return fn


def phase_mapping(rt: BoundSkill) -> np.ndarray:
    """6 x n_channels mapping of ``rt``'s current phase at its current target and world,
    by finite differences of the compiled ``hmap`` (one unit of each channel, trigger as is).
    """
    probes = _PROBES.setdefault(rt, {})
    probe = probes.get(rt.phase_index)
    n = rt.layout.n_channels
    if probe is None:
        hmap = rt.skill.phases[rt.phase_index].functions["hmap"]
        fn = _mapping_of(hmap, n, rt.P.size, rt.cfg.dt)
        probe = probes[rt.phase_index] = _Probe(fn, n, rt.P.size)
    probe.P[:] = rt.P
    probe.H[:] = rt.H_prev
    return probe()
