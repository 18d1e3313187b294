"""What viewers draw of a model (sctc/sim/visuals.py): every visible geom, fixed to its body."""

import base64
import json

import mujoco
import numpy as np

from sctc.sim.visuals import body_poses, scene_message, visuals

XML = """
<mujoco>
  <asset><mesh name="tet" vertex="0 0 0  0.1 0 0  0 0.1 0  0 0 0.1"/></asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 1"/>
    <body name="wheelchair" pos="0 0 0.3"><freejoint/>
      <geom type="box" size="0.3 0.2 0.1" rgba="0 0 1 1"/>
      <body name="link" pos="0 0 0.2"><joint type="hinge"/>
        <geom type="capsule" size="0.04 0.1" rgba="1 1 1 1"/>
        <geom type="mesh" mesh="tet"/>
        <geom type="sphere" size="0.02" group="3"/>
      </body>
    </body>
    <body name="table" pos="1 0 0.4"><geom type="cylinder" size="0.3 0.02" rgba="1 1 1 0.5"/>
      <geom type="box" size="0.1 0.1 0.1" rgba="1 0 0 0"/></body>
  </worldbody>
</mujoco>
"""


def test_visible_geoms_their_bodies_and_the_robot_tree():
    m = mujoco.MjModel.from_xml_string(XML)
    vis = visuals(m)
    # the collision-only sphere (group 3) and the invisible box (alpha 0) are left out
    assert [v.kind for v in vis] == ["plane", "box", "capsule", "mesh", "cylinder"]
    robot = {m.body(v.body).name for v in vis if v.robot}
    assert robot == {"wheelchair", "link"}


def test_the_scene_message_round_trips_and_the_poses_are_mujocos():
    m = mujoco.MjModel.from_xml_string(XML)
    d = mujoco.MjData(m)
    d.qpos[7] = 0.4
    mujoco.mj_forward(m, d)
    msg = json.loads(json.dumps(scene_message(m, 3)))
    assert msg["id"] == 3 and len(msg["geoms"]) == 5
    mesh = msg["meshes"]["0"]
    vert = np.frombuffer(base64.b64decode(mesh["vert"]), "<f4").reshape(-1, 3)
    face = np.frombuffer(base64.b64decode(mesh["face"]), "<u4").reshape(-1, 3)
    assert vert.shape == (m.mesh_vertnum[0], 3) and face.shape == (m.mesh_facenum[0], 3)
    assert np.allclose(vert, m.mesh_vert[: m.mesh_vertnum[0]])
    pose = np.array(body_poses(d, msg["body_ids"])).reshape(-1, 7)
    assert np.allclose(pose[:, :3], d.xpos[msg["body_ids"]], atol=1e-4)
    assert np.allclose(pose[:, 3:], d.xquat[msg["body_ids"]], atol=1e-4)
