"""The generic user under manual control: the skill is its plan, the interface its hands.

A person who operates the arm mode by mode still knows what the task takes: carry the
thermos upright, tilt it about its spout over the mug, pull the drawer level. The skill
says exactly that, so the user runs it in its head: a *plan*, the skill bound to the world as
the user sees it (its own :class:`~sctc.users.goal.ViewError`), which the generic user
(:class:`~sctc.users.goal.GoalIntent`) steers just as under shared control. The plan's
target is where the user wants the hand next; the manual interface is how it gets it there.

- **Tracking.** The user moves the real hand towards the plan's target, one mode at a time.
  The plan advances while the hand keeps up (within ``track_m`` / ``track_rad``); once the
  hand falls behind it waits, until the hand is back within ``done_m`` / ``done_rad``.
- **The hand.** A plan phase that grasps wants the fingers closed, one that opens them wants
  them open: the user switches to the fingers (once the hand is where the plan has it) and
  closes or opens them. The plan waits meanwhile.
- **The chair.** A plan phase with ``auto drive`` is a parking manoeuvre the user drives in
  the wheelchair mode (:class:`~sctc.control.parking.Parking`, a person's own line-up); a
  phase whose chair follows the hand (``follow outside box``) wants the chair moved when the
  plan's target leaves that box, since nothing else will move it.

The user sees what it would under shared control (frames, the hand, outcomes) plus the state
of its own fingers; the plan is its own, never the episode's.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from sctc.geometry.spatial import rotation_error, vnorm
from sctc.users.geometry import channels_for, ee_twist, saturate
from sctc.users.goal import GoalIntent, View, ViewError
from sctc.users.intents import V_MAX, W_MAX, Intent, Z, hand

if TYPE_CHECKING:
    from sctc.control.parking import Parking
    from sctc.native.skill import NativeRuntime
    from sctc.runtime.step import BoundSkill, MeasuredState, UserInput


class Want(NamedTuple):
    """What the plan asks of the interface this tick."""

    target: np.ndarray  # 4x4 where the plan wants the hand [m]
    grip: str | None  # "close" / "open": the fingers must change first
    drive: tuple[float, float] | None  # (forward [m/s], yaw rate [rad/s]) the chair needs
    done: bool  # the plan has ended (a terminal phase)


def _closed(config: str, grasp) -> bool | None:
    """Whether a phase's hand line closes the fingers (None: ``keep``, as they are)."""
    if config == "keep":
        return None
    return grasp is not None


