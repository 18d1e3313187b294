"""The kitchen's liquid, co-simulated in a MuJoCo model of its own on a second thread.

The liquid's 50 spheres cost more than the rest of the kitchen together (about 220 us of
contact solving per 1 ms step, see models/edan/README.md). They are split off into a model
that holds the spheres, the objects they can touch (the containers, the table, the floor)
and nothing of the robot, and that model steps at ``LIQUID_DT`` on a worker thread while the
main model steps the robot and the objects:

- the containers (the scene's free bodies) are mocap bodies in the liquid model, driven
  along the main model's trajectory of them, sampled at every liquid step;
- in the main model the spheres are collision-free geoms of one mocap body per instance
  (``<instance>_liquid``, at the origin), placed where the liquid model has them by their
  ``geom_pos`` (they are drawn, counted and logged from there: ``liquid_geoms``);
- the liquid's net contact wrench on each container (MuJoCo ``contact`` sensors) is applied
  to it in the main model (``xfrc_applied``): its weight, its sloshing. While the liquid
  rests, the weight on a container that could sleep is parked, since MuJoCo keeps any tree
  with an applied wrench awake (``PARK_STEPS``).

The two exchange every ``BLOCK_STEPS`` main steps, pipelined: the liquid steps block j while
the robot steps block j + 1, so the liquid runs ``BLOCK_STEPS`` to ``2 * BLOCK_STEPS`` ms
behind, and its wrench reaches the containers as late. The exchange is a fixed schedule, so
a run is as reproducible as before. The spheres no longer touch the robot (in the pour they
never did: the spout faces away from the palm).

The main thread is the bottleneck (robot model, controller stack, exchange), and the worker
needs the GIL at each block's start and end, so both keep their Python per block short: the
worker calls one reused rollout runner with its checks skipped, and the main thread prepares
and collects each block with a handful of numpy operations.
"""

from __future__ import annotations

import threading
import weakref
from dataclasses import dataclass

import mujoco
import numpy as np
from mujoco import rollout

LIQUID_DT = 0.002  # [s] the liquid model's step (its contacts' time constant is 4 ms)
# The liquid model's CG iterations per step (MuJoCo's default is 100; at tolerance 1e-8 it
# takes 29). Warm-started from the last step, 10 leave the liquid where 100 do (its centre
# within 0.01 mm after 3 s of tilting, mean penetration 129 against 126 um) at 28 % less
# time per step; at 4 the penetration grows by half (models/edan/README.md, "Kitchen").
LIQUID_ITERATIONS = 10
BLOCK_STEPS = 20  # main-model steps per exchange [1 ms each]; at 10 the exchange's own cost
# (about 100-200 us of Python per block in the loop) took 10-15 % of the main thread
# A block is skipped while the liquid rests: the containers stayed within STILL_M [m] (and
# their quaternions as close) of where the liquid last saw them, and no sphere moved faster
# than STILL_V [m/s] at the end of the last block. MuJoCo's sleeping does this in a single
# model; here the mocap containers, set at every step, keep the spheres awake (at rest they
# cost 160 us per ms).
STILL_M = 1e-5
STILL_V = 1e-3
# While the liquid rests, its weight on a container that stands still, touching nothing but
# the world, is taken off the container (``xfrc_applied``, which keeps a MuJoCo tree awake)
# so that MuJoCo can put the container to sleep, as it would in a single model; it is put back
# at the end of the step in which anything wakes the container. A container still awake
# PARK_STEPS steps later (MuJoCo needs 10 quiet steps) gets its weight back at once, and is
# not parked again until the liquid moves.
PARK_STEPS = 20
_CTRL = int(mujoco.mjtState.mjSTATE_MOCAP_POS | mujoco.mjtState.mjSTATE_MOCAP_QUAT)
_STATE = int(mujoco.mjtState.mjSTATE_FULLPHYSICS)


def liquid_body_names(spec: mujoco.MjSpec) -> list[str]:
    """Top-level bodies ``<instance>_liquid*`` of ``spec``."""
    return [b.name for b in spec.worldbody.bodies if "_liquid" in b.name]


# contact sensor parameters (mjSENS_CONTACT intprm): the data fields, the reduction
_DATA_FORCE_TORQUE_POS = sum(
    1 << int(f)
    for f in (
        mujoco.mjtConDataField.mjCONDATA_FORCE,
        mujoco.mjtConDataField.mjCONDATA_TORQUE,
        mujoco.mjtConDataField.mjCONDATA_POS,
    )
)
_REDUCE_NETFORCE = 3  # the net wrench of all matching contacts, in the world frame


