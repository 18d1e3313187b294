"""World-pose readout of the named frames (``<instance>.<frame>`` sites) of a scene."""

from __future__ import annotations

import mujoco
import numpy as np


def site_pose(model: mujoco.MjModel, data: mujoco.MjData, site: int) -> np.ndarray:
    """World pose (4x4) of site id ``site`` (after ``mj_forward``/``mj_step``)."""
    H = np.eye(4)
    H[:3, :3] = data.site_xmat[site].reshape(3, 3)
    H[:3, 3] = data.site_xpos[site]
    return H


def frame_poses(model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
    """World poses (4x4) of every site named ``<instance>.<frame>``, including ``ee.tcp``,
    ``ee.flange`` and ``wheelchair.origin``."""
    out = {}
    for i in range(model.nsite):
        name = model.site(i).name
        if "." in name:
            out[name] = site_pose(model, data, i)
    return out


def wheelchair_pose(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """World pose (4x4) of ``wheelchair.origin`` (floor level, chair centre, x forward)."""
    sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "wheelchair.origin")
    if sid < 0:
        raise KeyError("no site 'wheelchair.origin': the model must include models/edan/edan.xml")
    return site_pose(model, data, sid)
