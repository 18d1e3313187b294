"""``sctc bench``'s figures as text: the task episodes first, each figure with its target."""

from __future__ import annotations

# real-time targets for each scene, liquid included
SCENE_TARGETS = {"kitchen": 5.0, "drawer": 10.0, "door": 10.0}


def _scene_line(e: dict) -> str:
    s = f"{e['realtime_factor']:.1f}x real time"
    w = e.get("window_realtime_factor")
    if w:
        s += f" (1 s windows {w['min']:.1f}-{w['max']:.1f}x)"
    if "liquid_contacts" in e:
        s += f", {e['realtime_factor_one_core']:.1f}x counting both threads"
    if "slip_m" in e:
        s += f", slip {e['slip_m'] * 1e3:.1f} mm"
    if "reference_step_us" in e:
        s += f"; bare mj_step {e['reference_step_us']:.0f} us"
    if e.get("cycle") == "python":
        s += "; Python control cycle (the compiled one could not be built)"
    elif "python_cycle_realtime_factor" in e:
        s += f"; Python cycle {e['python_cycle_realtime_factor']:.1f}x"
    return s


def format_table(result: dict) -> str:
    lines = []
    quick = bool((result.get("machine") or {}).get("quick"))
    ep = result.get("episodes")
    if ep:
        from sctc.bench.episodes import format_lines

        lines += format_lines(ep, quick)
    fe = result.get("frontend")
    if fe:
        lines.append(
            f"frontend  {fe['file']} ({fe['lines']} lines): parse {fe['parse_ms']:.1f} ms "
            "(target ≤ 100)"
        )
    for name, e in result.get("skills", {}).items():
        s = f"skills.{name:14s} {e['lines']:4d} lines  parse {e['parse_ms']:6.1f} ms"
        if "step_us" in e:
            s += (
                f"  compile {e['compile_ms']:6.1f} ms  load {e['load_ms']:5.1f} ms  "
                f"step p50 {e['step_us']['p50']:6.1f} us p99 {e['step_us']['p99']:6.1f} us  "
                f"baseline p50 {e['baseline_step_us']['p50']:6.1f} us  "
                f"violation {e['max_violation']:.1e} (baseline {e['baseline_max_violation']:.1e})"
            )
            if e.get("approach_cycles"):
                s += (
                    f"  approaching new hard rows {e['approach_cycles']} cycles "
                    f"(violation {e['approach_max_violation']:.1e}, decreasing)"
                )
        if "error" in e:
            s += f"  error: {e['error']}"
        lines.append(s)
    c = result.get("controller")
    if c:
        lines.append(
            f"controller step p50 {c['step_us']['p50']:.1f} us p99 {c['step_us']['p99']:.1f} us"
            " (target p50 ≤ 30)"
        )
    for name, e in (result.get("scenes") or {}).items():
        if "realtime_factor" not in e:
            lines.append(f"scenes.{name:8s} {e}")
            continue
        target = SCENE_TARGETS.get(name)
        span = " over 10 s; --quick times 1 s from a scene still settling" if quick else ""
        goal = f" (target ≥ {target:g}x{span})" if target else ""
        lines.append(f"scenes.{name:8s} {_scene_line(e)}{goal} [proxy: the arm tracks a sine]")
        for sub in ("liquid_moving", "liquid_moving_coupled"):
            if sub in e:
                also = goal if sub == "liquid_moving" else " (for comparison)"
                lines.append(f"scenes.{name}.{sub} {_scene_line(e[sub])}{also}")
    tb = result.get("tablet")
    if tb:
        a, w, p = tb["alone"], tb["watched"], tb["paced"]
        lines.append(
            f"tablet    loop cycle p50 {a['cycle_us']['p50']:.0f} us alone, "
            f"{w['cycle_us']['p50']:.0f} us with {w['clients']} tabs; slowdown "
            f"{tb['slowdown']:.3f}x; updates {tb['update_hz_min']} Hz per tab (target ≥ 10); "
            f"paced: {p['late_chunks']} late 10 ms chunks, {tb['paced_update_hz_min']} Hz"
        )
        br = tb.get("browser") or {}
        if br.get("measured"):
            lines.append(
                f"tablet.browser  Chromium showing the 3D view ({br['view_frames_hz']} frames/s, "
                f"{br['view_geoms']} geoms): loop {br['realtime']:.2f}x real time (target 1.0), "
                f"cycle p50 {br['cycle_us']['p50']:.0f} us, p99 {br['cycle_us']['p99']:.0f} us, "
                f"{br['late_chunks']} late 10 ms chunks"
            )
        elif br:
            lines.append(f"tablet.browser  not measured: {br['why']}")
    cl = result.get("cli")
    if cl:
        lines += _cli_lines(cl)
    return "\n".join(lines)


def _cli_lines(cl: dict) -> list[str]:
    lines = []
    for name, e in cl["commands"].items():
        s = f"cli.{name:16s} {e['argv']:34s} {e['wall_s']:6.3f} s"
        if e["target_s"] is None:
            s += f"  (the reference; median of {cl['runs']})"
        else:
            s += f"  {e['ratio']:5.1f}x python -c pass  (target ≤ {e['target_s']:g} s)"
        if e.get("exit_code"):
            s += f"  exit {e['exit_code']}: {e.get('error', '')[-200:]}"
        lines.append(s)
    if not cl.get("bytecode_cache", True):
        lines.append(
            "cli: PYTHONDONTWRITEBYTECODE is set: each run compiles sctc's sources again "
            "(an installed sctc has its .pyc files)"
        )
    return lines