class PlanIntent:
    """The manual user's intent (``sctc.users.intents.TaskIntent``): track the plan.

    ``track_m`` [m], ``track_rad`` [rad]: the plan waits once the hand is this far behind;
    ``done_m``, ``done_rad``: and goes on once it is back this close (the gap closes at the
    profile's gains, as any other); ``drive_gain``
    [1/s], ``drive_speed`` [m/s]: the chair when the plan's target leaves the follow box
    (more than ``box_m`` [m]); ``dt`` [s]: one plan step (the user's rate).
    """

    def __init__(
        self,
        goal: GoalIntent | None = None,
        view: ViewError | None = None,
        track_m: float = 0.04,
        track_rad: float = 0.2,
        done_m: float = 0.015,
        done_rad: float = 0.08,
        box_m: float = 0.03,
        drive_gain: float = 1.0,
        drive_speed: float = 0.12,
        dt: float = 0.01,
    ) -> None:
        self.goal = goal or GoalIntent(view=view)
        self.view_error = view if view is not None else self.goal.view_error
        self.track_m, self.track_rad, self.done_m, self.done_rad = (
            track_m,
            track_rad,
            done_m,
            done_rad,
        )
        self.box_m, self.drive_gain, self.drive_speed = box_m, drive_gain, drive_speed
        self.dt = dt
        self.slack = 1.5  # the other part's tolerance in the mode in hand, times track_*
        self.max_lag = 0.02  # [m] the target leading the hand more: it meets resistance
        self.min_push = 0.2  # the least a planned motion pushes a channel [-1..1]
        self.reset()

    def reset(self) -> None:
        self.goal.reset()
        self.plan: BoundSkill | None = None  # the skill bound to the world as the user sees it
        self._native: NativeRuntime | None = None  # the plan's cycle compiled, where it can be
        self._plan_t = 0.0  # [s] the plan's own clock
        self._carried: set[str] = set()
        self._waiting = False  # the hand fell behind: the plan waits for it
        self._chair_prev: np.ndarray | None = None
        self._parking: Parking | None = None
        self._boxes: dict[int, tuple[float, float]] = {}  # phase -> follow box's x bounds [m]
        self._arrived = False
        self._gripped: str | None = None  # the last grip the user finished
        self.want: Want | None = None

    def on_grip(self, action: str) -> None:
        """The user finished closing (``"close"``) or opening the hand."""
        self._gripped = action

    # ------------------------------------------------------------------ the world as seen
    def _seen(self, obs, view: View):
        from sctc.runtime.step import MeasuredState

        skill = obs.skill
        held = dict(getattr(obs, "held", {}) or {})
        P = hand(obs)
        # an object the view cannot place is passed on as None: the plan's runtime rejects it
        objects: dict[str, Any] = {}
        grasps: dict[str, np.ndarray] = {}
        for role, _cls in skill.parameters:
            inst = obs.roles.get(role, role)
            H = obs.frames.get(f"{inst}.origin")
            if H is None:
                continue
            if role in self._carried:  # carried in the hand: where the hand holds it
                grasps[role] = np.linalg.inv(P) @ np.asarray(H, float)
            else:
                objects[role] = view.origin(role)
        chair = np.asarray(obs.frames["wheelchair.origin"], float)
        return MeasuredState(objects=objects, grasped=held, grasps=grasps, wheelchair=chair)

    def _bind(self, obs, seen, view: View) -> None:
        from sctc.runtime.step import RuntimeConfig, World

        objects = {}
        for r, _ in obs.skill.parameters:
            H = view.origin(r)
            if H is not None:
                objects[r] = H
        world = World(
            objects=objects,
            grasps=dict(seen.grasps),
            wheelchair=seen.wheelchair,
            grasped=dict(seen.grasped),
        )
        self.plan, self._native = _bind_plan(obs.skill, world, hand(obs), RuntimeConfig(dt=self.dt))

    def _plan_view(self, obs):
        """The observation as under shared control, with the plan in the runtime's place:
        the plan's phase, exits, mapping and target. The user sees the real hand trail the
        plan's target, and waits for it as it waits for a template's hand."""
        from sctc.runtime.mapping import phase_mapping

        rt = self.plan
        assert rt is not None, "the plan is bound before the first observation"
        ph = rt.skill.phases[rt.phase_index]
        return obs._replace(
            phase=rt.phase,
            target_pose=rt.target_pose,
            mapping=phase_mapping(rt),
            control="shared",
            exits=ph.exits,
        )

    # ------------------------------------------------------------------ the decision
    def __call__(self, obs, gain_pos: float, gain_rot: float) -> Intent:
        view = View(obs, self.view_error)
        seen = self._seen(obs, view)
        if self.plan is None:
            # what the hand holds at the start is carried (a thermos); what it grasps later
            # stays where it is built in (a drawer's handle, a door's)
            self._carried = {r for r, h in (getattr(obs, "held", {}) or {}).items() if h}
            seen = self._seen(obs, view)
            self._bind(obs, seen, view)
        rt = self.plan
        assert rt is not None
        chair = seen.wheelchair
        P = hand(obs)
        ph = rt.skill.phases[rt.phase_index]
        drive = self._drive(rt, ph, chair)
        if self._chair_prev is not None and ph.drive_timeout is not None:
            # the plan parks the chair: its target rides along, as the arm's does
            rt.move_target(chair @ np.linalg.inv(self._chair_prev) @ rt.target_pose)
        self._chair_prev = chair
        S = rt.target_pose
        e_p = S[:3, 3] - P[:3, 3]
        e_r = rotation_error(P[:3, :3], S[:3, :3])
        np_, nr = vnorm(e_p), vnorm(e_r)
        # the commanded target leading the hand: where it does not follow, something blocks it
        lead = np.asarray(obs.target_pose, float)[:3, 3] - P[:3, 3]
        n_lead = vnorm(lead)
        pressing = n_lead > self.max_lag  # the hand meets resistance
        # the mode in hand sets how far the other part may lag: a switch costs dead time, so
        # while rotating the user lets the position wait a little longer, and the other way
        mode = str(obs.phase).removeprefix("manual:")
        lim_p = self.track_m * (self.slack if mode == "rotation" else 1.0)
        lim_r = self.track_rad * (self.slack if mode == "translation" else 1.0)
        ok_p = self.track_m if mode == "rotation" else self.done_m
        ok_r = self.track_rad if mode == "translation" else self.done_rad
        if self._waiting and (np_ < ok_p or pressing) and nr < ok_r:
            # caught up, or pressing on what resists (a door, a drawer): the plan goes on, as
            # a person who feels the resistance follows the motion the task takes
            self._waiting = False
        elif not self._waiting and (np_ > lim_p or nr > lim_r):
            self._waiting = True
        h = ph.controller.get("hand") or {}
        want_closed = _closed(str(h.get("configuration", "keep")), h.get("grasp"))
        closed = bool(getattr(obs, "hand_closed", False))
        grip = None
        if want_closed is not None and want_closed != closed:
            grip = "close" if want_closed else "open"
        parks = ph.drive_timeout is not None  # the plan itself drives the chair now
        if grip is None and not (self._waiting and not parks) and self._terminal(rt) is None:
            self._advance(obs, rt, seen, gain_pos, gain_rot)  # else it waits for the hand
            if parks:
                rt.drive_arrived(self._arrived)
        done = self._terminal(rt) is not None
        self.want = Want(rt.target_pose, grip, drive, done)
        if grip == "close" and (np_ > self.done_m or nr > self.done_rad):
            grip = None  # the hand first goes where the plan grasps (it lets go anywhere)
        if done and np_ < self.done_m and nr < self.done_rad:
            return Intent(P[:3, 3], Z, Z)
        v = saturate(gain_pos * e_p, V_MAX)
        w = saturate(gain_rot * e_r, W_MAX)
        if pressing:  # it pushes against something: no harder that way
            d = lead / n_lead
            v = v - max(0.0, float(v @ d)) * d
        return Intent(P[:3, 3], v, w, grip=grip, pos_err=np_, rot_err=nr, drive=drive)

    @staticmethod
    def _terminal(rt) -> str | None:
        return rt.skill.phases[rt.phase_index].terminal

    def _advance(self, obs, rt, seen, gain_pos: float, gain_rot: float) -> None:
        """One plan step: the generic user's intent on the plan, as channels, into the plan."""
        from sctc.runtime.step import UserInput

        # the plan runs on its own clock: it stands still while the user waits for the hand,
        # so a trial of a channel is judged over the plan's time, not the wait's
        pv = self._plan_view(obs)._replace(time=self._plan_t)
        self._plan_t += self.dt
        it = self.goal(pv, gain_pos, gain_rot)
        S = rt.target_pose
        M = np.asarray(pv.mapping, float)
        ch = channels_for(M, ee_twist(it.point, it.v, it.w, S[:3, 3]))
        peak = max(map(abs, ch.tolist()), default=0.0)  # np.max(np.abs(ch), initial=0.0)
        if 1e-6 < peak < self.min_push:  # a wanted motion is made, not crept towards
            ch = ch * (self.min_push / peak)
        self._step(rt, UserInput(tuple(float(c) for c in ch), bool(it.trigger)), seen)

    def _step(self, rt: BoundSkill, ui: UserInput, seen: MeasuredState) -> None:
        """``rt.step(ui, seen)``: on the compiled cycle where it was built, the cycles it
        hands back finished in Python, as the episode's runtime runs (bit for bit)."""
        nrt = self._native
        if nrt is None:
            rt.step(ui, seen)
            return
        from sctc.native.skill import ALL_DONE

        if not rt.begin(ui, seen):
            rt._result("hold", 0, 1.0)  # what step() returns for a rejected input
            return
        res = nrt.run(1, True)
        if res.code != ALL_DONE:
            nrt.resume(res.code)

    def _drive(self, rt, ph, chair: np.ndarray) -> tuple[float, float] | None:
        """The chair command the plan needs now, or None."""
        if ph.drive_timeout is not None and self._terminal(rt) is None:
            from sctc.control.parking import Parking

            goal = rt.drive_goal()
            if goal is None:
                return None
            if self._parking is None:
                self._parking = Parking()
            cmd = self._parking.compute_command(chair, goal)
            self._arrived = bool(cmd.arrived)
            return None if cmd.arrived else (float(cmd.forward), float(cmd.yaw_rate))
        self._parking = None
        wb = ph.controller.get("whole_body") or {}
        if not wb.get("enabled"):
            return None
        S = rt.target_pose
        p = np.linalg.inv(chair) @ np.array([S[0, 3], S[1, 3], S[2, 3], 1.0])
        box = self._boxes.get(rt.phase_index)
        if box is None:  # the follow box's x bounds [m], once per phase
            lo, hi = (wb.get(k, (s * math.inf,) * 3)[0] for k, s in (("lo", -1), ("hi", 1)))
            box = self._boxes[rt.phase_index] = (_num(lo), _num(hi))
        lo0, hi0 = box
        x = float(p[0])
        out = x - hi0 if x > hi0 else x - lo0 if x < lo0 else 0.0
        if abs(out) < self.box_m:
            return None
        fwd = max(-self.drive_speed, min(self.drive_speed, self.drive_gain * out))
        return (fwd, 0.0)


def _bind_plan(skill, world, H, cfg):
    """The plan bound with its compiled functions and its cycle compiled, or (no compiler,
    a projection the compiled cycle does not run) as far as it can be, else interpreted."""
    from sctc.native import NativeUnavailable
    from sctc.native.skill import NativeRuntime
    from sctc.runtime.step import bind

    try:
        rt = bind(skill, world, H, cfg, native=True)
    except NativeUnavailable:
        return bind(skill, world, H, cfg), None
    try:
        return rt, NativeRuntime(rt)
    except NativeUnavailable:
        return rt, None


def _num(x) -> float:
    if isinstance(x, str):
        return float(x)  # "inf" / "-inf" as the controller dicts carry them
    return float(x)
