"""EDAN's controllers: pose interpolator, Cartesian impedance, whole-body, hand, safety."""

from sctc.control.dynamics import RobotModel
from sctc.control.hand import CONFIGURATIONS, HandController
from sctc.control.ik import IKResult, solve_ik
from sctc.control.impedance import ImpedanceConfig
from sctc.control.interpolator import InterpolatorLimits, PoseInterpolator
from sctc.control.observer import MomentumObserver
from sctc.control.safety import SafetyEvent, SafetyMonitor
from sctc.control.stack import ControllerStack, RobotState, StackOutput
from sctc.control.trajectory import TimedPath, auto_motion_profile, time_parameterize
from sctc.control.whole_body import BaseCommand, WholeBodyConfig, WholeBodyFollower

__all__ = [
    "CONFIGURATIONS",
    "BaseCommand",
    "ControllerStack",
    "HandController",
    "IKResult",
    "ImpedanceConfig",
    "InterpolatorLimits",
    "MomentumObserver",
    "PoseInterpolator",
    "RobotModel",
    "RobotState",
    "SafetyEvent",
    "SafetyMonitor",
    "StackOutput",
    "TimedPath",
    "WholeBodyConfig",
    "WholeBodyFollower",
    "auto_motion_profile",
    "solve_ik",
    "time_parameterize",
]
