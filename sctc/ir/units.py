"""Units: parsing ``N*m/rad``-style unit strings into an SI scale and a dimension.

A dimension is a tuple of exponents over (length, angle, time, force, mass). Angle is
kept as its own dimension so that ``rad`` and ``m`` cannot be confused.
"""

from __future__ import annotations

import math
import re
from typing import NamedTuple

from sctc.errors import SctcError


class Dim(NamedTuple):
    length: int = 0
    angle: int = 0
    time: int = 0
    force: int = 0
    mass: int = 0

    def __mul__(self, other: Dim) -> Dim:  # type: ignore[override]
        return Dim(*(a + b for a, b in zip(self, other)))

    def __truediv__(self, other: Dim) -> Dim:
        return Dim(*(a - b for a, b in zip(self, other)))


NONE = Dim()
LENGTH = Dim(length=1)
ANGLE = Dim(angle=1)
TIME = Dim(time=1)
FORCE = Dim(force=1)
MASS = Dim(mass=1)
TORQUE = Dim(length=1, force=1)
LIN_STIFFNESS = Dim(length=-1, force=1)
ROT_STIFFNESS = Dim(length=1, angle=-1, force=1)
SPEED = Dim(length=1, time=-1)
ANGULAR_SPEED = Dim(angle=1, time=-1)

_ATOMS: dict[str, tuple[float, Dim]] = {
    "m": (1.0, LENGTH),
    "cm": (0.01, LENGTH),
    "mm": (0.001, LENGTH),
    "rad": (1.0, ANGLE),
    "deg": (math.pi / 180.0, ANGLE),
    "s": (1.0, TIME),
    "ms": (0.001, TIME),
    "N": (1.0, FORCE),
    "kg": (1.0, MASS),
    "Hz": (1.0, Dim(time=-1)),
}

DIM_NAMES: dict[Dim, str] = {
    NONE: "a plain number",
    LENGTH: "a length",
    ANGLE: "an angle",
    TIME: "a time",
    FORCE: "a force",
    MASS: "a mass",
    TORQUE: "a torque",
    LIN_STIFFNESS: "a translational stiffness",
    ROT_STIFFNESS: "a rotational stiffness",
    SPEED: "a speed",
    ANGULAR_SPEED: "an angular speed",
}

SI_UNIT: dict[Dim, str] = {
    LENGTH: "m",
    ANGLE: "rad",
    TIME: "s",
    FORCE: "N",
    MASS: "kg",
    TORQUE: "N*m",
    LIN_STIFFNESS: "N/m",
    ROT_STIFFNESS: "N*m/rad",
    SPEED: "m/s",
    ANGULAR_SPEED: "rad/s",
}

TYPE_DIMS: dict[str, Dim] = {
    "length": LENGTH,
    "angle": ANGLE,
    "time": TIME,
    "force": FORCE,
    "number": NONE,
    "stiffness": LIN_STIFFNESS,
    "rot_stiffness": ROT_STIFFNESS,
    "speed": SPEED,
    "angular_speed": ANGULAR_SPEED,
}


def describe(dim: Dim) -> str:
    if dim in DIM_NAMES:
        return DIM_NAMES[dim]
    parts = [f"{n}^{e}" for n, e in zip(Dim._fields, dim) if e]
    return "a quantity of " + "*".join(parts)


class UnitError(SctcError, ValueError):
    pass


def parse_unit(text: str) -> tuple[float, Dim]:
    """``"N*m/rad"`` -> (1.0, ROT_STIFFNESS). Raises UnitError on an unknown atom."""
    scale, dim = 1.0, NONE
    tokens = re.split(r"([*/])", text.strip())
    op = "*"
    for tok in tokens:
        if tok in ("*", "/"):
            op = tok
            continue
        if tok not in _ATOMS:
            raise UnitError(f"unknown unit `{tok}`")
        s, d = _ATOMS[tok]
        if op == "*":
            scale, dim = scale * s, dim * d
        else:
            scale, dim = scale / s, dim / d
    return scale, dim
