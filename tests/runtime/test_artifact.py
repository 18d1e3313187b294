"""Artifact round trip: compile -> write -> load in another directory -> same outputs."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from ir_examples import pour_water_world

from sctc import artifact
from sctc.runtime import World, bind

ROOT = Path(__file__).resolve().parents[2]

TRACE = (
    [(0.0, 0.0, 0.0, 0.0)] * 1000 + [(0.3, -0.7, -0.3, 0.0)] * 1500 + [(0.4, 0.2, 0.0, 0.0)] * 300
)

RUN = """
import json, sys
import numpy as np
from sctc import artifact
from sctc.runtime import World, bind
from ir_examples import pour_water_world
skill = artifact.load(sys.argv[1], use_c=sys.argv[2] == "c")
w = pour_water_world()
b = bind(skill, World(w["objects"], w["grasps"], w["wheelchair"]), w["ee"])
trace = json.loads(sys.argv[3])
out = []
for u in trace:
    r = b.step(u)
    out.append([r.phase, r.target_pose.ravel().tolist()])
assert "lark" not in sys.modules and "sctc.frontend.parse" not in sys.modules
print(json.dumps(out))
"""


def _run_here(skill) -> list:
    w = pour_water_world()
    b = bind(skill, World(w["objects"], w["grasps"], w["wheelchair"]), w["ee"])
    return [[r.phase, r.target_pose.ravel().tolist()] for r in map(b.step, TRACE)]


def _run_elsewhere(path: Path, cwd: Path, mode: str, env: dict) -> list:
    import os

    here = str(Path(__file__).resolve().parent)  # ir_examples, beside this file
    env = dict(env, PYTHONPATH=os.pathsep.join(p for p in (here, env.get("PYTHONPATH")) if p))
    r = subprocess.run(
        [sys.executable, "-c", RUN, str(path), mode, json.dumps(TRACE)],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def _compare(a: list, b: list, atol: float) -> None:
    assert [x[0] for x in a] == [x[0] for x in b]
    np.testing.assert_allclose(np.array([x[1] for x in a]), np.array([x[1] for x in b]), atol=atol)


@pytest.mark.parametrize("as_dir", [False, True])
def test_round_trip_in_another_directory(pour, tmp_path, as_dir):
    path = tmp_path / ("pour_dir/" if as_dir else "pour.sctc")
    artifact.write(pour, str(path) if not as_dir else str(path) + os.sep)
    m = artifact.read_manifest(path)
    assert m["name"] == "pour_water" and m["source_hash"] == "hand-built:pour_water:v1"
    assert [p["name"] for p in m["phases"]] == ["lift", "translate", "tilt", "pour", "done"]
    assert set(m["tools"]) >= {"casadi", "proxsuite", "sctc"}
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    _compare(_run_here(pour), _run_elsewhere(path.resolve(), elsewhere, "sx", env), 1e-12)


def test_c_codegen_round_trip(pour, tmp_path):
    path = artifact.write(pour, tmp_path / "pour.sctc", codegen="c")
    env = dict(os.environ, PYTHONPATH=str(ROOT), SCTC_CACHE=str(tmp_path / "cache"))
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    _compare(_run_here(pour), _run_elsewhere(path, elsewhere, "c", env), 1e-9)
    assert len(list((tmp_path / "cache").glob("*.so"))) == 1


def test_load_errors_say_how_to_fix(tmp_path):
    with pytest.raises(artifact.ArtifactError, match="sctc compile"):
        artifact.load(tmp_path / "missing.sctc")
