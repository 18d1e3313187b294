"""The tasks simulated users know: a fresh intent per episode."""

from __future__ import annotations

from sctc.users.handles import OpenDoor, OpenDrawer
from sctc.users.intents import TaskIntent
from sctc.users.pour import PourWater

INTENTS: dict[str, type] = {
    "pour_water": PourWater,
    "open_drawer": OpenDrawer,
    "open_door": OpenDoor,
}


def make_intent(task: str) -> TaskIntent:
    """A fresh intent for ``task``; ``KeyError`` lists the tasks simulated users know."""
    try:
        return INTENTS[task]()
    except KeyError:
        raise KeyError(
            f"simulated users know no task {task!r}, only {', '.join(sorted(INTENTS))}; "
            "drive another skill with --user replay:FILE (a recorded input CSV) or a device"
        ) from None
