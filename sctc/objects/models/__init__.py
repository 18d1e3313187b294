"""Parametric object models: MuJoCo bodies, joints and geoms generated from a class's
properties (MjSpec).

A class names its builder in its YAML (``model: {builder: cup}``); the builder's
parameters are read from the class's properties of the same name (SI units), and a
parameter the class does not set takes the builder's default. An instance in a world may
override properties (``params: {height: 12 cm}``).

Conventions every builder keeps, so that class frames, outcomes and the liquid work on any
object:

- the object is built at the world origin, in its own frame (x, y, z of the class doc);
  the world file's pose moves it afterwards (``sctc.sim.scene``);
- ``root`` is the instance's top-level body, named ``<instance>``; a free object adds a
  free joint named ``<instance>``; a fixed one adds none;
- each moving part is a child body named ``<instance>_<part>`` whose frame coincides with
  the object's origin in the rest configuration (all joints at 0): a class frame ``on:``
  that part is the same offset in that body as on the root. Joints sit at their axes and are
  named ``<instance>_<joint>`` (an outcome ``joint: {role: door, joint: hinge}`` reads
  ``<instance>_hinge``);
- collision bits as models/edan/README.md: furniture ``contype=1 conaffinity=3``; parts
  only the robot touches ``contype=0 conaffinity=2``; the robot is ``contype=2
  conaffinity=1``;
- a container's liquid is top-level bodies ``<instance>_liquid<k>`` of one sphere each (the
  liquid co-simulation, ``sctc.sim.liquid``, splits them off);
- no sites: the caller adds one per class frame (``<instance>.<frame>``).
"""

from __future__ import annotations

from sctc.objects.models.registry import REGISTRY, Builder, Param, register

__all__ = ["Builder", "Param", "builder", "builders", "register"]


def builder(name: str) -> Builder | None:
    _load()
    return REGISTRY.get(name)


def builders() -> dict[str, Builder]:
    _load()
    return dict(REGISTRY)


def _load() -> None:
    """Import the builder modules (each registers its builders)."""
    from sctc.objects.models import containers, doors, furniture, small  # noqa: F401
