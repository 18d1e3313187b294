"""Simulation of EDAN in MuJoCo: model files, scenes, stepping, sensors and frame readout."""

from sctc.paths import SCENES, scene_path
from sctc.robot import ARM_JOINTS, HAND_ACTUATED, ROBOT_JOINTS, edan_xml
from sctc.robot.state import RobotState
from sctc.sim.contacts import hand_contacts, is_grasped, is_held
from sctc.sim.frames import frame_poses, site_pose, wheelchair_pose
from sctc.sim.robot import robot_index
from sctc.sim.scene import Scene, load_scene
from sctc.sim.simulation import Simulation, SimulationWarning

__all__ = [
    "ARM_JOINTS",
    "HAND_ACTUATED",
    "ROBOT_JOINTS",
    "SCENES",
    "RobotState",
    "Scene",
    "Simulation",
    "SimulationWarning",
    "edan_xml",
    "frame_poses",
    "hand_contacts",
    "is_grasped",
    "is_held",
    "load_scene",
    "robot_index",
    "scene_path",
    "site_pose",
    "wheelchair_pose",
]
