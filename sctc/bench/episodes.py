"""How fast whole task episodes run (``sctc bench``'s headline): each bundled task with the
sEMG user, as ``sctc run skills/<task>.sct --user semg --seed 1`` runs it.

Each figure is a real-time factor (simulated over wall time) and a ratio to a bare
``mj_step`` loop of the same model, measured in the same run: MuJoCo's state is copied at
every simulated second of the episode and stepped on its own (controls held), so that the
reference sees the episode's own contacts. For the kitchen the reference is the main model
only; its liquid steps in a model of its own, on a second thread (``sctc.sim.liquid``).
"""

from __future__ import annotations

import time
from collections.abc import Callable

import mujoco

TASKS = ("open_drawer", "open_door", "pour_water")
TARGETS = {"open_drawer": 20.0, "open_door": 20.0, "pour_water": 8.0}  # [x real time]
_BARE_STEPS = 200  # mj_step calls per sampled state


def _bare_step_s(model: mujoco.MjModel, states: list[mujoco.MjData]) -> float:
    """Mean wall time [s] of one ``mj_step`` from the sampled states."""
    total, n = 0.0, 0
    for d0 in states:
        d = mujoco.MjData(model)
        mujoco.mj_copyData(d, model, d0)
        t = time.perf_counter()
        for _ in range(_BARE_STEPS):
            mujoco.mj_step(model, d)
        total += time.perf_counter() - t
        n += _BARE_STEPS
    return total / max(n, 1)


# the Python a tick runs, by part: (the episode's attribute holding it, dotted, or None; the
# method). None of them calls another; a part whose owner an episode lacks is left out.
PARTS = {
    "user": ("user", "act"),
    "observation": (None, "observation"),
    "watch": (None, "_watch"),
    "log": ("rec", "row"),
    "perception": ("sim", "frames"),
    "runtime": ("rt", "begin"),  # the runtime's input and world update, before a cycle
    "outcomes": ("crit", "done"),
    "results": (None, "_sync"),  # the compiled cycle's output copied back
    "liquid": ("sim.liquid", "_exchange"),  # a block's exchange, its wait for the thread
}


def _owner(ep, path: str | None):
    obj = ep
    for name in path.split(".") if path else ():
        obj = getattr(obj, name, None)
    return obj


def _timed_parts(ep) -> dict[str, float]:
    """Time [s] spent in each of :data:`PARTS` the episode has, accumulated as it runs: each
    method is shadowed on its instance by a timer around it (about 0.5 us a call)."""
    acc: dict[str, float] = {}
    for part, (owner, name) in PARTS.items():
        obj = _owner(ep, owner)
        if obj is None:
            continue
        acc[part] = 0.0
        fn = getattr(obj, name)

        def timed(*args, _fn=fn, _part=part, **kw):
            t0 = time.perf_counter()
            try:
                return _fn(*args, **kw)
            finally:
                acc[_part] += time.perf_counter() - t0

        setattr(obj, name, timed)
    return acc


