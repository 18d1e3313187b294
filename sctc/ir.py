"""The lowered skill: frozen dataclasses, every name resolved, every number in SI units.

This is the contract between the front end (parse -> analyze -> lower) and the back end
(codegen -> runtime). Nothing here refers to source text except the optional ``span``
used to point diagnostics and reports back at the skill file.

Conventions
-----------
* A pose is a 4x4 homogeneous transform; a constant pose is stored as ``Pose(xyz, rpy)``.
* Euler pose ``[x, y, z, roll, pitch, yaw]`` (the paper's ``[x, y, z, alpha, beta, gamma]``):
  ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``.
* ``DOFS`` names the six components in that order; index with ``DOFS.index(name)``.
* Lengths [m], angles [rad], time [s], force [N], torque [N*m], stiffness [N/m] or
  [N*m/rad].
* User inputs are the interface channels ``x1..xN`` in [-1, 1] and ``trigger`` in {0, 1}.
  A mapping turns them into a displacement per control cycle of
  ``channel * scaling * rate * dt``, where ``rate`` is the interface's ``linear_rate`` [m/s]
  for x, y, z and ``angular_rate`` [rad/s] for roll, pitch, yaw.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Union

DOFS: tuple[str, ...] = ("x", "y", "z", "roll", "pitch", "yaw")
POSITION_DOFS: tuple[str, ...] = DOFS[:3]
ORIENTATION_DOFS: tuple[str, ...] = DOFS[3:]
INF = float("inf")


@dataclass(frozen=True)
class Span:
    """Where something came from: file, 1-based line and column."""

    path: str
    line: int
    column: int
    end_line: int = 0
    end_column: int = 0


@dataclass(frozen=True)
class Pose:
    """A constant transform: translation [m] and roll-pitch-yaw [rad]."""

    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)


IDENTITY = Pose()


# --------------------------------------------------------------------------- frames
# A frame expression is evaluated every cycle from the end-effector target pose H and the
# world (object poses by role, grasp transforms).


@dataclass(frozen=True)
class WorldFrame:
    """A frame fixed to a world object: ``H_world[role] @ offset``.

    ``role`` is a skill parameter name (``target``) or a well-known role
    (``wheelchair``, ``world``). ``offset`` comes from the object database.
    """

    role: str
    frame: str
    offset: Pose = IDENTITY


@dataclass(frozen=True)
class EEFrame:
    """A frame that moves with the end-effector target pose H.

    ``H @ T_grasp[via] @ offset`` when ``via`` names a grasped role (the transform from the
    end-effector to that object, measured at grasp time), else ``H @ offset``.
    """

    frame: str = "tcp"
    via: str | None = None
    offset: Pose = IDENTITY


@dataclass(frozen=True)
class FacingFrame:
    """Origin at ``body``; z along ``up``'s z axis; x the horizontal direction to ``toward``
    (from ``origin`` when given, else from ``body``: a direction from a fixed frame, such as
    the wheelchair, stays defined when the body passes straight over ``toward``).

    The paper's ``tip_goal``. The DoFs of a ``FacingFrame`` used as a *subject* are those of
    ``body`` expressed in this frame (the tilt of the bottle towards the target).
    """

    name: str
    body: FrameExpr
    toward: FrameExpr
    up: FrameExpr
    origin: FrameExpr | None = None  # direction from this frame's origin (None: from body)


@dataclass(frozen=True)
class OffsetFrame:
    """``base @ offset``: a named frame defined by a constant offset from another one."""

    name: str
    base: FrameExpr
    offset: Pose


FrameExpr = Union[WorldFrame, EEFrame, FacingFrame, OffsetFrame]


# --------------------------------------------------------------------------- scalar exprs


@dataclass(frozen=True)
class Const:
    value: float


@dataclass(frozen=True)
class Dof:
    """One Euler-pose component of ``subject`` expressed in ``ref`` (``ref^-1 @ subject``).

    When ``subject`` is a ``FacingFrame`` and ``ref`` is ``None``, the component is that of
    the facing frame's body in the facing frame. ``ref=None`` otherwise means the world.
    """

    subject: FrameExpr
    dof: str
    ref: FrameExpr | None = None


@dataclass(frozen=True)
class Distance:
    """Weighted Euclidean norm of selected components of ``a`` expressed in ``b``.

    ``dofs`` selects from ``DOFS``; position components in [m], orientation ones in [rad]
    (Euler components of the relative pose). ``weights`` has one entry per selected DoF.
    """

    a: FrameExpr
    b: FrameExpr
    dofs: tuple[str, ...] = POSITION_DOFS
    weights: tuple[float, ...] = (1.0, 1.0, 1.0)
    frame: FrameExpr | None = None  # components of (a - b) expressed in this frame; None: b


@dataclass(frozen=True)
class AxisAngle:
    """Angle [rad] between axis ``axis_a`` of frame ``a`` and axis ``axis_b`` of frame ``b``."""

    a: FrameExpr
    axis_a: str
    b: FrameExpr
    axis_b: str


@dataclass(frozen=True)
class TimeInPhase:
    """Seconds since the phase was entered [s]."""


@dataclass(frozen=True)
class Force:
    """Measured external force [N] along unit ``direction`` (in ``frame``; world if None).

    With ``direction=None`` the magnitude of the force.
    """

    direction: tuple[float, float, float] | None = None
    frame: FrameExpr | None = None


@dataclass(frozen=True)
class Input:
    """An interface channel's current value (``x1``.., or ``trigger``)."""

    channel: str


