"""The compiled control cycle (sctc.native) against the Python one: the same simulation, bit
for bit, through phase changes, the hand's ramp, a safety trip and the kitchen's liquid."""

import numpy as np
import pytest

from sctc.control import ControllerStack
from sctc.ir import ControllerParams, HandCommand, WholeBodyBounds
from sctc.native.build import NativeUnavailable, library
from sctc.native.cycle import NativeCycle, native_cycle
from sctc.native.loop import run_closed_loop
from sctc.sim import Simulation, SimulationWarning, load_scene


def _script(scene: str, native: bool) -> list[tuple]:
    """Four segments: free motion, a whole-body phase with a power grasp (the hand ramps,
    the base follows, the heading is held), a push that trips the safety, a reset."""
    sim = Simulation(load_scene(scene))
    stack = ControllerStack()
    H0 = stack.reset(sim.state())
    box = (np.linalg.inv(sim.state().H_chair) @ H0)[:3, 3]

    def wave(t: float) -> np.ndarray:
        H = H0.copy()
        H[:3, 3] += 0.04 * np.array([np.sin(2.0 * t), np.sin(1.3 * t), np.sin(1.7 * t)])
        return H

    free = ControllerParams(safety_force=25.0)
    follow = ControllerParams(
        safety_force=25.0,
        hand=HandCommand("power", stiffness=1.0),
        whole_body=WholeBodyBounds(
            lo=tuple(box - 0.03), hi=tuple(box + 0.03), enabled=True, hold_heading=True
        ),
    )
    out_of_box = H0.copy()
    out_of_box[:3, 3] += (0.2, 0.0, 0.0)
    hand = sim.model.body("hand").id
    marks = []

    def mark(res):
        d = sim.data
        marks.append(
            (
                d.time,
                d.qpos.copy(),
                d.qvel.copy(),
                d.ctrl.copy(),
                tuple(res.last),
                stack._obs.args[5].copy(),
                list(stack.safety.events),
            )
        )

    mark(run_closed_loop(sim, stack, 0.4, free, wave, native=native))
    mark(run_closed_loop(sim, stack, 0.6, follow, out_of_box, native=native))
    sim.data.xfrc_applied[hand, :3] = (0.0, -40.0, 0.0)
    mark(run_closed_loop(sim, stack, 0.3, follow, out_of_box, native=native))
    sim.data.xfrc_applied[hand] = 0.0
    stack.reset_safety()
    calm = ControllerParams(safety_force=80.0)  # the arm springs back from where it sagged
    mark(run_closed_loop(sim, stack, 0.3, calm, wave, native=native))
    if native:
        cyc = stack.native
        assert isinstance(cyc, NativeCycle)
        # in Python: the latched cycles after the trip (about 280), each phase's first cycle
        assert cyc.native_cycles > 1300 and cyc.python_cycles < 300
    return marks


def _same(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        np.testing.assert_array_equal(a, b)
    elif isinstance(a, (tuple, list)):
        assert len(a) == len(b)
        for x, y in zip(a, b):
            _same(x, y)
    else:
        assert a == b


def test_native_cycle_is_the_python_cycle_bit_for_bit():
    py, nat = _script("edan", native=False), _script("edan", native=True)
    for seg, (a, b) in enumerate(zip(py, nat)):
        try:
            _same(a, b)
        except AssertionError as exc:
            raise AssertionError(f"segment {seg} differs") from exc
    events = nat[2][-1]
    assert len(events) == 1 and events[0].force > 25.0  # the push tripped, once
    assert nat[2][4][-1] and not nat[3][4][-1]  # tripped; reset


def test_native_cycle_with_the_kitchens_liquid():
    runs = []
    for native in (False, True):
        sim = Simulation(load_scene("kitchen"))
        stack = ControllerStack()
        H0 = stack.reset(sim.state())
        run_closed_loop(sim, stack, 0.5, ControllerParams(), H0, native=native)
        runs.append((sim.data.qpos.copy(), sim.data.xfrc_applied.copy(), sim.liquid.k))
    _same(runs[0], runs[1])


def test_a_mujoco_warning_in_a_compiled_cycle_raises():
    sim = Simulation(load_scene("drawer"))
    stack = ControllerStack()
    H0 = stack.reset(sim.state())
    run_closed_loop(sim, stack, 0.01, ControllerParams(), H0)
    assert isinstance(stack.native, NativeCycle)
    sim.data.qvel[sim.index.dof[5]] = 1e12  # a joint flung at an absurd speed
    with pytest.raises(SimulationWarning, match="mjWARN_BADQACC|mjWARN_BADQVEL"):
        run_closed_loop(sim, stack, 0.05, ControllerParams(), H0)
    assert np.any(sim.data.warning.number)


def test_without_a_compiler_the_python_cycle_runs(monkeypatch, tmp_path):
    monkeypatch.setenv("CXX", str(tmp_path / "no-such-compiler"))
    with pytest.raises(NativeUnavailable, match="compiling cycle.cpp failed"):
        library(tmp_path)
    monkeypatch.setattr("sctc.native.cycle.load", lambda: library(tmp_path))
    sim = Simulation(load_scene("drawer"))
    stack = ControllerStack()
    H0 = stack.reset(sim.state())
    assert native_cycle(sim, stack) is None
    res = run_closed_loop(sim, stack, 0.05, ControllerParams(), H0)
    assert stack.native is False and res.steps == 50 and not res.last.tripped


def test_the_compiler_runs_with_its_time_shown_and_its_errors_kept(capsys, monkeypatch):
    import subprocess
    import sys

    from sctc.native.build import _compile

    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)
    _compile([sys.executable, "-c", "import time; time.sleep(0.3)"], "cycle.cpp", every_s=0.1)
    assert "compiling cycle.cpp" in capsys.readouterr().err
    with pytest.raises(subprocess.CalledProcessError) as e:
        _compile([sys.executable, "-c", "import sys; sys.exit('bad line 3')"], "skill.cpp")
    assert e.value.returncode == 1 and "bad line 3" in e.value.stderr


def test_a_library_is_found_once_per_process_while_it_and_its_source_stay(monkeypatch, tmp_path):
    from sctc.native import build

    src = tmp_path / "cycle.cpp"
    src.write_text("// one\n")
    lib = tmp_path / "built.so"
    calls = []

    def fake(cache_dir, source_file):
        calls.append(source_file)
        lib.write_text("x")
        return lib

    monkeypatch.setattr(build, "_FOUND", {})
    monkeypatch.setattr(build, "_library", fake)
    assert build.library(tmp_path, src) == lib == build.library(tmp_path, src)
    assert len(calls) == 1
    lib.unlink()  # the file is gone: looked for (and built) again
    build.library(tmp_path, src)
    src.write_text("// two, longer\n")  # the source changed
    build.library(tmp_path, src)
    monkeypatch.setenv("CXX", "another-compiler")
    build.library(tmp_path, src)
    assert len(calls) == 4
