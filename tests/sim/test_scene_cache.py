"""A process compiles each placed scene once: later loads get copies of that model, which
step as a fresh compile does, bit for bit, and a changed file or placement compiles anew."""

from __future__ import annotations

import os

import mujoco
import numpy as np

from sctc.geometry.spatial import pose, rot_z
from sctc.paths import models_dir
from sctc.sim import scene as scene_mod
from sctc.sim.scene import load_scene


def _counting(monkeypatch) -> list:
    calls: list = []
    compile_scene = scene_mod._compile_scene
    monkeypatch.setattr(scene_mod, "_SCENES", {})
    monkeypatch.setattr(
        scene_mod, "_compile_scene", lambda *a: calls.append(a[0].base) or compile_scene(*a)
    )
    return calls


def test_a_scene_is_compiled_once_and_each_load_gets_its_own_model(monkeypatch):
    calls = _counting(monkeypatch)
    H = pose(rot_z(0.2), np.array([0.7, -0.1, 0.72]))
    a = load_scene("kitchen", {"thermos": H})
    b = load_scene("kitchen", {"thermos": H})
    assert calls == ["kitchen"]
    assert a.model is not b.model and a.liquid.model is not b.liquid.model
    assert np.array_equal(a.model.geom_pos, b.model.geom_pos)
    a.model.geom_pos[0] += 1.0  # the liquid's co-simulation moves a scene's own geoms
    c = load_scene("kitchen", {"thermos": H})
    assert np.array_equal(c.model.geom_pos, b.model.geom_pos)
    H2 = H.copy()
    H2[0, 3] += 0.01
    load_scene("kitchen", {"thermos": H2})
    load_scene("kitchen", {"thermos": H}, cosim_liquid=False)
    assert calls == ["kitchen"] * 3  # another placement, another split: compiled anew


def test_a_copied_scene_steps_as_a_fresh_compile_does(monkeypatch):
    calls = _counting(monkeypatch)
    chair = pose(rot_z(-0.3), np.array([0.2, 0.1, 0.0]))
    runs = []
    for fresh in (True, False, True):
        if fresh:
            monkeypatch.setattr(scene_mod, "_SCENES", {})
        sc = load_scene("drawer", {"wheelchair": chair}, arm_q=np.full(7, 0.3))
        sc.data.ctrl[:] = 0.1
        for _ in range(300):
            mujoco.mj_step(sc.model, sc.data)
        runs.append(sc.data.qpos.copy())
    assert len(calls) == 2
    assert np.array_equal(runs[0], runs[1]) and np.array_equal(runs[1], runs[2])
    assert abs(runs[0][0] - 0.2) < 0.05  # the chair's placement is the state's, kept


def test_a_changed_scene_file_is_compiled_anew(monkeypatch, tmp_path):
    calls = _counting(monkeypatch)
    edan = models_dir() / "edan" / "scene.xml"
    xml = tmp_path / "mine.xml"
    xml.write_text(f'<mujoco model="mine"><include file="{edan}"/></mujoco>')
    load_scene(str(xml))
    load_scene(str(xml))
    st = xml.stat()
    os.utime(xml, ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))
    load_scene(str(xml))
    assert calls == [str(xml)] * 2
