"""The object database's frame offsets agree with the MJCF sites of the bundled scenes."""

import numpy as np
import pytest

from sctc.episode.perception import frame_offset, pose_matrix
from sctc.objects.db import load_db
from sctc.objects.world import load_world
from sctc.sim import frame_poses, load_scene


@pytest.mark.parametrize("name", ["kitchen", "drawer", "door"])
def test_database_frames_match_scene_sites(name):
    db = load_db()
    world, diags = load_world(name)
    assert world is not None and not diags
    sc = load_scene(world.scene)
    sites = frame_poses(sc.model, sc.data)
    checked = 0
    for inst in world.instances:
        H = pose_matrix(inst.pose)
        np.testing.assert_allclose(sites[f"{inst.name}.origin"], H, atol=1e-6, err_msg=inst.name)
        for frame, spec in db.frames(inst.cls).items():
            key = f"{inst.name}.{frame}"
            if spec.facing_body is not None or key not in sites:
                continue
            want = H @ frame_offset(db, inst.cls, frame)
            np.testing.assert_allclose(sites[key], want, atol=1e-6, err_msg=key)
            checked += 1
    assert checked >= 2


def test_end_effector_frames_match():
    db = load_db()
    sc = load_scene("edan")
    s = frame_poses(sc.model, sc.data)
    rel = np.linalg.inv(s["ee.tcp"]) @ s["ee.flange"]
    np.testing.assert_allclose(rel, frame_offset(db, "ee", "flange"), atol=1e-6)