def split_liquid(spec: mujoco.MjSpec, liquid_dt: float = LIQUID_DT) -> mujoco.MjSpec | None:
    """Split ``spec``'s liquid off (in place) and return the liquid model's spec.

    ``spec`` keeps the spheres as collision-free geoms of a mocap body (``liquid_geoms``).
    The returned spec holds the spheres, the object instances (top-level bodies with an
    ``<name>.origin`` site; those with a free joint become mocap bodies), the world's geoms,
    and one net-force contact sensor per driven body. ``None`` when the scene has no liquid.
    """
    names = liquid_body_names(spec)
    if not names:
        return None
    liq = spec.copy()
    keep = set(names)
    for b in liq.worldbody.bodies:
        if any(s.name == f"{b.name}.origin" for s in b.sites):
            keep.add(b.name)
    for kind in ("actuators", "sensors", "tendons", "equalities", "excludes", "pairs", "keys"):
        for el in list(getattr(liq, kind)):
            liq.delete(el)
    for b in list(liq.worldbody.bodies):
        if b.name not in keep:
            liq.delete(b)
    for b in liq.worldbody.bodies:
        if b.name in names:
            continue
        free = [j for j in b.joints if j.type == mujoco.mjtJoint.mjJNT_FREE]
        if free:
            for j in free:
                liq.delete(j)
            b.mocap = True
            liq.add_sensor(
                type=mujoco.mjtSensor.mjSENS_CONTACT,
                name=f"liquid_on_{b.name}",
                objtype=mujoco.mjtObj.mjOBJ_UNKNOWN,
                reftype=mujoco.mjtObj.mjOBJ_BODY,
                refname=b.name,
                intprm=[_DATA_FORCE_TORQUE_POS, _REDUCE_NETFORCE, 1],
            )
    liq.option.timestep = liquid_dt
    liq.option.solver = mujoco.mjtSolver.mjSOL_CG
    liq.option.iterations = LIQUID_ITERATIONS
    liq.option.noslip_iterations = 0  # the kitchen's is for the chair and the grasp
    # No midphase: a sphere is a body of one geom, so the midphase's only work here is to walk
    # a container's tree of 14 geoms for every sphere near it, which costs more than the
    # sphere-box tests it saves (9-13 % of a liquid step; the contacts are the same, bitwise)
    liq.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_MIDPHASE
    # In the main model, each instance's spheres become the collision-free geoms of one mocap
    # body <instance>_liquid at the origin, moved by their geom_pos: 50 bodies cost every
    # per-body pass of mj_step (kinematics, com, rne, broadphase) about 5 us per step.
    holders: dict[str, mujoco.MjsBody] = {}
    for n in names:
        inst = n.split("_liquid")[0]
        if inst not in holders:
            holders[inst] = spec.worldbody.add_body(name=f"{inst}_liquid", mocap=True)
        body = spec.body(n)
        for g0 in body.geoms:
            offset = np.zeros(3)
            mujoco.mju_rotVecQuat(offset, np.asarray(g0.pos, float), np.asarray(body.quat, float))
            g = holders[inst].add_geom(name=n, type=g0.type, size=g0.size, rgba=g0.rgba)
            g.pos = np.asarray(body.pos, float) + offset
            g.material, g.group = g0.material, g0.group
            g.contype = g.conaffinity = 0
            g.density = 0.0
        spec.delete(body)
    return liq


def liquid_geoms(model: mujoco.MjModel, instance: str) -> np.ndarray:
    """Geom ids of the liquid spheres that start in ``instance``: the geoms of the bodies
    named ``<instance>_liquid*`` (one body per sphere in a coupled model, one mocap body for
    all of them in a co-simulated one)."""
    prefix = f"{instance}_liquid"
    bodies = {i for i in range(model.nbody) if model.body(i).name.startswith(prefix)}
    return np.array([g for g in range(model.ngeom) if model.geom_bodyid[g] in bodies], dtype=int)


@dataclass(frozen=True)
class LiquidModel:
    """The liquid's model, compiled."""

    model: mujoco.MjModel
    spheres: tuple[str, ...]  # liquid body names (mocap bodies in the main model)
    driven: tuple[str, ...]  # bodies free in the main model, mocap in the liquid model


def compile_liquid(liq: mujoco.MjSpec) -> LiquidModel:
    model = liq.compile()
    spheres = tuple(liquid_body_names(liq))
    driven = tuple(b.name for b in liq.worldbody.bodies if b.mocap and b.name not in spheres)
    return LiquidModel(model, spheres, driven)


