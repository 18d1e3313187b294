"""Projection of ``H_im`` onto a phase's active constraints.

Mode ``qp`` (default): SQP on ``min ||W (delta - delta_im)||^2`` subject to the linearised
rows, each QP solved by one warm-started proxsuite dense QP object per phase. Hard rows are
QP rows; soft rows get a slack with their weight (priority levels scale it by
``PRIORITY_GAIN``). When the hard rows are infeasible, hard constraints are relaxed
(turned into heavily weighted soft rows) lowest priority first, later-declared first among
equals, until the QP solves; then those not in the conflict are taken back (highest
priority first), and the relaxed names are reported.

Full SQP steps are taken until the linearisation predicts the rows poorly (model error
above a quarter of the step); then the trust radius (largest step component) halves. This
is the only globalisation (no line search), so a large nonlinear move may end at the cap
(status ``max_iter``; the step bound and the runtime's hard-row correction then apply).
SQP stops when the hard rows hold within ``tol`` and either every row holds, or the
linearisation predicted the rows at the new point within ``model_tol`` (the soft compromise
is then first-order optimal), or the step fell below ``step_tol``; else after
``max_sqp_iter`` QPs (status ``max_iter``). If no QP is needed (``H_im`` already satisfies
every row) the input is returned unchanged (status ``free``).

Mode ``sequential``: the paper's Algorithm 2 with the same compiled rows; each constraint
in turn is enforced by a minimum-norm Gauss-Newton correction, ignoring the others.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, NamedTuple

import numpy as np
import proxsuite

from sctc.geometry.buffers import bind

if TYPE_CHECKING:
    from sctc.codegen.compile import CompiledPhase


BIG = 1e20  # an infinite bound for proxsuite
_SOLVED = proxsuite.proxqp.QPSolverOutput.PROXQP_SOLVED


@dataclass(frozen=True)
class ProjectionConfig:
    """Solver settings. ``tol`` [m or rad] is the accepted hard-row violation."""

    mode: str = "qp"  # "qp" or "sequential"
    tol: float = 1e-7
    max_sqp_iter: int = 8
    max_qp_iter: int = 100
    eps_abs: float = 1e-9
    relax_weight: float = 1e4
    step_tol: float = 1e-10  # [m, rad] SQP step below which soft compromises are converged
    model_tol: float = 1e-7  # [m, rad] linearisation error accepted for soft compromises
    extra_sqp_iter: int = 32  # first fallback: more SQP iterations for a result off the hard rows
    # [s] wall-time budget of those extra iterations, or None: bounded by their count only,
    # so that a run does not depend on the machine's speed (a study's seeds reproduce; the
    # compiled and the Python cycle agree bit for bit). Set it on a real-time target.
    extra_budget_s: float | None = None
    restore_iter: int = 32  # second fallback: hard-rows-only restoration iterations


class ProjectionResult(NamedTuple):
    H: np.ndarray  # 16-vector, column-major 4x4 (a view of the projector's buffer)
    iterations: int  # QP solves
    violation: float  # worst hard-row violation left (relaxed rows excluded)
    relaxed: tuple[str, ...]  # constraints that gave way this cycle
    status: str  # "free", "solved", "relaxed", "max_iter", "failed"


def make_qp(n: int, m: int, cfg: ProjectionConfig) -> proxsuite.proxqp.dense.QP:
    """A proxsuite dense QP (``n`` variables, ``m`` two-sided rows) with safe settings:
    duality-gap check on, bounded iterations, warm start from the previous result."""
    qp = proxsuite.proxqp.dense.QP(n, 0, m)
    s = qp.settings
    s.check_duality_gap = True
    s.max_iter = cfg.max_qp_iter
    s.max_iter_in = 50
    s.eps_abs = cfg.eps_abs
    s.eps_rel = 0.0
    s.eps_duality_gap_abs = cfg.eps_abs
    s.eps_duality_gap_rel = 0.0
    s.verbose = False
    s.initial_guess = proxsuite.proxqp.InitialGuess.WARM_START_WITH_PREVIOUS_RESULT
    return qp


class Projector:
    """Hot-path projection for one phase. Not thread-safe; one per bound skill and phase."""

    def __init__(
        self,
        phase: CompiledPhase,
        P: np.ndarray,
        H_prev: np.ndarray,
        config: ProjectionConfig,
        functions: dict | None = None,
        native_qp: bool = False,
    ):
        """``P`` and ``H_prev`` are the caller's arrays, read on every :meth:`project`.

        ``functions``: the phase's ``start`` and ``iter`` compiled (``casadi.external``),
        used instead of the phase's own; ``native_qp``: the main QP solved by
        ``sctc.native.skill.NativeQP`` (the compiled runtime cycle shares it).
        """
        self.phase = phase
        self.cfg = config
        self.m = m = len(phase.rows)
        self.n = n = 6 + phase.n_soft
        self.P = P
        self.H_prev = H_prev
        self.H_im = np.zeros(16)
        self.H_k = np.zeros(16)
        self.H_next = np.zeros(16)
        self.delta = np.zeros(6)
        self.q = np.zeros(n)
        self._cbuf = np.zeros(m * n)
        self.C = self._cbuf.reshape(n, m).T  # F-ordered view of CasADi's column-major output
        self.l = np.zeros(m)
        self.u = np.zeros(m)
        self.vh = np.zeros(1)
        self.va = np.zeros(1)
        self.me = np.zeros(1)
        f = functions or phase.functions
        self._start_buf, self._start = bind(
            f["start"],
            (self.H_prev, self.P),
            (self.H_im, self.q, self._cbuf, self.l, self.u, self.vh, self.va, self.me),
        )
        self._iter_buf, self._iter = bind(
            f["iter"],
            (self.H_k, self.delta, self.H_im, self.P),
            (self.H_next, self.q, self._cbuf, self.l, self.u, self.vh, self.va, self.me),
        )
        self.hard = np.array([r.hard for r in phase.rows], dtype=bool)
        self._trust = np.inf
        self.Q = np.diag(phase.hessian)
        self.native_qp = None
        self.native_x = np.zeros(n)
        if native_qp and m:
            from sctc.native.skill import NativeQP

            self.native_qp = NativeQP(
                n,
                m,
                phase.hessian,
                self.q,
                self._cbuf,
                self.l,
                self.u,
                config.max_qp_iter,
                config.eps_abs,
            )
            self.native_x = self.native_qp.x
        self.qp = self._make_qp(n, m)
        self._qp_ready = False
        self._relaxed_qps: dict[tuple[int, ...], proxsuite.proxqp.dense.QP] = {}
        # hard constraints in relaxation order: lowest priority first, later-declared first
        hard_c = {r.index: r.priority for r in phase.rows if r.hard}
        self.relax_order = sorted(hard_c, key=lambda i: (hard_c[i], -i))

    def result(self, H: np.ndarray, iters: int, violation: float, status: str) -> ProjectionResult:
        """A projection's result as this projector reports it (the compiled runtime's too)."""
        return ProjectionResult(H, iters, violation, (), status)

    def _make_qp(self, n: int, m: int) -> proxsuite.proxqp.dense.QP:
        return make_qp(n, m, self.cfg)

    # ------------------------------------------------------------------ modes
    def project(self) -> ProjectionResult:
        """Map and project: reads ``self.H_prev`` and ``self.P`` (filled by the caller)."""
        self._start()
        if self.cfg.mode == "sequential":
            return self._sequential()
        if self.va[0] <= self.cfg.tol:
            return ProjectionResult(self.H_im, 0, float(self.vh[0]), (), "free")
        return self._sqp()

    def _take(self, x: np.ndarray) -> bool:
        """Copy the QP step into ``delta``, scaled into the trust radius; True if scaled."""
        d = self.delta
        d[:] = x[:6]
        big = float(np.abs(d).max())
        if big <= self._trust:
            return False
        d *= self._trust / big
        return True

    def _update_trust(self, vh_before: float) -> None:
        """Shrink the trust radius when the linear model predicted the rows poorly, or when
        the step took the iterate further off the hard rows than it was (``vh_before``)."""
        big = float(np.abs(self.delta).max())
        if self.me[0] > 0.25 * big or (vh_before > self.cfg.tol and self.vh[0] > vh_before):
            self._trust = 0.5 * big

    def _solve(self) -> np.ndarray | None:
        if self.native_qp is not None:
            return self.native_qp.solve()
        qp = self.qp
        if self._qp_ready:
            qp.update(g=self.q, C=self.C, l=self.l, u=self.u)
        else:
            qp.init(self.Q, self.q, None, None, self.C, self.l, self.u)
            self._qp_ready = True
        qp.solve()
        r = qp.results
        x = r.x
        if r.info.status != _SOLVED or not np.isfinite(x @ x):
            self._qp_ready = False  # a failed solve poisons the warm start: re-init next time
            return None
        return x

    def _sqp(self) -> ProjectionResult:
        self.H_k[:] = self.H_im
        self._trust = np.inf
        return self._sqp_loop(0, self.cfg.max_sqp_iter, None)

    def _sqp_loop(self, it: int, cap: int, deadline: float | None) -> ProjectionResult:
        """SQP iterations from ``H_k`` (whose rows are in the QP buffers) until converged or
        ``cap`` QPs in all (``it`` done already), or past ``deadline`` (perf_counter [s])."""
        cfg = self.cfg
        tol, vh, va, delta, Hk, Hn = cfg.tol, self.vh, self.va, self.delta, self.H_k, self.H_next
        first = it
        while it < cap:
            if deadline is not None and it > first and time.perf_counter() > deadline:
                break
            x = self._solve()
            it += 1
            if x is None:
                if it == 1:
                    return self._relaxed_sqp()
                break
            before = float(vh[0])
            damped = self._take(x)
            self._iter()
            self._update_trust(before)
            Hk[:] = Hn
            if vh[0] <= tol and (
                va[0] <= tol
                or (not damped and self.me[0] <= cfg.model_tol)
                or np.abs(delta).max() <= cfg.step_tol
            ):
                return ProjectionResult(Hk, it, float(vh[0]), (), "solved")
        status = "max_iter" if self.vh[0] > cfg.tol else "solved"
        return ProjectionResult(self.H_k, it, float(self.vh[0]), (), status)

    def resume(self, done: int, deadline: float | None = None) -> ProjectionResult:
        """More SQP iterations after :meth:`project` ended off the hard rows (``done`` QPs
        so far): up to ``extra_sqp_iter`` more, stopping past ``deadline`` (perf_counter [s],
        None: no time limit)."""
        return self._sqp_loop(done, done + self.cfg.extra_sqp_iter, deadline)

    def correct_hard(self, Hc: np.ndarray, max_iter: int | None = None) -> ProjectionResult | None:
        """Nearest pose to ``Hc`` (16-vector) that satisfies the hard rows, soft rows ignored.

        Used after the step bound clipped a projection (the clipped pose is pulled back onto
        the hard constraints by a small correction) and as the feasibility restoration of a
        result off the hard rows. At most ``max_iter`` QPs (default ``max_sqp_iter``).
        Returns None if that fails.
        """
        if self.cfg.mode != "qp" or not self.m or not self.hard.any():
            return None
        cfg = self.cfg
        cap = cfg.max_sqp_iter if max_iter is None else max_iter
        soft = ~self.hard
        self.H_im[:] = Hc
        self.H_k[:] = Hc
        self._trust = np.inf
        self.delta[:] = 0.0
        self._iter()
        it = 0
        while True:
            if self.vh[0] <= cfg.tol:
                return ProjectionResult(self.H_k, it, float(self.vh[0]), (), "bounded")
            if it >= cap:
                return None
            self.l[soft] = -BIG
            self.u[soft] = BIG
            x = self._solve()
            it += 1
            if x is None:
                return None
            before = float(self.vh[0])
            self._take(x)
            self._iter()
            self._update_trust(before)
            self.H_k[:] = self.H_next

    def violation_at(self, H: np.ndarray, skip: tuple[str, ...] = ()) -> float:
        """Worst hard-row violation at the 16-vector pose ``H`` [m or rad], leaving out the
        constraints named in ``skip`` (relaxed ones). Overwrites the QP buffers."""
        if not self.m:
            return 0.0
        self.H_k[:] = H
        self.delta[:] = 0.0
        self._iter()
        if not skip:
            return float(self.vh[0])
        names = self.phase.constraints
        keep = self.hard & np.array([names[r.index] not in skip for r in self.phase.rows])
        return self._viol(keep)

    # ------------------------------------------------------------------ relaxation
    def _solve_relaxed(self, rows: tuple[int, ...]) -> np.ndarray | None:
        k = len(rows)
        E = np.zeros((self.m, k))
        for j, i in enumerate(rows):
            E[i, j] = 1.0
        C = np.hstack([self.C, E])
        q = np.concatenate([self.q, np.zeros(k)])
        qp = self._relaxed_qps.get(rows)
        if qp is None:
            qp = self._make_qp(self.n + k, self.m)
            Q = np.diag(np.concatenate([self.phase.hessian, np.full(k, 2 * self.cfg.relax_weight)]))
            qp.init(Q, q, None, None, C, self.l, self.u)
            self._relaxed_qps[rows] = qp
        else:
            qp.update(g=q, C=C, l=self.l, u=self.u)
        qp.solve()
        x = qp.results.x
        if qp.results.info.status != _SOLVED or not np.isfinite(x).all():
            del self._relaxed_qps[rows]  # a failed solve poisons the warm start
            return None
        return x

    def _relaxed_sqp(self) -> ProjectionResult:
        """Hard rows conflict: relax lowest-priority constraints until the QP solves."""
        rows_of = {
            ci: tuple(i for i, r in enumerate(self.phase.rows) if r.index == ci)
            for ci in self.relax_order
        }
        relaxed: list[int] = []
        x = None

        def rows_for(cs: list[int]) -> tuple[int, ...]:
            return tuple(sorted(i for c in cs for i in rows_of[c]))

        for ci in self.relax_order:
            relaxed.append(ci)
            x = self._solve_relaxed(rows_for(relaxed))
            if x is not None:
                break
        if x is not None and len(relaxed) > 1:
            # give way minimally: take back each relaxed constraint, highest priority first,
            # that the others leave room for (relaxing in order over-relaxes: a low-priority
            # constraint tried first may not have been in the conflict at all)
            for ci in sorted(relaxed[:-1], key=self.relax_order.index, reverse=True):
                trial = [c for c in relaxed if c != ci]
                xt = self._solve_relaxed(rows_for(trial))
                if xt is not None:
                    relaxed, x = trial, xt
            x = self._solve_relaxed(rows_for(relaxed))  # the QP state of the final set
        rows = rows_for(relaxed)
        names = tuple(self.phase.constraints[c] for c in relaxed)
        if x is None:  # even the fully relaxed QP failed: hold the previous target
            return ProjectionResult(self.H_prev, 1, float(self.vh[0]), names, "failed")
        self._trust = np.inf
        keep = self.hard.copy()
        for i in rows:
            keep[i] = False
        it = 1
        while True:
            self._take(x)
            self._iter()
            self._update_trust(0.0)  # relaxed rows may legitimately grow
            np.copyto(self.H_k, self.H_next)
            viol = self._viol(keep)
            if it >= self.cfg.max_sqp_iter or np.abs(self.delta).max() <= self.cfg.step_tol:
                break
            x = self._solve_relaxed(rows)
            it += 1
            if x is None:
                break
        return ProjectionResult(self.H_k, it, viol, names, "relaxed")

    def _viol(self, mask: np.ndarray) -> float:
        if not mask.any():
            return 0.0
        v = np.maximum(np.maximum(self.l[mask], -self.u[mask]), 0.0)
        return float(v.max())

    # ------------------------------------------------------------------ Algorithm 2
    def _sequential(self) -> ProjectionResult:
        """Each constraint in declaration order, as if it were alone (the paper's Alg. 2)."""
        np.copyto(self.H_k, self.H_im)
        w = np.array(self.phase.hessian[:6]) / 2.0
        winv = 1.0 / w
        self.delta[:] = 0.0
        self._iter()  # rows at H_k (delta = 0)
        it = 0
        for ci in range(len(self.phase.constraints)):
            rows = np.array([r.index == ci for r in self.phase.rows])
            for _ in range(self.cfg.max_sqp_iter):
                # needed change of each row: into [lo, hi]; l = lo - g, u = hi - g
                need = np.clip(0.0, self.l[rows], self.u[rows])
                if np.abs(need).max(initial=0.0) <= self.cfg.tol:
                    break
                J = self.C[rows, :6]
                act = np.abs(need) > 0
                Ja, r = J[act], need[act]
                A = (Ja * winv) @ Ja.T
                self.delta[:] = winv * (Ja.T @ np.linalg.lstsq(A, r, rcond=None)[0])
                self._iter()
                np.copyto(self.H_k, self.H_next)
                self.delta[:] = 0.0
                self._iter()
                it += 1
        return ProjectionResult(self.H_k, it, float(self.vh[0]), (), "sequential")
