"""The geometric lint's axes: input channels whose motion a phase's hard constraints
cancel (``dead-axis``) and translations they leave free that no channel drives
(``undriven-axis``), at a sampled world's nominal pose."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from sctc import ir
from sctc.diagnostics import Diagnostic, warning

if TYPE_CHECKING:
    from sctc.verify.geometric import Sample

HELD_RANGE = 0.25  # [m or rad] a two-sided hard range this narrow holds its direction


def _channel_span(p: ir.Phase, channel: str) -> ir.Span | None:
    """Where ``p`` maps ``channel`` (its first `map` of it), else the phase's header."""

    def mentions(x: object) -> bool:
        if isinstance(x, ir.Input):
            return x.channel == channel
        if isinstance(x, ir.NormalizedScalar):
            return channel in x.channels
        if isinstance(x, ir.Binary):
            return mentions(x.left) or mentions(x.right)
        return False

    for m in p.mappings:
        for i, term in enumerate(m.components):
            if term is not None and mentions(term):
                return m.span_of(i) or p.span
    return p.span


def dead_axes(p: ir.Phase, compiled, sample: Sample) -> list[Diagnostic]:
    """Channels whose displacement the hard equality rows cancel (at the nominal pose)."""
    if not p.mappings or p.auto:
        return []
    idx = compiled.phase_index(p.name)
    ph = compiled.phases[idx]
    L = compiled.layout
    H = sample.ee.ravel(order="F")
    P = sample.P.copy()
    P[L.scalar("dt")] = 1.0  # one full-deflection second: displacement = rate
    hmap = ph.functions["hmap"]
    base = np.array(hmap(H, P)).reshape(4, 4, order="F")
    rows = ph.functions["rows"](H, P)
    J = np.array(rows[1]) if len(rows) > 1 else np.zeros((0, 6))
    eq = [i for i, r in enumerate(ph.rows) if r.hard and abs(r.hi - r.lo) < 1e-12]
    Jeq = J[eq] if len(eq) and J.size else np.zeros((0, 6))
    if Jeq.shape[0]:
        _, sv, vt = np.linalg.svd(Jeq)
        rank = int((sv > 1e-9 * max(1.0, sv.max())).sum())
        null = vt[rank:].T  # the directions the hard equality rows leave free
    else:
        null = np.eye(6)
    out = []
    channels_dirs = []
    for ci, ch in enumerate(L.channels):
        Pc = P.copy()
        Pc[ci] = 1.0
        moved = np.array(hmap(H, Pc)).reshape(4, 4, order="F")
        v = _twist(base, moved)
        if np.linalg.norm(v) < 1e-9:
            continue  # not mapped in this phase
        channels_dirs.append(v)
        if Jeq.shape[0]:
            # the part of v the equality rows allow: project on their null space
            free = null @ (null.T @ v) if null.size else np.zeros(6)
            if np.linalg.norm(free) < 1e-6 * np.linalg.norm(v):
                out.append(
                    warning(
                        "dead-axis",
                        f"in phase `{p.name}`, channel {ch} moves the target only in "
                        "directions the hard constraints hold fixed: it does nothing",
                        _channel_span(p, ch),
                        "map it to a direction the constraints leave free",
                    )
                )
    # a two-sided hard range (a slab, a cylinder's tolerance band, its height bounds) holds
    # its direction as well as an equality does: the target cannot drift along it
    held = eq + [
        i
        for i, r in enumerate(ph.rows)
        if r.hard and 1e-12 <= r.hi - r.lo <= HELD_RANGE and max(abs(r.lo), abs(r.hi)) < 1e19
    ]
    rows = J[held] if held and J.size else np.zeros((0, 6))
    # a small sphere the target stays inside holds every translation (its one row, radial,
    # holds only the direction it points in at this pose)
    if any(r.hard and r.label.endswith("sphere") and r.hi <= HELD_RANGE for r in ph.rows):
        rows = np.vstack([rows, np.eye(6)[:3]])
    free = _null_space(rows if rows.shape[0] else None)
    out += _undriven_translations(p, sample, free, channels_dirs)
    return out


def _null_space(J: np.ndarray | None) -> np.ndarray:
    """An orthonormal basis (6 x k) of the displacements the rows of ``J`` leave free."""
    if J is None or not J.shape[0]:
        return np.eye(6)
    _, sv, vt = np.linalg.svd(J)
    rank = int((sv > 1e-9 * max(1.0, sv.max())).sum())
    return vt[rank:].T


def _undriven_translations(
    p: ir.Phase, sample: Sample, null: np.ndarray, channels: list[np.ndarray]
) -> list[Diagnostic]:
    """Translations along the wheelchair's axes that the hard constraints leave free and that
    no channel moves at all: the user cannot correct the target along them."""
    if not channels:
        return []
    W = sample.wheelchair[:3, :3]
    out = []
    for k, name in enumerate(("forward (x)", "sideways (y)", "up-down (z)")):
        a = np.concatenate([W[:, k], np.zeros(3)])
        if np.linalg.norm(a - null @ (null.T @ a)) > 1e-6:
            continue  # a hard constraint holds this translation
        if max(abs(float(a @ v)) for v in channels) > 1e-6:
            continue  # some channel moves the target along it
        out.append(
            warning(
                "undriven-axis",
                f"in phase `{p.name}`, the constraints leave the {name} "
                "translation free but no input channel moves the target along it",
                p.mappings[0].span or p.span,
                "map a channel to it (scaled down if it should move little), or constrain it",
            )
        )
    return out


def _twist(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """Small displacement from A to B: translation [m] and rotation vector [rad], world."""
    dR = B[:3, :3] @ A[:3, :3].T
    w = 0.5 * np.array([dR[2, 1] - dR[1, 2], dR[0, 2] - dR[2, 0], dR[1, 0] - dR[0, 1]])
    return np.concatenate([B[:3, 3] - A[:3, 3], w])