@dataclass(frozen=True)
class Unary:
    op: str  # "neg", "abs", "sqrt", "sin", "cos"
    arg: Expr


@dataclass(frozen=True)
class Binary:
    op: str  # "+", "-", "*", "/"
    left: Expr
    right: Expr


@dataclass(frozen=True)
class Polynomial:
    """``sum(coeffs[i] * arg**i)``: coefficients in increasing order."""

    arg: Expr
    coeffs: tuple[float, ...]


@dataclass(frozen=True)
class Clamp:
    arg: Expr
    lo: float
    hi: float


@dataclass(frozen=True)
class Ramp:
    """Linear interpolation from ``(x0, y0)`` to ``(x1, y1)``, held constant outside."""

    arg: Expr
    x0: float
    y0: float
    x1: float
    y1: float


@dataclass(frozen=True)
class Dot:
    """Dot product of axis ``axis_a`` of frame ``a`` with axis ``axis_b`` of frame ``b``."""

    a: FrameExpr
    axis_a: str
    b: FrameExpr
    axis_b: str


Expr = Union[
    Const,
    Dof,
    Distance,
    AxisAngle,
    TimeInPhase,
    Force,
    Input,
    Unary,
    Binary,
    Polynomial,
    Clamp,
    Ramp,
    Dot,
]


# --------------------------------------------------------------------------- constraints


@dataclass(frozen=True)
class Softness:
    """Hard rows are QP constraints; soft rows get a slack penalised by ``weight``.

    ``priority``: higher is more important; when hard rows conflict, the lowest priority
    gives way first.
    """

    hard: bool = True
    weight: float = 1.0
    priority: int = 0


@dataclass(frozen=True)
class Bound:
    """``lo <= expr <= hi``; a fixed value has ``lo == hi``; ``-inf``/``inf`` for one side."""

    name: str
    expr: Expr
    lo: float
    hi: float
    softness: Softness = Softness()
    span: Span | None = None


