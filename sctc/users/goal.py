"""The generic simulated user: it pursues the current phase's goal as the tablet states it.

It knows no task. It reads the phase's exits (``sctc.codegen.goals``: each transition's
guard as conditions, and how far its target is from the skill's success), picks the
success-ward exit, and acts on what a person sees: the frames of the scene, the hand, the
task's declared outcomes (how far the drawer is open, how much is in the mug), the phase and
its mapping. It never reads the runtime's internal target.

- A distance to get under (``distance(ee, drawer.grasp) < 5 cm``): it moves that point
  towards the other, in the components the guard names.
- Another quantity to change (an angle, a pose component): it probes the mapped channels
  one by one and keeps pushing the one that moves the quantity the right way.
- Only a trigger (``-> release when trigger``): it pursues the task's outcomes that do not
  hold yet (a joint to open, a frame to get past), and presses once they hold as it sees them.
- A trigger beside other conditions: it presses once the others hold as it sees them.
- A grasp, a release, a time or an automatic motion: it waits.

While the hand trails its target along the wanted motion (it pushes against something) it
waits; stalled for ``stall_s`` it backs off for ``back_s`` and re-aims. After ``patience_s``
in one phase it gives up. It sees each object as far off as its :class:`ViewError` says
(one rigid offset per object and episode: a person's misjudgement, set by the user's
experience, ``sctc.users.experience``).
"""

from __future__ import annotations

import math
import zlib

import numpy as np

from sctc.geometry.spatial import euler_of, euler_pose, vnorm
from sctc.users.geometry import cross3, saturate
from sctc.users.intents import Intent, Z, hand, lag

AXES = {"x": 0, "y": 1, "z": 2}
_WAIT = ("grasped", "auto_done")


_POSES: dict[tuple, np.ndarray] = {}


def _pose(off) -> np.ndarray:
    """The 4x4 of a JSON offset ``[xyz, rpy]`` (cached: the skill's offsets are few)."""
    if not off:
        return np.eye(4)
    key = (*off[0], *off[1])
    H = _POSES.get(key)
    if H is None:
        H = _POSES[key] = euler_pose(off[0], off[1])
    return H


class ViewError:
    """How far off one user sees each object: a rigid offset about its origin, drawn once per
    object and episode (standard deviations ``metres`` [m] and ``radians`` [rad])."""

    def __init__(self, metres: float = 0.0, radians: float = 0.0, seed: int = 0) -> None:
        self.metres, self.radians, self.seed = metres, radians, int(seed)
        self._off: dict[str, np.ndarray] = {}

    def of(self, instance: str) -> np.ndarray | None:
        if self.metres <= 0.0 and self.radians <= 0.0:
            return None
        H = self._off.get(instance)
        if H is None:
            rng = np.random.default_rng([self.seed, zlib.crc32(instance.encode())])
            H = self._off[instance] = euler_pose(
                tuple(rng.normal(0.0, self.metres, 3)), tuple(rng.normal(0.0, self.radians, 3))
            )
        return H


