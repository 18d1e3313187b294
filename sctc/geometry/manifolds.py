"""Residual rows for geometric sets: ``lo <= expr <= hi`` keeps a point on or inside the set.

``q`` is always the subject point expressed in the manifold's reference frame [m].
"""

from __future__ import annotations

from typing import NamedTuple

import casadi as ca

from sctc.geometry.pose import AXES, smooth_norm

INF = float("inf")


class Row(NamedTuple):
    """One scalar constraint row ``lo <= expr <= hi``; ``label`` names it in reports."""

    expr: ca.SX
    lo: float
    hi: float
    label: str


def _unit(axis: str) -> ca.DM:
    try:
        i, sign = AXES[axis]
    except KeyError:
        raise ValueError(f"unknown axis {axis!r}: use one of {sorted(AXES)}") from None
    e = ca.DM.zeros(3)
    e[i] = sign
    return e


def cone_rows(q: ca.SX, axis: str, half_angle: float) -> list[Row]:
    """Inside the cone with apex at the origin, opening along ``axis``, ``half_angle`` [rad].

    ``|q_perp| - tan(half_angle) * (q . a) <= 0`` [m]: a convex second-order-cone row.
    """
    if not 0.0 < half_angle < 1.5707963267948966:
        raise ValueError(f"cone half_angle must be in (0, pi/2) rad, got {half_angle}")
    a = _unit(axis)
    h = ca.dot(q, a)
    perp = q - h * a
    return [Row(smooth_norm(perp) - ca.tan(half_angle) * h, -INF, 0.0, "cone")]


def cylinder_rows(
    q: ca.SX,
    axis: str,
    radius: float,
    radius_tolerance: float = 0.0,
    min_height: float = -INF,
    max_height: float = INF,
) -> list[Row]:
    """On the cylinder of ``radius`` [m] (band ``radius_tolerance``) around ``axis``."""
    a = _unit(axis)
    h = ca.dot(q, a)
    r = smooth_norm(q - h * a)
    rows = [Row(r, radius - radius_tolerance, radius + radius_tolerance, "radius")]
    if min_height > -INF or max_height < INF:
        rows.append(Row(h, min_height, max_height, "height"))
    return rows


def plane_rows(q: ca.SX, axis: str, offset: float = 0.0, side: str = "above") -> list[Row]:
    """Signed height ``q . n - offset`` [m]: ``above`` >= 0, ``below`` <= 0, ``on`` == 0."""
    lo, hi = {"above": (0.0, INF), "below": (-INF, 0.0), "on": (0.0, 0.0)}[_side(side, "plane")]
    return [Row(ca.dot(q, _unit(axis)) - offset, lo, hi, "plane")]


def sphere_rows(q: ca.SX, radius: float, side: str = "inside") -> list[Row]:
    """``|q|`` [m] against ``radius``: ``inside``, ``outside`` or ``on``."""
    lo, hi = {"inside": (-INF, radius), "outside": (radius, INF), "on": (radius, radius)}[
        _side(side, "sphere")
    ]
    return [Row(smooth_norm(q), lo, hi, "sphere")]


def box_rows(q: ca.SX, lo: tuple[float, ...], hi: tuple[float, ...]) -> list[Row]:
    """Axis-aligned box ``lo <= q <= hi`` [m] in the reference frame."""
    return [Row(q[i], float(lo[i]), float(hi[i]), "xyz"[i]) for i in range(3)]


def _side(side: str, kind: str) -> str:
    allowed = {"plane": ("above", "below", "on"), "sphere": ("inside", "outside", "on")}[kind]
    if side not in allowed:
        raise ValueError(f"{kind} side must be one of {allowed}, got {side!r}")
    return side