def episode_speed(
    task: str, seed: int = 1, max_time_s: float | None = None, native: bool = True
) -> dict:
    """One episode of ``task`` with the sEMG user (``seed``): its speed and outcome."""
    from sctc.episode.episode import Episode
    from sctc.users import make_user

    states: list[mujoco.MjData] = []
    last = [-1.0]

    def sample(t: float, sim) -> None:
        if t - last[0] >= 1.0:
            last[0] = t
            d = mujoco.MjData(sim.model)
            mujoco.mj_copyData(d, sim.model, sim.data)
            states.append(d)

    ep = Episode(
        task, make_user("semg", seed), seed=seed, max_time_s=max_time_s, hook=sample, native=native
    )
    parts = _timed_parts(ep)
    while ep.advance():
        pass
    res = ep.finish()
    m = res.metrics
    bare = _bare_step_s(ep.sim.model, states)
    dt = ep.sim.dt
    rtf = m["realtime_factor"]
    nrt = ep._nrt
    # the compiled calls' own time per cycle, and what is left per tick of Python's
    comp_us = 1e6 * nrt.native_s / max(nrt.native_cycles, 1) if nrt else None
    ticks = max(1, ep.k // ep._user_every)
    py_us = 1e6 * (m["wall_time_s"] - (nrt.native_s if nrt else 0.0)) / ticks
    return {
        "success": m["success"],
        "reason": m["reason"],
        "sim_time_s": m["sim_time_s"],
        "wall_time_s": m["wall_time_s"],
        "realtime_factor": rtf,
        "bare_mj_step_us": round(bare * 1e6, 1),
        "bare_realtime_factor": round(dt / bare, 2) if bare > 0 else None,
        "share_of_bare": round(rtf * bare / dt, 3) if bare > 0 else None,
        "cycle": "compiled" if nrt is not None else "python",
        "compiled_share": round(nrt.native_cycles / max(ep.k, 1), 3) if nrt else 0.0,
        "handed_back": dict(nrt.handed_back) if nrt else {},
        "compiled_us_per_cycle": round(comp_us, 1) if comp_us is not None else None,
        # the episode's real-time factor if Python cost nothing: its compiled cycle's ceiling
        "compiled_realtime_factor": round(dt / (comp_us * 1e-6), 2) if comp_us else None,
        "python_us_per_tick": round(py_us, 1),
        # that Python by part (PARTS), and the rest: the runtime's and the cycle's exchange
        "python_parts_us_per_tick": {k: round(1e6 * v / ticks, 1) for k, v in parts.items()},
        "target": TARGETS.get(task),
    }


def episodes_section(
    quick: bool = False, progress: Callable[[str], None] | None = None, seed: int = 1
) -> dict:
    """Every bundled task's episode (``quick``: its first 5 simulated seconds; the door's
    first 1.5 s line the chair up, in Python)."""
    out = {}
    for task in TASKS:
        if progress:
            progress(f"episodes.{task}")
        try:
            out[task] = episode_speed(task, seed, 5.0 if quick else None)
        except Exception as exc:  # noqa: BLE001 - a failing task is reported, not fatal
            out[task] = {"error": f"{type(exc).__name__}: {exc}"}
    return out


def format_lines(section: dict, quick: bool) -> list[str]:
    lines = []
    for task, e in section.items():
        if "error" in e:
            lines.append(f"episodes.{task:12s} error: {e['error']}")
            continue
        goal = f" (target ≥ {e['target']:g}x)" if e.get("target") and not quick else ""
        outcome = "success" if e["success"] else e["reason"]
        lines.append(
            f"episodes.{task:12s} {e['realtime_factor']:5.1f}x real time{goal}: "
            f"{e['sim_time_s']:.1f} s simulated in {e['wall_time_s']:.1f} s, {outcome}; "
            f"bare mj_step {e['bare_mj_step_us']:.0f} us = {e['bare_realtime_factor']:.1f}x, "
            f"the episode at {100 * e['share_of_bare']:.0f} % of it; "
            f"{100 * e['compiled_share']:.0f} % of cycles compiled ({e['cycle']})"
        )
        if e.get("compiled_us_per_cycle"):
            lines.append(
                f"episodes.{task:12s} the compiled cycle {e['compiled_us_per_cycle']:.0f} us "
                f"({e['compiled_realtime_factor']:.1f}x if Python cost nothing), Python "
                f"{e['python_us_per_tick']:.0f} us per 10 ms tick (the user, perception, the log)"
            )
        parts = e.get("python_parts_us_per_tick")
        if parts:
            rest = e["python_us_per_tick"] - sum(parts.values())
            each = ", ".join(f"{k} {v:.0f}" for k, v in parts.items())
            lines.append(f"episodes.{task:12s} Python per tick: {each}, the rest {rest:.0f} us")
    return lines
