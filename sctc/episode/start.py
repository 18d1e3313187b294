"""Start conditions: EDAN at home, or already holding an object by contact physics."""

from __future__ import annotations

import os
from collections.abc import Mapping

import mujoco
import numpy as np

from sctc.control import ControllerStack, RobotModel
from sctc.control.ik import solve_ik
from sctc.errors import SctcError
from sctc.geometry.spatial import yaw_of
from sctc.ir import ControllerParams, HandCommand
from sctc.native import native_cycle
from sctc.robot import ARM_HOME, ARM_JOINTS, BASE_JOINTS
from sctc.sim import Simulation, is_grasped, load_scene
from sctc.sim.build import SceneSource
from sctc.sim.user import KeepOut

APPROACH_BACK = 0.06  # [m] the pre-grasp pose sits this far back along the approach axis
POWER_GRASP = HandCommand("power", stiffness=1.0)


class StartError(SctcError, RuntimeError):
    """The start condition could not be set up physically (IK or grasp failed)."""


def _run(sim: Simulation, stack: ControllerStack, H, params, seconds: float) -> None:
    """The stack toward ``H`` with ``params`` for ``seconds`` [s]: on the compiled cycle
    where it can be built (bit for bit the Python cycle, three times as fast)."""
    nc = native_cycle(sim, stack)
    for _ in range(int(round(seconds / sim.dt))):
        if nc is not None:
            nc.step(H, params)
            continue
        out = stack.step(H, params, sim.state())
        sim.apply(out)
        sim.step()


# the start postures found in this process, by what they depend on (``_start_key``): the
# IK's 41 solves are the same for every trial of a study in the same world
_POSTURES: dict[tuple, tuple[np.ndarray, np.ndarray]] = {}
_MAX_POSTURES = 64


def _start_key(scene, placements: Mapping[str, np.ndarray], instance: str, back: float):
    """What a start posture depends on, or None where it cannot be told (a scene by name
    only): the scene's source and its files' modification times, the placements, the
    instance, the distance back [m]."""
    if not isinstance(scene, SceneSource):
        return None
    files = [scene.base, *(o.mjcf for o in scene.objects if o.mjcf)]
    stamps = tuple((f, os.stat(f).st_mtime_ns if os.path.isfile(f) else None) for f in files)
    placed = tuple(sorted((k, np.asarray(v, float).tobytes()) for k, v in placements.items()))
    key = (scene, stamps, placed, instance, float(back))
    try:
        hash(key)
    except TypeError:
        return None
    return key


def _posture(
    robot: RobotModel,
    scene: str | SceneSource,
    placements: Mapping[str, np.ndarray],
    instance: str,
    back: float,
) -> tuple[np.ndarray, np.ndarray]:
    """``<instance>.grasp``'s world pose and the arm posture [rad] with the TCP ``back``
    [m] behind it along its approach axis (IK, out of the user's keep-out volumes); once
    per process for the same scene, placements and instance."""
    key = _start_key(scene, placements, instance, back)
    got = _POSTURES.get(key) if key is not None else None
    if got is None:
        G = _grasp_frame(scene, placements, instance)
        pre = G.copy()
        pre[:3, 3] -= back * G[:3, 2]
        q = _ik(robot, pre, instance, placements, _clear_of_user(scene, placements))
        got = (G, q)
        if key is not None:
            if len(_POSTURES) >= _MAX_POSTURES:
                _POSTURES.clear()
            _POSTURES[key] = got
    return got[0].copy(), got[1].copy()


def start_at_home(
    scene: str | SceneSource, placements: Mapping[str, np.ndarray], arm_q=None
) -> tuple[Simulation, ControllerStack]:
    sim = Simulation(load_scene(scene, dict(placements), arm_q=arm_q))
    stack = ControllerStack()
    stack.reset(sim.state())
    return sim, stack


def start_before(
    scene: str | SceneSource,
    placements: Mapping[str, np.ndarray],
    instance: str,
    back: float = 0.15,
) -> tuple[Simulation, ControllerStack]:
    """EDAN with the tcp ``back`` [m] behind ``<instance>.grasp`` along its approach axis,
    oriented for the grasp (the user has already turned the hand towards the object)."""
    robot = RobotModel()
    _, q = _posture(robot, scene, placements, instance, back)
    sim = Simulation(load_scene(scene, dict(placements), arm_q=q))
    stack = ControllerStack(robot)
    stack.reset(sim.state())
    return sim, stack


