"""The builder registry: what a parametric model is (``Builder``, its ``Param``s) and the
builders registered so far."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import mujoco

# build(spec, root, instance, params) -> {part: body}; params hold every Param [SI]
BuildFn = Callable[[mujoco.MjSpec, mujoco.MjsBody, str, Mapping[str, float]], dict]


@dataclass(frozen=True)
class Param:
    """A builder parameter: its default [SI] and dimension (``length``, ``angle``, ``mass``,
    ``stiffness`` [N m/rad or N/m], ``damping``, ``count``, ``none``)."""

    name: str
    default: float
    dim: str = "length"
    doc: str = ""


@dataclass(frozen=True)
class Builder:
    """A parametric model: ``parts`` the class frames may ride on (the first is the root,
    ``body``), ``joints`` it creates (without the instance prefix), ``frames_on`` the part a
    frame rides on by default."""

    name: str
    doc: str
    params: tuple[Param, ...]
    build: BuildFn
    parts: tuple[str, ...] = ("body",)
    joints: tuple[str, ...] = ()
    frames_on: str = "body"
    free: bool = False  # the object is loose (a free joint), not fixed to the world

    def values(self, props: Mapping[str, float]) -> dict[str, float]:
        """Every parameter [SI]: the class's property of that name, else the default."""
        return {p.name: float(props.get(p.name, p.default)) for p in self.params}


REGISTRY: dict[str, Builder] = {}


def register(b: Builder) -> Builder:
    if b.name in REGISTRY:
        raise ValueError(f"builder {b.name!r} is registered twice")
    REGISTRY[b.name] = b
    return b
