"""Where the liquid is: the kitchen's spheres counted inside the thermos, the mug, or neither."""

from __future__ import annotations

from typing import NamedTuple

import mujoco
import numpy as np

from sctc.native.watch import liquid_counter
from sctc.sim.liquid import liquid_geoms


class Container(NamedTuple):
    instance: str
    radius: float  # [m] inner radius
    height: float  # [m] wall height (a sphere counts up to 2 cm above the rim)


def inside(xpos: np.ndarray, H: np.ndarray, c: Container) -> np.ndarray:
    """Which of the points ``xpos`` (n x 3, world) are inside container ``c`` at pose ``H``."""
    return _inside(xpos, H[:3, :3], H[:3, 3], c)


def _inside(xpos: np.ndarray, R: np.ndarray, p: np.ndarray, c: Container) -> np.ndarray:
    local = (xpos - p) @ R
    return (
        (np.hypot(local[:, 0], local[:, 1]) < c.radius)
        & (local[:, 2] > -0.005)
        & (local[:, 2] < c.height + 0.02)
    )


class LiquidGauge:
    """Fractions of the liquid in the source, in the target and spilled (neither)."""

    def __init__(
        self,
        model: mujoco.MjModel,
        source: Container,
        target: Container,
        data: mujoco.MjData | None = None,
    ) -> None:
        """``data``: the episode's, whose spheres the compiled counter reads (else numpy
        counts whichever data :meth:`measure` is given)."""
        self.geoms = liquid_geoms(model, source.instance)
        if len(self.geoms) == 0:
            raise ValueError(f"the scene has no liquid in {source.instance!r} (bodies *_liquid*)")
        self.source, self.target = source, target
        self._s = model.body(source.instance).id
        self._t = model.body(target.instance).id
        self._data, self._count = data, None
        if data is not None:
            s, t = (self._s, source.radius, source.height), (self._t, target.radius, target.height)
            self._count = liquid_counter(data, self.geoms, s, t)

    def measure(self, data: mujoco.MjData) -> dict[str, float]:
        n = float(len(self.geoms))
        if self._count is not None and data is self._data:
            n_s, n_t = self._count.run()
            return {"in_target": n_t / n, "in_source": n_s / n, "spilled": (n - n_s - n_t) / n}
        x = data.geom_xpos[self.geoms]
        xmat, xpos = data.xmat, data.xpos
        s = _inside(x, xmat[self._s].reshape(3, 3), xpos[self._s], self.source)
        t = _inside(x, xmat[self._t].reshape(3, 3), xpos[self._t], self.target) & ~s
        return {
            "in_target": float(t.sum()) / n,
            "in_source": float(s.sum()) / n,
            "spilled": float((~s & ~t).sum()) / n,
        }
