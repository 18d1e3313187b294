"""The runtime's common cycle compiled (``skill.cpp``): a bound skill and the control cycle
stepped together, many cycles per call.

:func:`skill_functions` generates a compiled skill's per-phase CasADi functions (``start``,
``iter``, ``guards``) to C in one library. A :class:`~sctc.runtime.step.BoundSkill` bound with
``native=True`` evaluates them through ``casadi.external`` and solves its main QPs with
:class:`NativeQP`, the proxsuite object in ``skill.cpp``. :class:`NativeRuntime` then runs
whole stretches of cycles in C++ on the very same buffers; a cycle with anything rare in it
(a transition, a relaxation, a fallback, the step bound, the safety monitor) returns to
Python at the point it was reached, and the Python runtime finishes it. Both paths thus
compute the same numbers, to the last bit (tests/runtime/test_native_runtime.py).
"""

from __future__ import annotations

import collections
import ctypes
import hashlib
import logging
import os
import shutil
import subprocess
import tempfile
import time
import weakref
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

import casadi as ca
import numpy as np

from sctc.native.build import NativeUnavailable, load_skill

if TYPE_CHECKING:
    from sctc.codegen.compile import CompiledSkill
    from sctc.native.cycle import NativeCycle
    from sctc.runtime.step import BoundSkill

_LOG = logging.getLogger("sctc.native")
KINDS = ("start", "iter", "guards")

# return codes of sctc_skill_run (skill.cpp, enum Rc)
ALL_DONE, NOT_BEGUN, TRANSITION, RELAXED, RESULT, CONTROL, WARNING = range(7)
FN_FAILED = -3
# slots of the shared scalars (skill.cpp, enum Slot)
S_TIME, S_TPHASE, S_CYCLE, S_VIOL, S_VIOLMAX, S_TRUST, S_ITERS, S_STATUS, S_ONHIM = range(9)
S_DONE, S_RAMPING, S_FORCE, N_SLOTS = 9, 10, 11, 12
STATUS = ("free", "solved", "max_iter")
_REASONS = {
    NOT_BEGUN: "wrench",
    TRANSITION: "transition",
    RELAXED: "relaxation",
    RESULT: "projection",
    CONTROL: "safety",
    WARNING: "warning",
}


class SkillLibrary(NamedTuple):
    path: Path
    functions: tuple[dict[str, ca.Function], ...]  # per phase: kind -> casadi.external


def _library(skill: CompiledSkill, cache_dir: Path | None) -> Path:
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        raise NativeUnavailable("no C compiler (gcc or cc) on PATH")
    cg = ca.CodeGenerator("sctc_skill_fns.c", {"with_header": False})
    for p in skill.phases:
        for k in KINDS:
            cg.add(p.functions[k])
    source = cg.dump()
    digest = hashlib.sha1(source.encode()).hexdigest()[:16]
    folder = cache_dir or Path(tempfile.gettempdir()) / "sctc-casadi"
    lib = folder / f"skill_{digest}.so"
    if lib.exists():
        return lib
    folder.mkdir(parents=True, exist_ok=True)
    src = folder / f"skill_{digest}_{os.getpid()}.c"
    tmp = folder / f"skill_{digest}_{os.getpid()}.so"
    src.write_text(source)
    try:
        subprocess.run(
            [cc, "-O1", "-fPIC", "-shared", str(src), "-o", str(tmp)],
            check=True,
            capture_output=True,
            text=True,
        )
        os.replace(tmp, lib)  # atomic: parallel processes may compile the same skill
    except (OSError, subprocess.CalledProcessError) as exc:
        tmp.unlink(missing_ok=True)
        detail = getattr(exc, "stderr", "") or str(exc)
        msg = f"compiling skill {skill.name!r} to C failed: {detail[-800:]}"
        raise NativeUnavailable(msg) from exc
    finally:
        src.unlink(missing_ok=True)
    return lib


def skill_functions(skill: CompiledSkill, cache_dir: Path | None = None) -> SkillLibrary:
    """The phases' ``start``, ``iter`` and ``guards`` functions compiled to C (once per
    machine, cached by a hash of the generated source); ``NativeUnavailable`` without a C
    compiler. Kept per skill object while it lives (its C source is generated to be hashed,
    ~45 ms for the door's)."""
    key = (id(skill), cache_dir)
    got = _LIBRARIES.get(key)
    if got is not None and got[0]() is skill:
        return got[1]
    lib = _library(skill, cache_dir)
    fns = tuple(
        {k: ca.external(p.functions[k].name(), str(lib)) for k in KINDS} for p in skill.phases
    )
    out = SkillLibrary(lib, fns)
    _LIBRARIES[key] = (weakref.ref(skill), out)
    weakref.finalize(skill, _LIBRARIES.pop, key, None)
    return out


# skill_functions' results by the skill object they were built for (a CompiledSkill holds
# dicts, so it cannot key a WeakKeyDictionary): the entry goes with the skill
_LIBRARIES: dict[tuple[int, Path | None], tuple[weakref.ref, SkillLibrary]] = {}


