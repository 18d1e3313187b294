"""``sctc run --rerun FILE.rrd``: the episode as a rerun recording (the ``rerun`` extra,
``pip install 'sctc[rerun]'``).

On the ``sim`` timeline [s]:

* ``world/bodies/*``: every visible geom of the MuJoCo model (robot, objects, room) as a
  rerun primitive or mesh, once, and each body's pose at ``pose_hz``;
* ``world/ee/{target,command,measured}``: the runtime's target, the interpolator's command
  and the measured TCP, as coordinate axes;
* ``world/constraints``: the current phase's geometric constraints (cone, cylinder, plane,
  sphere, box, ``CompiledPhase.shapes``) where the robot perceives them;
* ``phase``: the phase as a text log entry at each change;
* ``input/*`` and ``wrench/*``: the user's channels and trigger, the force and torque, as
  scalars.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sctc.errors import SctcError
from sctc.viz.shapes import shape_lines


class RerunError(SctcError, RuntimeError):
    """rerun-sdk is missing; the message says what to install."""


def _rerun():
    try:
        import rerun as rr
    except ImportError as exc:
        raise RerunError(
            "--rerun writes a rerun recording through rerun-sdk: pip install 'sctc[rerun]' "
            "(or pip install rerun-sdk)"
        ) from exc
    return rr


class RerunRecorder:
    """Logs an episode to ``path`` as it runs (see the module's docstring)."""

    def __init__(self, sim, path: str | Path, skill=None, pose_hz: float = 25.0) -> None:
        rr = self.rr = _rerun()
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.rec = rr.RecordingStream("sctc")
        self.rec.save(str(self.path))
        self.sim, self.skill = sim, skill
        self.period = 1.0 / pose_hz
        self.next_t = 0.0
        self._phase: str | None = None
        self._shown: set[str] = set()  # the constraint shapes drawn now
        self.rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        self._bodies = self._log_geoms()

    def _log_geoms(self) -> list[int]:
        """Every visible geom once (static), under its body; returns the bodies drawn."""
        from sctc.sim.visuals import drawn_bodies, mesh_arrays, visuals

        rr, m, rec = self.rr, self.sim.model, self.rec
        vis = [v for v in visuals(m) if v.kind != "plane"]  # the floor is left out
        for v in vis:
            size = np.asarray(v.size)
            color = (np.asarray(v.rgba) * 255).astype(np.uint8)
            if v.kind == "box":
                arch = rr.Boxes3D(half_sizes=[size], colors=[color], fill_mode="solid")
            elif v.kind in ("sphere", "ellipsoid"):
                half = [size[0]] * 3 if v.kind == "sphere" else size
                arch = rr.Ellipsoids3D(half_sizes=[half], colors=[color], fill_mode="solid")
            elif v.kind == "capsule":
                arch = rr.Capsules3D(
                    lengths=[2 * size[1]],
                    radii=[size[0]],
                    colors=[color],
                    translations=[[0, 0, -size[1]]],
                )
            elif v.kind == "cylinder":
                arch = rr.Cylinders3D(
                    lengths=[2 * size[1]], radii=[size[0]], colors=[color], fill_mode="solid"
                )
            else:  # a mesh
                vert, face = mesh_arrays(m, v.mesh)
                arch = rr.Mesh3D(vertex_positions=vert, triangle_indices=face, albedo_factor=color)
            q = v.quat  # w, x, y, z
            path = f"world/bodies/b{v.body}/g{v.geom}"
            rec.log(
                path,
                rr.Transform3D(
                    translation=v.pos, quaternion=rr.Quaternion(xyzw=[q[1], q[2], q[3], q[0]])
                ),
                static=True,
            )
            rec.log(path, arch, static=True)
        return drawn_bodies(vis)

    def _axes(self, path: str, H: np.ndarray, length: float = 0.08) -> None:
        rr = self.rr
        rgb = [[230, 40, 40], [40, 200, 40], [40, 80, 230]]
        arrows = rr.Arrows3D(origins=[H[:3, 3]] * 3, vectors=(H[:3, :3] * length).T, colors=rgb)
        self.rec.log(path, arrows)

    def log(
        self,
        t: float,
        phase: str,
        phase_index: int,
        channels,
        trigger: bool,
        H_target,
        H_cmd,
        H_tcp,
        wrench,
        frames=None,
        roles=None,
    ) -> None:
        """One tick at time ``t`` [s] of the episode."""
        rr, rec, data = self.rr, self.rec, self.sim.data
        rec.set_time("sim", duration=float(t))
        for i, c in enumerate(channels):
            rec.log(f"input/x{i + 1}", rr.Scalars(float(c)))
        rec.log("input/trigger", rr.Scalars(float(trigger)))
        w = np.asarray(wrench, float)
        rec.log("wrench/force", rr.Scalars(float(np.linalg.norm(w[:3]))))
        rec.log("wrench/torque", rr.Scalars(float(np.linalg.norm(w[3:]))))
        if phase != self._phase:
            self._phase = phase
            rec.log("phase", rr.TextLog(f"phase {phase}"))
        if t + 1e-9 < self.next_t:
            return
        self.next_t += self.period
        self._constraints(phase_index, frames, roles)
        for b in self._bodies:
            q = data.xquat[b]
            quat = rr.Quaternion(xyzw=[q[1], q[2], q[3], q[0]])
            rec.log(f"world/bodies/b{b}", rr.Transform3D(translation=data.xpos[b], quaternion=quat))
        self._axes("world/ee/target", np.asarray(H_target))
        self._axes("world/ee/command", np.asarray(H_cmd), 0.06)
        self._axes("world/ee/measured", np.asarray(H_tcp), 0.04)

    def _constraints(self, phase_index: int, frames, roles) -> None:
        """The phase's shapes where they are now."""
        rr, rec = self.rr, self.rec
        drawn: set[str] = set()
        if self.skill is not None and phase_index >= 0 and frames is not None:
            from types import SimpleNamespace

            from sctc.users.goal import View

            view = View(SimpleNamespace(frames=frames, roles=roles or {}))
            for k, sh in enumerate(self.skill.phases[phase_index].shapes):
                H = view.frame(sh["ref"])
                strips = shape_lines(sh, H) if H is not None else []
                if strips:
                    path = f"world/constraints/{k}_{sh['kind']}"
                    rec.log(path, rr.LineStrips3D(strips, colors=[[255, 160, 0]], radii=0.003))
                    drawn.add(path)
        for path in self._shown - drawn:  # the last phase's, no longer active
            rec.log(path, rr.Clear(recursive=False))
        self._shown = drawn

    def close(self) -> Path:
        self.rec.flush()
        return self.path