def _grasp_frame(
    scene: str | SceneSource, placements: Mapping[str, np.ndarray], instance: str
) -> np.ndarray:
    frames = Simulation(load_scene(scene, dict(placements))).frames()
    key = f"{instance}.grasp"
    if key not in frames:
        raise StartError(f"scene {scene!r} has no site {key!r} to grasp {instance!r} by")
    return frames[key]


def _chair_q(placements: Mapping[str, np.ndarray]) -> np.ndarray:
    """The base joints (x, y, yaw) of the world's wheelchair pose (origin if not placed), as
    ``load_scene`` sets them."""
    H = placements.get("wheelchair")
    if H is None:
        return np.zeros(3)
    H = np.asarray(H, dtype=float)
    return np.array([H[0, 3], H[1, 3], yaw_of(H)])


def _clear_of_user(scene, placements: Mapping[str, np.ndarray]):
    """``accept(q)`` for the IK: the posture leaves the arm out of the seated user's
    keep-out volumes (sctc.sim.user); None when the scene seats no user."""
    sc = load_scene(scene, dict(placements), cosim_liquid=False)
    if sc.user is None:
        return None
    ko = KeepOut(sc.model)
    m, d = sc.model, sc.data
    adr = sc.index.qpos[len(BASE_JOINTS) : len(BASE_JOINTS) + len(ARM_JOINTS)]

    def accept(q: np.ndarray) -> bool:
        d.qpos[adr] = q[len(BASE_JOINTS) : len(BASE_JOINTS) + len(ARM_JOINTS)]
        mujoco.mj_kinematics(m, d)
        return ko.check(d) is None

    return accept


def _ik(
    robot: RobotModel,
    H: np.ndarray,
    instance: str,
    placements: Mapping[str, np.ndarray],
    accept=None,
) -> np.ndarray:
    """Arm posture putting the tcp at ``H`` (world) with the chair where the world puts it
    and, with ``accept``, the arm out of the user's keep-out volumes."""
    q0 = np.zeros(robot.nv)
    q0[robot.base] = _chair_q(placements)
    q0[robot.arm] = ARM_HOME
    ik = solve_ik(robot, H, q0, restarts=40, accept=accept)
    if not ik.converged:
        if accept is not None and solve_ik(robot, H, q0, restarts=40).converged:
            raise StartError(
                f"every arm posture that reaches the start pose before {instance!r} puts the "
                "arm into the seated user's keep-out volumes; move the object, or the chair, "
                "in the world file so that the arm reaches it from the side"
            )
        raise StartError(
            f"no arm posture reaches the start pose before {instance!r}; move it closer to "
            "the wheelchair in the world file"
        )
    return ik.q[robot.arm]


def start_in_hand(
    scene: str | SceneSource,
    placements: Mapping[str, np.ndarray],
    instance: str,
    hand: HandCommand = POWER_GRASP,
    approach_s: float = 1.2,
    close_s: float = 1.2,
    cosim_liquid: bool = True,
) -> tuple[Simulation, ControllerStack]:
    """EDAN holding ``instance`` by its ``<instance>.grasp`` site, through contact only.

    The arm starts (by IK) 6 cm back from the grasp frame, moves in with the controller
    stack, and the hand closes; no weld or equality is added. Raises ``StartError`` if the
    object is not held afterwards. ``cosim_liquid``: see ``load_scene``.
    """
    robot = RobotModel()
    G, q = _posture(robot, scene, placements, instance, APPROACH_BACK)
    sim = Simulation(load_scene(scene, dict(placements), arm_q=q, cosim_liquid=cosim_liquid))
    stack = ControllerStack(robot)
    stack.reset(sim.state())
    _run(sim, stack, G, ControllerParams(safety_force=80.0), approach_s)
    _run(sim, stack, G, ControllerParams(safety_force=80.0, hand=hand), close_s)
    if not is_grasped(sim.model, sim.data, instance):
        raise StartError(f"the hand did not close on {instance!r} (check its grasp site)")
    return sim, stack