def _ptr(a: np.ndarray) -> int:
    if not (a.flags["C_CONTIGUOUS"] and a.dtype == np.float64):
        raise ValueError("native buffers must be C-contiguous float64 arrays")
    return a.ctypes.data


class NativeQP:
    """A projector's main QP (proxsuite dense, ``n`` variables, ``m`` rows, Hessian
    ``diag(hdiag)``), solved in ``skill.cpp``, on the projector's own buffers."""

    def __init__(self, n: int, m: int, hdiag, q, cbuf, l, u, max_iter: int, eps_abs: float):
        self._dll = load_skill()
        self._h = np.ascontiguousarray(hdiag, dtype=float)
        self.handle = self._dll.sctc_qp_new(n, m, _ptr(self._h), max_iter, eps_abs)
        if not self.handle:
            raise NativeUnavailable("the native QP could not be created")
        self.x = np.zeros(n)
        self._args = (self.handle, _ptr(q), _ptr(cbuf), _ptr(l), _ptr(u), _ptr(self.x))
        self._solve = self._dll.sctc_qp_solve
        self._free = self._dll.sctc_qp_free

    def solve(self) -> np.ndarray | None:
        """Init (first time, or after a failure) or update, then solve: ``x``, or None if
        the QP did not solve (its warm start is dropped)."""
        return self.x if self._solve(*self._args) else None

    def __del__(self) -> None:
        h = getattr(self, "handle", None)
        if h:
            self._free(h)
            self.handle = None


class RunResult(NamedTuple):
    code: int  # ALL_DONE, or the reason the last cycle went back to Python
    done: int  # cycles completed in C++


