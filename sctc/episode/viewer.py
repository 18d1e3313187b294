"""Interactive run in MuJoCo's viewer with the keyboard as the input device.

Keys (held keys repeat; each press holds its channel for 0.25 s):

========  ============================================
W / S     x1 + / -  (forward / back; manual: mode axis 1)
A / D     x2 + / -  (left / right)
R / F     x3 + / -  (up / down)
Space     trigger
M         switch mode (manual control)
========  ============================================

It needs a display; it cannot run headless.
"""

from __future__ import annotations

import time

from sctc.sim import Simulation
from sctc.users.observation import Command

HOLD_S = 0.25  # [s] a key press holds its channel this long (key repeat keeps it held)
KEYS: dict[str, tuple[int, float]] = {
    "W": (0, 1.0),
    "S": (0, -1.0),
    "A": (1, 1.0),
    "D": (1, -1.0),
    "R": (2, 1.0),
    "F": (2, -1.0),
}


class KeyboardViewer:
    """``mujoco.viewer.launch_passive`` plus a key callback turning presses into commands."""

    def __init__(self, sim: Simulation, sync_every_s: float = 1.0 / 60.0) -> None:
        import mujoco.viewer

        self.sim = sim
        self._pressed: dict[str, float] = {}
        self.handle = mujoco.viewer.launch_passive(sim.model, sim.data, key_callback=self._key)
        self._every = sync_every_s
        self._next = 0.0
        self._wall0 = time.perf_counter()
        self._sim0 = sim.time

    def _key(self, keycode: int) -> None:
        self._pressed[chr(keycode) if 32 <= keycode < 127 else ""] = time.perf_counter()

    def _held(self, key: str) -> bool:
        t = self._pressed.get(key)
        return t is not None and time.perf_counter() - t < HOLD_S

    @property
    def running(self) -> bool:
        return self.handle.is_running()

    def command(self, n_channels: int) -> Command:
        ch = [0.0] * n_channels
        for key, (i, v) in KEYS.items():
            if i < n_channels and self._held(key):
                ch[i] = v
        return Command(tuple(ch), self._held(" "), self._held("M"))

    def sync(self) -> None:
        """Redraw at about 60 Hz and keep the simulation at real time."""
        if self.sim.time < self._next:
            return
        self._next = self.sim.time + self._every
        self.handle.sync()
        ahead = (self.sim.time - self._sim0) - (time.perf_counter() - self._wall0)
        if ahead > 0:
            time.sleep(ahead)

    def close(self) -> None:
        self.handle.close()