class View:
    """What the user sees this tick: frames by the skill's frame descriptions (JSON), each
    object as far off as ``error`` says."""

    def __init__(self, obs, error: ViewError | None = None) -> None:
        self.frames, self.roles = obs.frames, dict(getattr(obs, "roles", {}) or {})
        self.error = error
        self._seen: dict[int, np.ndarray | None] = {}  # this tick's frames, by description
        # this tick's values and distance components, by expression (the exits' conditions
        # are judged twice a decision: to pick an alternative, then to act on it)
        self._values: dict[int, float | None] = {}
        self._comps: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray] | None] = {}

    def frame(self, F: dict | None) -> np.ndarray | None:
        if F is None:
            return None
        key = id(F)
        if key not in self._seen:
            self._seen[key] = self._frame(F)
        return self._seen[key]

    def origin(self, role: str) -> np.ndarray | None:
        if role == "world":
            return np.eye(4)
        inst = self.roles.get(role, role)
        f = self.frames.get(f"{inst}.origin")
        if f is None:
            return None
        off = self.error.of(inst) if self.error is not None else None
        return np.asarray(f, dtype=float) if off is None else np.asarray(f, float) @ off

    def _frame(self, F: dict) -> np.ndarray | None:
        k = F.get("kind")
        if k == "world":
            base = self.origin(F["role"])
            return None if base is None else base @ _pose(F["offset"])
        if k == "ee":
            if F.get("via"):
                base = self.origin(F["via"])
            else:
                base = self.frames.get(f"ee.{F['frame']}")
            return None if base is None else np.asarray(base, float) @ _pose(F["offset"])
        if k == "offset":
            base = self.frame(F["base"])
            return None if base is None else base @ _pose(F["offset"])
        if k == "facing":
            body, toward, up = self.frame(F["body"]), self.frame(F["toward"]), self.frame(F["up"])
            src = self.frame(F.get("origin")) if F.get("origin") else body
            if body is None or toward is None or up is None or src is None:
                return None
            z = up[:3, 2]
            d = toward[:3, 3] - src[:3, 3]
            x = d - z * (d @ z)
            n = vnorm(x)
            x = x / n if n > 1e-9 else up[:3, 0]
            H = np.eye(4)
            H[:3, 0], H[:3, 1], H[:3, 2], H[:3, 3] = x, cross3(z, x), z, body[:3, 3]
            return H
        return None

    # ------------------------------------------------------------------ expressions
    def value(self, E: dict) -> float | None:
        key = id(E)
        if key not in self._values:
            self._values[key] = self._value(E)
        return self._values[key]

    def _value(self, E: dict) -> float | None:
        k = E.get("kind")
        if k == "distance":
            c = self._components(E)
            if c is None:
                return None
            w = np.asarray(E["weights"], float)
            return vnorm(w * c[0])
        if k == "angle":
            a, b = self.frame(E["a"]), self.frame(E["b"])
            if a is None or b is None:
                return None
            u, v = a[:3, AXES[E["axis_a"]]], b[:3, AXES[E["axis_b"]]]
            return float(math.acos(min(1.0, max(-1.0, float(u @ v)))))
        if k == "dof":
            s = self.frame(E["subject"])
            r = self.frame(E["ref"]) if E.get("ref") else np.eye(4)
            if s is None or r is None:
                return None
            i = ("x", "y", "z", "roll", "pitch", "yaw").index(E["dof"])
            return float(euler_of(np.linalg.inv(r) @ s)[i])
        return None

    def _components(self, E: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """The distance's selected components of a relative to b, the world direction of
        each (rows), and a's world position."""
        key = id(E)
        if key not in self._comps:
            self._comps[key] = self._components_now(E)
        return self._comps[key]

    def _components_now(self, E: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        a, b = self.frame(E["a"]), self.frame(E["b"])
        if a is None or b is None:
            return None
        ref = self.frame(E["in"]) if E.get("in") else b
        if ref is None:
            return None
        R = ref[:3, :3]
        rel = R.T @ (a[:3, 3] - b[:3, 3])
        idx = [AXES[d] for d in E["dofs"] if d in AXES]
        return rel[idx], R[:, idx].T, a[:3, 3]


def _holds(c: dict, view: View, t_phase: float) -> bool | None:
    """A condition as the user sees it: True, False, or None (it cannot tell)."""
    k = c["kind"]
    if k in ("compare", "range"):
        E = c["expr"]
        v = t_phase if E.get("kind") == "time" else view.value(E)
        if v is None:
            return None
        if k == "range":
            ok = c["lo"] <= v <= c["hi"]
        else:
            x, op = c["value"], c["op"]
            ok = {"<": v < x, "<=": v <= x, ">": v > x, ">=": v >= x, "==": v == x}[op]
        return ok != bool(c.get("negated"))
    return None


class GoalIntent:
    """The generic user's intent (``sctc.users.intents.TaskIntent``).

    ``aim``, ``inside`` [m]: a distance threshold is aimed at ``max(aim * threshold,
    threshold - inside)`` (5 cm: at 3 cm; 40 cm: at 38 cm); ``still_m`` [m]: a hand that
    moved less than this in ``stall_s`` while the user wanted motion is stalled; ``flow_s``
    [s]: liquid seen rising this recently still flows; ``settle_s`` [s]: a new trial's first
    part, while what the last one set moving settles (its motion counts as no progress);
    ``speed`` [m/s] towards an outcome; ``reach_speed`` [m/s] the most it asks for towards a
    frame (the channels saturate first); ``max_lag`` [m]: the hand trailing its target by
    more means it pushes against something; ``probe_s`` [s]: how long it tries a channel,
    ``probe_push`` how far it pushes it on trial [-1..1] (a channel that helps: fully);
    ``margin``: outcomes are pursued this much past their threshold (a
    share of it).
    """

    def __init__(
        self,
        aim: float = 0.5,
        speed: float = 0.06,
        max_lag: float = 0.02,
        stall_s: float = 2.0,
        back_s: float = 0.5,
        probe_s: float = 1.0,
        patience_s: float = 60.0,
        margin: float = 0.1,
        probe_push: float = 0.6,
        reach_speed: float = 0.3,
        inside: float = 0.02,
        still_m: float = 0.004,
        flow_s: float = 1.0,
        settle_s: float = 0.6,
        view: ViewError | None = None,
    ) -> None:
        self.reach_speed, self.inside, self.still_m = reach_speed, inside, still_m
        self.flow_s, self.settle_s = flow_s, settle_s
        # [m or rad] a trial that moves the quantity this far on by itself helps
        self.clear_gain = 0.01
        self.aim, self.speed, self.max_lag, self.probe_push = aim, speed, max_lag, probe_push
        self.stall_s, self.back_s, self.probe_s = stall_s, back_s, probe_s
        self.patience_s, self.margin = patience_s, margin
        self.view_error = view  # how far off it sees the objects (None: as they are)
        self.reset()

    def reset(self) -> None:
        self._phase: str | None = None
        self._t0 = 0.0
        self._stall_since: float | None = None
        self._stall_at = Z
        self._back_until = -math.inf
        self._back_v = Z
        self._probe: list = []  # [candidate index, trial start, baseline, kept]
        self._doubt = 0  # trials a kept channel failed
        self._failed = 0  # trials in a row that helped nothing
        self._best = -math.inf  # the best value a probe reached (signed towards its goal)
        self._flow_level, self._flow_t = 0.0, -math.inf  # liquid last seen rising, when
        self._exhausted = False  # no channel helps: the phase's goal is as far as it goes
        self._waiting = False  # the last motion waited for the hand
        self.gave_up = False  # ``patience_s`` in one phase passed: the user stops trying

    def on_grip(self, action: str) -> None:  # manual control: the generic user has no grips
        pass

    # ------------------------------------------------------------------ the decision
    def __call__(self, obs, gain_pos: float, gain_rot: float) -> Intent:
        t = float(obs.time)
        if obs.phase != self._phase:
            self._phase, self._t0 = obs.phase, t
            self._probe = []
            self._stall_since = None
            self._exhausted = False
        t_phase = t - self._t0
        H = hand(obs)
        p = H[:3, 3]
        if t_phase > self.patience_s:  # given up
            self.gave_up = True
            return Intent(p, Z, Z)
        if t < self._back_until:  # backing off after a stall
            return Intent(p, self._back_v, Z)
        view = View(obs, self.view_error)
        alt = self._alternative(obs, view, t_phase)
        if alt is None:
            return Intent(p, Z, Z)
        press = any(c["kind"] == "trigger" and not c.get("negated") for c in alt)
        conds = [
            c for c in alt if c["kind"] in ("compare", "range") and c["expr"].get("kind") != "time"
        ]
        if any(c["kind"] in _WAIT for c in alt) or (not conds and not press):
            return Intent(p, Z, Z)  # a grasp, a release, an automatic motion, a time: wait
        if not conds:  # only the trigger: the task's outcomes say what is left to do
            o = self._open_outcome(obs)
            if o is None or self._exhausted:
                return Intent(p, Z, Z, trigger=True)
            if o["kind"] == "liquid":
                return self._pour(obs, view, o, p, t)
            return self._guarded(obs, p, self._outcome_motion(o, p), t)
        for c in conds:
            E = c["expr"]
            if E["kind"] == "distance" and c["kind"] == "compare" and c["op"] in ("<", "<="):
                v, near = self._towards(view, E, c["value"], gain_pos)
                if not near:
                    return self._guarded(obs, p, v, t)
            elif _holds(c, view, t_phase) is False:
                if E["kind"] == "distance" and c["kind"] == "compare":  # to get beyond
                    v, _ = self._towards(view, E, 0.0, gain_pos)
                    return self._guarded(obs, p, -v, t)
                return self._condition_probe(obs, view, c, p, t)
        # every condition holds as the user sees it: press if the exit wants it, else wait
        return Intent(p, Z, Z, trigger=press)

    def _alternative(self, obs, view: View, t_phase: float) -> list[dict] | None:
        """The success-ward exit's alternative with the fewest conditions left."""
        exits = [e for e in (getattr(obs, "exits", ()) or ()) if e.get("steps") is not None]
        if not exits:
            return None
        best = min(e["steps"] for e in exits)
        exits = [e for e in exits if e["steps"] == best]
        alts = [a for e in exits for a in e["alternatives"]]
        return min(alts, key=lambda a: sum(_holds(c, view, t_phase) is False for c in a))

    # ------------------------------------------------------------------ motions
    def _towards(self, view: View, E: dict, threshold: float, gain: float):
        """Velocity [m/s] of the guard's point ``a`` towards ``b``, and whether it is near."""
        got = view._components(E)
        if got is None:
            return Z, False
        comp, dirs, _ = got
        goal = max(self.aim * threshold, threshold - self.inside)  # well inside, not at 0
        dist = vnorm(comp)
        if dist <= goal:
            return Z, True
        err = -(dirs.T @ comp) * (1.0 - goal / dist)
        return saturate(gain * err, self.reach_speed), False

    def _pour(self, obs, view: View, o: dict, p: np.ndarray, t: float) -> Intent:
        """Liquid to pour: hold still while it visibly flows into the target; when it has
        not for ``flow_s``, tip the source further (the channel that does is found by
        trying). When nothing tips it further, the user is ``_exhausted``."""
        if o["value"] > self._flow_level + 0.005:
            self._flow_level, self._flow_t = o["value"], t
        if t - self._flow_t < self.flow_s:
            return Intent(p, Z, Z)
        src = view.frames.get(f"{o['source']}.origin")
        if src is None:
            return Intent(p, Z, Z)
        tilt = math.acos(min(1.0, max(-1.0, float(src[2, 2]))))
        return self._probing(obs, tilt, True, p, t)

    def _open_outcome(self, obs) -> dict | None:
        """The first declared outcome that does not hold yet as the user sees it."""
        for o in getattr(obs, "outcomes", ()) or ():
            goal = o["goal"] + self.margin * abs(o["goal"])
            if not o.get("done") and o["value"] < goal:
                return o
        return None

    def _outcome_motion(self, o: dict, p: np.ndarray) -> np.ndarray:
        """Hand velocity [m/s] that brings outcome ``o`` on: a joint opened, a frame passed."""
        d = np.asarray(o.get("direction") or (0.0, 0.0, 0.0), float)
        if o["kind"] == "joint" and o.get("type") == "hinge":
            d = cross3(np.asarray(o["axis"], float), p - np.asarray(o["anchor"], float))
        n = vnorm(d)
        return d / n * self.speed if n > 1e-9 else Z

    def _guarded(self, obs, p: np.ndarray, v: np.ndarray, t: float) -> Intent:
        """``v``, unless the hand trails its target along it (it pushes against something):
        then wait. A hand that has not moved for ``stall_s`` while the user wanted motion is
        stalled: the user backs off for ``back_s`` and re-aims."""
        n = vnorm(v)
        if n <= 1e-9:
            self._stall_since = None
            return Intent(p, Z, Z)
        if self._stall_since is None:
            self._stall_since, self._stall_at = t, p.copy()
        elif vnorm(p - self._stall_at) > self.still_m:
            self._stall_since, self._stall_at = t, p.copy()
        elif t - self._stall_since > self.stall_s:
            self._stall_since = None
            self._back_until = t + self.back_s
            self._back_v = -v / n * min(n, self.speed)
            return Intent(p, self._back_v, Z)
        self._waiting = lag(obs, v / n) > self.max_lag
        if self._waiting:
            return Intent(p, Z, Z, pos_err=1.0)
        return Intent(p, v, Z, pos_err=float(n))

    def _condition_probe(self, obs, view: View, c: dict, p: np.ndarray, t: float) -> Intent:
        value = view.value(c["expr"])
        if value is None:
            return Intent(p, Z, Z)
        up = (c["kind"] == "range" and value < c["lo"]) or c.get("op") in (">", ">=")
        return self._probing(obs, value, up != bool(c.get("negated")), p, t)

    def _probing(self, obs, value: float, up: bool, p: np.ndarray, t: float) -> Intent:
        """Try each mapped channel both ways for ``probe_s``; keep the one that moves
        ``value`` up (``up``) or down. When no channel helps twice over, the user is
        ``_exhausted`` (it presses, for a trigger-only exit: the template allows no more)."""
        M = np.asarray(obs.mapping, float)
        cands = [
            (i, s) for i in range(M.shape[1]) if np.abs(M[:, i]).sum() > 1e-12 for s in (1.0, -1.0)
        ]
        if not cands:
            return Intent(p, Z, Z)
        sign = 1.0 if up else -1.0
        if not self._probe:
            self._probe = [0, t, value, False]
            self._failed = 0
            self._best = sign * value
        k, t0, base, kept = self._probe
        if kept and self._waiting:  # the hand trails its target: no verdict while it does
            self._probe[1] = t0 = t0 + 0.01
        if not kept and t - t0 < self.settle_s:
            # a new trial: what the last one set moving still settles (the device's lag), and
            # where it settles is not this trial's progress
            if t - t0 > 0.5 * self.settle_s:
                self._best = max(self._best, sign * value)
            self._probe[2] = value  # the trial's own progress counts from where it settled
        elif t - t0 >= self.probe_s + (0.0 if kept else self.settle_s):
            # progress is beyond the best seen: winning back lost ground is none. Or the
            # trial itself moved it on clearly: against a spring (a door's closer), the
            # quantity falls back between trials, and the best seen may never come again
            gain = sign * (value - base)
            beyond = sign * value > self._best + 2e-3
            # a trial that climbs back to the best and stops there met a bound (it won back
            # what a reverse trial lost); one that climbs but stays well short of it works
            # against a spring, whose run-out set the best
            sprung = gain > self.clear_gain and sign * value < self._best - 2 * self.clear_gain
            if beyond or sprung:  # it helps
                if beyond:  # real progress
                    self._best = sign * value
                    self._failed = 0
                else:
                    self._doubt = 1  # no second chance if it stops
                self._probe = [k, t, value, True]
            elif kept and self._doubt < 1:  # it helped before: give it one more trial
                self._doubt += 1
                self._probe = [k, t, value, True]
            else:
                self._doubt = 0
                self._failed += 1
                if self._failed >= 2 * len(cands):
                    self._exhausted = True
                self._probe = [(k + 1) % len(cands), t, value, False]
            k = self._probe[0]
        i, s = cands[k]
        if self._probe[3]:  # a channel that helps: pushed fully, waiting while the hand trails
            tw = M[:, i] * s
            return self._guarded(obs, p, tw[:3], t)._replace(w=tw[3:])
        tw = M[:, i] * (s * self.probe_push)  # the twist of that channel pushed this far
        return Intent(p, tw[:3], tw[3:], pos_err=1.0)  # a trial: pushed through
