"""The 1 kHz control cycle, compiled: ``ControllerStack.step`` and ``Simulation.step`` in C++.

A Python cycle spends about as long in the interpreter (state readout, ~30 numpy and
Pinocchio calls, the commands) as MuJoCo spends stepping EDAN. ``NativeCycle`` runs the same
cycle in ``cycle.cpp``: MuJoCo's state read from ``MjData``, Pinocchio's kinematics and
dynamics (the controller's model, copied from the Python one), the CasADi-generated laws,
the commands, ``mj_step``. It works on the numpy buffers the stack binds to its laws, so the
Python and the compiled cycle share their state and results agree to the last bit
(tests/sim/test_native_cycle.py).

Rare cycles run in Python, through the stack itself: a phase change, the heading capture,
the observer's first cycle, and any cycle in which the safety monitor has something to
decide (an estimate over the threshold, a count, a latch).
"""

from __future__ import annotations

import ctypes
import logging
import time
from collections.abc import Callable
from pathlib import Path

import mujoco
import numpy as np

from sctc.control.compiled import WB, Buffered
from sctc.control.manual_law import MANUAL_CFG
from sctc.control.stack import ControllerStack, StackOutput
from sctc.control.whole_body import BaseCommand
from sctc.ir import ControllerParams
from sctc.native.build import NativeUnavailable, load
from sctc.sim.liquid import BLOCK_STEPS, LiquidCosim
from sctc.sim.simulation import Simulation

_LOG = logging.getLogger("sctc.native")


# the inputs cycle.cpp binds by position (sctc.control.compiled.build_law, build_observer)
LAW_INPUTS = (
    "Ht",
    "Jt",
    "v",
    "IPt",
    "ipv",
    "HTt",
    "gains",
    "q",
    "qn",
    "g",
    "lim",
    "HCt",
    "wb",
    "hand",
    "hand_lim",
)
OBSERVER_INPUTS = ("Mt", "Mpt", "v", "tau", "nle", "state", "Jt")
_MANUAL_LIVE = MANUAL_CFG.index("live")


def _symbol(so: ctypes.CDLL, name: str) -> ctypes.c_void_p:
    return ctypes.cast(getattr(so, name), ctypes.c_void_p)


def _ints(a) -> ctypes.Array:
    return (ctypes.c_int * len(a))(*(int(x) for x in a))


def _ptrs(arrays: list[np.ndarray]) -> ctypes.Array:
    for a in arrays:
        if not (a.flags["C_CONTIGUOUS"] and a.dtype == np.float64):
            raise ValueError("CasADi buffers must be C-contiguous float64 arrays")
    return (ctypes.c_void_p * len(arrays))(*(a.ctypes.data for a in arrays))


