"""A joint at its stop is named as such, not reported as an external force alone."""

from __future__ import annotations

import json
import subprocess
import sys

import mujoco
import numpy as np

from sctc.paths import models_dir, skills_dir
from sctc.robot import ARM_JOINTS
from sctc.sim.limits import JointLimitWatch
from sctc.sim.scene import load_scene


def test_the_watch_names_a_joint_at_its_stop_with_hysteresis():
    scene = load_scene("door")
    m = scene.model
    watch = JointLimitWatch(m)
    j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "arm_j4")
    adr, (lo, _) = m.jnt_qposadr[j], m.jnt_range[j]
    q = np.zeros(m.nq)
    q[adr] = lo + np.radians(0.5)
    reached, left = watch.update(q)
    assert [(a.joint, a.side) for a in reached] == [("arm_j4", "lower")] and not left
    q[adr] = lo + np.radians(1.5)  # inside the release band: still at the stop
    assert watch.update(q) == ([], []) and [a.joint for a in watch.current] == ["arm_j4"]
    q[adr] = lo + np.radians(5.0)
    reached, left = watch.update(q)
    assert not reached and [a.joint for a in left] == ["arm_j4"]
    assert {a.joint for a in JointLimitWatch(m).at_limit(q)} <= set(ARM_JOINTS)


def test_a_target_beyond_the_stops_stops_the_run_as_a_joint_limit(tmp_path):
    # the mug's palm-forward grasp pose is 90 deg away from home: the elbow runs into its
    # stop and the observer reads the stop's reaction as about 60 N of external force
    out = tmp_path / "run"
    skill, world = skills_dir() / "grasp_object.sct", models_dir() / "worlds" / "kitchen.yaml"
    args = ["--world", str(world), "--bind", "obj=mug", "--user", "semg", "--max-time", "3"]
    cmd = [sys.executable, "-m", "sctc.cli", "run", str(skill), *args, "--out", str(out)]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert r.returncode == 1, r.stderr
    metrics = json.loads((out / "metrics.json").read_text())
    events = json.loads((out / "events.json").read_text())
    assert metrics["reason"] == "joint_limit"
    limit = [e for e in events if e["kind"] == "joint_limit"]
    trip = [e for e in events if e["kind"] == "safety_trip"]
    assert limit and "arm_j" in limit[0]["detail"] and "limit" in limit[0]["detail"]
    assert trip and limit[0]["detail"] in trip[0]["detail"] and limit[0]["t"] <= trip[0]["t"]


def test_a_stretched_arm_is_near_a_singularity_a_bent_one_is_not():
    from sctc.robot import ARM_HOME
    from sctc.sim.limits import SINGULAR, SingularityWatch
    from sctc.sim.simulation import Simulation

    sim = Simulation(load_scene("door"))
    watch = SingularityWatch(sim.model, sim.index.tcp_site, sim._arm_dof)
    q = sim.data.qpos
    arm = [
        sim.model.jnt_qposadr[mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_JOINT, n)]
        for n in ARM_JOINTS
    ]
    q[arm] = ARM_HOME
    mujoco.mj_forward(sim.model, sim.data)
    assert watch.sigma_min(sim.data) > 2 * SINGULAR and watch.update(sim.data) is None
    q[arm] = 0.0  # straight out: the elbow's axis and the wrist's line up
    mujoco.mj_forward(sim.model, sim.data)
    entered, sigma = watch.update(sim.data)
    assert entered and sigma < SINGULAR
    q[arm] = ARM_HOME
    mujoco.mj_forward(sim.model, sim.data)
    assert watch.update(sim.data)[0] is False  # left again
