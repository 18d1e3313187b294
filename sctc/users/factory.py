"""``make_user(spec, seed)``: the users ``sctc run --user`` and ``sctc study`` accept."""

from __future__ import annotations

from sctc.users.profiles import PROFILES, get_profile

USER_SPECS = (*sorted(PROFILES), *(f"generic:{p}" for p in sorted(PROFILES)), "replay:FILE",
              "device:spacemouse", "device:gamepad")  # fmt: skip


def make_user(spec: str, seed: int = 0):
    """A user for ``spec``:

    * ``spacemouse`` / ``semg``: a simulated user with that device profile
      (:class:`sctc.users.SimulatedUser`), reproducible from ``seed``; the generic user
      (``sctc.users.goal``) for a task without a task-specific one;
    * ``generic:spacemouse`` / ``generic:semg``: the generic user for every task;
    * ``replay:FILE``: replays a recorded input log (CSV or an episode's ``log.npz``);
    * ``device:spacemouse`` / ``device:gamepad``: a real device (needs the optional extra).
    """
    kind, sep, arg = spec.partition(":")
    if kind in PROFILES and not sep:
        from sctc.users.simulated import SimulatedUser

        return SimulatedUser(get_profile(kind), seed)
    if kind == "generic" and arg in PROFILES:
        from sctc.users.simulated import SimulatedUser

        return SimulatedUser(get_profile(arg), seed, generic=True)
    if kind == "replay" and arg:
        from sctc.users.replay import ReplayUser

        return ReplayUser.from_file(arg)
    if kind == "device" and arg:
        from sctc import devices

        return devices.open_device(arg)
    raise ValueError(f"unknown user {spec!r}: use one of {', '.join(USER_SPECS)}")
