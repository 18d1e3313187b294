"""The paper's three tasks: which skill, scene and world, how an episode starts and when it
has succeeded (measured in the simulation, not taken from the skill's own phases)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

import numpy as np

from sctc import ir
from sctc.episode.liquid import Container, LiquidGauge

if TYPE_CHECKING:
    from sctc.codegen.compile import CompiledSkill
    from sctc.sim import Simulation


class Criterion(Protocol):
    """Success measured in simulation. ``progress`` in [0, 1]; ``done`` when achieved."""

    def bind(self, sim: Simulation) -> None: ...

    def progress(self, sim: Simulation) -> float: ...

    def done(self, sim: Simulation) -> bool: ...


@dataclass
class LiquidPoured:
    """At least ``fraction`` of the liquid of ``source`` lies in ``target``."""

    source: Container
    target: Container
    fraction: float = 0.8
    gauge: LiquidGauge | None = field(default=None, repr=False)

    def bind(self, sim: Simulation) -> None:
        self.gauge = LiquidGauge(sim.model, self.source, self.target)

    def measure(self, sim: Simulation) -> dict[str, float]:
        assert self.gauge is not None, "call bind(sim) first"
        return self.gauge.measure(sim.data)

    def progress(self, sim: Simulation) -> float:
        return min(1.0, self.measure(sim)["in_target"] / self.fraction)

    def done(self, sim: Simulation) -> bool:
        m = self.measure(sim)
        # poured, and nothing left in flight (all of it in the mug or still in the thermos)
        return m["in_target"] >= self.fraction and m["spilled"] < 1.0 - self.fraction


@dataclass
class DrawerOpened:
    """The slide joint ``joint`` has opened by at least ``distance`` [m]."""

    joint: str = "drawer_slide"
    distance: float = 0.20
    _adr: int = -1

    def bind(self, sim: Simulation) -> None:
        self._adr = int(sim.model.joint(self.joint).qposadr[0])

    def opening(self, sim: Simulation) -> float:
        return float(sim.data.qpos[self._adr])

    def progress(self, sim: Simulation) -> float:
        return float(np.clip(self.opening(sim) / self.distance, 0.0, 1.0))

    def done(self, sim: Simulation) -> bool:
        return self.opening(sim) >= self.distance


@dataclass
class DoorPassed:
    """The door was opened at least ``min_angle`` [rad] and the wheelchair's rear end is
    ``clearance`` [m] past the doorway's plane (site ``doorway.origin``, x = passage)."""

    joint: str = "door_hinge"
    frame: str = "doorway.origin"
    min_angle: float = 1.0
    chair_half_length: float = 0.55  # [m]
    clearance: float = 0.10  # [m] past the wall (half its thickness included)
    _adr: int = -1
    _opened: bool = False

    def bind(self, sim: Simulation) -> None:
        self._adr = int(sim.model.joint(self.joint).qposadr[0])
        self._opened = False

    def passage(self, sim: Simulation) -> float:
        """Signed distance [m] of the chair's rear past the doorway plane."""
        H = sim.frames()[self.frame]
        c = sim.state().H_chair[:3, 3]
        return float((c - H[:3, 3]) @ H[:3, 0]) - self.chair_half_length

    def progress(self, sim: Simulation) -> float:
        angle = float(sim.data.qpos[self._adr])
        self._opened |= angle >= self.min_angle
        door = min(1.0, angle / self.min_angle) if not self._opened else 1.0
        through = np.clip(1.0 + self.passage(sim) / 1.5, 0.0, 1.0)
        return float(0.5 * door + 0.5 * through)

    def done(self, sim: Simulation) -> bool:
        self.progress(sim)
        return self._opened and self.passage(sim) >= self.clearance


@dataclass
class SkillSucceeded:
    """The skill reached a ``success`` phase (the episode reports it through
    :meth:`on_terminal`). A task with no outcome checked in simulation uses this alone."""

    reached: bool = False

    def bind(self, sim: Simulation) -> None:
        self.reached = False

    def on_terminal(self, kind: str) -> None:
        self.reached = self.reached or kind == "success"

    def progress(self, sim: Simulation) -> float:
        return 1.0 if self.reached else 0.0

    def done(self, sim: Simulation) -> bool:
        return self.reached


