"""``make_user(spec, seed)``: the users ``sctc run --user`` and ``sctc study`` accept."""

from __future__ import annotations

from sctc.users.experience import EXPERIENCES, get_experience
from sctc.users.profiles import PROFILES, get_profile

USER_SPECS = (
    *sorted(PROFILES),
    *(f"generic:{p}" for p in sorted(PROFILES)),
    "replay:FILE",
    "device:spacemouse",
    "device:gamepad",
)
LEVELS = tuple(EXPERIENCES)  # a simulated user's experience: `semg@novice`


def make_user(spec: str, seed: int = 0):
    """A user for ``spec``:

    * ``spacemouse`` / ``semg``: a simulated user with that device profile
      (:class:`sctc.users.SimulatedUser`), reproducible from ``seed``; the generic user
      (``sctc.users.goal``) for a task without a task-specific one;
    * ``generic:spacemouse`` / ``generic:semg``: the generic user for every task;
    * ``replay:FILE``: replays a recorded input log (CSV or an episode's ``log.npz``);
    * ``device:spacemouse`` / ``device:gamepad``: a real device (needs the optional extra).

    A simulated user takes an experience level after ``@`` (``semg@novice``,
    ``generic:spacemouse@expert``; default ``regular``, see ``sctc.users.experience``).
    """
    base, at, level = spec.partition("@") if not spec.startswith("replay:") else (spec, "", "")
    kind, sep, arg = base.partition(":")
    simulated = (kind in PROFILES and not sep) or (kind == "generic" and arg in PROFILES)
    if at and (not simulated or level not in EXPERIENCES):
        raise ValueError(
            f"unknown user {spec!r}: an experience level ({', '.join(LEVELS)}) follows a "
            "simulated user, as in semg@novice"
        )
    experience = get_experience(level or "regular")
    if kind in PROFILES and not sep:
        from sctc.users.simulated import SimulatedUser

        return SimulatedUser(get_profile(kind), seed, experience=experience)
    if kind == "generic" and arg in PROFILES:
        from sctc.users.simulated import SimulatedUser

        return SimulatedUser(get_profile(arg), seed, generic=True, experience=experience)
    if kind == "replay" and arg:
        from sctc.users.replay import ReplayUser

        return ReplayUser.from_file(arg)
    if kind == "device" and arg:
        from sctc.users import devices

        return devices.open_device(arg)
    raise ValueError(f"unknown user {spec!r}: use one of {', '.join(USER_SPECS)}")
