"""A fresh intent per episode: the generic user, under shared control on the skill's
phases, under manual control on its own plan of the same skill (``sctc.users.plan``)."""

from __future__ import annotations

from sctc.users.experience import REGULAR, Experience
from sctc.users.intents import TaskIntent


def make_intent(
    control: str = "shared", experience: Experience = REGULAR, seed: int = 0
) -> TaskIntent:
    """A fresh intent: the generic user (``sctc.users.goal``), which sees the objects as far
    off as its ``experience`` says (drawn from ``seed``); under manual control it tracks its
    plan (``sctc.users.plan``)."""
    from sctc.users.goal import GoalIntent, ViewError

    e = experience
    view = ViewError(e.view_error_m, e.view_error_rad, seed)
    goal = GoalIntent(stall_s=e.stall_s, patience_s=e.patience_s, view=view)
    if control == "manual":
        from sctc.users.plan import PlanIntent

        s = e.switch_slack
        return PlanIntent(
            goal, view, track_m=0.04 * s, track_rad=0.2 * s, done_m=0.015 * s, done_rad=0.08 * s
        )
    return goal
