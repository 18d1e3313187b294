"""Manual control, the baseline without a template, as EDAN's manual mode: the same 3
channels drive one mode at a time (translation, rotation about the TCP, the fingers, the
wheelchair); the head switch cycles through them, and each switch costs dead time."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from sctc.control.compiled import Buffered, native_library
from sctc.control.manual_law import MANUAL_CFG, build_manual
from sctc.ir import ControllerParams, HandCommand
from sctc.runtime.mapping import twist
from sctc.users.observation import MODES

_LIVE, _RIDE, _DT = (MANUAL_CFG.index(n) for n in ("live", "ride", "dt"))


@dataclass(frozen=True)
class ManualConfig:
    """Rates per unit input, the head switch's dead time [s], the hand's presets and the
    safety threshold [N]. A task's manual control takes the hand presets and the threshold
    of its skill (:func:`from_skill`): only the interface differs."""

    linear_rate: float = 0.08  # [m/s]
    angular_rate: float = 0.5  # [rad/s]
    drive_rate: float = 0.16  # [m/s] the chair, forward
    yaw_rate: float = 0.4  # [rad/s] the chair, turning
    switch_dead_time: float = 1.5  # [s] input ignored after a mode switch
    hand_close: str = "power"  # configuration the fingers close to
    hand_open: str = "open"  # configuration the fingers open to
    hand_stiffness: float = 0.5  # [N*m/rad]
    safety_force: float = 40.0  # [N]


def from_skill(skill, safety_force: float | None = None) -> ManualConfig:
    """The manual configuration with ``skill``'s hand presets: the fingers close as its first
    grasping phase does and open as its first phase that opens them; the threshold is
    ``safety_force`` (the task's) or the initial phase's."""
    close = opened = None
    stiffness = 0.5
    phases = sorted(skill.phases, key=lambda p: not p.initial)
    for p in phases:
        h = (p.controller or {}).get("hand") or {}
        cfg = str(h.get("configuration", "keep"))
        if cfg == "keep":
            continue
        if h.get("grasp") is not None and close is None:
            close, stiffness = cfg, float(h.get("stiffness", 0.5))
        elif h.get("grasp") is None and opened is None:
            opened = cfg
    if safety_force is None:
        safety_force = float((phases[0].controller or {}).get("safety_force", 40.0))
    return ManualConfig(
        hand_close=close or "power",
        hand_open=opened or "open",
        hand_stiffness=stiffness,
        safety_force=safety_force,
    )


class ManualControl:
    """Turns commands into end-effector targets (and chair commands) for the stack.

    Translation moves the target in the wheelchair frame (x1 forward, x2 left, x3 up);
    rotation turns it about the end-effector's own point, axes of the wheelchair frame;
    fingers: x1 > 0.5 closes the hand, x1 < -0.5 opens it; wheelchair: x1 drives forward,
    x2 turns left. The target rides with the chair. Each cycle is one call of the compiled
    ``sctc_manual`` (``sctc.control.manual_law``), the function the compiled manual cycle
    runs too; ``law`` is it with its buffers (``H`` is its target input).
    """

    def __init__(
        self,
        H_start: np.ndarray,
        cfg: ManualConfig = ManualConfig(),
        closed: bool = False,
        compiled: bool = True,
    ) -> None:
        self.cfg = cfg
        fn, self.law_library = manual_law(compiled)
        self.law = Buffered(fn)
        a = self.law.args
        self.H = a[0]  # the target (4x4 world), the law's input, updated in place
        self.H[:] = np.asarray(H_start, dtype=float)
        c = a[4]
        for name, value in (
            ("linear_rate", cfg.linear_rate),
            ("angular_rate", cfg.angular_rate),
            ("drive_rate", cfg.drive_rate),
            ("yaw_rate", cfg.yaw_rate),
        ):
            c[MANUAL_CFG.index(name)] = value
        self.mode_index = 0
        self.switches = 0
        self.dead_until = -1.0
        self.closed = closed
        self.base = (0.0, 0.0)  # the chair's (forward [m/s], yaw rate [rad/s])
        self._prev_switch = False
        self._params: dict[bool, ControllerParams] = {}
        self._set_mode()

    @property
    def mode(self) -> str:
        return MODES[self.mode_index]

    def _set_mode(self) -> None:
        c = self.law.args[4]
        for m in ("translation", "rotation", "wheelchair"):
            c[MANUAL_CFG.index(m)] = 1.0 if self.mode == m else 0.0

    def params(self) -> ControllerParams:
        """Controller parameters for the current hand state (cached)."""
        p = self._params.get(self.closed)
        if p is None:
            cfg = self.cfg
            hand = HandCommand(
                cfg.hand_close if self.closed else cfg.hand_open, stiffness=cfg.hand_stiffness
            )
            p = ControllerParams(hand=hand, safety_force=cfg.safety_force)
            self._params[self.closed] = p
        return p

    def mapping(self, H_chair: np.ndarray, dt: float = 1e-3) -> np.ndarray:
        """6 x 3 twist per unit channel in the current mode: the end-effector's, or in
        ``wheelchair`` the chair's (zero in ``fingers``)."""
        out = np.zeros((6, 3))
        if self.mode == "translation":
            out[:3] = H_chair[:3, :3] * self.cfg.linear_rate
        elif self.mode == "rotation":
            out[3:] = H_chair[:3, :3] * self.cfg.angular_rate
        elif self.mode == "wheelchair":
            out[:3, 0] = H_chair[:3, 0] * self.cfg.drive_rate
            out[5, 1] = self.cfg.yaw_rate
        return out

    def step(
        self,
        channels: tuple[float, ...],
        switch: bool,
        t: float,
        H_chair: np.ndarray,
        dt: float,
        H_chair_prev: np.ndarray | None = None,
    ) -> np.ndarray:
        """Advance one cycle of ``dt`` [s] at time ``t`` [s]; returns the target (4x4).
        With ``H_chair_prev`` (the chair one cycle ago, 4x4 world) the target first rides
        with the chair's motion since."""
        rising = switch and not self._prev_switch
        self._prev_switch = switch
        self.base = (0.0, 0.0)
        live = not (t < self.dead_until) and not rising
        if rising and not t < self.dead_until:
            self.mode_index = (self.mode_index + 1) % len(MODES)
            self.switches += 1
            self.dead_until = t + self.cfg.switch_dead_time
            self._set_mode()
        a = self.law.args
        a[1][:] = H_chair
        if H_chair_prev is not None:
            a[2][:] = H_chair_prev
        c = a[4]
        c[_LIVE] = 1.0 if live else 0.0
        c[_RIDE] = 0.0 if H_chair_prev is None else 1.0
        c[_DT] = dt
        u = a[3]
        u[:] = 0.0
        n = min(3, len(channels))
        u[:n] = channels[:n]
        Hn, base = self.law()
        self.H[:] = Hn
        if live:
            if self.mode == "wheelchair":
                self.base = (float(base[0]), float(base[1]))
            elif self.mode == "fingers":
                x1 = min(1.0, max(-1.0, float(u[0])))
                if x1 > 0.5:
                    self.closed = True
                elif x1 < -0.5:
                    self.closed = False
        return self.H


@functools.lru_cache(maxsize=2)
def manual_law(compiled: bool = True) -> tuple[ca.Function, Path | None]:
    """``sctc_manual`` (compiled to C where a C compiler is found) and its shared library
    (None: interpreted), built once per process."""
    fn = build_manual()
    lib = native_library(fn) if compiled else None
    return (fn if lib is None else ca.external(fn.name(), str(lib))), lib


__all__ = ["MODES", "ManualConfig", "ManualControl", "from_skill", "manual_law", "twist"]
