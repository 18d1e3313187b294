"""What an episode exchanges with the skill's runtime and with its user: the runtime's
results turned into controller parameters and events, the chair parked where a phase says
``auto drive``, the observation the user acts on, and the user's command as the episode
takes it.

:class:`Exchange` holds that part of :class:`~sctc.episode.episode.Episode`.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from sctc.control.parking import Parking
from sctc.episode.outcomes import seen_outcomes
from sctc.episode.params import controller_params
from sctc.episode.state import EpisodeState
from sctc.ir import ControllerParams
from sctc.runtime.mapping import phase_mapping
from sctc.users.observation import Command, Observation


def checked_command(cmd: Command) -> tuple[tuple[float, ...], bool, str]:
    """A user's command as the episode uses it: channels clipped to [-1, 1] and a 0/1
    trigger, or, if any channel or the trigger is not a finite number (NaN, inf, garbage),
    zero channels and no press, with the reason."""
    try:
        vals = [float(c) for c in cmd.channels]
        trig = float(cmd.trigger)
    except (TypeError, ValueError):
        return (0.0,) * len(tuple(cmd.channels or ())), False, f"unreadable command {cmd!r}"
    if not all(math.isfinite(v) for v in vals) or trig not in (0.0, 1.0):
        return (0.0,) * len(vals), False, f"non-finite input: channels {vals}, trigger {trig}"
    return tuple(min(1.0, max(-1.0, v)) for v in vals), trig == 1.0, ""


class Exchange(EpisodeState):
    """The episode's exchanges with the runtime and the user (a mixin of ``Episode``)."""

    def _grasps_now(self, fr: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        return {r: np.linalg.inv(fr["ee.tcp"]) @ fr[f"{self.inst_of[r]}.origin"] for r in self.held}

    def observation(self, state) -> Observation:
        if self.control == "shared":
            assert self.rt is not None
            mapping, H_obs = phase_mapping(self.rt), self.rt.target_pose
        else:
            assert self.manual_ctl is not None
            mapping = self.manual_ctl.mapping(state.H_chair)
            H_obs = self.manual_ctl.H.copy()
        exits = self.rt.skill.phases[self.rt.phase_index].exits if self.rt is not None else ()
        return Observation(
            self.time,
            self.phase,
            self.phase_names,
            self.terminal,
            self.frames,
            self.liquid,
            H_obs,
            mapping,
            bool(self.out is not None and self.out.tripped),
            self.task.name,
            self.control,
            exits,
            self.inst_of,
            seen_outcomes(self.crit, self.sim, self.liquid, self.frames),
            self._held_seen,
            self._hand_closed(),
            self.skill if self.control == "manual" else None,
        )

    def _hand_closed(self) -> bool:
        """Whether the fingers are closed, as the user sees the hand."""
        if self.manual_ctl is not None:
            return self.manual_ctl.closed
        p = self.params
        return bool(p is not None and p.hand.configuration not in ("open", "ready", "keep"))

    def _park(self, state, t: float) -> None:
        """The current phase's ``auto drive``: this cycle's chair command towards its goal,
        which the runtime learns it has reached (``auto done``)."""
        rt = self.rt
        assert rt is not None  # the chair parks in shared control only
        timeout = self._drives[rt.phase_index] if self._drives else None
        if timeout is None:  # the phase that drove the chair has ended
            self._parking, self.drive = None, None
            return
        goal = rt.drive_goal()
        assert goal is not None  # a phase with a drive timeout drives the chair
        if self._parking is None:
            self._parking = Parking()
            gx, gy = goal[0, 3], goal[1, 3]
            self.rec.event(t, "drive", rt.phase, f"parking at ({gx:.3f}, {gy:.3f}) m")
        if rt.t_phase > timeout:
            if self.drive != (0.0, 0.0):
                self.rec.event(t, "drive", rt.phase, f"not parked within {timeout:g} s: stopped")
            self.drive = (0.0, 0.0)
            return
        cmd = self._parking.compute_command(state.H_chair, goal)
        self.drive = (cmd.forward, cmd.yaw_rate)
        if cmd.arrived and not rt._drive_done:
            self.rec.event(t, "drive", rt.phase, "parked")
        rt.drive_arrived(cmd.arrived)

    def _runtime_result(self, r, t: float) -> ControllerParams | None:
        """The episode's side of a runtime step ``r``: its events, the phase's controller
        parameters (the hand kept where the phase has no ``hand`` line), the target, a
        terminal. None if the episode ended (an abort)."""
        rt, rec = self.rt, self.rec
        assert rt is not None
        for e in r.events:
            if e.kind != "step_limited":
                rec.event(t, e.kind, e.phase, e.detail)
        params = self._params_cache.get(rt.phase_index)
        if params is None:
            params = controller_params(r.controller)
            self._params_cache[rt.phase_index] = params
        if params.hand.configuration == "keep":  # no `hand` line: as it was
            key = (rt.phase_index, self._hand_kept)
            kept = self._kept_cache.get(key)
            if kept is None:
                kept = dataclasses.replace(params, hand=self._hand_kept)
                self._kept_cache[key] = kept
            params = kept
        else:
            self._hand_kept = params.hand
        self.H_tar = r.target_pose
        self.phase, self.phase_index = r.phase, rt.phase_index
        self.max_viol = max(self.max_viol, float(r.violation))
        if r.terminal is not None and self.terminal is None:
            self.terminal = r.terminal
            rec.event(t, "terminal", self.phase, r.terminal)
            on_terminal = getattr(self.crit, "on_terminal", None)
            if on_terminal is not None:  # a task whose success is the skill's own
                on_terminal(r.terminal)
            if r.terminal == "abort":
                self.stop("abort")
                return None
            self._settle_until = t + self.settle_s
        return params
