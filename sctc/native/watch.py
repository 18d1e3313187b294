"""The episode's watch compiled (``watch.cpp``): the keep-out volumes' bounding test, the
joints' release bands and the TCP's distance to the head, in one call on MuJoCo's arrays.

Only the tests are compiled; what they find (a geom that may be inside a volume, a joint
near a stop) goes on in Python, on the same code as without them: ``mj_geomDistance`` for
the depth, :class:`~sctc.sim.limits.JointLimitWatch` for the events.
"""

from __future__ import annotations

from typing import NamedTuple

import mujoco
import numpy as np

from sctc.native.build import NativeUnavailable, load_watch
from sctc.sim.limits import JointLimitWatch
from sctc.sim.simulation import Simulation
from sctc.sim.user import KeepOut


class Seen(NamedTuple):
    """One call's findings: the keep-out pairs (volume, geom) that may intersect, the
    joints' codes (:meth:`JointLimitWatch.codes`), the TCP's distance to the head's surface
    [m] (None without a seated user)."""

    pairs: list[tuple[int, int]]
    codes: tuple[int, ...]
    head_distance: float | None


def _ptr(a: np.ndarray) -> int:
    return int(a.ctypes.data)


class NativeWatch:
    """:class:`KeepOut`'s and :class:`JointLimitWatch`'s tests on ``data``'s arrays (which
    must outlive it)."""

    def __init__(
        self, data: mujoco.MjData, keep_out: KeepOut | None, limits: JointLimitWatch, tcp: int
    ) -> None:
        self._dll = load_watch()
        i32 = np.int32
        if keep_out is not None:
            geoms, rb, vols, half, radius, head_r = keep_out.bounds()
        else:
            geoms, rb, vols = np.zeros(0, i32), np.zeros(0), np.zeros(0, i32)
            half, radius, head_r = np.zeros(0), np.zeros(0), 0.0
        adr, *bands = limits.bands()
        g, v, a = (np.ascontiguousarray(x, dtype=i32) for x in (geoms, vols, adr))
        r, h, rad = (np.ascontiguousarray(x, dtype=float) for x in (rb, half, radius))
        bands = [np.ascontiguousarray(x, dtype=float) for x in bands]
        self._data = data  # the arrays' owner, alive as long as the pointers are used
        arrays = (data.qpos, data.geom_xpos, data.geom_xmat, data.site_xpos)
        self._h = self._dll.sctc_watch_new(
            *(_ptr(x) for x in arrays),
            len(g),
            _ptr(g),
            _ptr(r),
            len(v),
            _ptr(v),
            _ptr(h),
            _ptr(rad),
            int(tcp),
            0,  # the head is the first volume (sctc.sim.user.VOLUMES)
            float(head_r),
            len(a),
            _ptr(a),
            *(_ptr(x) for x in bands),
        )
        if not self._h:
            raise NativeUnavailable("the compiled watch could not be built")
        self._user = keep_out is not None
        self._pairs = np.zeros(max(1, 2 * len(g) * len(v)), dtype=i32)
        self._codes = np.zeros(max(1, len(a)), dtype=i32)
        self._nj = len(a)
        self._out = np.zeros(1)
        self._run = self._dll.sctc_watch_run
        self._args = (self._h, _ptr(self._pairs), _ptr(self._codes), _ptr(self._out))

    def run(self) -> Seen:
        """The tests on the arrays as they are now (after the last ``mj_step``)."""
        n = self._run(*self._args)
        pairs = []
        if n:
            p = self._pairs[: 2 * n].tolist()
            pairs = list(zip(p[0::2], p[1::2]))
        codes = tuple(self._codes[: self._nj].tolist())
        return Seen(pairs, codes, float(self._out[0]) if self._user else None)

    def __del__(self) -> None:
        h = getattr(self, "_h", None)
        if h:
            self._dll.sctc_watch_free(h)
            self._h = None


class LiquidCounter:
    """The liquid's spheres counted in a source and a target container (``watch.cpp``):
    ``run() -> (in the source, in the target and not the source)``."""

    def __init__(
        self,
        data: mujoco.MjData,
        geoms: np.ndarray,
        source: tuple[int, float, float],
        target: tuple[int, float, float],
    ) -> None:
        """``source``, ``target``: (body id, inner radius [m], wall height [m])."""
        dll = load_watch()
        self._data = data  # the arrays' owner, alive as long as the pointers are used
        self._geoms = np.ascontiguousarray(geoms, dtype=np.int32)
        self._out = np.zeros(2, dtype=np.int32)
        arrays = (data.geom_xpos, data.xmat, data.xpos)
        self._run = dll.sctc_liquid_count
        self._args = (
            *(_ptr(x) for x in arrays),
            _ptr(self._geoms),
            len(self._geoms),
            int(source[0]),
            float(source[1]),
            float(source[2]),
            int(target[0]),
            float(target[1]),
            float(target[2]),
            _ptr(self._out),
        )

    def run(self) -> tuple[int, int]:
        self._run(*self._args)
        return int(self._out[0]), int(self._out[1])


def liquid_counter(data, geoms, source, target) -> LiquidCounter | None:
    """A :class:`LiquidCounter`, or None where it cannot be built (numpy counts)."""
    try:
        return LiquidCounter(data, geoms, source, target)
    except NativeUnavailable:
        return None


def native_watch(
    sim: Simulation, keep_out: KeepOut | None, limits: JointLimitWatch
) -> NativeWatch | None:
    """A :class:`NativeWatch` on ``sim``'s data and TCP, or None where it cannot be built
    (the numpy tests run)."""
    try:
        return NativeWatch(sim.data, keep_out, limits, sim.index.tcp_site)
    except NativeUnavailable:
        return None
