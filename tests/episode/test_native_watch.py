"""The episode's watch compiled (sctc/native/watch.cpp) finds what the numpy tests find:
the same keep-out pairs, the same joints at and near their stops, the same distance to the
head, on postures from all over the arm's range."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from sctc.native.watch import NativeWatch
from sctc.objects.world import load_world
from sctc.sim import load_scene
from sctc.sim.build import scene_source
from sctc.sim.limits import MARGIN, JointLimitWatch
from sctc.sim.user import VOLUMES, KeepOut


@pytest.fixture(scope="module")
def scene():
    from sctc.episode.perception import pose_matrix

    w, _ = load_world("door")
    placements = {i.name: pose_matrix(i.pose) for i in w.instances}
    placements["wheelchair"] = pose_matrix(w.wheelchair)
    return load_scene(scene_source(w), placements, cosim_liquid=False)


def _postures(m: mujoco.MjModel, n: int, seed: int = 3):
    """Arm postures drawn over each joint's range, a third of them pinned at or near a stop."""
    rng = np.random.default_rng(seed)
    watch = JointLimitWatch(m)
    adr, lo, hi = watch._adr, watch._lo, watch._hi
    for k in range(n):
        q = np.zeros(m.nq)
        q[adr] = rng.uniform(lo, hi)
        if k % 3 == 0:
            i = rng.integers(len(adr))
            off = rng.choice([-1, 1]) * rng.uniform(0, 3) * MARGIN
            q[adr[i]] = (lo[i] if k % 2 else hi[i]) + off
        yield q


def test_the_compiled_watch_finds_what_numpy_finds(scene):
    m, d = scene.model, mujoco.MjData(scene.model)
    ko, limits = KeepOut(m), JointLimitWatch(m)
    nw = NativeWatch(d, ko, limits, scene.index.tcp_site)
    tcp, hits, near_stop = scene.index.tcp_site, 0, 0
    for q in _postures(m, 300):
        d.qpos[:] = q
        mujoco.mj_forward(m, d)
        seen = nw.run()
        assert seen.pairs == ko.near(d)
        assert seen.codes == limits.codes(d.qpos)
        assert seen.head_distance == pytest.approx(ko.head_distance(d, d.site_xpos[tcp]), abs=1e-12)
        hits += bool(seen.pairs)
        near_stop += any(seen.codes)
    assert hits > 10 and near_stop > 50  # the postures test both the volumes and the stops
    assert len(VOLUMES) == 2 and ko.volumes[0] == m.geom("user_head").id


def test_the_limit_watch_reports_the_same_events_from_its_codes(scene):
    m = scene.model
    a, b = JointLimitWatch(m), JointLimitWatch(m)
    events = 0
    for q in _postures(m, 400, seed=5):
        ra, la = a.update(q)
        rb, lb = b.update(q, b.codes(q))
        assert (ra, la) == (rb, lb)
        assert a.current == b.current
        events += len(ra) + len(la)
    assert events > 50


def test_the_compiled_liquid_count_is_numpys_along_a_pour():
    """The pour's gauge counts the spheres in C on the episode's data; numpy counts the same
    on a copy of it, while the liquid leaves the thermos for the mug."""
    from sctc.episode.episode import Episode
    from sctc.users import make_user

    ep = Episode("pour_water", make_user("spacemouse", 1), seed=1, max_time_s=14.0)
    gauge = ep.crit.liquid.gauge
    assert gauge._count is not None
    m, copy, seen = ep.sim.model, mujoco.MjData(ep.sim.model), []
    while ep.advance():
        if ep.k % 200 == 0:
            mujoco.mj_copyData(copy, m, ep.sim.data)
            fast, slow = gauge.measure(ep.sim.data), gauge.measure(copy)
            assert fast == slow
            seen.append(fast["in_target"])
    assert max(seen) > 0.2 and min(seen) == 0.0  # both before and while it pours


def test_without_a_seated_user_the_watch_tests_the_joints_only(scene):
    m, d = scene.model, mujoco.MjData(scene.model)
    limits = JointLimitWatch(m)
    nw = NativeWatch(d, None, limits, scene.index.tcp_site)
    for q in _postures(m, 30):
        d.qpos[:] = q
        mujoco.mj_forward(m, d)
        seen = nw.run()
        assert seen.pairs == [] and seen.head_distance is None
        assert seen.codes == limits.codes(d.qpos)
