"""The runtime's step, timed per skill: ``sctc bench``'s ``skills.<name>`` entries.

:func:`bench_skill` measures, for one IR skill: compile time, artifact load time, the
runtime step (FSM, mapping, projection) and the numpy baseline (the paper's sequential
Algorithms 1 and 2) over the same input trace, and the worst hard-constraint violation of
each at its output pose (both measured with the compiled constraint rows).

The trace is recorded once in closed loop (see :func:`record_trace`: the channels steer
for the current phase's ``distance(a, b) < d`` guard, plus smooth noise, and the trigger
is pressed for one cycle every 2 s); both pipelines then replay the same inputs.
"""

from __future__ import annotations

import gc
import tempfile
import time
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from sctc import artifact, ir
from sctc.codegen import compile_skill
from sctc.objects.nominal import default_world
from sctc.runtime import RuntimeConfig, World, bind
from sctc.runtime.baseline import Baseline


def _distance_goal(g: ir.Guard) -> ir.Distance | None:
    """The first ``distance(...) < value`` in a guard (what the user is steering for)."""
    if isinstance(g, ir.Compare) and isinstance(g.expr, ir.Distance) and g.op in ("<", "<="):
        return g.expr
    for sub in getattr(g, "args", ()) or ((g.arg,) if isinstance(g, ir.Not) else ()):
        hit = _distance_goal(sub)
        if hit is not None:
            return hit
    return None


def record_trace(
    skill_c,
    world: Mapping,
    n_steps: int = 8000,
    seed: int = 0,
    gain: float = 8.0,
    trigger_period: float = 2.0,
    dt: float = 0.001,
    skill: ir.Skill | None = None,
) -> np.ndarray:
    """Closed-loop input trace ``(n_steps, n_channels + 1)``: channels then trigger.

    The first three channels steer (wheelchair frame = world here) towards a goal: with the
    IR ``skill``, the two frames of the first ``distance(a, b) < d`` guard of the current
    phase (moving ``a`` onto ``b``); otherwise 0.1 m above the first object not in the hand.
    Smooth noise is added and the trigger is pressed for one cycle every ``trigger_period``.
    """
    from sctc.runtime.baseline import Baseline, NpScope

    rng = np.random.default_rng(seed)
    b = bind(skill_c, World(world["objects"], world["grasps"], world["wheelchair"]), world["ee"])
    n = skill_c.layout.n_channels
    free = [r for r in skill_c.layout.roles if r not in world["grasps"]]
    goal = world["objects"][free[0]][:3, 3] + (0, 0, 0.1) if free else world["ee"][:3, 3]
    scope_world = (
        Baseline(skill, world["objects"], world["ee"], world["grasps"], world["wheelchair"])
        if skill is not None
        else None
    )
    noise = np.zeros(n)
    out = np.zeros((n_steps, n + 1))
    period = max(1, int(round(trigger_period / dt)))
    for k in range(n_steps):
        noise = 0.995 * noise + 0.05 * rng.normal(size=n)
        u = np.clip(noise, -1, 1)
        H = b.H_prev.reshape(4, 4, order="F")
        err = goal - H[:3, 3]
        if scope_world is not None and skill is not None:
            phase = skill.phase(b.phase)
            target = next(
                (d for d in (_distance_goal(t.guard) for t in phase.transitions) if d), None
            )
            if target is not None:
                sc = NpScope(H, scope_world)
                err = sc.frame(target.b)[:3, 3] - sc.frame(target.a)[:3, 3]
                for i, dof in enumerate(ir.POSITION_DOFS):
                    if dof not in target.dofs:
                        err[i] = 0.0
        for i in range(min(n, 3)):
            u[i] = np.clip(0.3 * u[i] + gain * err[i], -1.0, 1.0)
        out[k, :n] = u
        out[k, n] = 1.0 if (k % period == period - 1) else 0.0
        b.step(out[k])
    return out


def _pct(ts: list[float]) -> dict:
    a = np.asarray(ts) * 1e6
    return {"p50": float(np.percentile(a, 50)), "p99": float(np.percentile(a, 99))}


