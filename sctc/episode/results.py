"""An episode's result: its outcome, its metrics, and its files."""

from __future__ import annotations

import time as _time
from typing import TYPE_CHECKING

from sctc.episode.prepare import EpisodeResult

if TYPE_CHECKING:
    from sctc.episode.episode import Episode


def finish_episode(ep: Episode) -> EpisodeResult:
    """Metrics, and with ``out_dir`` the log, events, metrics (and video) files."""
    sim, stack, rec, crit, task = ep.sim, ep.stack, ep.rec, ep.crit, ep.task
    elapsed = sim.time - ep._t0_sim
    wall = _time.perf_counter() - ep._wall0
    reason, success_at = ep.reason, ep.success_at
    if reason == "timeout" and crit.done(sim):
        reason, success_at = "success", success_at if success_at is not None else elapsed
    success = reason == "success"
    for ev in stack.safety.events[ep._n_safety0 :]:
        if not any(e["kind"] == "safety_trip" for e in rec.events):
            rec.event(ev.time, "safety_trip", ev.phase, f"force {ev.force:.1f} N")
    metrics = {"task": task.name, "control": ep.control, "seed": ep.seed}
    metrics.update(
        success=success,
        reason=reason,
        completion_time_s=round(success_at if success and success_at is not None else elapsed, 3),
        phase_times_s={p: round(v, 3) for p, v in ep.phase_time.items()},
        input_effort=round(ep.effort, 4),
        mode_switches=ep.manual_ctl.switches if ep.manual_ctl else 0,
        safety_trips=max(ep.trips, len(stack.safety.events) - ep._n_safety0),
        max_constraint_violation=ep.max_viol,
        progress=round(float(crit.progress(sim)), 4),
        sim_time_s=round(elapsed, 3),
        wall_time_s=round(wall, 3),
        realtime_factor=round(elapsed / max(wall, 1e-9), 2),
        pose_error=list(ep.pose_error),
        timeout_s=round(ep.timeout, 3),
        final_phase=ep.phase,
    )
    plan = getattr(getattr(ep.user, "intent", None), "plan", None)
    if ep.control != "shared" and plan is not None:
        # manual control has modes, not phases: the step of the task the user was at
        metrics["plan_phase"] = plan.phase
    if ep.offsets:
        metrics["placement_offsets"] = [o.as_dict() for o in ep.offsets]
    if ep.control == "shared":
        metrics["phases_visited"] = list(
            dict.fromkeys(e["phase"] for e in rec.events if e["kind"] == "phase_entered")
        )
    if task.liquid:
        lq = crit.measure(sim)
        metrics["liquid_in_target_fraction"] = round(lq["in_target"], 4)
        metrics["liquid_spilled_fraction"] = round(lq["spilled"], 4)
        metrics["liquid_in_source_fraction"] = round(lq["in_source"], 4)
    log_path = video_path = None
    if ep.renderer is not None:
        video_path = ep.renderer.close()
    if ep.rerun is not None:
        metrics["rerun"] = str(ep.rerun.close())
    if ep.out_dir is not None:
        log_path = rec.write(ep.out_dir, metrics)
    return EpisodeResult(success, metrics, log_path, ep.out_dir, reason, video_path)
