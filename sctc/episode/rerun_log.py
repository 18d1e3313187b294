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

import math
from pathlib import Path

import mujoco
import numpy as np


class RerunError(RuntimeError):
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


_AXES = {"x": 0, "y": 1, "z": 2}


def _num(v, big: float) -> float:
    if isinstance(v, str):
        v = float(v)
    return max(-big, min(big, float(v)))


def _axis(params: dict) -> tuple[int, float]:
    a = str(params.get("axis", "z"))
    return _AXES[a[-1]], (-1.0 if a.startswith("-") else 1.0)


def shape_lines(shape: dict, H: np.ndarray, n: int = 32) -> list[np.ndarray]:
    """Line strips [m] (world) that draw ``shape`` (``CompiledPhase.shapes``) whose
    reference frame is at ``H`` (4x4): a cone's rim and sides (30 cm long), a cylinder's
    end circles and sides (unbounded ends clipped to 40 cm), a plane's 60 cm square, a
    sphere's three great circles, a box's edges."""
    kind, p = shape["kind"], shape["params"]
    R, o = H[:3, :3], H[:3, 3]
    t = np.linspace(0.0, 2 * math.pi, n + 1)
    if kind in ("cone", "cylinder"):
        i, sign = _axis(p)
        ax = sign * R[:, i]
        u, v = R[:, (i + 1) % 3], R[:, (i + 2) % 3]
        if kind == "cone":
            L = 0.3
            r = L * math.tan(float(p.get("half_angle", 0.3)))
            rim = o + L * ax + r * (np.outer(np.cos(t), u) + np.outer(np.sin(t), v))
            sides = [np.stack([o, rim[k]]) for k in range(0, n, n // 8)]
            return [rim, *sides]
        rad = float(p.get("radius", 0.1))
        lo, hi = _num(p.get("min_height", "-inf"), 0.4), _num(p.get("max_height", "inf"), 0.4)
        ring = rad * (np.outer(np.cos(t), u) + np.outer(np.sin(t), v))
        a, b = o + lo * ax + ring, o + hi * ax + ring
        return [a, b, *[np.stack([a[k], b[k]]) for k in range(0, n, n // 8)]]
    if kind == "plane":
        i, sign = _axis(p)
        c = o + sign * R[:, i] * float(p.get("offset", 0.0))
        u, v = R[:, (i + 1) % 3] * 0.3, R[:, (i + 2) % 3] * 0.3
        return [np.stack([c + u + v, c - u + v, c - u - v, c + u - v, c + u + v])]
    if kind == "sphere":
        r = float(p.get("radius", 0.1))
        return [o + r * (np.outer(np.cos(t), R[:, a]) + np.outer(np.sin(t), R[:, b]))
                for a, b in ((0, 1), (1, 2), (2, 0))]  # fmt: skip
    if kind == "box":
        lo = np.array([_num(x, 2.0) for x in p.get("lo", (-0.1,) * 3)])
        hi = np.array([_num(x, 2.0) for x in p.get("hi", (0.1,) * 3)])
        c = [np.array([x, y, z]) for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
             for z in (lo[2], hi[2])]  # fmt: skip
        w = [o + R @ q for q in c]
        edges = [(0, 1), (0, 2), (0, 4), (1, 3), (1, 5), (2, 3), (2, 6), (3, 7), (4, 5),
                 (4, 6), (5, 7), (6, 7)]  # fmt: skip
        return [np.stack([w[a], w[b]]) for a, b in edges]
    return []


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
        rr, m, rec = self.rr, self.sim.model, self.rec
        G = mujoco.mjtGeom
        bodies: set[int] = set()
        for g in range(m.ngeom):
            if m.geom_rgba[g, 3] == 0.0 or m.geom_group[g] > 2:
                continue
            b = int(m.geom_bodyid[g])
            path = f"world/bodies/b{b}/g{g}"
            size, kind = m.geom_size[g], m.geom_type[g]
            color = (np.clip(m.geom_rgba[g], 0, 1) * 255).astype(np.uint8)
            if kind == G.mjGEOM_BOX:
                arch = rr.Boxes3D(half_sizes=[size[:3]], colors=[color], fill_mode="solid")
            elif kind == G.mjGEOM_SPHERE:
                arch = rr.Ellipsoids3D(half_sizes=[[size[0]] * 3], colors=[color],
                                       fill_mode="solid")  # fmt: skip
            elif kind == G.mjGEOM_ELLIPSOID:
                arch = rr.Ellipsoids3D(half_sizes=[size[:3]], colors=[color], fill_mode="solid")
            elif kind == G.mjGEOM_CAPSULE:
                arch = rr.Capsules3D(lengths=[2 * size[1]], radii=[size[0]], colors=[color],
                                     translations=[[0, 0, -size[1]]])  # fmt: skip
            elif kind == G.mjGEOM_CYLINDER:
                arch = rr.Cylinders3D(lengths=[2 * size[1]], radii=[size[0]], colors=[color],
                                      fill_mode="solid")  # fmt: skip
            elif kind == G.mjGEOM_MESH:
                i = int(m.geom_dataid[g])
                va, vn = m.mesh_vertadr[i], m.mesh_vertnum[i]
                fa, fn = m.mesh_faceadr[i], m.mesh_facenum[i]
                arch = rr.Mesh3D(vertex_positions=m.mesh_vert[va : va + vn],
                                 triangle_indices=m.mesh_face[fa : fa + fn],
                                 albedo_factor=color)  # fmt: skip
            else:  # planes (the floor) and heightfields are left out
                continue
            q = m.geom_quat[g]  # w, x, y, z
            rec.log(path, rr.Transform3D(translation=m.geom_pos[g],
                                         quaternion=rr.Quaternion(xyzw=[q[1], q[2], q[3], q[0]])),
                    static=True)  # fmt: skip
            rec.log(path, arch, static=True)
            bodies.add(b)
        return sorted(bodies)

    def _axes(self, path: str, H: np.ndarray, length: float = 0.08) -> None:
        rr = self.rr
        rgb = [[230, 40, 40], [40, 200, 40], [40, 80, 230]]
        arrows = rr.Arrows3D(origins=[H[:3, 3]] * 3, vectors=(H[:3, :3] * length).T, colors=rgb)
        self.rec.log(path, arrows)

    def log(self, t: float, phase: str, phase_index: int, channels, trigger: bool,
            H_target, H_cmd, H_tcp, wrench, frames=None, roles=None) -> None:  # fmt: skip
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