class _Channel:
    """What the main thread and the liquid's worker share: buffers, events, the stop flag."""

    def __init__(self, L: mujoco.MjModel, n_liquid: int) -> None:
        self.L, self.Ld = L, mujoco.MjData(L)
        self.ctrl = np.zeros((2, 1, n_liquid, 7 * L.nmocap))  # double-buffered mocap paths
        self.buf = 0  # the buffer the worker steps along
        self.state = np.zeros(mujoco.mj_stateSize(L, _STATE))
        self.out_state = np.zeros((1, n_liquid, self.state.size))
        self.out_sens = np.zeros((1, n_liquid, L.nsensordata))
        self.warmstart = np.zeros((1, L.nv))  # the solver's warm start for the next block
        # one rollout runner for the worker's life, called with its checks skipped (the
        # checks and the runner's creation in ``rollout.rollout`` cost more Python per block,
        # run with the GIL held, than the rest of the exchange)
        self.runner = rollout.Rollout(nthread=0)
        self.args = [
            (
                [L],
                [self.Ld],
                n_liquid,
                _CTRL,
                self.state[None],
                self.warmstart,
                c,
                self.out_state,
                self.out_sens,
                None,
            )
            for c in self.ctrl
        ]
        # Plain locks as binary semaphores, held while there is nothing to signal: waking on
        # one takes no Python, where an Event's condition variable runs a dozen lines with
        # the GIL, which the other thread then waits for.
        self.go, self.done = threading.Lock(), threading.Lock()
        self.go.acquire()
        self.done.acquire()
        self.busy = False  # a block was submitted and not yet waited for
        self.stop = False
        self.error: BaseException | None = None
        self.thread: threading.Thread | None = None

    def start(self) -> None:
        self.stop = False
        self.thread = threading.Thread(
            target=_worker, args=(self,), daemon=True, name="sctc-liquid"
        )
        self.thread.start()

    def submit(self, buf: int) -> None:
        """Have the worker step along control buffer ``buf``."""
        self.buf = buf
        self.busy = True
        self.go.release()

    def wait(self) -> None:
        """Wait for the submitted block (re-raises the worker's error)."""
        self.done.acquire()
        self.busy = False
        if self.error is not None:
            raise self.error

    def shutdown(self) -> None:
        """Let the block in flight finish, stop the worker and wait for it."""
        if self.thread is None:
            return
        if self.busy:
            self.done.acquire()
            self.busy = False
        self.stop = True
        self.go.release()
        if self.thread is not threading.current_thread():
            self.thread.join()
        self.thread = None


def _worker(ch: _Channel) -> None:
    """Steps one block per ``go``; the main thread prepares and collects (GIL-light)."""
    run = ch.runner.rollout_.rollout  # the C++ runner: releases the GIL while it steps
    while True:
        ch.go.acquire()
        if ch.stop:
            return
        try:
            run(*ch.args[ch.buf])
        except BaseException as exc:  # noqa: BLE001 - handed to the main thread
            ch.error = exc
        ch.done.release()


