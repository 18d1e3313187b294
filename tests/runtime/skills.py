"""Small hand-built skills for the runtime tests."""

from __future__ import annotations

import numpy as np

from sctc import ir
from sctc.codegen import compile_skill
from sctc.runtime import RuntimeConfig, World, bind

TCP = ir.EEFrame("tcp")
WORLD = ir.WorldFrame("world", "origin")
XYZ = ir.Mapping(WORLD, (ir.Input("x1"), ir.Input("x2"), ir.Input("x3"), None, None, None))
FREE = RuntimeConfig(max_step_m=10.0, max_step_rad=10.0)


def z_bound(name, lo, hi, hard=True, weight=1.0, priority=0):
    return ir.Bound(name, ir.Dof(TCP, "z"), lo, hi, ir.Softness(hard, weight, priority))


def one_phase(*constraints, mappings=(XYZ,)) -> ir.Skill:
    return ir.Skill(
        "t", (), ir.Interface(), (ir.Phase("p", mappings, tuple(constraints), initial=True),)
    )


def pose(xyz, rpy=(0.0, 0.0, 0.0)) -> np.ndarray:
    from sctc.geometry import spatial

    return spatial.euler_pose(xyz, rpy)


def project_once(skill: ir.Skill, H: np.ndarray, mode: str = "qp", config=FREE):
    from dataclasses import replace

    cfg = replace(config, projection=replace(config.projection, mode=mode))
    b = bind(compile_skill(skill), World({}), H, cfg)
    return b, b.step((0.0, 0.0, 0.0))