@dataclass(frozen=True)
class TaskSpec:
    """One task of the study.

    ``skill``: a skill file (``.sct``/``.yaml``, relative to ``skills/`` or absolute), a
    ``.sctc`` artifact, or a ``CompiledSkill``. ``binding``: role -> scene instance.
    ``tracked``: role -> the frame perception sees (the origin is recovered through the
    object database). ``start``: ``"home"``, ``"in_hand"`` (the instance of the first held
    role is grasped by the hand, through contact, before the episode starts) or ``"before"``
    (the hand turned towards the first role's grasp frame, ``start_back`` [m] behind it).
    ``arm_q``: start posture [rad] (``None``: EDAN's home). ``safety_force`` [N]: the
    manual baseline's threshold (shared control uses the skill's).
    """

    name: str
    skill: str | Path | CompiledSkill
    scene: str
    world: str
    binding: tuple[tuple[str, str], ...]
    criterion: Criterion = field(compare=False)
    timeout_s: float = 120.0
    start: str = "home"
    in_hand: tuple[str, ...] = ()  # roles held from the start
    tracked: tuple[tuple[str, str], ...] = ()
    arm_q: tuple[float, ...] | None = None
    start_back: float = 0.15  # [m]
    safety_force: float = 40.0
    liquid: bool = False

    @property
    def roles(self) -> dict[str, str]:
        return dict(self.binding)


TUCKED = (-0.61, -0.18, 0.87, -2.06, 0.67, -0.41, -0.49)  # tcp ahead, within the chair's width


def default_tasks() -> dict[str, TaskSpec]:
    """A fresh registry (criteria hold per-episode state, so each run gets its own)."""
    return {
        "pour_water": TaskSpec(
            name="pour_water",
            skill="pour_water.sct",
            scene="kitchen",
            world="kitchen",
            binding=(("grasped", "thermos"), ("target", "mug")),
            criterion=LiquidPoured(Container("thermos", 0.034, 0.25), Container("mug", 0.035, 0.1)),
            timeout_s=90.0,
            start="in_hand",
            in_hand=("grasped",),
            safety_force=25.0,
            liquid=True,
        ),
        "open_drawer": TaskSpec(
            name="open_drawer",
            skill="open_drawer.sct",
            scene="drawer",
            world="drawer",
            binding=(("drawer", "drawer"),),
            criterion=DrawerOpened(),
            timeout_s=90.0,
            start="before",
            tracked=(("drawer", "handle"),),
            safety_force=60.0,
        ),
        "open_door": TaskSpec(
            name="open_door",
            skill="open_door.sct",
            scene="door",
            world="door",
            binding=(("door", "door"), ("doorway", "doorway")),
            criterion=DoorPassed(),
            timeout_s=150.0,
            start="before",
            start_back=0.2,
            # what a camera sees: the handle and the frame's hinge at the arm's height (a 5 deg
            # error about a floor-level site would move the perceived handle by 10 cm)
            tracked=(("door", "handle"), ("doorway", "hinge")),
            safety_force=60.0,
        ),
    }


TASKS: dict[str, TaskSpec] = default_tasks()


def task_for_world(
    skill: ir.Skill,
    path: str | Path,
    world_path: str,
    scene: str,
    binding: tuple[tuple[str, str], ...],
    timeout_s: float = 120.0,
) -> TaskSpec:
    """A task for any skill in any world: its roles bound (``sctc.objects.binding``), its
    success the skill's own ``success`` phase. An ``in hand`` role starts held: the hand
    grasps that instance through contact before the episode starts."""
    held = tuple(p.name for p in skill.parameters if p.in_hand)
    return TaskSpec(
        name=skill.name,
        skill=Path(path).resolve(),
        scene=scene,
        world=world_path,
        binding=binding,
        criterion=SkillSucceeded(),
        timeout_s=timeout_s,
        start="in_hand" if held else "home",
        in_hand=held[:1],
    )
