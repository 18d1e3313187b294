"""Benchmark: a scene simulated with the controller stack in the loop."""

from __future__ import annotations

import math
import statistics
import time

import mujoco
import numpy as np

from sctc.control.stack import ControllerStack
from sctc.geometry.spatial import skew
from sctc.ir import ControllerParams, HandCommand
from sctc.native.cycle import NativeCycle
from sctc.native.loop import run_closed_loop
from sctc.sim.scene import load_scene
from sctc.sim.simulation import Simulation

WINDOW = 1.0  # [s] of simulated time per timing window
PYTHON_SECONDS = 3.0  # [s] simulated with the Python cycle after each scene, for comparison


def _timed(sim, stack, seconds, params, target, native: bool = True) -> dict:
    """Run ``seconds`` in windows of ``WINDOW``: the whole run's figures, and the spread of
    the windows' real-time factors (on a shared machine the speed drifts within a run).
    ``cycle`` names the control cycle that ran: "compiled" (``sctc.native``) or "python"."""
    t0, c0 = time.perf_counter(), time.process_time()
    n = max(1, int(round(seconds / WINDOW)))
    windows = []
    steps, res = 0, None
    for _ in range(n):
        w0 = time.perf_counter()
        res = run_closed_loop(sim, stack, seconds / n, params, target, native=native)
        windows.append(res.sim_time / (time.perf_counter() - w0))
        steps += res.steps
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    sim_time = steps * sim.dt
    out = {
        "realtime_factor": sim_time / wall,
        "sim_seconds": sim_time,
        "wall_seconds": wall,
        "us_per_step": wall / steps * 1e6,
        "contacts": int(sim.data.ncon),
        "cycle": "compiled" if native and isinstance(stack.native, NativeCycle) else "python",
        "window_realtime_factor": {
            "min": min(windows),
            "median": statistics.median(windows),
            "max": max(windows),
        },
    }
    # CPU time of the process: with the liquid, of both threads (it steps on a second one)
    out["cpu_seconds"] = cpu
    out["realtime_factor_one_core"] = sim_time / cpu
    if sim.liquid is not None:
        out["liquid_contacts"] = int(sim.liquid.ch.Ld.ncon)
    return out


def reference_step_us(sim: Simulation, steps: int = 200, repeat: int = 7) -> float:
    """The machine's speed now: the median time [us] of one bare ``mj_step`` of ``sim``'s
    model (no controller, no Python per step) from its current state, on a copy of its data.

    Read beside ``realtime_factor``: a shared machine's speed drifts by up to 2x over minutes
    (see models/edan/README.md), and this tells a slow machine from slow code.
    """
    m, d = sim.model, sim.data
    scratch = mujoco.MjData(m)
    ts = []
    for _ in range(repeat):
        mujoco.mj_copyData(scratch, m, d)
        t0 = time.perf_counter()
        mujoco.mj_step(m, scratch, steps)
        ts.append((time.perf_counter() - t0) / steps * 1e6)
    return statistics.median(ts)


def scene_bench(name: str, seconds: float = 10.0, warmup: float = 0.3) -> dict:
    """Real-time factor of scene ``name`` over ``seconds`` of simulated time.

    The arm holds a slowly moving target near its home pose (so the controller and the
    observer work every cycle) while the scene's objects (the kitchen's liquid, ...) are
    simulated. Setup (compilation, model loading) and the first ``warmup`` seconds of
    simulated time (caches, resting objects falling asleep) are not timed. For the kitchen,
    ``liquid_moving`` also times EDAN holding the thermos (grasped by contact) while it tilts
    it back and forth by up to 40 deg, so the liquid moves all the time; ``slip_m`` [m] is
    how far the thermos moved in the hand meanwhile. The liquid is co-simulated on a second
    thread (``sctc.sim.liquid``): ``realtime_factor_one_core`` counts the CPU time of both
    threads, and ``liquid_moving_coupled`` times the same motion with the liquid kept in the
    robot's model (one thread, coupled at every step), for comparison.

    Each run reports the spread of its 1 s windows' real-time factors
    (``window_realtime_factor``) and, measured just before, ``reference_step_us``, a bare
    ``mj_step`` of the same model: the machine's speed at the time.
    """
    sim = Simulation(load_scene(name))
    stack = ControllerStack()
    H0 = stack.reset(sim.state())
    params = ControllerParams()

    def target(t: float) -> np.ndarray:
        H = H0.copy()
        H[:3, 3] += 0.03 * np.array([np.sin(0.5 * t), 0.0, np.sin(0.3 * t)])
        return H

    if warmup > 0.0:
        run_closed_loop(sim, stack, warmup, params, target)
    ref = reference_step_us(sim)
    out: dict = _timed(sim, stack, seconds, params, target)
    out["reference_step_us"] = ref
    if out["cycle"] == "compiled":  # the same run on, with the Python cycle, for comparison
        py = _timed(sim, stack, PYTHON_SECONDS, params, target, native=False)
        out["python_cycle_realtime_factor"] = py["realtime_factor"]
    if name == "kitchen":
        out["liquid_moving"] = _liquid_bench(seconds)
        out["liquid_moving_coupled"] = _liquid_bench(seconds, cosim=False)
    return out


def _liquid_bench(seconds: float, cosim: bool = True) -> dict[str, float]:
    from sctc.episode.start import start_in_hand  # the contact grasp start condition

    sim, stack = start_in_hand("kitchen", {}, "thermos", cosim_liquid=cosim)
    hold = ControllerParams(safety_force=80.0, hand=HandCommand("power", stiffness=1.0))
    G = stack.commanded_pose
    t_start = sim.time

    def rel() -> np.ndarray:
        f = sim.frames()
        return np.linalg.inv(f["ee.tcp"]) @ f["thermos.origin"]

    # tilt about the approach axis: exp3(a * axis) = I + sin(a) K + (1 - cos(a)) K^2 with K the
    # skew matrix of the unit axis (Rodrigues), precomputed to keep the timed loop lean
    K = skew(G[:3, 2])
    RG, KG, K2G = G[:3, :3], K @ G[:3, :3], K @ K @ G[:3, :3]

    def target(t: float) -> np.ndarray:
        s = t - t_start
        ramp = min(1.0, s / 2.0)
        a = math.radians(40.0) * ramp * math.sin(0.8 * s)  # [rad]
        H = G.copy()
        H[:3, :3] = RG + math.sin(a) * KG + (1.0 - math.cos(a)) * K2G
        H[2, 3] += 0.08 * ramp  # [m]
        return H

    R0 = rel()
    ref = reference_step_us(sim)
    res = _timed(sim, stack, seconds, hold, target)
    res["reference_step_us"] = ref
    res["slip_m"] = float(np.linalg.norm(rel()[:3, 3] - R0[:3, 3]))
    return res


def scenes_section(quick: bool = False, progress=None) -> dict | None:
    out = {}
    for name in ("kitchen", "drawer", "door"):
        if progress:
            progress(f"scenes.{name}")
        try:
            out[name] = scene_bench(name, 1.0 if quick else 10.0)
        except Exception as exc:  # noqa: BLE001
            out[name] = {"error": f"{type(exc).__name__}: {exc}"}
    return out
