"""An episode's cycles on the compiled cycle: the ones between the user's commands, the
perception and the log run in C++ (``sctc.native``: the skill's runtime, manual control, the
controller stack, MuJoCo), many per call; a cycle the C++ hands back is finished in Python
at the exact point it stopped, so either path leaves the same state, bit for bit.

:class:`CompiledCycles` holds that half of :class:`~sctc.episode.episode.Episode`.
"""

from __future__ import annotations

import math

from sctc.episode.state import EpisodeState
from sctc.native.skill import ALL_DONE, CONTROL, NOT_BEGUN, S_VIOLMAX, WARNING
from sctc.runtime import MeasuredState, UserInput
from sctc.sim.liquid import BLOCK_STEPS


class CompiledCycles(EpisodeState):
    """The compiled half of an episode's cycle (a mixin of ``Episode``, on its state)."""

    def _tick(self, k: int) -> bool:
        """Python has work at cycle ``k``: the user's command, perception, the log, the
        progress report."""
        return (
            k % self._user_every == 0
            or k % self._perc_every == 0
            or k % self._log_every == 0
            or (self.progress_cb is not None and k % self._prog_every == 0)
        )

    def _chunk(self, n: int) -> int:
        """How many of the next ``n`` cycles may run compiled: none that is a tick, past the
        settling time or past the timeout, nor past the liquid's next exchange point."""
        k0 = self.k
        n = min(n, self.steps - k0)
        m = 0
        while m < n and not self._tick(k0 + m):
            if self._settle_until is not None and (k0 + m) * self.dt >= self._settle_until:
                break
            m += 1
        return m

    def _native_ok(self) -> bool:
        return (
            self._nrt is not None
            and not self.finished
            and self.drive is None
            and not self.hold
            and not self._base.active
            and self.renderer is None
            and self.rerun is None
            and self.params is not None
            and self._nrt.ready(self.params)
        )

    # ------------------------------------------------------------------ manual, compiled
    def _manual_ok(self) -> bool:
        # ``_manual_native``: manual control, with its compiled cycle
        return (
            self._manual_native
            and not self.finished
            and not self.hold
            and self.renderer is None
            and self.rerun is None
            and self.params is not None
            and self.manual_ctl is not None
            and self.params is self.manual_ctl.params()
            and self._nc is not None
            and self._nc.ready(self.params)
        )

    def _manual_chunk(self, n: int) -> None:
        """Cycles ``k .. k+n-1`` (none of them a tick) of manual control in C++: the
        target's ride and motion, the chair's drive, the control cycle. A cycle the C++
        hands back is finished (or run) here, and the chunk goes on while it can."""
        self._synced = True
        try:
            self._manual_cycles(n)
        finally:
            if not self._synced:
                self._manual_sync()

    def _manual_cycles(self, n: int) -> None:
        nc, mc, liquid = self._nc, self.manual_ctl, self.sim.liquid
        assert nc is not None and mc is not None
        e = math.sqrt(sum(c * c for c in self.channels)) * self.dt
        phase = self.phase
        while n > 0 and not self.finished:
            assert self.params is not None  # _manual_ok() holds at each cycle
            m = self._liquid_span(n, nc)
            x1 = min(1.0, max(-1.0, float(mc.law.args[3][0])))
            flips = (x1 > 0.5 and not mc.closed) or (x1 < -0.5 and mc.closed)
            sampled = liquid is not None and nc.sample(True)
            try:
                rc, done = nc.manual_run(
                    m,
                    self.k,
                    mc.dead_until,
                    mc.mode == "fingers" and flips,
                    mc.mode == "wheelchair",
                    self.params,
                )
            finally:
                if sampled:
                    nc.sample(False)
            if done:
                pt = self.phase_time.get(phase, 0.0)
                for _ in range(done):
                    self.effort += e
                    pt += self.dt
                self.phase_time[phase] = pt
                if sampled:
                    assert liquid is not None
                    liquid.after_steps(done)
                elif liquid is not None:
                    for _ in range(done):
                        liquid.after_step()
                self.k += done
                n -= done
                self._synced = False
            if rc == 0:
                if liquid is not None:
                    self.sim.check_warnings()
                continue
            if rc == 2:  # the warning is the last completed cycle's, as in step()
                self.k -= 1
                self.sim.check_warnings()
                self.k += 1
                if not self._manual_ok():
                    return
                continue
            self._manual_sync()
            self._synced = True
            if rc == 3:  # a live cycle would open or close the hand: Python's
                self.step()
            else:  # rc == 1: the law ran, the safety monitor decides
                state = self.sim.state()
                self._H_chair_prev = state.H_chair
                out = nc.decide(self.params, phase)
                self.effort += e
                self._control(self.params, state, self._ch, self._trigger, self.cmd, out)
                if not self.finished:
                    self.k += 1
            n -= 1
            if not self._manual_ok():
                return

    def _override(self, out):
        """``BaseOverride.apply`` for a cycle the compiled cycle hands back to Python."""
        return self._base.apply(out, self.stack, self.drive, self.hold, self.dt)

    def _manual_sync(self) -> None:
        """The compiled manual cycles' state as the Python cycle would have left it."""
        nc, mc, b = self._nc, self.manual_ctl, self._base.state
        assert nc is not None and mc is not None
        base = mc.law.res[1]
        mc.base = (float(base[0]), float(base[1]))
        self.drive = mc.base if b[3] != 0.0 else None
        H_chair = mc.law.args[1].copy()
        self._H_chair_last = self._H_chair_prev = H_chair
        self.H_tar = mc.H
        out = self.out = nc.output()  # its base: the override's, where it drove the chair
        self.wrench = out.wrench

    def _native_chunk(self, n: int) -> None:
        """Cycles ``k .. k+n-1`` (none of them a tick) in C++; a cycle handed back to Python
        is finished here, and the chunk goes on while the compiled cycle can run."""
        nrt, liquid = self._nrt, self.sim.liquid
        assert nrt is not None and nrt.nc is not None
        e = math.sqrt(sum(c * c for c in self.channels)) * self.dt
        while n > 0 and not self.finished:
            params = self.params
            m = self._liquid_span(n, nrt.nc)
            sampled = liquid is not None and nrt.nc.sample(True)
            try:
                res = nrt.run(m, False, params)
            finally:
                if sampled:
                    nrt.nc.sample(False)
            self._native_done(res.done, e, sampled)
            self.k += res.done
            n -= res.done
            if res.code == ALL_DONE:
                continue
            if res.code == WARNING:
                self.k -= 1  # the warning is the last completed cycle's, as in step()
                self.sim.check_warnings()
                self.k += 1
                if not self._native_ok():
                    return
                continue
            self.effort += e
            self._sync()
            self._finish_cycle(res.code)
            if self.finished:
                return
            self.k += 1
            n -= 1
            if not self._native_ok():
                return

    def _liquid_span(self, n: int, nc) -> int:
        """How many of ``n`` cycles one compiled call may run with the co-simulated liquid:
        to its block's end where the compiled cycle takes the liquid's samples, one at a
        time while a container is parked, else to the next sample."""
        liquid = self.sim.liquid
        if liquid is None:
            return n
        if liquid._parked:
            return 1
        if nc._liquid is liquid:
            return min(n, BLOCK_STEPS - liquid.k % BLOCK_STEPS)
        return min(n, liquid.sub - liquid.k % liquid.sub)

    def _native_done(self, done: int, effort: float, sampled: bool = False) -> None:
        """Book ``done`` cycles the compiled cycle completed (of the phase ``self.phase``);
        ``sampled``: it took the liquid's samples of them."""
        if not done:
            return
        sim, nrt = self.sim, self._nrt
        assert nrt is not None
        self.max_viol = max(self.max_viol, float(nrt.S[S_VIOLMAX]))
        pt = self.phase_time.get(self.phase, 0.0)
        for _ in range(done):
            self.effort += effort
            pt += self.dt
        self.phase_time[self.phase] = pt
        if sampled:
            assert sim.liquid is not None
            sim.liquid.after_steps(done)
            sim.check_warnings()
        elif sim.liquid is not None:
            for _ in range(done):
                sim.liquid.after_step()
            sim.check_warnings()
        self._stale = True

    def _sync(self) -> None:
        """The last compiled cycle's output, wrench, target and chair pose, as the Python
        cycle would have left them."""
        if not self._stale:
            return
        self._stale = False
        assert self._nrt is not None and self.rt is not None
        nc = self._nrt.nc
        assert nc is not None
        self.out = nc.output()
        self.wrench = self.out.wrench
        self.H_tar = self.rt.target_pose
        self._H_chair_prev = nc.stack._law.args[11].copy()

    def _finish_cycle(self, code: int) -> None:
        """Cycle ``k``, handed back by the compiled cycle at ``code``, finished in Python."""
        rt, t, sim = self.rt, self.time, self.sim
        assert rt is not None and self._nrt is not None
        state = sim.state()
        self._H_chair_prev = state.H_chair
        if code == CONTROL:  # the target is accepted; the safety monitor decides
            self.max_viol = max(self.max_viol, float(self._nrt.S[S_VIOLMAX]))
            self.H_tar = rt.target_pose
            params = self.params
            assert params is not None and self._nrt.nc is not None
            out = self._nrt.nc.decide(params, self.phase)
        else:
            if code == NOT_BEGUN:
                r = rt.step(UserInput(self._ch, self._trigger), MeasuredState(wrench=self.wrench))
            else:
                r = self._nrt.resume(code)
            params = self._runtime_result(r, t)
            if params is None:
                return
            out = None
        self._control(params, state, self._ch, self._trigger, self.cmd, out)

    def _native_first(self, state, ch, trigger, cmd) -> None:
        """The rest of a begun cycle ``k`` in C++, or handed back and finished in Python."""
        assert self._nrt is not None
        res = self._nrt.run(1, True, self.params)
        if res.done == 1:
            self._native_done(1, 0.0)  # its effort is booked already
            self._sync()
            if res.code == WARNING:
                self.sim.check_warnings()
            self._after(state, ch, trigger, cmd, self.out)
        else:
            self._finish_cycle(res.code)