class NativeCycle:
    """``stack`` driving ``sim``, one compiled cycle per ``step``.

    ``NativeUnavailable`` if the cycle cannot be built (no C++ compiler, no headers, the
    stack's laws interpreted); ``native_cycle`` returns None then.
    """

    def __init__(self, sim: Simulation, stack: ControllerStack) -> None:
        if stack.law_library is None or stack.observer_library is None:
            raise NativeUnavailable("the stack's laws run interpreted (no C compiler found)")
        self.sim, self.stack = sim, stack
        dll = load()
        try:
            law_so = ctypes.CDLL(str(stack.law_library))
            obs_so = ctypes.CDLL(str(stack.observer_library))
        except OSError as exc:
            raise NativeUnavailable(f"loading the compiled laws failed: {exc}") from exc
        law, obs = stack._law, stack._obs
        ix, rm = sim.index, stack.robot
        for f, names in ((law.f, LAW_INPUTS), (obs.f, OBSERVER_INPUTS)):
            if f.name_in() != list(names):
                raise NativeUnavailable(f"{f.name()}'s inputs changed: update cycle.cpp")
        fn = _symbol
        self._keep = [
            _ints(ix.qpos),
            _ints(ix.dof),
            _ints(ix.arm_torque_sensor),
            _ints(ix.arm_act),
            _ints(ix.hand_act),
            _ints(ix.base_act),
            _ptrs(law.args),
            _ptrs(law.res),
            _ptrs(obs.args),
            _ptrs(obs.res),
            law_so,
            obs_so,
        ]
        k = self._keep
        err = ctypes.create_string_buffer(1024)
        self._handle = dll.sctc_cycle_new(
            rm.text().encode(),
            sim.model._address,
            sim.data._address,
            int(rm.tcp),
            int(rm.nv),
            k[0],
            k[1],
            k[2],
            k[3],
            k[4],
            k[5],
            int(ix.chair_site),
            int(ix.qpos[2]),
            WB.index("prev_v"),
            WB.index("prev_w"),
            fn(law_so, "sctc_law"),
            fn(law_so, "sctc_law_work"),
            k[6],
            k[7],
            fn(obs_so, "sctc_observer"),
            fn(obs_so, "sctc_observer_work"),
            k[8],
            k[9],
            stack._hand_now.ctypes.data,
            stack._hand_goal.ctypes.data,
            stack._weight.ctypes.data,
            err,
            len(err),
        )
        if not self._handle:
            raise NativeUnavailable(f"the native cycle refused the scene: {err.value.decode()}")
        self._dll = dll
        self._free = dll.sctc_cycle_free
        self._step = dll.sctc_cycle_step
        self._force = ctypes.c_double(0.0)
        self._force_ptr = ctypes.addressof(self._force)
        self._H_tar = law.args[5]
        self._ramp = stack.hand.cfg.target_rate * stack.dt  # [rad] per cycle
        self._ready: ControllerParams | None = None  # params the compiled cycle may run with
        self._last: StackOutput | None = None
        self.native_cycles = 0
        self.native_s = 0.0  # [s] wall time in the compiled calls of manual_run
        self.python_cycles = 0
        self._step_on_trip = True
        self._ovr: np.ndarray | None = None  # the chair's override state (bind_override)
        self._liquid: LiquidCosim | None = None  # whose containers it samples (bind_liquid)
        # the override of a cycle this finishes in Python (BaseOverride.apply, bound)
        self.override: Callable[[StackOutput], StackOutput] | None = None

    def bind_override(self, state: np.ndarray, accel: tuple[float, float]) -> None:
        """The chair's external drive: ``state``, ``BaseOverride``'s array, which the
        compiled cycle ramps in place, within ``accel`` ([m/s^2], [rad/s^2]). Set
        :attr:`override` too, for the cycles Python finishes."""
        if state.shape != (7,) or not state.flags["C_CONTIGUOUS"] or state.dtype != np.float64:
            raise ValueError("the override's state must be a C-contiguous float64 array of 7")
        self._ovr = state
        self._dll.sctc_cycle_set_override(
            self._handle, state.ctypes.data, float(accel[0]), float(accel[1]), self.stack.dt
        )

    def bind_manual(self, law: Buffered, library: Path) -> None:
        """Manual control's compiled law (``sctc_manual`` in ``library``, its buffers
        ``law``), for :meth:`manual_run`."""
        try:
            so = ctypes.CDLL(str(library))
        except OSError as exc:
            raise NativeUnavailable(f"loading the manual law failed: {exc}") from exc
        ins, outs = _ptrs(law.args), _ptrs(law.res)
        self._keep += [so, ins, outs]
        fn, work = _symbol(so, "sctc_manual"), _symbol(so, "sctc_manual_work")
        if self._dll.sctc_cycle_set_manual(self._handle, fn, work, ins, outs) != 0:
            raise NativeUnavailable("the manual law does not have the expected signature")
        self._manual_law = law
        self._mS = np.zeros(3)

    def bind_liquid(self, liquid: LiquidCosim) -> None:
        """Let the compiled cycle take the co-simulated liquid's samples of its containers
        (``LiquidCosim.after_step``) while :meth:`sample` is on."""
        pos, quat = liquid.sampling_indices
        idx = (_ints(pos), _ints(quat))
        self._keep.append(idx)
        self._dll.sctc_cycle_set_sampler(
            self._handle, BLOCK_STEPS, liquid.sub, len(pos), len(quat), idx[0], idx[1]
        )
        self._liquid = liquid

    def sample(self, on: bool) -> bool:
        """Turn the liquid's sampling on (from its current step, into its current block) or
        off; True if it is on."""
        liq = self._liquid
        if liq is None or (on and liq._parked):
            on = False
        rows = liq.sample_rows() if on and liq is not None else None
        k = liq.k if liq is not None else 0
        self._dll.sctc_cycle_sample(
            self._handle, 1 if on else 0, k, None if rows is None else rows.ctypes.data
        )
        return on

    def ready(self, params: ControllerParams) -> bool:
        """True if the next cycle can run compiled with ``params`` (as :meth:`step` would)."""
        st = self.stack
        if params is not st._params or st._obs_fresh:
            return False
        b = params.whole_body
        return st._heading is not None or not (b.enabled and b.hold_heading)

    def manual_run(
        self,
        n: int,
        k0: int,
        dead_until: float,
        stop_live: bool,
        wheelchair: bool,
        params: ControllerParams,
    ) -> tuple[int, int]:
        """Up to ``n`` cycles of manual control from cycle ``k0`` (``sctc_manual_run``):
        (return code, cycles done). Needs :meth:`bind_override` and :meth:`bind_manual`."""
        st, S = self.stack, self._mS
        t0 = time.perf_counter()
        S[2] = 1.0 if st._hand_ramping else 0.0
        rc = self._dll.sctc_manual_run(
            self._handle,
            n,
            k0,
            dead_until,
            _MANUAL_LIVE,
            1 if stop_live else 0,
            1 if wheelchair else 0,
            params.safety_force,
            0 if st.safety.idle else 1,
            self._ramp,
            S.ctypes.data,
        )
        st._hand_ramping = S[2] != 0.0
        done = int(S[0])
        self.native_s += time.perf_counter() - t0
        self.native_cycles += done
        if done or rc == 1:
            self._last = None
        if rc < 0:
            raise self._error(rc)
        return rc, done

    def __del__(self) -> None:
        handle = getattr(self, "_handle", None)
        if handle:
            self._free(handle)
            self._handle = None

    def step(
        self,
        H_tar: np.ndarray,
        params: ControllerParams,
        phase: str = "",
        step_on_trip: bool = True,
    ) -> None:
        """One 1 ms cycle toward tcp target ``H_tar`` (4x4, world) with ``params``; raises
        ``SimulationWarning`` as ``Simulation.step`` does. ``step_on_trip=False``: a cycle
        whose safety check trips applies nothing and does not step (as an episode ends)."""
        st = self.stack
        self._step_on_trip = step_on_trip
        if params is not self._ready or params is not st._params or st._obs_fresh:
            self._python(H_tar, params, phase)
            return
        np.copyto(self._H_tar, H_tar)
        ramping = st._hand_ramping
        rc = self._step(
            self._handle,
            params.safety_force,
            not st.safety.idle,
            self._ramp if ramping else 0.0,
            self._force_ptr,
        )
        if ramping:
            st._hand_ramping = not np.array_equal(st._hand_now, st._hand_goal)
        if rc == 1:
            self._safety(params, phase)
            return
        if rc < 0:
            raise self._error(rc)
        self._last = None
        self.native_cycles += 1
        sim = self.sim
        if sim.liquid is not None:
            sim.liquid.after_step()
            sim.check_warnings()
        elif rc == 2:
            sim.check_warnings()

    def _error(self, rc: int) -> Exception:
        if rc == -1:
            return RuntimeError("the compiled control law or observer failed to evaluate")
        why = self._dll.sctc_cycle_error(self._handle).decode(errors="replace")
        return mujoco.FatalError(f"in the compiled control cycle at t={self.sim.time:.3f} s: {why}")

    def _python(self, H_tar: np.ndarray, params: ControllerParams, phase: str) -> None:
        sim, st = self.sim, self.stack
        out = st.step(H_tar, params, sim.state(), phase)
        if self.override is not None:
            out = self.override(out)
        self._last = out
        self.python_cycles += 1
        if out.tripped and not self._step_on_trip:
            self._ready = None
            return
        sim.apply(out)
        sim.step()
        b = params.whole_body
        holds = b.enabled and b.hold_heading
        ok = st._params is params and (st._heading is not None or not holds)
        self._ready = params if ok else None

    def decide(self, params: ControllerParams, phase: str) -> StackOutput:
        """The compiled cycle computed everything but left the decision to the safety
        monitor: its output (the commands not applied, MuJoCo not stepped)."""
        st = self.stack
        law, obs = st._law, st._obs
        tau, IPn, _, base, htau, _ = law.res
        st._H_tcp = law.args[0].copy()
        return st.finish(
            tau,
            BaseCommand(float(base[0]), float(base[1])),
            htau,
            IPn,
            obs.res[1],
            law.args[9],
            params,
            self.sim.time,
            phase,
        )

    def _safety(self, params: ControllerParams, phase: str) -> None:
        sim = self.sim
        out = self.decide(params, phase)
        if self.override is not None:
            out = self.override(out)
        self._last = out
        self.python_cycles += 1
        if out.tripped and not self._step_on_trip:
            return
        sim.apply(out)
        sim.step()

    def output(self) -> StackOutput:
        """The last cycle's commands and estimates (copies)."""
        if self._last is not None:
            return self._last
        st = self.stack
        law, obs = st._law, st._obs
        tau, IPn, _, base, htau, _ = law.res
        b = self._ovr
        if b is not None and b[6] != 0.0:  # the compiled cycle drove the chair
            base = b[1:3]
        return StackOutput(
            tau.copy(),
            BaseCommand(float(base[0]), float(base[1])),
            htau.copy(),
            IPn.copy(),
            law.args[0].copy(),
            obs.res[1].copy(),
            st.safety.tripped,
        )


def native_cycle(sim: Simulation, stack: ControllerStack) -> NativeCycle | None:
    """A ``NativeCycle``, or None (logged, with the reason) where it cannot be built."""
    try:
        return NativeCycle(sim, stack)
    except NativeUnavailable as exc:
        _LOG.warning("%s: the control cycle runs in Python", exc)
        return None
