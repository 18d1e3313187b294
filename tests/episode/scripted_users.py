"""Goal-directed scripted users for the episode tests: they look at the scene's frames, want
the task's goal, and turn the end-effector motion they want into channels through the
phase's mapping (least squares), pressing the trigger when they see it is time."""

from __future__ import annotations

import numpy as np

from sctc.episode import Command, Observation


def _horiz(v: np.ndarray) -> np.ndarray:
    v = np.array([v[0], v[1], 0.0])
    n = np.linalg.norm(v)
    return v / n if n > 1e-9 else v


def _channels(M: np.ndarray, twist: np.ndarray, rows=slice(0, 6)) -> tuple[float, ...]:
    A = M[rows]
    if not np.any(A):
        return (0.0,) * M.shape[1]
    u, *_ = np.linalg.lstsq(A, twist[rows], rcond=1e-6)
    u = np.clip(u, -1.0, 1.0)
    return tuple(float(x) for x in u)


def _toward(p: np.ndarray, goal: np.ndarray, gain: float = 2.0, vmax: float = 0.08):
    v = gain * (goal - p)
    n = np.linalg.norm(v)
    return v * (vmax / n) if n > vmax else v


class ScriptedUser:
    """One user for the three tasks (shared control), pressing the trigger as a pulse."""

    def __init__(self, pour_until: float = 0.92, aim: float = 0.025) -> None:
        self.pour_until = pour_until  # stop pouring at this fraction in the mug
        self.aim = aim  # [m] the tip aims this far short of the mug's centre

    def reset(self, seed: int, task: str, control: str) -> None:
        self.task = task
        self.rng = np.random.default_rng(seed)
        self._trig_t = -1.0
        self._pour_start = None
        self._h0 = None
        self._flow = None
        self._d = np.array([0.0, 1.0, 0.0])

    def _pulse(self, t: float) -> bool:
        """Press for 0.1 s, then release for 0.4 s (a rising edge every 0.5 s)."""
        if self._trig_t < 0 or t - self._trig_t > 0.5:
            self._trig_t = t
        return t - self._trig_t < 0.1

    def act(self, obs: Observation) -> Command:
        n = obs.mapping.shape[1]
        zero = Command((0.0,) * n, False)
        if obs.terminal is not None:
            return zero
        f, M, t = obs.frames, obs.mapping, obs.time
        tw = np.zeros(6)
        if self.task == "pour_water":
            tip, mug = f["thermos.tip"][:3, 3], f["mug.opening"][:3, 3]
            axis = f["thermos.origin"][:3, 2]
            tilt = float(np.arccos(np.clip(axis[2], -1.0, 1.0)))
            if obs.phase in ("carry", "tilt"):
                self._d = _horiz(mug - f["thermos.origin"][:3, 3])
                goal = mug + np.array([0, 0, 0.28]) - self.aim * self._d
                tw[:3] = _toward(tip, goal)
                return Command(_channels(M, tw, slice(0, 3)), False)
            if obs.phase == "pour":
                lq = obs.liquid or {}
                if lq.get("in_target", 0.0) >= self.pour_until or lq.get("in_source", 1) < 0.03:
                    return Command((0.0,) * n, self._pulse(t))
                # tilt towards the mug, slower once it flows; lower the tip as it tilts
                rate = 0.5 if lq.get("in_source", 1.0) > 0.97 else 0.15
                src = lq.get("in_source", 1.0)
                if self._flow is None or src < self._flow[0] - 0.01:
                    self._flow = (src, t)
                if t - self._flow[1] > 1.5:  # nothing flows any more: shake it loose
                    rate = 0.8 * (1.0 if int((t - self._flow[1]) / 0.3) % 2 else -1.0)
                tw[3:] = rate * np.cross([0.0, 0.0, 1.0], self._d)
                u = list(_channels(M, tw, slice(3, 6)))
                drop = 0.2 * float(np.clip((tilt - 0.5) / 0.6, 0.0, 1.0))
                if n > 2 and M[2, 2] != 0.0:
                    u[2] = float(np.clip(2.0 * (mug[2] + 0.28 - drop - tip[2]) / M[2, 2], -1, 1))
                return Command(tuple(u), False)
            return zero
        if self.task == "open_drawer":
            G = f["drawer.grasp"][:3, 3]
            if obs.phase == "approach":
                p = f["ee.tcp"][:3, 3]
                tw[:3] = _toward(p, G, vmax=0.08)
                near = np.linalg.norm(G - p) < 0.012
                return Command(_channels(M, tw, slice(0, 3)), near and self._pulse(t))
            if obs.phase == "pull":
                if self._h0 is None:
                    self._h0 = G.copy()
                opened = float(np.linalg.norm(G - self._h0))
                if opened > 0.26:
                    return Command((0.0,) * n, self._pulse(t))
                tw[:3] = 0.06 * f["drawer.origin"][:3, 0]
                return Command(_channels(M, tw, slice(0, 3)), False)
            return zero
        if self.task == "open_door":
            G = f["door.grasp"][:3, 3]
            if obs.phase == "approach":
                p = f["ee.tcp"][:3, 3]
                tw[:3] = _toward(p, G, vmax=0.08)
                near = np.linalg.norm(G - p) < 0.012
                return Command(_channels(M, tw, slice(0, 3)), near and self._pulse(t))
            if obs.phase in ("push", "press"):
                tw[:3] = 0.04 * f["door.origin"][:3, 0]  # along the leaf's normal: open it
                return Command(_channels(M, tw, slice(0, 3)), False)
            if obs.phase == "drive":
                return Command((1.0,) + (0.0,) * (n - 1), False)
            return zero
        return zero
