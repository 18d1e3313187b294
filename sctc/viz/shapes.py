"""The geometric constraints of a phase (``CompiledPhase.shapes``) as line strips a viewer
draws: the rerun recording and the tablet's 3D view."""

from __future__ import annotations

import math

import numpy as np

_AXES = {"x": 0, "y": 1, "z": 2}


def _num(v, big: float) -> float:
    if isinstance(v, str):
        v = float(v)
    return max(-big, min(big, float(v)))


def _axis(params: dict) -> tuple[int, float]:
    a = str(params.get("axis", "z"))
    return _AXES[a[-1]], (-1.0 if a.startswith("-") else 1.0)


def shape_lines(shape: dict, H: np.ndarray, n: int = 32) -> list[np.ndarray]:
    """Line strips [m] (world) that draw ``shape`` (``CompiledPhase.shapes``) whose
    reference frame is at ``H`` (4x4): a cone's rim and sides (30 cm long), a cylinder's
    end circles and sides (unbounded ends clipped to 40 cm), a plane's 60 cm square, a
    sphere's three great circles, a box's edges."""
    kind, p = shape["kind"], shape["params"]
    R, o = H[:3, :3], H[:3, 3]
    t = np.linspace(0.0, 2 * math.pi, n + 1)
    if kind in ("cone", "cylinder"):
        i, sign = _axis(p)
        ax = sign * R[:, i]
        u, v = R[:, (i + 1) % 3], R[:, (i + 2) % 3]
        if kind == "cone":
            L = 0.3
            r = L * math.tan(float(p.get("half_angle", 0.3)))
            rim = o + L * ax + r * (np.outer(np.cos(t), u) + np.outer(np.sin(t), v))
            sides = [np.stack([o, rim[k]]) for k in range(0, n, n // 8)]
            return [rim, *sides]
        rad = float(p.get("radius", 0.1))
        lo, hi = _num(p.get("min_height", "-inf"), 0.4), _num(p.get("max_height", "inf"), 0.4)
        ring = rad * (np.outer(np.cos(t), u) + np.outer(np.sin(t), v))
        a, b = o + lo * ax + ring, o + hi * ax + ring
        return [a, b, *[np.stack([a[k], b[k]]) for k in range(0, n, n // 8)]]
    if kind == "plane":
        i, sign = _axis(p)
        c = o + sign * R[:, i] * float(p.get("offset", 0.0))
        u, v = R[:, (i + 1) % 3] * 0.3, R[:, (i + 2) % 3] * 0.3
        return [np.stack([c + u + v, c - u + v, c - u - v, c + u - v, c + u + v])]
    if kind == "sphere":
        r = float(p.get("radius", 0.1))
        return [
            o + r * (np.outer(np.cos(t), R[:, a]) + np.outer(np.sin(t), R[:, b]))
            for a, b in ((0, 1), (1, 2), (2, 0))
        ]
    if kind == "box":
        b_lo = np.array([_num(x, 2.0) for x in p.get("lo", (-0.1,) * 3)])
        b_hi = np.array([_num(x, 2.0) for x in p.get("hi", (0.1,) * 3)])
        corners = [
            np.array([x, y, z])
            for x in (b_lo[0], b_hi[0])
            for y in (b_lo[1], b_hi[1])
            for z in (b_lo[2], b_hi[2])
        ]
        w = [o + R @ q for q in corners]
        edges = [
            (0, 1),
            (0, 2),
            (0, 4),
            (1, 3),
            (1, 5),
            (2, 3),
            (2, 6),
            (3, 7),
            (4, 5),
            (4, 6),
            (5, 7),
            (6, 7),
        ]
        return [np.stack([w[a], w[b]]) for a, b in edges]
    return []
