"""What an episode watches at the perception rate, whatever the skill says: the held
objects' weight (the safety force is net of it), the arm's joint stops and singularities,
and the person in the chair (keep-out volumes, the speed bound near the face).

:class:`Watches` holds that part of :class:`~sctc.episode.episode.Episode`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from sctc.control.stack import _HAND_IDX
from sctc.episode.state import EpisodeState
from sctc.sim import is_held

if TYPE_CHECKING:
    from sctc.native.watch import Seen


class Watches(EpisodeState):
    """The episode's watchers (a mixin of ``Episode``, on its state)."""

    def _watch(self, t: float, phase: str) -> bool:
        """The perception tick's checks after cycle ``k``'s step; True when the episode
        stopped."""
        k, sim = self.k, self.sim
        self._hold_weight()
        seen = self._nwatch.run() if self._nwatch is not None else None
        reached, left = self._limits.update(sim.data.qpos, seen.codes if seen else None)
        for a in reached:
            self.rec.event(t, "joint_limit", phase, a.describe())
        for a in left:
            self.rec.event(t, "joint_limit", phase, f"{a.joint} left its {a.side} limit")
        if k % (10 * self._perc_every) == 0:  # 10 Hz: one SVD of the arm's Jacobian
            sg = self._singular.update(sim.data)
            if sg is not None:
                what = "near a singularity" if sg[0] else "away from the singularity"
                self.rec.event(t, "singularity", phase, f"{what} (sigma_min {sg[1]:.3f} m/rad)")
        return self._user_safety(t, phase, seen)

    def _sensed_grasp(self, state) -> dict[str, bool]:
        """Role -> held, as the hand senses it (``sctc.episode.grasp_sense``)."""
        gs, p = self.grasp_sense, self.params
        if p is not None:
            h = p.hand
            closing = h.configuration not in ("open", "ready", "keep")
            gs.update(
                self.time,
                state.q[_HAND_IDX],
                state.v[_HAND_IDX],
                self.stack._hand_now,
                h.grasp,
                closing,
            )
        return gs.grasped(self.roles)

    def _hold_weight(self) -> None:
        """The safety force is the external force net of the held objects' known weight."""
        sim = self.sim
        held = self.grasp_sense.grasped(self.roles) if self.control == "shared" else None
        m = sum(
            mass
            for r, mass in self._masses.items()
            if (held[r] if held is not None else is_held(sim.model, sim.data, self.inst_of[r]))
        )
        if m != self._held_mass:
            self._held_mass = m
            self.stack.hold_weight(m)

    def _user_safety(self, t: float, phase: str, seen: Seen | None = None) -> bool:
        """The person in the chair: a trip when the arm is inside a keep-out volume, and
        the hand's speed bound near the face (``seen``: the compiled tests' findings, else
        they are made here). True when the episode stopped."""
        ko = self.keep_out
        if ko is None:
            return False
        data = self.sim.data
        hit = ko.check(data) if seen is None else ko.deepest(data, seen.pairs)
        if hit is not None:
            self.trips += 1
            self.stack.safety.tripped = True
            what = f"keep-out: {hit.body} {hit.depth * 100:.1f} cm inside the user's {hit.volume}"
            self.rec.event(t, "safety_trip", phase, what)
            self.stop("safety")
            return True
        user = self.sim.scene.user
        assert user is not None  # the keep-out volumes are the seated user's
        if seen is None or seen.head_distance is None:
            head = ko.head_distance(data, data.site_xpos[self.sim.index.tcp_site])
        else:
            head = seen.head_distance
        near = head < user.face_zone
        if near != self._near_face:
            self._near_face = near
            self.stack.bound_speed(user.face_speed if near else None)
            what = f"entered: speed bounded to {user.face_speed * 100:.0f} cm/s"
            self.rec.event(t, "face_zone", phase, what if near else "left")
        return False
