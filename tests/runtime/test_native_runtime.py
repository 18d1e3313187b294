"""The compiled runtime cycle (sctc.native.skill) computes what the Python runtime computes,
to the last bit: the same targets, violations and events, whether a cycle stays in C++ or is
handed back to Python (a transition, a relaxation, the iteration cap, the step bound)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from sctc import ir
from sctc.codegen import compile_skill
from sctc.native.build import NativeUnavailable
from sctc.runtime import RuntimeConfig, UserInput, World, bind

sys.path.insert(0, str(Path(__file__).parent))
from skills import TCP, WORLD, one_phase, pose, z_bound  # noqa: E402


def _native():
    try:
        from sctc.native.skill import NativeRuntime, load_skill

        load_skill()
        return NativeRuntime
    except NativeUnavailable as exc:  # the README's test command installs g++
        pytest.fail(f"the compiled runtime cycle cannot be built here: {exc}")


def _twins(skill: ir.Skill, start, cfg: RuntimeConfig):
    sk = compile_skill(skill)
    a = bind(sk, World({}), pose(start), cfg, native=True)  # Python, compiled kernels
    b = bind(sk, World({}), pose(start), cfg, native=True)
    return a, b, _native()(b)


def _run(a, b, nrt, inputs, hold: int = 10) -> None:
    """Each input held ``hold`` cycles: Python steps ``a``; ``b`` reads the input, then runs
    natively, each handed-back cycle finished in Python. Compared bit for bit per block."""
    from sctc.native.skill import ALL_DONE, NOT_BEGUN

    for u in inputs:
        for _ in range(hold):
            a.step(UserInput(u))
        n, begun = hold, b.begin(UserInput(u))
        if not begun:  # a rejected input: every cycle holds in Python (the episode never
            for _ in range(hold - 1):  # hands such an input to the compiled cycle)
                b.step(UserInput(u))
            n = 0
        while n > 0:
            res = nrt.run(n, begun)
            n -= res.done
            if res.code == ALL_DONE:
                break
            if res.code == NOT_BEGUN:
                b.step(UserInput(u))
            else:
                nrt.resume(res.code)
            n -= 1
            begun = False
        assert np.array_equal(a.H_prev, b.H_prev), (a.cycle, b.cycle)
        assert (a.cycle, a.time, a.t_phase, a.phase_index) == (
            b.cycle,
            b.time,
            b.t_phase,
            b.phase_index,
        )
        assert a._violation == b._violation
        assert [e[1:] for e in a.log] == [e[1:] for e in b.log]


def test_free_and_solved_cycles_stay_native():
    skill = one_phase(z_bound("floor", 0.3, 1.0))
    a, b, nrt = _twins(skill, (0.4, 0.0, 0.5), RuntimeConfig())
    _run(a, b, nrt, [(0.0, 0.0, -1.0)] * 6 + [(0.5, 0.2, 1.0)] * 4)
    assert nrt.native_cycles >= 90
    assert a.target_pose[2, 3] >= 0.3 - 1e-9


def test_relaxation_is_handed_back_and_agrees():
    low = z_bound("low", 0.6, 1.0, priority=0)
    high = z_bound("high", -1.0, 0.4, priority=1)
    a, b, nrt = _twins(one_phase(low, high), (0.4, 0.0, 0.4), RuntimeConfig())
    _run(a, b, nrt, [(0.0, 0.0, 1.0), (0.0, 0.0, -1.0)] * 3)
    assert nrt.handed_back["relaxation"] > 0
    assert any(e.kind == "constraint_relaxed" for e in b.log)


def test_iteration_cap_and_step_bound_are_handed_back_and_agree():
    sphere = ir.Manifold("shell", "sphere", TCP, WORLD, (("radius", 0.5), ("side", "on")))
    goal = ir.Bound("far_x", ir.Dof(TCP, "x"), 1.0, ir.INF, ir.Softness(False, 10.0))
    cfg = RuntimeConfig(max_step_m=0.003, max_step_rad=0.02)
    a, b, nrt = _twins(one_phase(sphere, goal), (0.0, 0.0, 0.5), cfg)
    _run(a, b, nrt, [(0.0, 0.0, 0.0)] * 40)
    assert nrt.handed_back["projection"] > 0
    assert a.target_pose[0, 3] > 0.1


def test_rejected_input_holds_in_both():
    skill = one_phase(z_bound("floor", 0.3, 1.0))
    a, b, nrt = _twins(skill, (0.4, 0.0, 0.5), RuntimeConfig())
    _run(a, b, nrt, [(0.0, 0.0, 1.0), (float("nan"), 0.0, 0.0), (0.0, 0.0, -1.0)])
    assert any(e.kind == "input_rejected" for e in b.log)
