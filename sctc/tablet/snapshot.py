"""What the tablet's page is sent: the state snapshot, and the 3D view's scene.

The control loop calls :func:`snapshot` at the page's rate; the server only serialises what
it returns. :class:`SceneView` keeps the 3D view's geometry (one message per model, served at
``/api/scene``) and builds its live part: the bodies' poses, the target, the constraints.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from sctc.episode import Episode
from sctc.geometry.spatial import yaw_of
from sctc.sim import is_grasped

if TYPE_CHECKING:
    from sctc.tablet.session import Tablet


def snapshot(tb: Tablet) -> dict:
    """What the page shows now, as JSON (about 3 kB): the session, and the robot's state."""
    r = tb.robot
    snap: dict = {
        "type": "state",
        "status": tb.status,
        "message": tb.message,
        "task": tb.task.id if tb.task else None,
        "device": tb.device,
        "selection": tb.selection,
        "hold": tb.hold,
        "controller": tb.controller,
        "watchers": len(tb.clients),
        "tasks_version": tb.tasks_version,
        "result": tb.result,
        "log": list(tb.log),
        "user": tb.user_spec,
    }
    if r is None:
        return snap
    sim = r.sim
    st = sim.state()
    H = st.H_chair
    snap["t"] = round(r.time, 3)
    snap["chair"] = [
        round(float(H[0, 3]), 3),
        round(float(H[1, 3]), 3),
        round(math.degrees(yaw_of(H)), 1),
    ]
    raw, trig = tb.last_input
    snap["channels"] = [round(float(c), 3) for c in raw]  # the user's signals
    snap["trigger"] = trig
    ch = list(r.channels) + [0.0] * 3
    snap["to_skill"] = [round(float(c), 3) for c in ch[:3]]  # zero unless on the arm
    out = r.out
    force = float(np.linalg.norm(out.wrench[:3])) if out is not None else 0.0
    thr = float(r.params.safety_force) if r.params is not None else 0.0
    snap["safety"] = {
        "tripped": bool(out.tripped) if out is not None else False,
        "force": round(force, 2),
        "threshold": round(thr, 1),
    }
    snap["scene"] = tb.scene.live(r, sim)
    frames = sim.frames()
    objs = {}
    for inst in tb.world.instances if tb.world else ():
        Hi = frames.get(f"{inst.name}.origin")
        if Hi is not None:
            objs[inst.name] = _pose_json(Hi) | {"role": "", "held": False}
    if isinstance(r, Episode):
        snap["phase"] = r.phase
        snap["phase_index"] = int(r.phase_index)
        snap["terminal"] = r.terminal
        snap["progress"] = round(float(r.crit.progress(sim)), 3)
        if r.liquid:
            snap["liquid"] = {k: round(v, 3) for k, v in r.liquid.items()}
        for role, name in r.inst_of.items():
            Hp = r.objects_seen.get(role)
            held = role in r.held
            base = objs.get(name, {})
            objs[name] = (_pose_json(Hp) if Hp is not None else base) | {"role": role, "held": held}
    snap["objects"] = objs
    needed = {n for t in tb.tasks for n in t.needs_in_hand}  # only what the list asks
    snap["in_hand"] = sorted(
        n for n in needed if objs.get(n, {}).get("held") or is_grasped(sim.model, sim.data, n)
    )
    return snap


class SceneView:
    """The 3D view's state for one tablet."""

    def __init__(self) -> None:
        self.json: bytes = b"{}"  # the geometry message (GET /api/scene)
        self.id = 0
        self._model = None
        self._bodies: list[int] = []
        self._lines: dict = {}  # constraint strips in their frames (_constraint_lines)

    def new_task(self) -> None:
        """A task starts: the last one's constraint strips are gone."""
        self._lines = {}

    def live(self, r, sim) -> dict:
        """The live part of the 3D view: the bodies' poses, the TCP target and the active
        phase's constraints as line strips [m] (world). The geometry itself (one message per
        model, ``scene_json``) is served apart, at ``/api/scene``."""
        import json

        from sctc.sim.visuals import body_poses, scene_message

        if sim.model is not self._model:
            self.id += 1
            msg = scene_message(sim.model, self.id)
            self._bodies = msg["body_ids"]
            self.json = json.dumps(msg, separators=(",", ":")).encode()
            self._model = sim.model
        out: dict = {"id": self.id, "pose": body_poses(sim.data, self._bodies)}
        if isinstance(r, Episode):
            H = np.asarray(r.H_tar)
            out["target"] = np.round(H[:3, :4].T.ravel(), 4).tolist()  # column-major 4x3
            out["lines"] = _constraint_lines(r, self._lines)
        return out


def _constraint_lines(ep: Episode, cache: dict) -> list[list[list[float]]]:
    """The shapes of the episode's current phase where they are now, as line strips. Each
    shape's strips are drawn once in its reference frame (``cache``, by phase and shape)
    and only moved with that frame here."""
    if ep.rt is None or ep.frames is None or not 0 <= ep.phase_index < len(ep.skill.phases):
        return []
    from types import SimpleNamespace

    from sctc.users.goal import View
    from sctc.viz.shapes import shape_lines

    view = View(SimpleNamespace(frames=ep.frames, roles=ep.inst_of))
    out = []
    for k, sh in enumerate(getattr(ep.skill.phases[ep.phase_index], "shapes", ())):
        H = view.frame(sh["ref"])
        if H is None:
            continue
        key = (ep.phase_index, k)
        local = cache.get(key)
        if local is None:
            strips = shape_lines(sh, np.eye(4), n=24)
            local = cache[key] = (np.vstack(strips), np.cumsum([len(x) for x in strips])[:-1])
        pts, cuts = local
        world = np.round(pts @ H[:3, :3].T + H[:3, 3], 3)
        out += [w.tolist() for w in np.split(world, cuts)]
    return out


def _pose_json(H: np.ndarray) -> dict:
    R = H[:3, :3]
    yaw = yaw_of(R)
    pitch = math.asin(max(-1.0, min(1.0, -R[2, 0])))
    roll = math.atan2(R[2, 1], R[2, 2])
    return {
        "xyz": [round(float(v), 3) for v in H[:3, 3]],
        "rpy_deg": [round(math.degrees(a), 1) for a in (roll, pitch, yaw)],
    }