# the Levi-Civita symbol as a (9, 3) matrix: (a outer b).reshape(9) @ _EPS = a x b
_LEVI = np.zeros((3, 3, 3))
_LEVI[0, 1, 2] = _LEVI[1, 2, 0] = _LEVI[2, 0, 1] = 1.0
_LEVI[0, 2, 1] = _LEVI[2, 1, 0] = _LEVI[1, 0, 2] = -1.0
_EPS = _LEVI.transpose(1, 2, 0).reshape(9, 3)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross products along the last axis (``np.cross`` costs ~10 us on small arrays)."""
    outer = a[..., :, None] * b[..., None, :]
    return outer.reshape(*outer.shape[:-2], 9) @ _EPS


class LiquidCosim:
    """Steps a ``LiquidModel`` beside a main model and exchanges with it (see module doc)."""

    def __init__(self, lm: LiquidModel, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        L = lm.model
        ratio = L.opt.timestep / model.opt.timestep
        self.sub = int(round(ratio))
        if abs(ratio - self.sub) > 1e-9 or BLOCK_STEPS % self.sub:
            raise ValueError("the liquid's step must divide a block of main-model steps")
        self.lm, self.data = lm, data
        self.ch = ch = _Channel(L, BLOCK_STEPS // self.sub)
        self._drv_main = np.array([model.body(n).id for n in lm.driven], dtype=int)
        self._sph_geom = np.array([model.geom(n).id for n in lm.spheres], dtype=int)
        self._geom_pos = model.geom_pos  # a view: the drawn spheres move by their geom_pos
        self._drv_mocap = np.array([L.body_mocapid[L.body(n).id] for n in lm.driven], dtype=int)
        self._sph_L = np.array([L.body(n).id for n in lm.spheres], dtype=int)
        sens = [L.sensor_adr[L.sensor(f"liquid_on_{n}").id] for n in lm.driven]
        self._sens = np.array([[a + k for k in range(9)] for a in sens], dtype=int)  # (nd, 9)
        self._nm = nm = L.nmocap
        if nm != len(lm.driven):
            raise ValueError("the liquid model's mocap bodies must be the driven containers")
        # the containers' poses, read straight from MjData's buffers in mocap order
        order = np.argsort(self._drv_mocap)
        main_ids = self._drv_main[order]
        self._xpos, self._xquat = data.xpos.reshape(-1), data.xquat.reshape(-1)
        self._pos_src = (3 * main_ids[:, None] + np.arange(3)).ravel()
        self._quat_src = (4 * main_ids[:, None] + np.arange(4)).ravel()
        self._xfrc, self._xipos = data.xfrc_applied, data.xipos
        n3 = 3 * nm
        self._rows = [[(r[:n3], r[n3:]) for r in c[0]] for c in ch.ctrl]  # per buffer and step
        self.n_warnings = 0  # MuJoCo warnings the liquid model raised so far
        self._fill = 0  # the buffer the main model fills
        self._resting = False  # the spheres were at rest after the last block
        self.skipped = 0  # blocks skipped, the liquid at rest
        self.k = 0  # main-model steps taken
        # parking the resting liquid's weight (see PARK_STEPS)
        self._sleep = bool(model.opt.enableflags & mujoco.mjtEnableBit.mjENBL_SLEEP)
        self._sleep_tol = float(model.opt.sleep_tolerance)
        self._tree = model.body_treeid[self._drv_main]
        self._tree_dofs = [
            np.arange(model.tree_dofadr[t], model.tree_dofadr[t] + model.tree_dofnum[t])
            for t in self._tree
        ]
        self._dof_length = model.dof_length
        self._geom_tree = model.body_treeid[model.geom_bodyid]
        self._tree_asleep = data.tree_asleep  # a view: MuJoCo's sleep state per tree
        nd = len(lm.driven)
        self._stash = np.zeros((nd, 6))  # the parked wrenches
        # parked containers: index -> [tree, body, steps since parked, fell asleep since];
        # plain Python, since it is looked at after every step
        self._parked: dict[int, list] = {}
        self._no_park = np.zeros(nd, dtype=bool)  # did not fall asleep: not till the liquid moves
        self.warnings = np.zeros_like(ch.Ld.warning.number)
        # start from the main model's poses
        self._drive_now(ch.Ld.mocap_pos, ch.Ld.mocap_quat)
        mujoco.mj_forward(L, ch.Ld)
        mujoco.mj_getState(L, ch.Ld, ch.state, _STATE)
        ch.warmstart[0] = ch.Ld.qacc_warmstart
        ch.ctrl[:] = np.concatenate([ch.Ld.mocap_pos.ravel(), ch.Ld.mocap_quat.ravel()])
        self._last = ch.ctrl[0, 0, -1].copy()  # the containers' pose the liquid last saw

    def _drive_now(self, pos: np.ndarray, quat: np.ndarray) -> None:
        d = self.data
        pos[self._drv_mocap] = d.xpos[self._drv_main]
        quat[self._drv_mocap] = d.xquat[self._drv_main]

    def after_step(self) -> None:
        """Record the containers' poses; every ``BLOCK_STEPS`` steps, exchange."""
        j = self.k % BLOCK_STEPS
        self.k += 1
        if j % self.sub == self.sub - 1:
            pos, quat = self._rows[self._fill][j // self.sub]
            self._xpos.take(self._pos_src, out=pos)  # the method: np.take's wrapper costs 1 us
            self._xquat.take(self._quat_src, out=quat)
        if self._parked:
            self._watch_parked()
        if j == BLOCK_STEPS - 1:
            self._exchange()

    def sample_rows(self) -> np.ndarray:
        """The block buffer the main model fills now ((rows, 7 * containers): positions,
        then quaternions), for the compiled cycle's sampling (``sctc_cycle_sample``)."""
        rows = self.ch.ctrl[self._fill, 0]
        if not rows.flags["C_CONTIGUOUS"]:
            raise ValueError("the liquid's block buffer must be C-contiguous")
        return rows

    @property
    def sampling_indices(self) -> tuple[np.ndarray, np.ndarray]:
        """Flat indices into ``xpos`` and ``xquat`` of the containers' poses, in the order
        ``after_step`` records them."""
        return self._pos_src, self._quat_src

    def after_steps(self, n: int) -> None:
        """``n`` steps whose samples the compiled cycle took (none of them with a parked
        container, none past the block's end): counted, and at the block's end exchanged,
        as ``n`` calls of :meth:`after_step` would."""
        if n <= 0:
            return
        if self._parked or self.k % BLOCK_STEPS + n > BLOCK_STEPS:
            raise ValueError("compiled liquid samples must stay within one unparked block")
        self.k += n
        if self.k % BLOCK_STEPS == 0:
            self._exchange()

    def _exchange(self) -> None:
        ch = self.ch
        if ch.busy:
            ch.wait()
            self._collect()
            self._resting = float(np.abs(ch.Ld.qvel).max(initial=0.0)) < STILL_V
            if not self._resting:  # the liquid moves: the containers may park again
                self._no_park[:] = False
        path = ch.ctrl[self._fill, 0]
        if self._resting and float(np.abs(path - self._last).max()) < STILL_M:
            self.skipped += 1
            if self._sleep:
                self._park()
            return  # the liquid rests where it is, its weight still on the containers
        self._last[:] = path[-1]
        if ch.thread is None:
            ch.start()
            weakref.finalize(self, ch.shutdown)
        ch.submit(self._fill)
        self._fill ^= 1

    def _park(self) -> None:
        """Take the resting liquid's weight off each container that could sleep: still
        (MuJoCo's sleep test: every dof's velocity times its length under the tolerance),
        touching only the world."""
        d = self.data
        con_trees = self._geom_tree[d.contact.geom[: d.ncon]] if d.ncon else None
        for i, b in enumerate(self._drv_main):
            if i in self._parked or self._no_park[i] or not self._xfrc[b].any():
                continue
            dofs = self._tree_dofs[i]
            if np.max(np.abs(d.qvel[dofs]) * self._dof_length[dofs]) >= self._sleep_tol:
                continue
            t = self._tree[i]
            if con_trees is not None:
                mine = (con_trees == t).any(axis=1)
                if (con_trees[mine] >= 0).all(axis=1).any():
                    continue  # touches another dynamic body (the hand, an object)
            self._stash[i] = self._xfrc[b]
            self._xfrc[b] = 0.0
            self._parked[i] = [int(t), int(b), 0, False]

    def _watch_parked(self) -> None:
        """Give a parked container its weight back when it wakes or did not fall asleep."""
        asleep = self._tree_asleep
        for i, p in list(self._parked.items()):
            if asleep[p[0]] >= 0:
                p[3] = True
                continue
            p[2] += 1
            timed_out = not p[3] and p[2] > PARK_STEPS
            if p[3] or timed_out:
                self._xfrc[p[1]] = self._stash[i]
                del self._parked[i]
                self._no_park[i] = timed_out

    def _collect(self) -> None:
        """A liquid block is done: place the spheres, push on the containers."""
        ch = self.ch
        self._geom_pos[self._sph_geom] = ch.Ld.xpos[self._sph_L]
        S = ch.out_sens[0][:, self._sens]  # (liquid steps, driven, 9): force, torque, point
        # the net wrench acts at the contacts' centroid p; averaged over the block, about
        # each container's centre of mass c: mean(t + (p - c) x f) = mean(t + p x f) - c x mean(f)
        W = S[..., :6]  # a copy (fancy indexing above)
        W[..., 3:] += _cross(S[..., 6:9], S[..., 0:3])
        w = W.sum(axis=0) * (1.0 / W.shape[0])
        w[:, 3:] -= _cross(self._xipos[self._drv_main], w[:, :3])
        self._xfrc[self._drv_main] = w  # a fresh wrench: nothing parked any more
        self._parked.clear()
        ch.state[:] = ch.out_state[0, -1]  # the next block starts where this one ended
        ch.warmstart[0] = ch.Ld.qacc_warmstart
        w = ch.Ld.warning.number
        if w.any():
            self.warnings += w
            self.n_warnings = int(self.warnings.sum())
            w[:] = 0

    def container_wrench(self, name: str) -> np.ndarray:
        """The liquid's wrench [N, N*m] on container ``name`` (about its centre of mass, in
        the world frame) as last collected: applied, or parked while the container sleeps."""
        i = self.lm.driven.index(name)
        b = self._drv_main[i]
        return (self._stash[i] if i in self._parked else self._xfrc[b]).copy()

    @property
    def n_parked(self) -> int:
        """Containers whose resting liquid's weight is parked (see ``PARK_STEPS``)."""
        return len(self._parked)

    def close(self) -> None:
        """Let the block in flight finish and stop the worker thread."""
        self.ch.shutdown()