class NativeRuntime:
    """``rt`` (bound with ``native=True``) and the control cycle ``nc`` stepped in C++.

    Without ``nc`` the runtime runs alone (its cycles hold the input and the wrench, as
    ``rt.step(user_input)`` does without a measured state). ``native_cycles`` counts the
    cycles completed in C++, ``handed_back`` the cycles returned to Python, by reason.
    """

    def __init__(self, rt: BoundSkill, nc: NativeCycle | None = None) -> None:
        if rt.native is None:
            raise NativeUnavailable("the skill was bound without its compiled functions")
        if rt.cfg.projection.mode != "qp":
            raise NativeUnavailable("the sequential projection (Algorithm 2) runs in Python")
        self.rt, self.nc = rt, nc
        dll = self._dll = load_skill()
        L, cfg = rt.layout, rt.cfg
        pc = cfg.projection
        ints = (ctypes.c_int * 7)(
            L.scalar("t_phase"),
            L.scalar("auto_active"),
            L.scalar("auto_done"),
            L.auto_ds,
            L.scalar("trigger_edge"),
            L.wrench,
            pc.max_sqp_iter,
        )
        reals = np.array(
            [cfg.dt, rt._max_lin2, rt._min_cos, pc.tol, cfg.hard_tol, pc.model_tol, pc.step_tol]
        )
        self._handle = dll.sctc_skill_new(_ptr(rt.P), _ptr(rt.H_prev), ints, _ptr(reals))
        self._free = dll.sctc_skill_free
        self._keep: list = [reals]
        fns = rt.native.functions
        so = ctypes.CDLL(str(rt.native.path))
        self._keep.append(so)
        for i, (ph, pj) in enumerate(zip(rt.skill.phases, rt.projectors)):
            g = rt._guard_arrays[i]
            sym = [
                ctypes.cast(getattr(so, f"{fns[i][k].name()}{suffix}"), ctypes.c_void_p)
                for k in KINDS
                for suffix in ("", "_work")
            ]
            fptr = (ctypes.c_void_p * 6)(*(s.value for s in sym))
            arrays = (
                pj.H_im,
                pj.H_k,
                pj.H_next,
                pj.delta,
                pj.q,
                pj._cbuf,
                pj.l,
                pj.u,
                pj.vh,
                pj.va,
                pj.me,
                g[0],
                g[1],
                g[2],
                pj.native_x,
            )
            aptr = (ctypes.c_void_p * 15)(*(_ptr(a) for a in arrays))
            n_samples = len(ph.autos[0].s) if ph.autos else 0
            if any(len(a.s) != n_samples for a in ph.autos):
                raise NativeUnavailable(f"phase {ph.name!r}: auto profiles of unequal length")
            prof = np.array([a.duration for a in ph.autos] + [x for a in ph.autos for x in a.s])
            self._keep += [fptr, aptr, prof]
            qp = pj.native_qp.handle if pj.native_qp is not None else None
            if dll.sctc_skill_add_phase(
                self._handle,
                fptr,
                aptr,
                qp,
                pj.n,
                pj.m,
                len(ph.transitions),
                len(ph.autos),
                n_samples,
                _ptr(prof) if prof.size else None,
            ):
                raise NativeUnavailable(f"phase {ph.name!r}: a compiled function's signature")
        self.S = np.zeros(N_SLOTS)
        self._S = _ptr(self.S)
        self.native_cycles = 0
        self.native_s = 0.0  # [s] wall time in the compiled calls (run)
        self.handed_back: collections.Counter[str] = collections.Counter()
        self._ptrs: tuple[int | None, int | None, int | None, int | None]
        if nc is not None:
            st = nc.stack
            self._cycle_step = ctypes.cast(nc._dll.sctc_cycle_step, ctypes.c_void_p).value
            self._ptrs = (
                _ptr(nc._H_tar),
                _ptr(st._obs.res[1]),
                _ptr(st._hand_now),
                _ptr(st._hand_goal),
            )
        else:
            self._cycle_step = None
            self._F = rt.P[L.wrench : L.wrench + 6].copy()  # the wrench as it stands
            self._ptrs = (None, _ptr(self._F), None, None)
        self._run = dll.sctc_skill_run

    def __del__(self) -> None:
        h = getattr(self, "_handle", None)
        if h:
            self._free(h)
            self._handle = None

    def ready(self, params) -> bool:
        """True if the control cycle can run natively with ``params`` (NativeCycle.step's
        condition: the stack has taken them, and its first-cycle work is done)."""
        if self.nc is None:
            return True
        st = self.nc.stack
        if params is None or params is not st._params or st._obs_fresh:
            return False
        assert params is not None
        b = params.whole_body
        return st._heading is not None or not (b.enabled and b.hold_heading)

    def run(self, n: int, begun: bool, params=None) -> RunResult:
        """Up to ``n`` cycles of the current phase in C++ (``begun``: the first cycle's input
        and measured state are already read) with the controller ``params``. Afterwards the
        Python runtime's and stack's state is the one the cycles left."""
        rt, nc, S = self.rt, self.nc, self.S
        t0 = time.perf_counter()
        S[S_TIME], S[S_TPHASE], S[S_CYCLE] = rt.time, rt.t_phase, rt.cycle
        H_tar, F, hn, hg = self._ptrs
        if nc is not None:
            st = nc.stack
            S[S_RAMPING] = 1.0 if st._hand_ramping else 0.0
            code = self._run(
                self._handle,
                rt.phase_index,
                n,
                1 if begun else 0,
                self._cycle_step,
                nc._handle,
                params.safety_force,
                0 if st.safety.idle else 1,
                nc._ramp,
                H_tar,
                F,
                hn,
                hg,
                len(st._hand_now),
                self._S,
            )
        else:
            L = rt.layout
            self._F[:] = rt.P[L.wrench : L.wrench + 6]
            code = self._run(
                self._handle,
                rt.phase_index,
                n,
                1 if begun else 0,
                None,
                None,
                0.0,
                0,
                0.0,
                None,
                F,
                None,
                None,
                0,
                self._S,
            )
        done = int(S[S_DONE])
        self.native_s += time.perf_counter() - t0
        self.native_cycles += done
        if code != ALL_DONE:
            self.handed_back[_REASONS.get(code, str(code))] += 1
        rt.time, rt.t_phase, rt.cycle = float(S[S_TIME]), float(S[S_TPHASE]), int(S[S_CYCLE])
        if nc is not None:
            nc.stack._hand_ramping = S[S_RAMPING] != 0.0
        accepted = done + (1 if code == CONTROL else 0)  # cycles whose target C++ accepted
        if accepted:
            rt.accept_native(float(S[S_VIOL]))
        if code == FN_FAILED:
            raise RuntimeError("a compiled function of the skill failed to evaluate")
        if code == -1:
            raise RuntimeError("the compiled control law or observer failed to evaluate")
        if code == -2:
            why = self._dll.sctc_skill_error(self._handle).decode(errors="replace")
            if why or self.nc is None:
                raise RuntimeError(why or "the compiled cycle failed")
            raise self.nc._error(-2)
        return RunResult(code, done)

    def projection(self):
        """The projection result a ``RESULT`` return left (for ``BoundSkill.resume``)."""
        pj, S = self.rt.projectors[self.rt.phase_index], self.S
        status = STATUS[int(S[S_STATUS])]
        on_him = S[S_ONHIM] != 0.0
        if not on_him:
            pj._trust = float(S[S_TRUST])
        return pj.result(pj.H_im if on_him else pj.H_k, int(S[S_ITERS]), float(pj.vh[0]), status)

    def resume(self, code: int):
        """Finish in Python the cycle handed back with ``code`` (TRANSITION, RELAXED or
        RESULT): the ``BoundSkill.resume`` for that point; its ``StepResult``."""
        if code == TRANSITION:
            return self.rt.resume()
        if code == RELAXED:
            return self.rt.resume("relaxed")
        if code == RESULT:
            return self.rt.resume("result", self.projection())
        raise ValueError(f"cycle handed back with {code}: not a runtime stage")
