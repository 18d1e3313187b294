"""A fresh intent per episode: the generic user under shared control, and under manual
control (which has no skill phases to read) the task-specific users of the bundled tasks."""

from __future__ import annotations

from sctc.users.handles import OpenDoor, OpenDrawer
from sctc.users.intents import TaskIntent
from sctc.users.pour import PourWater

INTENTS: dict[str, type] = {
    "pour_water": PourWater,
    "open_drawer": OpenDrawer,
    "open_door": OpenDoor,
}


def make_intent(task: str, generic: bool = False, control: str = "shared") -> TaskIntent:
    """A fresh intent for ``task``: under shared control (or with ``generic``) the generic
    user's (``sctc.users.goal``), which reads the skill's phases; under manual control,
    which has no phases to read, the task's own (``INTENTS``)."""
    if generic or control == "shared" or task not in INTENTS:
        from sctc.users.goal import GoalIntent

        return GoalIntent()
    return INTENTS[task]()
