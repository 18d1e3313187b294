"""Real input devices as users of the episode loop: a 3-D spacemouse (``pyspacemouse``) and a
gamepad (``pygame``). Both are optional extras; opening one without its package raises an
error naming the package to install. Keyboard input lives in the episode viewer."""

from __future__ import annotations

import importlib
from dataclasses import dataclass

import numpy as np

from sctc.errors import SctcError

DEVICES = ("spacemouse", "gamepad")


class DeviceError(SctcError, RuntimeError):
    """A device is missing or its driver package is not installed; the message says how to
    fix it."""


def _require(module: str, package: str, device: str):
    try:
        return importlib.import_module(module)
    except ImportError as e:
        raise DeviceError(
            f"the {device} needs the Python package {package!r}: pip install {package} ({e})"
        ) from None


def _command(channels, trigger: bool, switch: bool):
    from sctc.users.observation import Command

    return Command(tuple(float(np.clip(c, -1.0, 1.0)) for c in channels), trigger, switch)


@dataclass(frozen=True)
class AxisMap:
    """Device axes -> channels x1 (forward), x2 (left), x3 (up): axis index per channel,
    sign per channel, and a deadzone (fraction of full deflection)."""

    axes: tuple[int, int, int]
    signs: tuple[float, float, float]
    deadzone: float = 0.05

    def apply(self, values) -> np.ndarray:
        v = np.array([s * float(values[a]) for a, s in zip(self.axes, self.signs)])
        return np.where(np.abs(v) < self.deadzone, 0.0, v)


class SpaceMouseUser:
    """A 3Dconnexion spacemouse through ``pyspacemouse``: translation axes are the channels,
    the left button is the trigger and the right button switches mode (manual control)."""

    def __init__(self, axis_map: AxisMap = AxisMap((1, 0, 2), (1.0, -1.0, 1.0))) -> None:
        self._m = _require("pyspacemouse", "pyspacemouse", "spacemouse")
        if not self._m.open():
            raise DeviceError("no spacemouse found: plug one in (and check udev permissions)")
        self.map = axis_map

    def reset(self, seed: int, task: str, control: str) -> None:
        pass

    def act(self, obs):
        s = self._m.read()
        b = tuple(getattr(s, "buttons", ()) or ())
        ch = self.map.apply((s.x, s.y, s.z))
        return _command(ch, bool(b[0]) if b else False, bool(b[1]) if len(b) > 1 else False)


class GamepadUser:
    """A gamepad through ``pygame``: left stick x1/x2, right stick vertical x3, button A the
    trigger, button B switches mode (manual control)."""

    def __init__(
        self, index: int = 0, axis_map: AxisMap = AxisMap((1, 0, 3), (-1.0, -1.0, -1.0), 0.1)
    ) -> None:
        pg = _require("pygame", "pygame", "gamepad")
        pg.init()
        pg.joystick.init()
        if pg.joystick.get_count() <= index:
            raise DeviceError(f"no gamepad #{index} found ({pg.joystick.get_count()} connected)")
        self._pg = pg
        self._js = pg.joystick.Joystick(index)
        self._js.init()
        self.map = axis_map

    def reset(self, seed: int, task: str, control: str) -> None:
        pass

    def act(self, obs):
        self._pg.event.pump()
        js = self._js
        axes = [js.get_axis(i) for i in range(js.get_numaxes())]
        if len(axes) <= max(self.map.axes):
            raise DeviceError(f"the gamepad has {len(axes)} axes; pass an AxisMap that fits")
        btn = [js.get_button(i) for i in range(js.get_numbuttons())]
        return _command(
            self.map.apply(axes),
            bool(btn[0]) if btn else False,
            bool(btn[1]) if len(btn) > 1 else False,
        )


def open_device(name: str):
    """A user reading the real device ``name`` (``spacemouse`` or ``gamepad``)."""
    if name == "spacemouse":
        return SpaceMouseUser()
    if name == "gamepad":
        return GamepadUser()
    raise DeviceError(f"unknown device {name!r}: use one of {DEVICES}")
