"""The person in the chair: frames that follow their size, keep-out volumes the safety
layer enforces whatever the skill says, and the speed bound near the face."""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

import numpy as np
import pytest

from sctc.episode.perception import pose_matrix
from sctc.objects.world import load_world
from sctc.sim import load_scene
from sctc.sim.build import scene_source
from sctc.sim.user import KeepOut

PROBE = """\
import "lib/motion.sct"

skill touch_face(switch: switch)
  interface: x1, x2, x3, trigger
  rates: 8 cm/s, 30 deg/s
  phase reach initial
    use translate()
    hand ready
    -> done success when distance(ee, wheelchair.head) < 2 cm
"""

# the user's head put where the hand starts near it (a probe, not a person's proportions)
NEAR = """\
wheelchair: {xyz: [0, 0, 0], rpy: [0, 0, 0], params: {head_x: 55 cm, sitting_height: 62 cm}}
objects:
  wall: {class: doorway, xyz: [1.02, 0.45, 0]}
  opener: {class: switch, xyz: [0.875, -0.3, 1.0], rpy: [0, 0, 3.14159265]}
start: {before: opener, back: 20 cm}
"""


def _write(d: Path, name: str, text: str) -> Path:
    p = d / name
    p.write_text(textwrap.dedent(text))
    return p


def test_the_user_frames_follow_their_sitting_height(tmp_path):
    w, diags = load_world(str(_write(tmp_path, "w.yaml", NEAR)))
    assert not diags
    mouth = w.db.frames("wheelchair")["mouth"].offset.xyz
    assert mouth == pytest.approx((0.55 + 0.09, 0, 0.52 + 0.75 * 0.62))
    bad = _write(tmp_path, "b.yaml", "wheelchair: {params: {sitting_height: 80 kg}}\n")
    _, diags = load_world(str(bad))
    assert [(d.code, d.span.line) for d in diags] == [("property-value", 1)]


@pytest.mark.parametrize("world", ["kitchen", "door", "drawer", "hallway"])
def test_the_bundled_worlds_start_clear_of_the_user(world):
    w, _ = load_world(world)
    placements = {i.name: pose_matrix(i.pose) for i in w.instances}
    placements["wheelchair"] = pose_matrix(w.wheelchair)
    scene = load_scene(scene_source(w), placements, cosim_liquid=False)
    ko = KeepOut(scene.model)
    assert len(ko.geoms) > 20  # the arm's links, the palm and the fingers
    assert ko.check(scene.data) is None
    tcp = scene.data.site_xpos[scene.index.tcp_site]
    assert ko.head_distance(scene.data, tcp) > 0.4


def test_the_arm_is_stopped_at_the_keep_out_and_slow_near_the_face(tmp_path):
    from sctc.episode import run_episode
    from sctc.episode.tasks import task_for_world
    from sctc.users import make_user
    from sctc.verify import check_file

    skill = check_file(_write(tmp_path, "touch_face.sct", PROBE)).skill
    world = _write(tmp_path, "near.yaml", NEAR)
    binding = (("switch", "opener"),)
    task = task_for_world(skill, tmp_path / "touch_face.sct", str(world), "edan", binding, 20.0)
    res = run_episode(task, make_user("semg", 1), seed=1, out_dir=tmp_path / "run")
    assert not res.success and res.reason == "safety"
    events = json.loads((tmp_path / "run" / "events.json").read_text())
    zone = [e for e in events if e["kind"] == "face_zone"]  # (joint_limit events besides)
    assert zone and "speed bounded to 5 cm/s" in zone[0]["detail"]
    trip = next(e for e in events if e["kind"] == "safety_trip")
    assert trip["detail"].startswith("keep-out: ") and "inside the user's" in trip["detail"]
    log = np.load(tmp_path / "run" / "log.npz")
    v = np.linalg.norm(np.diff(log["ipol_pos"], axis=0), axis=1) / np.diff(log["t"])
    assert v.max() <= 0.05 + 1e-6  # the commanded hand, under the face's speed bound


@pytest.mark.parametrize(
    "task", ["pour_water", "open_drawer", "open_door", "press_switch", "open_cupboard"]
)
def test_every_bundled_task_starts_with_the_arm_clear_of_the_user(task):
    """The start postures come from IK that rejects postures inside the keep-out (the door's
    first solution put the upper arm 14 cm into the user's torso)."""
    from sctc.episode.episode import Episode
    from sctc.users import make_user

    ep = Episode(task, make_user("semg", 0), seed=0)
    assert ep.keep_out is not None and ep.keep_out.check(ep.sim.data) is None
