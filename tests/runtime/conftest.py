from __future__ import annotations

import numpy as np
import pytest
from ir_examples import open_door, open_door_world, pour_water, pour_water_world

from sctc.codegen import compile_skill
from sctc.runtime import World, bind


@pytest.fixture(scope="session")
def pour():
    return compile_skill(pour_water())


@pytest.fixture(scope="session")
def door():
    return compile_skill(open_door())


def world_of(d: dict) -> World:
    return World(d["objects"], d["grasps"], d["wheelchair"])


@pytest.fixture
def pour_bound(pour):
    w = pour_water_world()
    return bind(pour, world_of(w), w["ee"])


@pytest.fixture
def door_bound(door):
    w = open_door_world()
    return bind(door, world_of(w), w["ee"])


def flat(H: np.ndarray) -> np.ndarray:
    return np.asarray(H, dtype=float).ravel(order="F")
