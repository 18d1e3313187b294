"""Who controls the tablet and where the 3-D input goes: the tabs that connect and leave,
the messages they send (validated by :mod:`sctc.tablet.protocol`), the device the input
drives (the arm, the chair, the task list) and the command the robot gets each cycle.

:class:`Router` holds that part of :class:`~sctc.tablet.session.Tablet` (a mixin on its
state, under its lock).
"""

from __future__ import annotations

import math
import time

from sctc.episode import Command
from sctc.tablet.protocol import DEVICES, Message
from sctc.tablet.state import TabletState
from sctc.users.observation import Observation

DRIVE_SPEED = 0.3  # [m/s] wheelchair forward speed at full x1 (drive mode)
DRIVE_YAW = 0.5  # [rad/s] yaw rate at full x2
INPUT_TIMEOUT_S = 0.5  # [s] a page input older than this counts as released
SELECT_EDGE = 0.5  # x1 beyond this moves the tablet selection by one


class Router(TabletState):
    """The tablet's clients and input routing (a mixin of ``Tablet``)."""

    def connect(self, client: str) -> None:
        with self.lock:
            self.clients.add(client)
            if self.controller is None:
                self.controller = client

    def disconnect(self, client: str) -> None:
        with self.lock:
            self.clients.discard(client)
            if self.controller == client:
                self.controller = None
                self.hold = True  # the robot holds its pose until a tab resumes
                self._page_cmd = Command((0.0, 0.0, 0.0))
                self._page_time = -math.inf
                self.log.append("the controlling tab left: holding")

    def handle(self, client: str, msg: Message) -> str | None:
        """Apply a validated message; returns a refusal reason, or None."""
        with self.lock:
            if msg.type == "control":
                if self.controller not in (None, client):
                    return "another tab controls the robot"
                self.controller = client
                return None
            if client != self.controller:
                return "this tab only watches; take control first"
            if msg.type == "input":
                self._page_cmd = Command(msg.channels, msg.trigger)
                self._page_time = time.monotonic()
            elif msg.type == "switch":
                self._page_switch = True
            elif msg.type == "device":
                self._set_device(msg.device)
            elif msg.type == "select":
                self._move_selection(msg.delta)
            elif msg.type == "choose":
                entry = next((t for t in self.tasks if t.id == msg.task), None)
                if entry is None:
                    return f"no task {msg.task[:80]!r} in this world"
                self.pending = entry
            elif msg.type == "stop":
                self.stop_requested = True
            elif msg.type == "reset":
                self.reset_requested = True
            elif msg.type == "resume":
                self.hold = False
                self.log.append("resumed")
        return None

    def _set_device(self, device: str) -> None:
        if device in DEVICES and device != self.device:
            self.device = device
            self.log.append(f"input drives the {device}")

    def _move_selection(self, delta: int) -> None:
        if self.tasks:
            self.selection = (self.selection + delta) % len(self.tasks)

    # ------------------------------------------------------------------ input routing
    def _raw(self, obs: Observation | None) -> Command:
        """The 3-D input this cycle, from the device, the simulated user or the page."""
        if self.device_user is not None:
            return self.device_user.act(obs)
        with self.lock:
            fresh = time.monotonic() - self._page_time < INPUT_TIMEOUT_S
            page = self._page_cmd if fresh else Command((0.0, 0.0, 0.0))
            switch, self._page_switch = self._page_switch, False
        if self.sim_user is not None and self.device == "arm" and obs is not None:
            c = self.sim_user.act(obs)
            return Command(c.channels, c.trigger, switch)
        return Command(page.channels, page.trigger, switch)

    def route(self, obs: Observation | None) -> Command:
        """Called by the robot at the user rate: head switch, drive and tablet modes; returns
        the command for the skill (zero unless the input drives the arm)."""
        raw = self._raw(obs)
        ch = tuple(raw.channels) + (0.0,) * (3 - len(raw.channels))
        self.last_input = (ch[:3], bool(raw.trigger))
        with self.lock:
            if raw.switch_mode and not self._prev_switch:
                self._set_device(DEVICES[(DEVICES.index(self.device) + 1) % len(DEVICES)])
            self._prev_switch = bool(raw.switch_mode)
            robot = self.robot
            trig_edge = raw.trigger and not self._prev_trigger
            self._prev_trigger = bool(raw.trigger)
            hold = self.hold
            if robot is not None:
                robot.hold = hold
                robot.drive = (
                    (DRIVE_SPEED * ch[0], DRIVE_YAW * ch[1])
                    if self.device == "wheelchair" and not hold
                    else None
                )
            if self.device == "tablet" and not hold:
                if abs(ch[0]) >= SELECT_EDGE > abs(self._prev_x1):
                    self._move_selection(-1 if ch[0] > 0 else 1)  # forward: up the list
                if trig_edge and self.tasks:
                    self.pending = self.tasks[self.selection]
            self._prev_x1 = ch[0]
            if self.device != "arm" or hold:
                n = len(raw.channels)
                return Command((0.0,) * n)
        return Command(raw.channels, raw.trigger)

    # ------------------------------------------------------------------ the robot
