"""Shared helpers: EDAN alone on a floor with the controller stack in the loop."""

import numpy as np
import pytest

from sctc.control import ControllerStack, RobotModel
from sctc.sim import Simulation, load_scene


@pytest.fixture(scope="session")
def robot_model():
    return RobotModel()


class Loop:
    """Steps the simulation with the stack; records tcp position and outputs."""

    def __init__(self, robot_model, scene="edan", **stack_kw):
        self.sim = Simulation(load_scene(scene))
        self.stack = ControllerStack(robot_model, **stack_kw)
        self.H0 = self.stack.reset(self.sim.state())
        self.out = None

    def run(self, H_tar, params, steps, record=False):
        trace = []
        for _ in range(steps):
            self.out = self.stack.step(H_tar, params, self.sim.state())
            self.sim.apply(self.out)
            self.sim.step()
            if record:
                trace.append(self.sim.tcp_pose()[:3, 3].copy())
        return np.array(trace)


@pytest.fixture
def loop(robot_model):
    return lambda **kw: Loop(robot_model, **kw)
