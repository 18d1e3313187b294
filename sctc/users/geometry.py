"""Geometry the simulated users need: frames from an observation, twists, least squares."""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping

import numpy as np
from numpy.linalg import _umath_linalg

from sctc.geometry.spatial import vnorm

# Weight of the rotation rows in the least squares [m/rad]: 1 rad/s counts like 0.1 m/s.
ROT_WEIGHT = 0.1


def frame(frames: Mapping[str, np.ndarray], name: str) -> np.ndarray:
    """The 4x4 world pose of frame ``name``; ``KeyError`` lists the visible frames."""
    try:
        return np.asarray(frames[name], dtype=float)
    except KeyError:
        raise KeyError(
            f"frame {name!r} is not visible to the user; visible: {sorted(frames)}"
        ) from None


def instance_with(frames: Mapping[str, np.ndarray], suffix: str, exclude: tuple = ()) -> str:
    """The first instance (sorted) that has a frame ``<instance>.<suffix>``."""
    for name in sorted(frames):
        inst, _, f = name.partition(".")
        if f == suffix and inst not in exclude and inst not in ("ee", "wheelchair"):
            return inst
    raise KeyError(f"no visible frame '<instance>.{suffix}'; visible: {sorted(frames)}")


def cross3(a, b) -> np.ndarray:
    """``a x b`` of two 3-vectors: ``np.cross``'s products and differences, to the last bit,
    without its ~20 us of axis handling."""
    a0, a1, a2 = float(a[0]), float(a[1]), float(a[2])
    b0, b1, b2 = float(b[0]), float(b[1]), float(b[2])
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def ee_twist(point: np.ndarray, v: np.ndarray, w: np.ndarray, p_ee: np.ndarray) -> np.ndarray:
    """End-effector twist [m/s, rad/s] (world frame, at ``p_ee``) that moves ``point`` [m] at
    ``v`` [m/s] while rotating at ``w`` [rad/s]: v_ee = v + w x (p_ee - point)."""
    return np.concatenate([v + cross3(w, p_ee - point), w])


def channels_for(
    mapping: np.ndarray, twist: np.ndarray, rot_weight: float = ROT_WEIGHT, rcond: float = 0.05
) -> np.ndarray:
    """Channel values that best produce ``twist`` through ``mapping`` (6 x n, twist per unit
    channel): weighted least squares (rotation rows times ``rot_weight`` [m/rad]), minimum
    norm, directions with singular values under ``rcond`` x the largest ignored, then scaled
    down uniformly so that no channel leaves [-1, 1] (which keeps the direction).

    The user calls this once or twice a decision: its checks run on Python floats (the
    same sums, maxima and comparisons as numpy's), which halves its cost (about 42 to 22
    us for three channels) for the same result, bit for bit."""
    M = mapping
    if type(M) is not np.ndarray or M.dtype != np.float64:
        M = np.asarray(M, dtype=float)
    if M.ndim != 2 or M.shape[0] != 6:
        raise ValueError(f"mapping must be 6 x n_channels, got shape {M.shape}")
    if type(twist) is not np.ndarray or twist.dtype != np.float64:
        twist = np.asarray(twist, dtype=float)
    W, Wc = _weights(rot_weight)
    # singular values under ``rcond`` of the largest are dropped: nearly parallel columns (as
    # normalized_scalar mappings make) must not trade huge opposite inputs for tiny gains
    c = _lstsq(Wc * M, W * twist, rcond)
    # a column that moves nothing (sum of its magnitudes, down the rows, 1e-12 or less) gets 0
    rows = M.tolist()
    n = M.shape[1]
    for j in range(n):
        mag = 0.0
        for r in rows:
            mag += abs(r[j])
        if not mag > 1e-12:
            c = np.where(np.abs(M).sum(axis=0) > 1e-12, c, 0.0)
            break
    peak = max(map(abs, c.tolist())) if n else 0.0
    if peak > 1.0:
        c = c / peak
    return c


def _lstsq(A: np.ndarray, b: np.ndarray, rcond: float) -> np.ndarray:
    """``np.linalg.lstsq(A, b, rcond)[0]`` for a vector ``b``: numpy's own LAPACK routine
    (``gelsd``), to the last bit, without the ~15 us of its wrapper; numpy's wrapper
    decides where an input is not finite or the routine fails (its errors, its warnings)."""
    if (
        A.shape[1]
        and b.ndim == 1
        and A.dtype == b.dtype == np.float64
        and math.isfinite(sum(A.ravel().tolist()) + sum(b.tolist()))
    ):
        with np.errstate(all="ignore"):
            x = _umath_linalg.lstsq(A, b[:, None], rcond, signature="ddd->ddid")[0]
        if math.isfinite(sum(x.ravel().tolist())):
            return x[:, 0]
    return np.linalg.lstsq(A, b, rcond=rcond)[0]


@functools.lru_cache(maxsize=8)
def _weights(rot_weight: float) -> tuple[np.ndarray, np.ndarray]:
    """The rows' weights of :func:`channels_for`, as a vector and as a column (read-only:
    shared between calls)."""
    W = np.array([1.0, 1.0, 1.0, rot_weight, rot_weight, rot_weight])
    W.flags.writeable = False
    Wc = W[:, None]
    return W, Wc


def saturate(v: np.ndarray, vmax: float) -> np.ndarray:
    """``v`` scaled down to norm ``vmax`` if longer."""
    n = vnorm(v)
    return v if n <= vmax or n == 0 else v * (vmax / n)
