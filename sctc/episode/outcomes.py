"""Outcomes declared in a task file, measured on the simulation's ground truth.

A task succeeds when all of its outcomes hold at once (an ``ever`` outcome once it has held):

* ``skill: success``: the skill reached a ``success`` phase;
* ``liquid: {from: ROLE, into: ROLE, at_least: F}``: at least the fraction F of the liquid of
  ``from`` lies in ``into``, and less than 1 - F is anywhere else (the containers' inner
  radius and height are their classes' ``inner_radius`` and ``height``);
* ``joint: {role: ROLE, joint: NAME, at_least: Q[, ever: true]}``: the MJCF joint
  ``<instance>_<NAME>`` of the role's object is open by at least Q (``20 cm``, ``1 rad``);
* ``offset: {of: FRAME, from: FRAME, along: x|y|z, at_least: D}``: the origin of ``of`` is D
  past ``from`` along that axis of ``from`` (``wheelchair.origin`` past ``doorway.origin``);
  frames are ``role.frame`` or ``wheelchair.origin``.

Each outcome also reports a progress in [0, 1], for the live display.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from sctc.episode.liquid import Container, LiquidGauge

if TYPE_CHECKING:
    from sctc.sim import Simulation

AXES = {"x": 0, "y": 1, "z": 2}


@dataclass
class SkillSuccess:
    """The skill reached a ``success`` phase (the episode calls :meth:`on_terminal`)."""

    reached: bool = False
    ever: bool = True

    def bind(self, sim: Simulation) -> None:
        self.reached = False

    def on_terminal(self, kind: str) -> None:
        self.reached = self.reached or kind == "success"

    def value(self, sim: Simulation) -> float:
        return 1.0 if self.reached else 0.0

    def progress(self, sim: Simulation) -> float:
        return self.value(sim)

    def holds(self, sim: Simulation) -> bool:
        return self.reached


@dataclass
class LiquidIn:
    """A fraction of the source's liquid in the target, and little of it anywhere else."""

    source: Container
    target: Container
    fraction: float = 0.8
    ever: bool = False
    gauge: LiquidGauge | None = field(default=None, repr=False)

    def bind(self, sim: Simulation) -> None:
        self.gauge = LiquidGauge(sim.model, self.source, self.target, sim.data)

    def measure(self, sim: Simulation) -> dict[str, float]:
        assert self.gauge is not None, "call bind(sim) first"
        return self.gauge.measure(sim.data)

    def value(self, sim: Simulation) -> float:
        return self.measure(sim)["in_target"]

    def progress(self, sim: Simulation) -> float:
        return min(1.0, self.value(sim) / self.fraction)

    def holds(self, sim: Simulation) -> bool:
        m = self.measure(sim)
        # poured, and nothing left in flight (all of it in the target or still in the source)
        return m["in_target"] >= self.fraction and m["spilled"] < 1.0 - self.fraction


@dataclass
class JointOpen:
    """The joint ``joint`` (MJCF name) is at least ``at_least`` [m or rad]."""

    joint: str
    at_least: float
    ever: bool = False
    _adr: int = -1
    _id: int = -1  # the joint's id (MuJoCo's named accessor costs ~5 us a call)

    def bind(self, sim: Simulation) -> None:
        try:
            j = sim.model.joint(self.joint)
            self._adr, self._id = int(j.qposadr[0]), int(j.id)
        except KeyError:
            raise ValueError(f"the scene has no joint `{self.joint}`") from None

    def value(self, sim: Simulation) -> float:
        return float(sim.data.qpos[self._adr])

    def progress(self, sim: Simulation) -> float:
        return float(np.clip(self.value(sim) / self.at_least, 0.0, 1.0))

    def holds(self, sim: Simulation) -> bool:
        return self.value(sim) >= self.at_least


@dataclass
class OffsetPast:
    """Site ``of``'s origin is ``at_least`` [m] past site ``ref`` along ``ref``'s axis."""

    of: str
    ref: str
    axis: str
    at_least: float
    ever: bool = False
    scale: float = 1.5  # [m] progress: 0 this far short of the goal, 1 at it

    def bind(self, sim: Simulation) -> None:
        frames = sim.frames()
        for site in (self.of, self.ref):
            if site not in frames:
                raise ValueError(f"the scene has no frame `{site}`")
        self._sites = (sim.model.site(self.ref).id, sim.model.site(self.of).id)

    def value(self, sim: Simulation) -> float:
        sites = getattr(self, "_sites", None)
        if sites is None:
            return self._offset(sim.frame(self.ref), sim.frame(self.of))
        # _offset's products, straight from MuJoCo's arrays (no 4x4 poses built)
        d, (r, o) = sim.data, sites
        return float((d.site_xpos[o] - d.site_xpos[r]) @ d.site_xmat[r][AXES[self.axis] :: 3])

    def value_in(self, f: dict[str, np.ndarray]) -> float:
        """The offset [m] in the frames ``f`` (``Simulation.frames()``)."""
        return self._offset(f[self.ref], f[self.of])

    def _offset(self, H: np.ndarray, of: np.ndarray) -> float:
        return float((of[:3, 3] - H[:3, 3]) @ H[:3, AXES[self.axis]])

    def progress(self, sim: Simulation) -> float:
        return float(np.clip(1.0 + (self.value(sim) - self.at_least) / self.scale, 0.0, 1.0))

    def holds(self, sim: Simulation) -> bool:
        return self.value(sim) >= self.at_least


