"""Worlds built from object classes: frame expressions, instance params, located world
diagnostics, MJCF assets, start states, and the built scene's sites where the class says."""

from __future__ import annotations

import textwrap
from pathlib import Path

import mujoco
import numpy as np
import pytest

from sctc.episode.perception import pose_matrix
from sctc.episode.prepare import start_plan
from sctc.episode.tasks import TaskSpec
from sctc.ir import units as U
from sctc.objects.db import load_db, load_db_checked
from sctc.objects.expr import ExprError, Quantity, evaluate
from sctc.objects.world import load_world
from sctc.sim import Simulation, load_scene
from sctc.sim.build import scene_source


def _write(d: Path, rel: str, text: str) -> Path:
    p = d / rel
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(textwrap.dedent(text))
    return p


def _codes(diags) -> set[tuple[str, int, int]]:
    return {(d.code, d.span.line, d.span.column) for d in diags}


def test_expressions_carry_units_and_reject_mixed_ones():
    h = {"height": Quantity(0.1, U.LENGTH), "tilt": Quantity(0.5, U.ANGLE)}
    assert evaluate("-height / 2 - 5 mm", h).value == pytest.approx(-0.055)
    assert evaluate("2 * (height + 1 cm)", h).value == pytest.approx(0.22)
    assert evaluate("90 deg", {}).value == pytest.approx(np.pi / 2)
    for bad in ("height + tilt", "heigth", "height /", "height ) 2", "1 / 0", "3 furlong"):
        with pytest.raises(ExprError):
            evaluate(bad, h)


def test_frames_follow_the_class_sizes_and_an_instance_own_params():
    db = load_db()
    cup = db.frames("cup")
    assert cup["opening"].offset.xyz == pytest.approx((0, 0, 0.10))
    assert cup["grasp"].offset.xyz == pytest.approx((-0.045, 0, 0.05))
    tall = db.derive("cup@tall", "cup", ())  # nothing overridden: the class's frames
    assert tall.frames("cup@tall")["opening"].offset.xyz == pytest.approx((0, 0, 0.10))


def test_a_bad_frame_expression_is_located(tmp_path, monkeypatch):
    _write(
        tmp_path,
        "objects/mine.yaml",
        """\
        jar:
          is: container
          properties: {height: 12 cm}
          frames:
            opening: {xyz: [0, 0, heigth]}
            lid: {xyz: [0, 0, height + 10 deg]}
        """,
    )
    monkeypatch.setenv("SCTC_PATH", str(tmp_path))
    _, diags = load_db_checked()
    got = {(d.code, d.span.line) for d in diags}
    assert ("frame-expression", 5) in got and ("frame-expression", 6) in got
    assert any("its properties: height" in d.message for d in diags)


def test_a_world_builds_library_objects_with_their_own_sizes():
    path = Path(__file__).parent / "hall.yaml"
    w, diags = load_world(str(path))
    assert not diags, diags
    by = {i.name: i for i in w.instances}
    assert by["tall"].cls == "cup@tall" and by["tall"].built and by["tall"].base_cls == "cup"
    assert w.db.frames("cup@tall")["opening"].offset.xyz == pytest.approx((0, 0, 0.14))
    assert w.db.is_a("cup@tall", "container")
    src = scene_source(w)
    placements = {i.name: pose_matrix(i.pose) for i in w.instances}
    scene = load_scene(src, placements, cosim_liquid=False)
    sim = Simulation(scene)
    f = sim.frames()
    # the sites of the class frames are where the class and the world put them
    assert f["tall.opening"][:3, 3] == pytest.approx((1.2, -0.1, 0.72 + 0.14), abs=1e-9)
    assert f["short.opening"][:3, 3] == pytest.approx((1.2, 0.1, 0.72 + 0.10), abs=1e-9)
    # the cupboard's frames ride on its door: they turn with the hinge
    m, d = scene.model, scene.data
    h = f["cabinet.handle"][:3, 3].copy()
    d.qpos[m.jnt_qposadr[m.joint("cabinet_hinge").id]] = 0.5
    mujoco.mj_forward(m, d)
    h2 = Simulation(scene).frames()["cabinet.handle"][:3, 3]
    assert np.linalg.norm(h2 - h) > 0.1
    hinge = f["cabinet.hinge"][:3, 3]
    assert np.linalg.norm((h2 - hinge)[:2]) == pytest.approx(np.linalg.norm((h - hinge)[:2]))
    # the cups stand on the table for a second
    d.qpos[m.jnt_qposadr[m.joint("cabinet_hinge").id]] = 0.0
    mujoco.mj_forward(m, d)
    p0 = d.body("tall").xpos.copy()
    for _ in range(int(1.0 / m.opt.timestep)):
        mujoco.mj_step(m, d)
    assert np.linalg.norm(d.body("tall").xpos - p0) < 0.003
    assert sorted(scene.instances) == ["cabinet", "short", "table1", "tall"]


