"""The controller stack: interpolator -> arm impedance + whole-body base follower + hand.

One ``step`` per 1 ms control cycle turns the runtime's target tcp pose ``H_tar`` and the
phase's ``ControllerParams`` into arm torques, a base command (forward speed, yaw rate) and
hand torques; the momentum observer and the safety monitor run alongside. The algebra runs
in CasADi (``sctc.control.compiled``); Pinocchio supplies kinematics and dynamics.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path
from typing import NamedTuple

import casadi as ca
import numpy as np
import pinocchio as pin

from sctc.control.compiled import (
    LIM,
    N_ARM,
    N_BASE,
    WB,
    Buffered,
    build_law,
    build_observer,
    native_library,
)
from sctc.control.dynamics import RobotModel
from sctc.control.hand import TORQUE_LIMITS as HAND_TORQUE_LIMITS
from sctc.control.hand import HandConfig, HandController
from sctc.control.impedance import ImpedanceConfig, ImpedanceGains
from sctc.control.interpolator import InterpolatorLimits
from sctc.control.safety import SafetyMonitor
from sctc.control.whole_body import BaseCommand, WholeBodyConfig, box_lever
from sctc.geometry.spatial import yaw_of
from sctc.ir import ControllerParams
from sctc.robot import ARM_HOME, HAND_ACTUATED, ROBOT_JOINTS
from sctc.robot.state import RobotState

__all__ = ["ControllerStack", "RobotState", "StackOutput"]

_BIG = 1e9  # stands in for an infinite box side
_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
_WORLD = pin.Convention.WORLD  # crba in the world frame: the same M, ~25 % faster for EDAN


class StackOutput(NamedTuple):
    arm_torque: np.ndarray  # (7,) [N*m]
    base: BaseCommand  # forward [m/s], yaw rate [rad/s]
    hand_torque: np.ndarray  # (15,) [N*m], order HAND_ACTUATED
    H_cmd: np.ndarray  # 4x4 interpolated tcp pose the impedance tracks
    H_tcp: np.ndarray  # 4x4 measured tcp pose (from the model)
    wrench: np.ndarray  # (6,) estimated external wrench at the tcp [N, N*m], world
    tripped: bool


_HAND_IDX = np.array([ROBOT_JOINTS.index(n) for n in HAND_ACTUATED])


@functools.lru_cache(maxsize=8)
def _laws(
    dt: float,
    regularization: float,
    hand_damping: float,
    nv: int,
    hand_idx: tuple[int, ...],
    damping: tuple[float, ...],
    observer_gain: float,
    compiled: bool,
) -> tuple[ca.Function, ca.Function, Path | None, Path | None]:
    """The stack's law and observer (``dt`` [s], the joints' ``damping`` [N*m*s/rad]) and
    their shared libraries (None: interpreted), built once per process for the same
    arguments: building and hashing them took about a third of an episode's set-up. Their
    callers bind buffers of their own (``Buffered``), so stacks share them."""
    law = build_law(dt, regularization, hand_damping, nv, hand_idx)
    obs = build_observer(nv, dt, observer_gain, np.asarray(damping, dtype=float))
    law_lib = native_library(law) if compiled else None
    obs_lib = native_library(obs) if compiled else None
    if law_lib is not None:
        law = ca.external(law.name(), str(law_lib))
    if obs_lib is not None:
        obs = ca.external(obs.name(), str(obs_lib))
    return law, obs, law_lib, obs_lib


_NR = N_BASE + N_ARM
_ARM = slice(N_BASE, _NR)
_PREV_V, _PREV_W, _HEADING = WB.index("prev_v"), WB.index("prev_w"), WB.index("heading")


class ControllerStack:
    """Everything between the runtime's target pose and the actuators, at ``dt`` = 1 ms.

    Call ``reset(state)`` once, then ``step(H_tar, params, state)`` every cycle. With
    ``compiled`` the CasADi laws are compiled to C (cached on disk; interpreted if no C
    compiler is found).
    """

    def __init__(
        self,
        robot: RobotModel | None = None,
        dt: float = 1e-3,
        limits: InterpolatorLimits | None = None,
        impedance: ImpedanceConfig | None = None,
        whole_body: WholeBodyConfig | None = None,
        hand: HandConfig | None = None,
        observer_gain: float = 60.0,
        compiled: bool = True,
    ) -> None:
        self.robot = robot or RobotModel()
        if self.robot.nv != len(ROBOT_JOINTS):
            raise ValueError("the robot model must be EDAN (sctc.control.dynamics.RobotModel)")
        self.dt = dt
        self.limits = limits or InterpolatorLimits()
        self.impedance = impedance or ImpedanceConfig()
        self.wb_cfg = whole_body or WholeBodyConfig()
        self.hand = HandController(hand)
        self.safety = SafetyMonitor()
        damping = tuple(float(x) for x in np.asarray(self.robot.model.damping, dtype=float))
        law, obs, law_lib, obs_lib = _laws(
            dt,
            float(self.impedance.regularization),
            float(self.hand.cfg.damping),
            self.robot.nv,
            tuple(int(i) for i in _HAND_IDX),
            damping,
            float(observer_gain),
            bool(compiled),
        )
        # the compiled laws' shared libraries (None: interpreted), for sctc.native's cycle
        self.law_library: Path | None = law_lib
        self.observer_library: Path | None = obs_lib
        self._law = Buffered(law)
        # the observer reads the velocity and the Jacobian the law was given
        self._obs = Buffered(obs, shared={2: self._law.args[2], 6: self._law.args[1]})
        self._obs_data = self.robot.model.createData()
        a = self._law.args
        lim = self.limits
        a[10][: len(LIM)] = (
            lim.linear_velocity,
            lim.linear_acceleration,
            lim.angular_velocity,
            lim.angular_acceleration,
            lim.gain,
        )
        a[10][len(LIM) :] = self.impedance.torque_limits
        a[14][:] = HAND_TORQUE_LIMITS
        w = self.wb_cfg
        for key, val in (
            ("gain", w.gain),
            ("heading_gain", w.heading_gain),
            ("v_max", w.max_speed),
            ("w_max", w.max_yaw_rate),
            ("a_max", w.max_acceleration),
            ("wa_max", w.max_yaw_acceleration),
        ):
            a[12][WB.index(key)] = val
        self._params: ControllerParams | None = None
        self._heading: float | None = None
        self._q_null_default = ARM_HOME.copy()
        self._started = False
        self._obs_fresh = True
        # ramped hand joint targets [rad] and their goal (fixed arrays: sctc.native reads them)
        self._hand_now = np.zeros(len(HAND_ACTUATED))
        self._hand_set = False  # _hand_now holds a phase's targets
        self._hand_goal = np.zeros(len(HAND_ACTUATED))
        self._hand_ramping = False  # _hand_now has not reached _hand_goal yet
        self._H_tcp: np.ndarray = np.eye(4)  # the measured tcp pose of the last control()
        # the held object's weight [N]: the safety force is the observed external force net
        # of it (a fixed array: sctc.native reads it)
        self._weight = np.zeros(1)
        # the compiled cycle driving this stack (sctc.native), kept by run_closed_loop;
        # False: it cannot be built here
        self.native: object = None

    # ------------------------------------------------------------------ lifecycle
    def reset(self, state: RobotState) -> np.ndarray:
        """Start from the measured state, the interpolator at rest at the measured tcp pose.

        Returns that pose (4x4), a good first ``H_tar``.
        """
        H = self.kinematics(state.q)[0].copy()
        self.hold_pose(H)
        self._set_base(0.0, 0.0)
        self._heading = None
        self._params = None
        self._hand_set = False
        self._hand_ramping = False
        self.safety.reset()
        self._q_null_default = state.q[_ARM].copy()
        self._law.args[8][:] = self._q_null_default
        self._obs_reset(state)
        self._started = True
        return H

    def hold_weight(self, mass: float) -> None:
        """The hand holds an object of ``mass`` [kg] (0: none): the safety force is the
        measured external force net of its weight. Only a downward force is discounted, and
        at most the weight: an object still resting on the table weighs nothing in the
        hand, and a contact pushing the hand up is never discounted."""
        self._weight[0] = 9.81 * max(float(mass), 0.0)

    def bound_speed(self, linear: float | None) -> None:
        """Cap the interpolator's linear speed at ``linear`` [m/s] (None: its own limit).
        The cap sits in the law's inputs, so the compiled cycle (``sctc.native``) obeys it
        from its next cycle on; no skill setting can raise it."""
        lim = self.limits.linear_velocity
        self._law.args[10][0] = lim if linear is None else min(lim, float(linear))

    @property
    def speed_bound(self) -> float:
        """The interpolator's linear speed limit in force [m/s]."""
        return float(self._law.args[10][0])

    def reset_safety(self) -> None:
        """Clear a latched safety trip (the event log stays in ``safety.events``)."""
        self.safety.reset()

    def hold_pose(self, H: np.ndarray) -> None:
        """Put the interpolator at rest at pose ``H`` (4x4)."""
        np.copyto(self._law.args[3], H)
        self._law.args[4][:] = 0.0

    @property
    def commanded_pose(self) -> np.ndarray:
        """The interpolator's current pose (4x4)."""
        return self._law.args[3].copy()

    def kinematics(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """tcp pose (4x4) and 6 x nv Jacobian at ``q``.

        One Pinocchio pass along the chain to the tcp (the fingers' placements in
        ``robot.data`` are not updated).
        """
        m, d, tcp = self.robot.model, self.robot.data, self.robot.tcp
        J = pin.computeFrameJacobian(m, d, q, tcp, _LWA)
        return d.oMf[tcp].homogeneous, J

    def drive_base(self, v: float, w: float) -> None:
        """The base is driven from outside (forward [m/s], yaw rate [rad/s]) this cycle;
        the whole-body law continues from this command."""
        self._set_base(v, w)

    def _set_base(self, v: float, w: float) -> None:
        wb = self._law.args[12]
        wb[_PREV_V] = v
        wb[_PREV_W] = w

    def _obs_reset(self, state: RobotState) -> None:
        M = pin.crba(self.robot.model, self._obs_data, state.q, _WORLD)
        a = self._obs.args
        np.copyto(a[0], M[:_NR])
        np.copyto(a[1], M[:_NR])
        Mf = np.triu(M) + np.triu(M, 1).T
        a[5][:_NR] = Mf[:_NR] @ state.v
        a[5][_NR:] = 0.0
        self._obs_fresh = True

    def _load_params(self, params: ControllerParams, state: RobotState) -> None:
        a = self._law.args
        g = ImpedanceGains(params, self.impedance)
        a[6][:6], a[6][6:12], a[6][12], a[6][13] = g.k, g.d, g.kn, g.dn
        if params.elbow is not None:
            elbow = np.asarray(params.elbow, dtype=float)
            if elbow.shape != (N_ARM,):
                raise ValueError(f"ControllerParams.elbow needs {N_ARM} joint angles [rad]")
            a[8][:] = elbow
        else:
            a[8][:] = self._q_null_default
        wb, b = a[12], params.whole_body
        wb[0:3] = np.clip(np.asarray(b.lo, float), -_BIG, _BIG)
        wb[3:6] = np.clip(np.asarray(b.hi, float), -_BIG, _BIG)
        wb[WB.index("enabled")] = float(b.enabled)
        wb[WB.index("hold")] = float(b.hold_heading)
        wb[WB.index("px")], wb[WB.index("py")] = box_lever(b, self.wb_cfg)
        qt, k = self.hand.targets(params.hand, state.q[_HAND_IDX])
        np.copyto(self._hand_goal, qt)
        if not self._hand_set:  # the first phase: start from where the fingers are
            np.copyto(self._hand_now, state.q[_HAND_IDX])
            self._hand_set = True
        a[13][0:15] = self._hand_now
        a[13][15:30] = k
        self._hand_ramping = not np.array_equal(self._hand_now, qt)
        self._params = params

    # ------------------------------------------------------------------ control
    def control(
        self, H_tar: np.ndarray, params: ControllerParams, state: RobotState
    ) -> tuple[np.ndarray, BaseCommand, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Interpolator + impedance + whole-body + hand law (no observer): the benchmarked part.

        Returns arm torques (with gravity), base command, hand torques, commanded pose,
        Jacobian and gravity vector. Arrays are reused by the next call: copy to keep them.
        """
        if not self._started:
            raise RuntimeError("call ControllerStack.reset(state) before stepping")
        q, v = state.q, state.v
        if params is not self._params:
            if params != self._params:  # a new phase (equal copies are cheap to skip)
                self._load_params(params, state)
            self._params = params
        a = self._law.args
        H, J = self.kinematics(q)
        g = pin.computeGeneralizedGravity(self.robot.model, self.robot.data, q)
        np.copyto(a[0], H)
        np.copyto(a[1], J[:, :_NR])
        np.copyto(a[2], v)
        np.copyto(a[5], H_tar)
        np.copyto(a[7], q)
        np.copyto(a[9], g)
        np.copyto(a[11], state.H_chair)
        b = params.whole_body
        if b.enabled and b.hold_heading:
            if self._heading is None:
                Hc = state.H_chair
                self._heading = yaw_of(Hc)
                a[12][_HEADING] = self._heading
        else:
            self._heading = None
        if self._hand_ramping:
            hn, hg = self._hand_now, self._hand_goal
            step = self.hand.cfg.target_rate * self.dt
            hn += np.clip(hg - hn, -step, step)
            a[13][0:15] = hn
            self._hand_ramping = not np.array_equal(hn, hg)
        tau, IPn, ipvn, base, htau, _ = self._law()
        np.copyto(a[3], IPn)
        np.copyto(a[4], ipvn)
        v_b, w_b = float(base[0]), float(base[1])
        wb = a[12]
        wb[_PREV_V] = v_b
        wb[_PREV_W] = w_b
        self._H_tcp = H
        return tau, BaseCommand(v_b, w_b), htau, IPn, J, g

    def observe(self, state: RobotState) -> np.ndarray:
        """Momentum-observer step; returns the estimated external tcp wrench [N, N*m].

        Call it after ``control`` with the same ``state``: the observer reads the velocity
        and the tcp Jacobian ``control`` gave the law.
        """
        m, d = self.robot.model, self._obs_data
        a = self._obs.args
        np.copyto(a[1], a[0])
        M = pin.crba(m, d, state.q, _WORLD)  # the faster of its two conventions
        np.copyto(a[0], M[:_NR])
        nle = pin.nonLinearEffects(m, d, state.q, state.v)
        np.copyto(a[3], state.tau[:_NR])
        np.copyto(a[4], nle[:_NR])
        st, F = self._obs()
        if self._obs_fresh:
            # the torques measured before the first command never acted: start from here
            self._obs_reset(state)
            self._obs_fresh = False
            F[:] = 0.0
            return F
        np.copyto(a[5], st)
        return F

    @property
    def external_torque(self) -> np.ndarray:
        """Observer residual [N] / [N*m] on the base and arm joints (copy)."""
        return self._obs.args[5][_NR:].copy()

    def step(
        self, H_tar: np.ndarray, params: ControllerParams, state: RobotState, phase: str = ""
    ) -> StackOutput:
        """One 1 kHz cycle: target tcp pose (4x4 world) and phase parameters -> commands."""
        tau, base, htau, H_cmd, J, g = self.control(H_tar, params, state)
        wrench = self.observe(state)
        return self.finish(tau, base, htau, H_cmd, wrench, g, params, state.time, phase)

    def finish(
        self,
        tau: np.ndarray,
        base: BaseCommand,
        htau: np.ndarray,
        H_cmd: np.ndarray,
        wrench: np.ndarray,
        g: np.ndarray,
        params: ControllerParams,
        time: float,
        phase: str,
    ) -> StackOutput:
        """The cycle's safety check and output, after ``control`` and ``observe`` (whose
        results these are; ``time`` [s] is the measured state's)."""
        fx, fy, fz = wrench[:3].tolist()
        if fz < 0.0:  # at most the weight, and only downwards: it may rest on the table
            fz = fz + min(-fz, float(self._weight[0]))
        force = math.sqrt(fx * fx + fy * fy + fz * fz)
        H = self._H_tcp
        if self.safety.check(force, params.safety_force, time, phase):
            tau = g[_ARM].copy()
            base = BaseCommand(0.0, 0.0)
            self._set_base(0.0, 0.0)
            self.hold_pose(H)
        return StackOutput(
            tau.copy(), base, htau.copy(), H_cmd.copy(), H, wrench.copy(), self.safety.tripped
        )