@dataclass
class Reached:
    """Site ``of``'s origin is within ``within`` [m] of site ``to``'s, with ``of``'s z axis
    at most ``tilt_at_most`` [rad] from the vertical (None: any tilt): a cup's opening at the
    user's mouth, held upright enough not to spill."""

    of: str
    to: str
    within: float
    tilt_at_most: float | None = None
    ever: bool = False
    scale: float = 0.5  # [m] progress: 0 this far beyond ``within``, 1 within it

    def bind(self, sim: Simulation) -> None:
        frames = sim.frames()
        for site in (self.of, self.to):
            if site not in frames:
                raise ValueError(f"the scene has no frame `{site}`")

    def value(self, sim: Simulation) -> float:
        """The distance [m]."""
        return float(np.linalg.norm(sim.frame(self.of)[:3, 3] - sim.frame(self.to)[:3, 3]))

    def tilt(self, sim: Simulation) -> float:
        """The angle [rad] of ``of``'s z axis from the world's vertical."""
        z = sim.frame(self.of)[:3, 2]
        return float(math.acos(max(-1.0, min(1.0, float(z[2])))))

    def progress(self, sim: Simulation) -> float:
        return float(np.clip(1.0 - (self.value(sim) - self.within) / self.scale, 0.0, 1.0))

    def holds(self, sim: Simulation) -> bool:
        if self.value(sim) > self.within:
            return False
        return self.tilt_at_most is None or self.tilt(sim) <= self.tilt_at_most


Outcome = SkillSuccess | LiquidIn | JointOpen | OffsetPast | Reached


@dataclass
class Outcomes:
    """All outcomes hold (an ``ever`` one once it held): the task's success criterion."""

    items: tuple[Outcome, ...]
    _held: list[bool] = field(default_factory=list)

    def bind(self, sim: Simulation) -> None:
        for o in self.items:
            o.bind(sim)
        self._held = [False] * len(self.items)

    def on_terminal(self, kind: str) -> None:
        for o in self.items:
            if isinstance(o, SkillSuccess):
                o.on_terminal(kind)

    def _update(self, sim: Simulation) -> list[bool]:
        now = [o.holds(sim) for o in self.items]
        self._held = [h or (n and o.ever) for h, n, o in zip(self._held, now, self.items)]
        return [n or h for n, h in zip(now, self._held)]

    def progress(self, sim: Simulation) -> float:
        ok = self._update(sim)
        if not self.items:
            return 0.0
        return float(np.mean([1.0 if k else o.progress(sim) for k, o in zip(ok, self.items)]))

    def done(self, sim: Simulation) -> bool:
        return bool(self.items) and all(self._update(sim))

    @property
    def liquid(self) -> LiquidIn | None:
        return next((o for o in self.items if isinstance(o, LiquidIn)), None)

    def measure(self, sim: Simulation) -> dict[str, float]:
        """The liquid's fractions (the first liquid outcome), for the episode's metrics."""
        lq = self.liquid
        if lq is None:
            return {"in_target": math.nan, "in_source": math.nan, "spilled": math.nan}
        return lq.measure(sim)

    def values(self, sim: Simulation) -> list[float]:
        return [o.value(sim) for o in self.items]


def seen_outcomes(
    crit, sim: Simulation, liquid: dict | None = None, frames: dict[str, np.ndarray] | None = None
) -> tuple[dict, ...]:
    """The declared outcomes as a person in the scene sees them (for the simulated user):
    how far each is, its goal, whether it has held, and which way it is reached.
    ``frames``: the scene's frames now (``sim.frames()``, read if not given)."""
    items = getattr(crit, "items", None)
    if not items:
        return ()
    held = getattr(crit, "_held", [False] * len(items))
    out = []
    for o, h in zip(items, held):
        if isinstance(o, JointOpen):
            m, d = sim.model, sim.data
            j = o._id if o._id >= 0 else m.joint(o.joint).id
            kind = "hinge" if m.jnt_type[j] == 3 else "slide"
            out.append(
                {
                    "kind": "joint",
                    "value": o.value(sim),
                    "goal": o.at_least,
                    "done": h,
                    "type": kind,
                    "axis": d.xaxis[j].tolist(),
                    "anchor": d.xanchor[j].tolist(),
                    "direction": d.xaxis[j].tolist(),
                }
            )
        elif isinstance(o, OffsetPast):
            f = frames if frames is not None else sim.frames()
            out.append(
                {
                    "kind": "offset",
                    "value": o.value_in(f),
                    "goal": o.at_least,
                    "done": h,
                    "direction": f[o.ref][:3, AXES[o.axis]].tolist(),
                }
            )
        elif isinstance(o, LiquidIn):
            v = (liquid or {}).get("in_target")
            sp = (liquid or {}).get("spilled")
            out.append(
                {
                    "kind": "liquid",
                    "value": float(v) if v is not None else 0.0,
                    "goal": o.fraction,
                    "done": h,
                    "source": o.source.instance,
                    "target": o.target.instance,
                    "spilled": float(sp) if sp is not None else 0.0,
                }
            )
    return tuple(out)
