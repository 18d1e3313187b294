"""The kitchen's liquid in a model of its own: the split, the coupling, reproducibility."""

import gc
import math
import threading

import mujoco
import numpy as np
import pytest

from sctc.control import ControllerStack
from sctc.episode.start import start_in_hand
from sctc.geometry.spatial import skew
from sctc.ir import ControllerParams, HandCommand
from sctc.native.loop import run_closed_loop
from sctc.sim import Simulation, load_scene
from sctc.sim.liquid import BLOCK_STEPS, LIQUID_DT, liquid_geoms
from sctc.sim.simulation import SimulationWarning

HOLD = ControllerParams(safety_force=80.0, hand=HandCommand("power", stiffness=1.0))


def test_the_split():
    sc = load_scene("kitchen")
    m, lm = sc.model, sc.liquid
    assert lm is not None and len(lm.spheres) >= 50
    L = lm.model
    assert set(lm.driven) == {"thermos", "mug"}
    # drawn and counted in the main model, as the collision-free geoms of one mocap body
    holder = m.body("thermos_liquid").id
    assert m.body_mocapid[holder] >= 0 and m.body_jntnum[holder] == 0
    geoms = liquid_geoms(m, "thermos")
    assert len(geoms) == len(lm.spheres) and set(m.geom_bodyid[geoms]) == {holder}
    assert not m.geom_contype[geoms].any() and not m.geom_conaffinity[geoms].any()
    np.testing.assert_array_equal(m.geom_size[geoms], L.geom_size[liquid_geoms(L, "thermos")])
    assert L.nv == 3 * len(lm.spheres)  # the spheres' slides only: containers are mocap
    assert L.opt.timestep == pytest.approx(LIQUID_DT)
    names = {L.body(i).name for i in range(L.nbody)}
    assert {"thermos", "mug", "table"} <= names and "base_x" not in names  # no robot
    assert L.nu == 0 and L.nsensor == len(lm.driven)
    # the coupled model, for comparison, keeps the liquid's dofs
    coupled = load_scene("kitchen", cosim_liquid=False)
    assert coupled.liquid is None and coupled.model.nv == m.nv + L.nv
    # scenes without a liquid are untouched
    assert load_scene("drawer").liquid is None


def test_the_thermos_carries_the_liquids_weight():
    sim = Simulation(load_scene("kitchen"))
    stack = ControllerStack()
    H0 = stack.reset(sim.state())
    run_closed_loop(sim, stack, 3.0, ControllerParams(), H0)
    m, d = sim.model, sim.data
    blocks = 3000 // BLOCK_STEPS
    assert sim.liquid.skipped > 0.3 * blocks  # the liquid rests: its blocks are skipped
    L = sim.liquid.ch.L
    mass = sum(L.body_mass[L.body(n).id] for n in sim.liquid.lm.spheres)  # [kg]
    f = sim.liquid.container_wrench("thermos")
    weight = mass * -L.opt.gravity[2]  # [N]
    assert 0.3 < weight < 0.4  # 35 cm^3 of water
    np.testing.assert_allclose(f[:3], [0.0, 0.0, -weight], atol=0.02 * weight)
    assert np.linalg.norm(f[3:]) < weight * 0.05  # at most 5 cm from the centre of mass
    np.testing.assert_allclose(sim.liquid.container_wrench("mug"), 0.0)  # the mug is empty
    np.testing.assert_allclose(d.xfrc_applied[m.body("mug").id], 0.0)


def test_a_resting_thermos_sleeps_and_gets_its_weight_back_when_woken():
    sim = Simulation(load_scene("kitchen"))
    stack = ControllerStack()
    H0 = stack.reset(sim.state())
    run_closed_loop(sim, stack, 2.0, ControllerParams(), H0)
    m, d, lq = sim.model, sim.data, sim.liquid
    tb = m.body("thermos").id
    tree = m.body_treeid[tb]
    # standing on the table, touching nothing else: its weight parked, asleep as in one model
    assert d.tree_asleep[tree] >= 0 and lq.n_parked == 1
    np.testing.assert_array_equal(d.xfrc_applied[tb], 0.0)
    parked = lq.container_wrench("thermos")
    assert parked[2] < -0.3
    asleep_ncon = d.ncon
    # something pushes it: MuJoCo wakes it, and the weight is back after that same step
    dof = m.body_dofadr[tb]
    d.qfrc_applied[dof] = 0.5  # [N] along x
    run_closed_loop(sim, stack, 0.001, ControllerParams(), H0)
    assert d.tree_asleep[tree] < 0 and lq.n_parked == 0
    np.testing.assert_array_equal(d.xfrc_applied[tb], parked)
    d.qfrc_applied[dof] = 0.0
    run_closed_loop(sim, stack, 0.02, ControllerParams(), H0)
    assert d.ncon > asleep_ncon  # awake, it stands on the table again


