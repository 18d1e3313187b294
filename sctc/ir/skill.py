"""Controller parameters, phases, and the lowered skill itself."""

from __future__ import annotations

from dataclasses import dataclass, field

from sctc.ir.constraints import AutoDrive, AutoMotion, Constraint, Mapping
from sctc.ir.frames import INF, FrameExpr, Span
from sctc.ir.guards import Transition

# --------------------------------------------------------------------------- controller


@dataclass(frozen=True)
class HandCommand:
    """Hand joint impedance: a named configuration or explicit joint targets [rad]."""

    configuration: str = "open"  # "open", "power", "pinch", "hold", or "custom"
    joints: tuple[tuple[str, float], ...] = ()
    stiffness: float = 0.5  # [N*m/rad], every joint unless overridden
    joint_stiffness: tuple[tuple[str, float], ...] = ()
    grasp: str | None = None  # role this hand command grasps, if any


@dataclass(frozen=True)
class WholeBodyBounds:
    """Box [m] in the wheelchair frame that the end-effector may use before the base follows.

    ``hold_heading`` keeps the wheelchair's yaw fixed while it follows (door passage).
    """

    lo: tuple[float, float, float] = (-INF, -INF, -INF)
    hi: tuple[float, float, float] = (INF, INF, INF)
    hold_heading: bool = False
    enabled: bool = False


@dataclass(frozen=True)
class ControllerParams:
    """Per-phase controller settings (the paper's Sec. III-D)."""

    translational_stiffness: tuple[float, float, float] = (800.0, 800.0, 800.0)  # [N/m]
    rotational_stiffness: tuple[float, float, float] = (40.0, 40.0, 40.0)  # [N*m/rad]
    damping_ratio: float = 0.7
    nullspace_stiffness: float = 5.0  # [N*m/rad]
    elbow: tuple[float, ...] | None = None  # joint-space attractor [rad], None: robot default
    hand: HandCommand = HandCommand()
    safety_force: float = 30.0  # [N] external force that trips the safety mechanism
    whole_body: WholeBodyBounds = WholeBodyBounds()


# --------------------------------------------------------------------------- skill


@dataclass(frozen=True)
class Phase:
    name: str
    mappings: tuple[Mapping, ...] = ()
    constraints: tuple[Constraint, ...] = ()
    transitions: tuple[Transition, ...] = ()
    controller: ControllerParams = ControllerParams()
    auto: tuple[AutoMotion, ...] = ()
    initial: bool = False
    terminal: str | None = None  # None, "success" or "abort"
    blocks: tuple[str, ...] = ()  # names of the blocks this phase uses, for reports
    extends: str | None = None
    span: Span | None = None
    drive: AutoDrive | None = None


@dataclass(frozen=True)
class Parameter:
    """A skill parameter: a role bound to a world object of class ``cls`` (or a subclass)."""

    name: str
    cls: str
    span: Span | None = None
    in_hand: bool = False  # the object is held by the hand: its frames move with the EE


@dataclass(frozen=True)
class Interface:
    channels: tuple[str, ...] = ("x1", "x2", "x3")
    trigger: bool = True
    linear_rate: float = 0.10  # [m/s] at full deflection
    angular_rate: float = 0.50  # [rad/s] at full deflection
    span: Span | None = None  # the `interface:` line, where one is written


@dataclass(frozen=True)
class Skill:
    name: str
    parameters: tuple[Parameter, ...]
    interface: Interface
    phases: tuple[Phase, ...]
    source_path: str = ""
    source_hash: str = ""
    frames: tuple[tuple[str, FrameExpr], ...] = field(default=())

    @property
    def initial(self) -> Phase:
        return next(p for p in self.phases if p.initial)

    def phase(self, name: str) -> Phase:
        for p in self.phases:
            if p.name == name:
                return p
        raise KeyError(name)

    @property
    def roles(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.parameters)