@dataclass(frozen=True)
class Manifold:
    """The point ``subject`` (its origin) kept on or inside a geometric set.

    kinds and their ``params``:
    * ``cone``: apex frame ``ref``; axis ``axis`` of ``ref``; ``half_angle`` [rad];
      point inside the cone.
    * ``cylinder``: axis ``axis`` of ``ref`` through its origin; ``radius`` [m]
      (``radius_tolerance`` [m] band), ``min_height``/``max_height`` [m] along the axis.
    * ``plane``: normal ``axis`` of ``ref``; ``offset`` [m]; ``side`` "above"|"below"|"on".
    * ``sphere``: centre ``ref``; ``radius`` [m]; ``side`` "inside"|"outside"|"on".
    * ``box``: in ``ref``, ``lo`` and ``hi`` corners (x, y, z) [m].
    """

    name: str
    kind: str
    subject: FrameExpr
    ref: FrameExpr
    params: tuple[tuple[str, float | str | tuple[float, ...]], ...]
    softness: Softness = Softness()
    span: Span | None = None

    def param(self, key: str, default: object = None) -> object:
        for k, v in self.params:
            if k == key:
                return v
        return default


Constraint = Union[Bound, Manifold]


# --------------------------------------------------------------------------- input maps


@dataclass(frozen=True)
class NormalizedScalar:
    """The paper's ``normalized_scalar``: projects the scaled input vector on a direction.

    ``s = dot(v, a) `` where ``v = (scaling * channels)`` is a 3-vector in ``input_frame``
    (the wheelchair by default) and ``a`` is axis ``axis`` of ``target_frame``, expressed in
    ``input_frame``, projected on its xy plane and normalised.
    """

    channels: tuple[str | None, ...]  # three entries, None where no channel
    scaling: tuple[float, float, float]
    target_frame: FrameExpr
    axis: str
    input_frame: FrameExpr


MapTerm = Union[Input, NormalizedScalar, Binary, Const]


@dataclass(frozen=True)
class Mapping:
    """One entry of Algorithm 1: displace ``ref`` along its own DoFs.

    ``components[i]`` drives ``DOFS[i]`` (None leaves it still); ``scaling[i]`` multiplies.
    """

    ref: FrameExpr
    components: tuple[MapTerm | None, ...]
    scaling: tuple[float, ...] = (1.0,) * 6
    span: Span | None = None
    component_spans: tuple[Span | None, ...] = ()  # where each DoF's `map` is written

    def span_of(self, index: int) -> Span | None:
        if index < len(self.component_spans) and self.component_spans[index] is not None:
            return self.component_spans[index]
        return self.span


@dataclass(frozen=True)
class AutoMotion:
    """An autonomous displacement of ``ref`` along ``dof`` by ``amount`` over ``duration``.

    While it runs it replaces the phase's input mappings; the runtime time-parameterises
    it (a time-optimal trapezoid) and drives a progress value s in [0, 1].
    """

    ref: FrameExpr
    dof: str
    amount: float
    duration: float
    span: Span | None = None


@dataclass(frozen=True)
class AutoDrive:
    """The chair parks itself at ``goal``: its origin on the frame's origin, its heading along
    the frame's x, within ``timeout`` [s] (``auto done`` once it stands there). The arm rides
    along; the user's input is ignored while it drives."""

    goal: FrameExpr
    timeout: float
    span: Span | None = None


# --------------------------------------------------------------------------- guards


@dataclass(frozen=True)
class Compare:
    expr: Expr
    op: str  # "<", "<=", ">", ">=", "=="
    value: float
    span: Span | None = None


@dataclass(frozen=True)
class InRange:
    expr: Expr
    lo: float
    hi: float
    span: Span | None = None


@dataclass(frozen=True)
class Trigger:
    """True on the cycle the user's trigger is pressed (rising edge)."""

    span: Span | None = None


@dataclass(frozen=True)
class GraspState:
    """True when the hand holds (``grasped=True``) or has released the object ``role``."""

    role: str
    grasped: bool = True
    span: Span | None = None


@dataclass(frozen=True)
class AutoDone:
    """True when the phase's autonomous motion has finished."""

    span: Span | None = None


@dataclass(frozen=True)
class And:
    args: tuple[Guard, ...]


@dataclass(frozen=True)
class Or:
    args: tuple[Guard, ...]


@dataclass(frozen=True)
class Not:
    arg: Guard


Guard = Union[Compare, InRange, Trigger, GraspState, AutoDone, And, Or, Not]


@dataclass(frozen=True)
class Transition:
    target: str
    guard: Guard
    span: Span | None = None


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
