"""Recorded inputs: replay a log so that a run reproduces exactly, and record one.

The CSV format (``#`` comment lines allowed)::

    time,x1,x2,x3,trigger,switch_mode
    0.001,0.0,0.5,0.0,0,0

``time`` [s] is the observation time at which the command was given; channels are in
[-1, 1]; ``trigger`` and ``switch_mode`` are 0/1 (``switch_mode`` may be omitted). An episode
log (``log.npz``, 100 Hz) works too: its ``t`` and ``user`` (x1, x2, x3, trigger) columns are
read, and under manual control a change of its ``mode`` column is a switch press.
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import NamedTuple

import numpy as np

from sctc.users.simulated import _command


class Recording(NamedTuple):
    time: np.ndarray  # (N,) [s], non-decreasing
    channels: np.ndarray  # (N, n) in [-1, 1]
    trigger: np.ndarray  # (N,) bool
    switch_mode: np.ndarray  # (N,) bool


def _from_columns(time, cols: np.ndarray, n: int | None, source: str) -> Recording:
    cols = np.atleast_2d(np.asarray(cols, dtype=float))
    time = np.asarray(time, dtype=float).ravel()
    if cols.shape[0] != time.shape[0]:
        raise ValueError(f"{source}: {time.shape[0]} times but {cols.shape[0]} input rows")
    n = cols.shape[1] - 1 if n is None else n
    if n < 1 or cols.shape[1] < n + 1:
        raise ValueError(f"{source}: need channels and a trigger column, got {cols.shape[1]}")
    if np.any(np.diff(time) < 0):
        raise ValueError(f"{source}: times must not decrease")
    sw = cols[:, n + 1] > 0.5 if cols.shape[1] > n + 1 else np.zeros(len(time), bool)
    return Recording(time, cols[:, :n].copy(), cols[:, n] > 0.5, sw)


def load_recording(path: str | Path) -> Recording:
    """Read a CSV input log or the ``time``/``user`` columns of an episode ``log.npz``."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no input log {path}: record one with `sctc run --out DIR`")
    if path.suffix == ".npz":
        with np.load(path, allow_pickle=False) as z:
            tkey = "t" if "t" in z.files else "time"
            missing = [k for k in (tkey, "user") if k not in z.files]
            if missing:
                raise ValueError(f"{path}: no column(s) {missing}; columns: {z.files}")
            user = np.atleast_2d(np.asarray(z["user"], dtype=float))
            if "mode" in z.files and len(z["mode"]) == len(user) and np.all(z["mode"] >= 0):
                # manual control: a mode change in the log is a switch press at that row
                mode = np.asarray(z["mode"])
                sw = np.r_[False, mode[1:] != mode[:-1]].astype(float)[:, None]
                user = np.hstack([user, sw])
                return _from_columns(z[tkey], user, user.shape[1] - 2, str(path))
            return _from_columns(z[tkey], user, None, str(path))
    with path.open(newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].lstrip().startswith("#")]
    if not rows or rows[0][0].strip() != "time":
        raise ValueError(f"{path}: the first row must be the header 'time,x1,...,trigger'")
    head = [h.strip() for h in rows[0]]
    if "trigger" not in head:
        raise ValueError(f"{path}: no 'trigger' column in {head}")
    n = head.index("trigger") - 1
    data = np.array([[float(v) for v in r] for r in rows[1:]], dtype=float).reshape(-1, len(head))
    return _from_columns(data[:, 0], data[:, 1:], n, str(path))


def save_recording(rec: Recording, path: str | Path) -> None:
    """Write ``rec`` as CSV (exact: floats are written with ``repr``)."""
    n = rec.channels.shape[1]
    with Path(path).open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", *(f"x{i + 1}" for i in range(n)), "trigger", "switch_mode"])
        for t, c, tr, sw in zip(*rec):
            w.writerow([repr(float(t)), *(repr(float(v)) for v in c), int(tr), int(sw)])


class ReplayUser:
    """Gives, at each observation time, the last recorded command at or before it (zeros
    before the first). ``reset`` rewinds; the task and control are not checked."""

    def __init__(self, recording: Recording, source: str = "") -> None:
        self.rec = recording
        self.source = source
        self._i = 0

    @classmethod
    def from_file(cls, path: str | Path) -> ReplayUser:
        return cls(load_recording(path), str(path))

    def reset(self, seed: int, task: str, control: str) -> None:
        self._i = 0

    def act(self, obs):
        r, t = self.rec, float(obs.time)
        i = int(np.searchsorted(r.time, t + 1e-9, side="right")) - 1
        if i < 0:
            return _command(np.zeros(r.channels.shape[1]), False, False)
        # a switch press fires once, at the observation that reaches its row
        sw = bool(r.switch_mode[i]) and i >= self._i
        self._i = i + 1 if sw else self._i
        return _command(r.channels[i], bool(r.trigger[i]), sw)


class RecordingUser:
    """Wraps a user and records every command it gives (see :meth:`recording`)."""

    def __init__(self, user) -> None:
        self.user = user
        self._rows: list[tuple] = []

    def reset(self, seed: int, task: str, control: str) -> None:
        self._rows = []
        self.user.reset(seed, task, control)

    def act(self, obs):
        cmd = self.user.act(obs)
        self._rows.append((float(obs.time), cmd.channels, cmd.trigger, cmd.switch_mode))
        return cmd

    def recording(self) -> Recording:
        if not self._rows:
            return Recording(np.zeros(0), np.zeros((0, 3)), np.zeros(0, bool), np.zeros(0, bool))
        t, c, tr, sw = zip(*self._rows)
        return Recording(np.array(t), np.array(c, float), np.array(tr, bool), np.array(sw, bool))
