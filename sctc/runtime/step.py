"""The step API: a compiled skill bound to a world, stepped once per control cycle.

``BoundSkill.step(user_input, measured_state)`` runs, in this order: input validation,
world update (object poses rate-limited by the step bound), phase estimation (guards of
the current phase evaluated at the previous target; after a transition the new phase's
guards are evaluated again in the same cycle, at most ``max_transitions`` times), input
mapping (Algorithm 1) and projection, then the step bound. Nothing raises out of ``step``:
any failure holds the previous target and logs an event.
"""

from __future__ import annotations

import collections
import time
from typing import TYPE_CHECKING

import numpy as np

from sctc.codegen.layout import ParamLayout
from sctc.geometry import spatial
from sctc.geometry.buffers import bind as bind_buffers
from sctc.runtime.io import BindError as BindError
from sctc.runtime.io import Event as Event
from sctc.runtime.io import MeasuredState as MeasuredState
from sctc.runtime.io import RuntimeConfig as RuntimeConfig
from sctc.runtime.io import StepResult as StepResult
from sctc.runtime.io import UserInput as UserInput
from sctc.runtime.io import World as World
from sctc.runtime.io import _pose16
from sctc.runtime.projection import ProjectionResult, Projector

if TYPE_CHECKING:
    from sctc.codegen.compile import CompiledSkill


_DEFAULT = RuntimeConfig()  # a frozen dataclass: one shared default
STEP_MARGIN = 0.8  # share of the step bound used before the hard-row correction


