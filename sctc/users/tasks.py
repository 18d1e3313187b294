"""A fresh intent per episode: the generic user under shared control, and under manual
control (which has no skill phases to read) the task-specific users of the bundled tasks."""

from __future__ import annotations

from sctc.users.experience import REGULAR, Experience
from sctc.users.handles import OpenDoor, OpenDrawer
from sctc.users.intents import TaskIntent
from sctc.users.pour import PourWater

INTENTS: dict[str, type] = {
    "pour_water": PourWater,
    "open_drawer": OpenDrawer,
    "open_door": OpenDoor,
}


def make_intent(
    task: str,
    generic: bool = False,
    control: str = "shared",
    experience: Experience = REGULAR,
    seed: int = 0,
) -> TaskIntent:
    """A fresh intent for ``task``: under shared control (or with ``generic``) the generic
    user's (``sctc.users.goal``), which reads the skill's phases and sees the objects as far
    off as its ``experience`` says (drawn from ``seed``); under manual control, which has no
    phases to read, the task's own (``INTENTS``)."""
    if generic or control == "shared" or task not in INTENTS:
        from sctc.users.goal import GoalIntent, ViewError

        e = experience
        view = ViewError(e.view_error_m, e.view_error_rad, seed)
        return GoalIntent(stall_s=e.stall_s, patience_s=e.patience_s, view=view)
    return INTENTS[task]()