def test_world_mistakes_about_built_objects_are_located(tmp_path):
    w = _write(
        tmp_path,
        "w.yaml",
        """\
        objects:
          cup1: {class: cup, params: {hieght: 12 cm}}
          cup2: {class: cup, params: {height: 12 kg}}
          thing: {class: object}
          base: {class: box}
          wheelchair: {class: box}
        start: {before: cupp, back: 20 cm}
        """,
    )
    world, diags = load_world(str(w))
    got = _codes(diags)
    assert ("unknown-param", 2, 31) in got
    assert ("property-value", 3, 39) in got
    assert ("no-model", 4, 18) in got
    assert ("name-taken", 5, 3) in got  # EDAN's own body
    assert ("name-taken", 6, 3) in got
    assert ("unknown-object", 7, 17) in got
    hint = next(d.hint for d in diags if d.code == "unknown-param")
    assert "height" in hint
    bad = _write(tmp_path, "b.yaml", "objects:\n  a: {class: jar}\nscene: room.xml\n")
    _, diags = load_world(str(bad))
    assert [d.code for d in diags] == ["unknown-scene"]


def test_a_class_may_name_an_mjcf_asset(tmp_path, monkeypatch):
    _write(
        tmp_path,
        "objects/knob.xml",
        """\
        <mujoco>
          <worldbody>
            <body name="knob">
              <geom type="cylinder" size="0.02 0.01" mass="0.05"/>
              <body name="cap" pos="0 0 0.01">
                <joint name="turn" type="hinge" axis="0 0 1"/>
                <geom type="sphere" size="0.01" mass="0.01"/>
              </body>
            </body>
          </worldbody>
        </mujoco>
        """,
    )
    _write(
        tmp_path,
        "objects/knob.yaml",
        """\
        knob:
          is: object
          model: {mjcf: knob.xml}
          frames:
            top: {xyz: [0, 0, 0.02], part: cap}
        """,
    )
    monkeypatch.setenv("SCTC_PATH", str(tmp_path))
    db, diags = load_db_checked()
    assert not diags
    w = _write(tmp_path, "w.yaml", "objects:\n  k: {class: knob, xyz: [0.6, 0, 0.8]}\n")
    world, diags = load_world(str(w), db)
    assert not diags
    scene = load_scene(scene_source(world), {"k": pose_matrix(world.instances[0].pose)})
    f = Simulation(scene).frames()
    assert f["k.top"][:3, 3] == pytest.approx((0.6, 0, 0.82))
    assert scene.model.joint("k_turn").id >= 0 and scene.model.body("k_cap").id >= 0


def test_a_task_start_wins_else_the_world_start_holds(tmp_path):
    w = _write(
        tmp_path,
        "w.yaml",
        """\
        objects:
          opener: {class: switch, xyz: [0.875, -0.3, 1.0], rpy: [0, 0, 3.14159265]}
          mug1: {class: cup, xyz: [0.8, -0.3, 0.0]}
        start: {before: opener, back: 25 cm}
        """,
    )
    world, diags = load_world(str(w))
    assert not diags
    task = TaskSpec("t", "x.sct", "edan", str(w), (("switch", "opener"),), None)
    plan = start_plan(task, world)
    assert plan.kind == "before" and plan.instance == "opener" and plan.back == 0.25
    held = TaskSpec(
        "t",
        "x.sct",
        "edan",
        str(w),
        (("cup", "mug1"),),
        None,
        start="in_hand",
        in_hand=("cup",),
        start_explicit=True,
    )
    plan = start_plan(held, world)
    assert plan.kind == "in_hand" and plan.instance == "mug1" and plan.held == ("cup",)
    arm = _write(tmp_path, "a.yaml", "start: {arm: [0, 90 deg, 0, 0, 0, 0, 0]}\n")
    world, diags = load_world(str(arm))
    assert not diags and start_plan(task, world).arm_q == pytest.approx(
        (0, np.pi / 2, 0, 0, 0, 0, 0)
    )