class BoundSkill:
    """A compiled skill bound to a world; call :meth:`step` once per cycle."""

    def __init__(
        self,
        skill: CompiledSkill,
        world: World,
        ee_pose: np.ndarray,
        config: RuntimeConfig = _DEFAULT,
        native: bool = False,
    ):
        self.skill = skill
        self.cfg = config
        L: ParamLayout = skill.layout
        self.layout = L
        missing = [r for r in L.roles if r not in world.objects]
        if missing:
            raise BindError(
                f"skill {skill.name!r} needs object poses for roles {missing}; "
                f"bind them in World(objects={{...}}) (roles: {list(L.roles)})"
            )
        self.P = np.zeros(L.size)
        self.H_prev = _pose16(ee_pose, "ee_pose")
        self.P[L.wheelchair : L.wheelchair + 16] = _pose16(world.wheelchair, "wheelchair pose")
        for r in L.roles:
            self.P[L.object_pose(r) : L.object_pose(r) + 16] = _pose16(
                world.objects[r], f"object {r!r}"
            )
            g = world.grasps.get(r, np.eye(4))
            self.P[L.grasp_pose(r) : L.grasp_pose(r) + 16] = _pose16(g, f"grasp {r!r}")
            self.P[L.grasped_flag(r)] = 1.0 if world.grasped.get(r, r in world.grasps) else 0.0
        self.P[L.scalar("dt")] = config.dt
        self._max_lin2 = config.max_step_m**2
        self._min_cos = float(np.cos(config.max_step_rad))
        self._i_ch = slice(0, L.n_channels)
        self._i_trig = L.scalar("trigger")
        self._i_edge = L.scalar("trigger_edge")
        self._i_t = L.scalar("t_phase")
        self._i_active = L.scalar("auto_active")
        self._i_done = L.scalar("auto_done")
        # native: the phases' functions compiled to C and the main QPs in C++, shared with
        # sctc.native.skill.NativeRuntime (NativeUnavailable if they cannot be built)
        self.native = None
        if native:
            from sctc.native.skill import skill_functions

            self.native = skill_functions(skill)
        fns = self.native.functions if self.native is not None else [None] * len(skill.phases)
        self.projectors = [
            Projector(p, self.P, self.H_prev, config.projection, f, native_qp=native)
            for p, f in zip(skill.phases, fns)
        ]
        self._guards, self._guard_arrays = [], []
        self._drive_goals: dict[int, tuple[np.ndarray, list]] = {}  # phase -> (out, buffer)
        for p, f in zip(skill.phases, fns):
            gf = (f or p.functions)["guards"]
            first = np.zeros(1)
            outs = (first, np.zeros(gf.numel_out(1)), np.zeros(gf.numel_out(2)))
            buf, call = bind_buffers(gf, (self.H_prev, self.P), outs)
            self._guards.append((buf, call, first, outs))
            self._guard_arrays.append(outs)
        self.log: collections.deque[Event] = collections.deque(maxlen=config.log_size)
        self.cycle = 0
        self.time = 0.0
        self._trigger_prev = False
        self._limited = False
        self._world_limited = False
        self._relaxed: tuple[str, ...] = ()
        self._violation = 0.0
        self._fallback: str | None = None
        self._events: list[Event] = []
        self.phase_index = -1
        self._enter(skill.initial, "initial")
        self.log.extend(self._events)
        self._events = []

    # ------------------------------------------------------------------ helpers
    @property
    def phase(self) -> str:
        return self.skill.phases[self.phase_index].name

    @property
    def target_pose(self) -> np.ndarray:
        return self.H_prev.reshape(4, 4, order="F").copy()

    def move_target(self, H: np.ndarray) -> None:
        """Put the target at pose ``H`` (4x4 world), e.g. carried along by the wheelchair."""
        self.H_prev[:] = _pose16(H, "target pose")

    def drive_goal(self) -> np.ndarray | None:
        """Where the current phase's ``auto drive`` parks the chair (4x4 world, from the
        perceived objects), or None if the phase does not drive it."""
        out = self._drive_goals.get(self.phase_index)  # bound once (from numpy: ~40 us a call)
        if out is None:
            f = self.skill.phases[self.phase_index].functions.get("drive_goal")
            if f is None:
                return None
            out = self._drive_goals[self.phase_index] = (np.zeros(16), [])
            out[1].extend(bind_buffers(f, (self.H_prev, self.P), (out[0],)))
        out[1][1]()
        return out[0].reshape(4, 4, order="F").copy()

    def drive_arrived(self, arrived: bool) -> None:
        """The chair stands at the drive's goal (``auto done`` from the next cycle on)."""
        self._drive_done = bool(arrived)

    def guard_values(self) -> tuple[tuple[str, ...], np.ndarray, np.ndarray]:
        """Current phase at the current target: (transition targets, fire 0/1 per
        transition, value of each compared guard expression in depth-first order)."""
        _, call, _, outs = self._guards[self.phase_index]
        call()
        return self.skill.phases[self.phase_index].transitions, outs[1].copy(), outs[2].copy()

    def _event(self, kind: str, detail: str = "") -> None:
        self._events.append(Event(self.cycle, self.time, kind, self.phase, detail))

    def _enter(self, index: int, why: str) -> None:
        self.phase_index = index
        self.t_phase = 0.0
        ph = self.skill.phases[index]
        self._durations = [a.duration for a in ph.autos]
        self._drive_done = False
        self._event("phase_entered", why)

    def _auto(self) -> float:
        """Fill the auto-motion slots of P for this cycle; returns the progress."""
        ph = self.skill.phases[self.phase_index]
        P, t, dt = self.P, self.t_phase, self.cfg.dt
        if ph.drive_timeout is not None:  # the chair parks: done when it stands there
            P[self._i_active] = 0.0 if self._drive_done else 1.0
            P[self._i_done] = 1.0 if self._drive_done else 0.0
            return 1.0 if self._drive_done else 0.0
        if not ph.autos:
            P[self._i_active] = 0.0
            P[self._i_done] = 1.0
            return 1.0
        base = self.layout.auto_ds
        active = False
        for k, prof in enumerate(ph.autos):
            P[base + k] = prof.at(t + dt) - prof.at(t)
            active = active or t < prof.duration
        P[self._i_active] = 1.0 if active else 0.0
        P[self._i_done] = 0.0 if active else 1.0
        return ph.autos[0].at(t + dt)

    def _hold(self, kind: str, detail: str) -> StepResult:
        self._event(kind, detail)
        self._limited = False
        self.t_phase += self.cfg.dt
        return self._result("hold", 0, 1.0)

    def _result(
        self, status: str, iterations: int, progress: float, fallback: str | None = None
    ) -> StepResult:
        ev = tuple(self._events)
        if ev:
            self.log.extend(ev)
            self._events = []
        ph = self.skill.phases[self.phase_index]
        return StepResult(
            self.H_prev.reshape(4, 4, order="F").copy(),
            ph.name,
            ev,
            self._violation,
            self._relaxed,
            iterations,
            status,
            progress,
            ph.terminal,
            ph.controller,
            self._limited,
            fallback,
        )

    # ------------------------------------------------------------------ inputs
    def _read_input(self, user_input) -> str | None:
        """Write channels/trigger into P; returns a rejection reason or None."""
        n = self.layout.n_channels
        try:
            if isinstance(user_input, UserInput):
                vals = [float(v) for v in user_input.channels]
                trig = float(user_input.trigger)
                if len(vals) != n:
                    return f"expected {n} channels, got {len(vals)}"
            else:
                if isinstance(user_input, np.ndarray):
                    user_input = user_input.ravel().tolist()
                vals = [float(v) for v in user_input]
                if len(vals) == n:
                    trig = 0.0
                elif len(vals) == n + 1:
                    trig = vals.pop()
                else:
                    return f"expected {n} channels (+ trigger), got {len(vals)} values"
        except (TypeError, ValueError) as e:
            return f"unreadable input {user_input!r}: {e}"
        for v in vals:
            if not -1.0 <= v <= 1.0:  # also false for NaN
                return f"channel not a finite value in [-1, 1]: {vals}"
        if trig != 0.0 and trig != 1.0:
            return f"trigger must be 0 or 1, got {trig}"
        self.P[self._i_ch] = vals
        pressed = trig > 0.5
        self.P[self._i_trig] = trig
        self.P[self._i_edge] = 1.0 if (pressed and not self._trigger_prev) else 0.0
        self._trigger_prev = pressed
        return None

    def _read_state(self, s: MeasuredState) -> None:
        L, P = self.layout, self.P
        if s.wrench is not None:
            w = np.asarray(s.wrench, dtype=float).ravel()
            if w.shape == (6,) and np.isfinite(w).all():
                P[L.wrench : L.wrench + 6] = w
            else:
                self._event("world_rejected", f"wrench {w.tolist()}")
        if s.grasped:
            for r, v in s.grasped.items():
                if r in L.roles:
                    P[L.grasped_flag(r)] = 1.0 if v else 0.0
        if s.grasps:
            for r, H in s.grasps.items():
                if r in L.roles:
                    self._set_pose(L.grasp_pose(r), H, f"grasp {r}", limit=False)
        if s.objects:
            limited = False
            for r, H in s.objects.items():
                if r in L.roles:
                    limited |= self._set_pose(L.object_pose(r), H, f"object {r}", limit=True)
            if limited and not self._world_limited:
                self._event("world_limited", "object pose jump limited by the step bound")
            self._world_limited = limited
        if s.wheelchair is not None:
            self._set_pose(L.wheelchair, s.wheelchair, "wheelchair", limit=True)

    def _set_pose(self, i: int, H, what: str, limit: bool) -> bool:
        H = np.asarray(H, dtype=float)
        if H.shape == (4, 4) and H.T.tobytes() == self.P[i : i + 16].tobytes():
            return False  # as it is, to the bit (what a step to it would leave)
        if H.shape != (4, 4) or not np.isfinite(H).all():
            self._event("world_rejected", f"{what}: not a finite 4x4 pose")
            return False
        cur = self.P[i : i + 16].reshape(4, 4, order="F")
        if limit:
            new, lim = spatial.limit_step(cur, H, self.cfg.max_step_m, self.cfg.max_step_rad)
        else:
            new, lim = H, False
        self.P[i : i + 16] = new.ravel(order="F")
        return lim

    # ------------------------------------------------------------------ FSM
    def _estimate_phase(self) -> None:
        for n in range(self.cfg.max_transitions + 1):
            self.P[self._i_t] = self.t_phase
            self._auto()
            ph = self.skill.phases[self.phase_index]
            if not ph.transitions:
                return
            _, call, first, _ = self._guards[self.phase_index]
            call()
            hit = int(first[0]) - 1
            if hit < 0:
                return
            if n == self.cfg.max_transitions:
                self._event(
                    "livelock",
                    f"more than {self.cfg.max_transitions} transitions in one cycle; "
                    f"staying in {self.phase!r}; check the guards for a cycle",
                )
                return
            target = ph.transitions[hit]
            self._enter(self.skill.phase_index(target), f"from {ph.name}")
            self.P[self._i_edge] = 0.0  # a trigger press fires at most one transition

    # ------------------------------------------------------------------ hard rows
    def _recover(self, pj: Projector, res: ProjectionResult) -> tuple[ProjectionResult, str]:
        """The projection ended off the hard rows (iteration cap, a QP status other than
        solved, or a wrong answer): more SQP iterations within the time budget, then a
        hard-rows-only restoration from the result, else the previous target."""
        tol, pc = self.cfg.hard_tol, self.cfg.projection
        start = res.H.copy()
        if res.status in ("solved", "max_iter") and not res.relaxed:
            budget = pc.extra_budget_s
            deadline = None if budget is None else time.perf_counter() + budget
            more = pj.resume(res.iterations, deadline)
            if more.violation <= tol and not more.relaxed:
                return more, "iterations"
            start = more.H.copy()
        fixed = pj.correct_hard(start, pc.restore_iter)
        if fixed is not None and fixed.violation <= tol:
            its = res.iterations + fixed.iterations
            return fixed._replace(status=res.status, iterations=its), "restoration"
        return res, "last_feasible"

    def _bound_step(
        self, pj: Projector, res: ProjectionResult
    ) -> tuple[np.ndarray, float, bool, int | None]:
        """Apply the step bound to the projection ``res``: (pose, hard violation, limited,
        QPs of the correction or None). A cut move is clipped with a margin and pulled back
        onto the hard rows; a smaller margin is tried if the correction leaves the bound."""
        H, Hp = res.H, self.H_prev
        dp = H[12:15] - Hp[12:15]
        lin2 = float(dp @ dp)
        # trace(R_prev^T R) (entries 3 and 7 are the zero bottom row)
        c = 0.5 * (float(H[:11] @ Hp[:11]) - 1.0)
        if lin2 <= self._max_lin2 and c >= self._min_cos:
            return H.copy(), res.violation, False, None
        if not self._limited:
            self._event("step_limited", f"requested {lin2**0.5:.4g} m")
        A = Hp.reshape(4, 4, order="F").copy()
        B = H.reshape(4, 4, order="F").copy()  # H views the projector's buffers
        mlin, mang = self.cfg.max_step_m, self.cfg.max_step_rad
        its = 0
        for margin in (STEP_MARGIN, STEP_MARGIN / 4):
            # clip with a margin, then pull the clipped pose back onto the hard rows
            Hc, _ = spatial.limit_step(A, B, margin * mlin, margin * mang)
            fixed = pj.correct_hard(Hc.ravel(order="F"))
            if fixed is None:
                continue
            its += fixed.iterations
            Hf, cut = spatial.limit_step(A, fixed.H.reshape(4, 4, order="F"), mlin, mang)
            if not cut:
                return Hf.ravel(order="F"), fixed.violation, True, its
        Hf, _ = spatial.limit_step(A, B, mlin, mang)
        H_cut = Hf.ravel(order="F")
        return H_cut, pj.violation_at(H_cut, res.relaxed), True, None

    # ------------------------------------------------------------------ step
    def step(self, user_input, measured_state: MeasuredState | None = None) -> StepResult:
        """One control cycle: input, world update, phase, mapping, projection, step bound.

        Args:
            user_input: a ``UserInput`` (channels in [-1, 1], trigger), or the channels
                (and the trigger last) as a sequence.
            measured_state: what the robot measured this cycle (wrench, object poses,
                grasps, the wheelchair); None keeps the last.

        Returns:
            The ``StepResult``: the target pose, the phase, this cycle's events, the
            violation, the status. Never raises: a failure holds the last target and says
            so in an event.
        """
        if not self.begin(user_input, measured_state):
            return self._result("hold", 0, 1.0)
        return self.resume()

    def begin(self, user_input, measured_state: MeasuredState | None = None) -> bool:
        """A cycle's start: the clock, the input and the measured state read. False if the
        input was rejected (the cycle then holds: :meth:`step` returns that result)."""
        self.cycle += 1
        self.time += self.cfg.dt
        try:
            bad = self._read_input(user_input)
            if bad is not None:
                self._event("input_rejected", bad)
                self._limited = False
                self.t_phase += self.cfg.dt
                return False
            if measured_state is not None:
                self._read_state(measured_state)
            return True
        except Exception as e:  # noqa: BLE001 - step must never raise
            self._event("hold", f"internal error: {type(e).__name__}: {e}")
            self._limited = False
            self.t_phase += self.cfg.dt
            return False

    def accept_native(self, violation: float) -> None:
        """The compiled cycle accepted targets (``sctc.native.skill``): what the Python step
        records for a cycle with nothing rare in it."""
        self._violation = violation
        self._limited = False
        self._relaxed = ()
        self._fallback = None

    def resume(self, stage: str = "estimate", res: ProjectionResult | None = None) -> StepResult:
        """The rest of a begun cycle. ``stage``: "estimate" (from the phase estimation),
        "relaxed" (the phase's first QP failed: relaxation) or "result" (``res`` is the
        projection's result); the compiled cycle hands a cycle over at these points."""
        try:
            if stage == "estimate":
                self._estimate_phase()
            self.P[self._i_t] = self.t_phase
            progress = self._auto()
            pj = self.projectors[self.phase_index]
            if stage == "relaxed":
                res = pj._relaxed_sqp()
            elif res is None:
                res = pj.project()
            if not np.isfinite(res.H @ res.H):
                return self._hold("hold", f"non-finite projection ({res.status})")
            if res.relaxed != self._relaxed:
                if res.relaxed:
                    self._event("constraint_relaxed", ", ".join(res.relaxed))
                self._relaxed = res.relaxed
            fallback = None
            # the paper's sequential Algorithm 2 is kept as it is, for comparison
            tol = np.inf if res.status == "sequential" else self.cfg.hard_tol
            if res.violation > tol and res.status != "failed":
                res, fallback = self._recover(pj, res)
            if fallback == "last_feasible":
                H_new, v_new, limited = None, 0.0, False
            else:
                H_new, v_new, limited, its = self._bound_step(pj, res)
                if its is not None:
                    res = res._replace(status="bounded", iterations=res.iterations + its)
            if H_new is None or v_new > tol:
                # the candidate is off the hard rows: keep the previous target if it holds
                # them; else (a phase entered off its constraints) accept only progress
                v_old = pj.violation_at(self.H_prev, res.relaxed)
                if H_new is not None and v_old > tol and v_new < v_old:
                    fallback = "approach"
                else:
                    fallback = "last_feasible"
                    H_new, v_new = None, v_old
            if H_new is not None:
                self.H_prev[:] = H_new
            self._violation = v_new
            self._limited = limited
            if fallback != self._fallback and fallback is not None:
                self._event(
                    "hard_fallback",
                    f"{fallback}: projection ended {res.status} with hard violation {v_new:.2g}",
                )
            self._fallback = fallback
            self.t_phase += self.cfg.dt
            return self._result(res.status, res.iterations, progress, fallback)
        except Exception as e:  # noqa: BLE001 - step must never raise
            try:
                return self._hold("hold", f"internal error: {type(e).__name__}: {e}")
            except Exception:  # noqa: BLE001
                return StepResult(
                    self.target_pose, "?", (), float("nan"), (), 0, "hold", 0.0, None, {}
                )


def bind(
    skill: CompiledSkill,
    world: World,
    ee_pose: np.ndarray,
    config: RuntimeConfig = _DEFAULT,
    native: bool = False,
) -> BoundSkill:
    """Bind a compiled skill to a world, ready to step.

    Args:
        skill: the compiled skill.
        world: the objects' poses by role (and the grasps, the wheelchair, what is held).
        ee_pose: the end-effector target to start from (4x4 world pose [m]).
        config: the cycle's period and step bounds, the projection's settings.
        native: evaluate the phases' functions compiled to C and solve the main QPs in
            C++, as ``sctc.native.skill.NativeRuntime`` needs.

    Returns:
        The ``BoundSkill``: call its ``step`` once per control cycle.

    Raises:
        BindError: a role has no pose in ``world``; the message lists the missing ones.
        NativeUnavailable: ``native`` and the compiled functions cannot be built.
    """
    return BoundSkill(skill, world, ee_pose, config, native)
