"""World-pose readout of the named frames (``<instance>.<frame>`` sites) of a scene."""

from __future__ import annotations

import weakref

import mujoco
import numpy as np


def site_pose(model: mujoco.MjModel, data: mujoco.MjData, site: int) -> np.ndarray:
    """World pose (4x4) of site id ``site`` (after ``mj_forward``/``mj_step``)."""
    H = np.eye(4)
    H[:3, :3] = data.site_xmat[site].reshape(3, 3)
    H[:3, 3] = data.site_xpos[site]
    return H


_FRAME_SITES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _frame_sites(model: mujoco.MjModel) -> tuple[np.ndarray, tuple[str, ...]]:
    got = _FRAME_SITES.get(model)
    if got is None:
        names = [(i, model.site(i).name) for i in range(model.nsite)]
        names = [(i, n) for i, n in names if "." in n]
        got = (np.array([i for i, _ in names], dtype=np.int64), tuple(n for _, n in names))
        _FRAME_SITES[model] = got
    return got


def frame_poses(model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
    """World poses (4x4) of every site named ``<instance>.<frame>``, including ``ee.tcp``,
    ``ee.flange`` and ``wheelchair.origin``."""
    ids, names = _frame_sites(model)
    H = np.zeros((len(ids), 4, 4))
    H[:, :3, :3] = data.site_xmat[ids].reshape(-1, 3, 3)
    H[:, :3, 3] = data.site_xpos[ids]
    H[:, 3, 3] = 1.0
    return dict(zip(names, H))


def wheelchair_pose(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """World pose (4x4) of ``wheelchair.origin`` (floor level, chair centre, x forward)."""
    sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "wheelchair.origin")
    if sid < 0:
        raise KeyError("no site 'wheelchair.origin': the model must include models/edan/edan.xml")
    return site_pose(model, data, sid)
