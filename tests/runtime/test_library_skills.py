"""The bundled .sct skills (through the front end) compile, have correct Jacobians
and run a generated trace without NaN or hard violations."""

from __future__ import annotations

import numpy as np
import pytest

from sctc import verify  # noqa: E402
from sctc.paths import skills_dir

SKILLS = sorted(p.name for p in skills_dir().glob("*.sct"))


def _load(name):
    r = verify.check_file(skills_dir() / name)
    assert r.skill is not None, f"{name} does not compile: {r.diagnostics}"
    return r.skill


@pytest.mark.parametrize("name", SKILLS)
def test_library_skill_runs(name):
    from sctc.bench.skill_steps import record_trace
    from sctc.codegen import compile_skill
    from sctc.geometry import spatial
    from sctc.objects.nominal import default_world
    from sctc.runtime import World, bind

    skill = _load(name)
    c = compile_skill(skill)
    w = default_world(skill)
    b = bind(c, World(w["objects"], w["grasps"], w["wheelchair"]), w["ee"])
    rng = np.random.default_rng(0)
    for ph in c.phases:
        if not ph.rows:
            continue
        for _ in range(3):
            H = w["ee"] @ spatial.euler_pose(rng.uniform(-0.05, 0.05, 3), rng.uniform(-0.3, 0.3, 3))
            f = ph.functions["rows"]
            g, J = (np.array(x) for x in f(H.ravel(order="F"), b.P))
            Jfd = np.zeros_like(J)
            for i in range(6):
                d = np.zeros(6)
                d[i] = 1e-6
                gp = np.array(f(spatial.retract(H, d).ravel(order="F"), b.P)[0]).ravel()
                gm = np.array(f(spatial.retract(H, -d).ravel(order="F"), b.P)[0]).ravel()
                Jfd[:, i] = (gp - gm) / 2e-6
            np.testing.assert_allclose(J, Jfd, rtol=1e-4, atol=1e-5, err_msg=f"{name}:{ph.name}")
    trace = record_trace(c, w, 1500)
    worst = 0.0
    for u in trace:
        r = b.step(u)
        assert np.isfinite(r.target_pose).all()
        if r.status != "hold":
            worst = max(worst, r.violation)
    assert worst <= 1e-6