def bench_skill(
    skill: ir.Skill,
    world: Mapping | None = None,
    trace: np.ndarray | None = None,
    n_steps: int = 8000,
    seed: int = 0,
    use_c: bool = False,
    config: RuntimeConfig | None = None,
) -> dict:
    """Benchmark one skill. Returns ``compile_ms``, ``load_ms``, ``step_us {p50, p99}``,
    ``baseline_step_us {p50, p99}``, ``speedup`` (baseline p50 / step p50),
    ``max_violation``, ``baseline_max_violation`` ([m or rad]), ``steps``,
    ``fallbacks`` (cycles per ``StepResult.fallback``), ``approach_cycles`` and
    ``approach_max_violation`` (cycles in which a phase entered off its hard rows moved the
    target onto them at the step bound; ``max_violation`` is over all the other cycles),
    ``step_us_by_phase`` (``{phase: {p50, p99, steps}}``), ``max_violation_unlimited``
    (cycles the step bound did not cut) and ``step_limited_cycles``,
    ``phases_visited`` and ``baseline_unsupported`` (constraints the baseline skipped)."""
    config = config or RuntimeConfig()

    world = dict(world) if world is not None else default_world(skill)
    t0 = time.perf_counter()
    compiled = compile_skill(skill)
    compile_ms = (time.perf_counter() - t0) * 1e3
    with tempfile.TemporaryDirectory() as d:
        path = artifact.write(
            compiled, Path(d) / f"{skill.name}.sctc", codegen="c" if use_c else None
        )
        if use_c:
            artifact.load(path, use_c=True)  # build once; the timed loads hit the cache
        loads = []
        for _ in range(3):
            t0 = time.perf_counter()
            loaded = artifact.load(path, use_c=use_c)
            loads.append((time.perf_counter() - t0) * 1e3)
    if trace is None:
        trace = record_trace(compiled, world, n_steps, seed, dt=config.dt, skill=skill)
    trace = np.asarray(trace, dtype=float)

    b = bind(
        loaded, World(world["objects"], world["grasps"], world["wheelchair"]), world["ee"], config
    )
    ts: list[float] = []
    phases: list[str] = []
    by_phase: dict[str, list[float]] = {}
    fallbacks: dict[str, int] = {}
    worst, worst_free, n_limited, worst_approach = 0.0, 0.0, 0, 0.0
    gc.collect()
    clock = time.perf_counter
    for u in trace:
        t0 = clock()
        r = b.step(u)
        dt = clock() - t0
        ts.append(dt)
        by_phase.setdefault(r.phase, []).append(dt)
        if r.fallback is not None:
            fallbacks[r.fallback] = fallbacks.get(r.fallback, 0) + 1
        if r.fallback == "approach":  # a phase entered off its hard rows: reaching them
            worst_approach = max(worst_approach, r.violation)
        elif r.violation > worst:
            worst = r.violation
        if r.limited:
            n_limited += 1
        elif r.violation > worst_free:
            worst_free = r.violation
        if not phases or phases[-1] != r.phase:
            phases.append(r.phase)

    base = Baseline(
        skill, world["objects"], world["ee"], world["grasps"], world["wheelchair"], config.dt
    )
    checker = bind(
        compiled, World(world["objects"], world["grasps"], world["wheelchair"]), world["ee"], config
    )
    n = compiled.layout.n_channels
    bts, bworst, bH = [], 0.0, []
    gc.collect()
    for u in trace:
        t0 = clock()
        H = base.step(u[:n], bool(u[n] > 0.5))
        bts.append(clock() - t0)
        bH.append((H, base.phase.name, base.t_phase, u))
    for H, ph, tph, u in bH:
        bworst = max(bworst, _hard_violation(checker, compiled, ph, H, tph, u))
    return {
        "compile_ms": compile_ms,
        "load_ms": float(np.median(loads)),
        "step_us": _pct(ts),
        "step_us_by_phase": {k: _pct(v) | {"steps": len(v)} for k, v in by_phase.items()},
        "baseline_step_us": _pct(bts),
        "speedup": float(np.percentile(bts, 50) / np.percentile(ts, 50)),
        "max_violation": float(worst),
        "approach_cycles": fallbacks.get("approach", 0),
        "approach_max_violation": float(worst_approach),
        "fallbacks": fallbacks,
        "max_violation_unlimited": float(worst_free),
        "step_limited_cycles": n_limited,
        "baseline_max_violation": float(bworst),
        "steps": int(len(trace)),
        "phases_visited": phases,
        "baseline_unsupported": sorted(base.unsupported),
        "codegen": "c" if use_c else "sx",
    }


def _hard_violation(
    checker, compiled, phase: str, H: np.ndarray, t_phase: float, u: np.ndarray
) -> float:
    ph = compiled.phases[compiled.phase_index(phase)]
    hard = [i for i, r in enumerate(ph.rows) if r.hard]
    if not hard:
        return 0.0
    P = checker.P.copy()
    L = compiled.layout
    P[: L.n_channels] = u[: L.n_channels]
    P[L.scalar("t_phase")] = t_phase
    g = np.array(ph.functions["rows"](H.ravel(order="F"), P)[0]).ravel()
    worst = 0.0
    for i in hard:
        r = ph.rows[i]
        worst = max(worst, r.lo - g[i], g[i] - r.hi)
    return max(worst, 0.0)


def bench_skills(skills: Mapping[str, ir.Skill], **kw) -> dict:
    """``{name: bench_skill(skill)}`` for several skills (the ``skills.<name>`` entries)."""
    return {name: bench_skill(s, **kw) for name, s in skills.items()}
