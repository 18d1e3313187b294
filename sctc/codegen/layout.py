"""The flat parameter vector ``P`` shared by every compiled function of a skill.

Poses are stored as 4x4 matrices flattened column-major (16 numbers), the layout CasADi
uses for a 4x4 SX, so numpy arrays can be handed to ``Function.buffer()`` without copies.
"""

from __future__ import annotations

from dataclasses import dataclass

SCALAR_SLOTS: tuple[str, ...] = (
    "trigger",  # current trigger value {0, 1}
    "trigger_edge",  # 1 on the cycle the trigger goes 0 -> 1 (consumed by a transition)
    "t_phase",  # [s] time since the phase was entered
    "dt",  # [s] control period
    "auto_active",  # 1 while the phase's autonomous motion runs (mappings are muted)
    "auto_done",  # 1 once it has finished (or the phase has none)
)


@dataclass(frozen=True)
class ParamLayout:
    """Offsets of every named slot in ``P``.

    Order: channels, scalars, wrench(6: force [N] then torque [N*m], world frame),
    auto progress increments (``n_auto`` slots, ds per cycle in [0, 1]), grasped flags
    (one per role), wheelchair pose (16), object poses (16 per role), grasp transforms
    (16 per role; end-effector -> object).
    """

    channels: tuple[str, ...]
    roles: tuple[str, ...]
    n_auto: int

    @property
    def n_channels(self) -> int:
        return len(self.channels)

    def channel(self, name: str) -> int:
        if name == "trigger":
            return self.scalar("trigger")
        try:
            return self.channels.index(name)
        except ValueError:
            raise KeyError(
                f"unknown input channel {name!r}; the interface declares {self.channels}"
            ) from None

    def scalar(self, name: str) -> int:
        return self.n_channels + SCALAR_SLOTS.index(name)

    @property
    def wrench(self) -> int:
        return self.n_channels + len(SCALAR_SLOTS)

    @property
    def auto_ds(self) -> int:
        return self.wrench + 6

    @property
    def grasped(self) -> int:
        return self.auto_ds + self.n_auto

    def grasped_flag(self, role: str) -> int:
        return self.grasped + self._role(role)

    @property
    def wheelchair(self) -> int:
        return self.grasped + len(self.roles)

    def object_pose(self, role: str) -> int:
        return self.wheelchair + 16 + 16 * self._role(role)

    def grasp_pose(self, role: str) -> int:
        return self.wheelchair + 16 + 16 * len(self.roles) + 16 * self._role(role)

    @property
    def size(self) -> int:
        return self.wheelchair + 16 + 32 * len(self.roles)

    def _role(self, role: str) -> int:
        try:
            return self.roles.index(role)
        except ValueError:
            raise KeyError(
                f"unknown role {role!r}; the skill's parameters are {self.roles} "
                "(plus the built-in roles 'world' and 'wheelchair')"
            ) from None

    def slots(self) -> dict[str, tuple[int, int]]:
        """Every named slot as ``name -> (offset, size)`` (for debugging and tools)."""
        out = {c: (self.channel(c), 1) for c in self.channels}
        out.update({s: (self.scalar(s), 1) for s in SCALAR_SLOTS})
        out["wrench"] = (self.wrench, 6)
        out["auto_ds"] = (self.auto_ds, self.n_auto)
        out.update({f"grasped[{r}]": (self.grasped_flag(r), 1) for r in self.roles})
        out["wheelchair"] = (self.wheelchair, 16)
        out.update({f"object[{r}]": (self.object_pose(r), 16) for r in self.roles})
        out.update({f"grasp[{r}]": (self.grasp_pose(r), 16) for r in self.roles})
        return out

    def to_json(self) -> dict:
        return {"channels": list(self.channels), "roles": list(self.roles), "n_auto": self.n_auto}

    @staticmethod
    def from_json(d: dict) -> ParamLayout:
        return ParamLayout(tuple(d["channels"]), tuple(d["roles"]), int(d["n_auto"]))