def test_a_resting_thermos_that_cannot_sleep_keeps_its_weight():
    sim = Simulation(load_scene("kitchen"))
    m, d, lq = sim.model, sim.data, sim.liquid
    tb = m.body("thermos").id
    m.tree_sleep_policy[m.body_treeid[tb]] = mujoco.mjtSleepPolicy.mjSLEEP_NEVER
    stack = ControllerStack()
    H0 = stack.reset(sim.state())
    run_closed_loop(sim, stack, 2.0, ControllerParams(), H0)
    # parked once, it did not fall asleep within PARK_STEPS: its weight is back for good
    assert lq.skipped > 0 and lq.n_parked == 0 and d.tree_asleep[m.body_treeid[tb]] < 0
    assert d.xfrc_applied[tb, 2] < -0.3
    np.testing.assert_array_equal(d.xfrc_applied[tb], lq.container_wrench("thermos"))


def _tilt_run(cosim: bool, seconds: float = 3.0):
    sim, stack = start_in_hand("kitchen", {}, "thermos", cosim_liquid=cosim)
    G = stack.commanded_pose
    K = skew(G[:3, 2])
    t0 = sim.time

    def target(t: float) -> np.ndarray:
        s = t - t0
        a = math.radians(40.0) * min(1.0, s / 1.5) * math.sin(1.2 * s)  # [rad]
        H = G.copy()
        H[:3, :3] = (np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K) @ G[:3, :3]
        H[2, 3] += 0.08 * min(1.0, s / 1.5)  # [m]
        return H

    skipped = sim.liquid.skipped if sim.liquid is not None else 0
    run_closed_loop(sim, stack, seconds, HOLD, target)
    if sim.liquid is not None:
        # moving, the liquid is simulated at every block (but the first ones of the ramp, over
        # which the thermos moves less than STILL_M)
        assert sim.liquid.skipped - skipped <= 2
    m, d = sim.model, sim.data
    tb = m.body("thermos").id
    local = (d.geom_xpos[liquid_geoms(m, "thermos")] - d.xpos[tb]) @ d.xmat[tb].reshape(3, 3)
    return sim, local


def test_the_liquid_moves_with_the_thermos_as_when_coupled():
    sim, split = _tilt_run(True)
    _, coupled = _tilt_run(False)
    for local in (split, coupled):  # all 50 still inside the thermos
        assert np.all(np.hypot(local[:, 0], local[:, 1]) < 0.037)
        assert np.all((local[:, 2] > 0.1) & (local[:, 2] < 0.25))
    # the liquid's centre in the thermos agrees within 5 mm (2.7 mm measured; the split liquid
    # runs 20-40 ms behind; the liquid is chaotic: moving the containers' path by 1e-9 to
    # 1e-6 m gives 2.7-3.8 mm)
    assert np.linalg.norm(split.mean(axis=0) - coupled.mean(axis=0)) < 0.005
    assert not np.any(sim.liquid.warnings)


def test_a_run_reproduces_exactly():
    a = _tilt_run(True, seconds=0.5)[1]
    b = _tilt_run(True, seconds=0.5)[1]
    np.testing.assert_array_equal(a, b)


def test_the_worker_thread_ends_with_the_simulation():
    def workers() -> int:
        return sum(t.name == "sctc-liquid" for t in threading.enumerate())

    gc.collect()
    before = workers()
    sim = Simulation(load_scene("kitchen"))
    sim.step(3 * BLOCK_STEPS)
    assert workers() == before + 1
    sim.liquid.close()
    assert workers() == before
    sim = Simulation(load_scene("kitchen"))
    sim.step(3 * BLOCK_STEPS)
    del sim
    gc.collect()
    assert workers() == before


def test_closing_with_a_block_in_flight_then_stepping_on():
    sim = Simulation(load_scene("kitchen"))
    sim.step(BLOCK_STEPS)  # the liquid is still settling: its first block is submitted
    ch = sim.liquid.ch
    assert ch.busy and ch.thread is not None
    sim.liquid.close()  # waits for the block, then stops the worker
    assert not ch.busy and ch.thread is None
    sim.step(3 * BLOCK_STEPS)  # a new worker takes over
    assert ch.thread is not None
    sim.liquid.close()


def test_a_warning_in_the_liquid_model_is_raised_in_the_simulation():
    sim = Simulation(load_scene("kitchen"))
    sim.step(BLOCK_STEPS)  # the first block is submitted
    ch = sim.liquid.ch
    ch.wait()  # the worker is idle: the next exchange submits without collecting
    ch.Ld.qvel[0] = 1e11  # beyond mjMAXVAL: MuJoCo warns (mjWARN_BADQVEL) and resets
    mujoco.mj_getState(ch.L, ch.Ld, ch.state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    sim.step(BLOCK_STEPS)  # submits the block that meets it
    with pytest.raises(SimulationWarning, match="mjWARN_BADQVEL"):
        sim.step(BLOCK_STEPS)  # collects it
    sim.liquid.close()


def test_a_mujoco_error_in_the_liquid_model_is_raised_in_the_simulation():
    sim = Simulation(load_scene("kitchen"))
    sim.step(BLOCK_STEPS)
    ch = sim.liquid.ch
    ch.wait()
    ch.L.opt.integrator = 99  # the liquid's mj_step fails: "invalid integrator"
    sim.step(BLOCK_STEPS)
    with pytest.raises(mujoco.FatalError, match="integrator"):
        sim.step(BLOCK_STEPS)
    sim.liquid.close()
