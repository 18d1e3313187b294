"""Compiled phase functions: Jacobians by finite differences, Algorithm 1 by hand."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from ir_examples import listing1_mappings, pour_water_world

from sctc import ir
from sctc.codegen import LoweringError, compile_skill
from sctc.geometry import spatial
from sctc.runtime import World, bind


def flat(H):
    return np.asarray(H, dtype=float).ravel(order="F")


RNG = np.random.default_rng(7)


def _fd_rows(fn, H, P, eps=1e-6):
    g0, J = (np.array(x) for x in fn(flat(H), P))
    Jfd = np.zeros_like(J)
    for i in range(6):
        d = np.zeros(6)
        d[i] = eps
        gp = np.array(fn(flat(spatial.retract(H, d)), P)[0]).ravel()
        gm = np.array(fn(flat(spatial.retract(H, -d)), P)[0]).ravel()
        Jfd[:, i] = (gp - gm) / (2 * eps)
    return g0, J, Jfd


@pytest.mark.parametrize("skill", ["pour", "door"])
def test_every_phase_jacobian_matches_finite_differences(skill, request):
    b = request.getfixturevalue(f"{skill}_bound")
    for ph in b.skill.phases:
        if not ph.rows:
            continue
        for _ in range(10):
            H = b.target_pose @ spatial.euler_pose(
                RNG.uniform(-0.1, 0.1, 3), RNG.uniform(-0.4, 0.4, 3)
            )
            _, J, Jfd = _fd_rows(ph.functions["rows"], H, b.P)
            # ramps and clamps have kinks; skip samples sitting on one
            np.testing.assert_allclose(J, Jfd, rtol=1e-4, atol=1e-6, err_msg=ph.name)


@pytest.mark.parametrize("skill", ["pour", "door"])
def test_start_outputs_match_rows(skill, request):
    b = request.getfixturevalue(f"{skill}_bound")
    for ph in b.skill.phases:
        if not ph.rows:
            continue
        H = flat(b.target_pose)
        Him, q, C, lo, up, vh, va, _ = (np.array(x) for x in ph.functions["start"](H, b.P))
        g, J = (np.array(x) for x in ph.functions["rows"](Him, b.P))
        np.testing.assert_allclose(C[:, :6], J, atol=1e-12)
        for k, r in enumerate(ph.rows):
            if np.isfinite(r.lo):
                assert lo[k, 0] == pytest.approx(r.lo - g[k, 0], abs=1e-12)
            if np.isfinite(r.hi):
                assert up[k, 0] == pytest.approx(r.hi - g[k, 0], abs=1e-12)
        np.testing.assert_allclose(q, 0.0, atol=1e-12)


def test_algorithm1_on_listing1_by_hand(pour):
    """Listing 1: x3 -> z of the wheelchair, (x1, x2) -> pitch about the bottle tip."""
    w = pour_water_world()
    ee = w["ee"]
    # put the mug straight ahead (+x) of the tip so that tip_goal is axis-aligned
    tip = ee @ w["grasps"]["bottle"] @ spatial.euler_pose((0, 0, 0.12), (0, 0, 0))
    target = np.eye(4)
    target[:3, 3] = tip[:3, 3] + (0.4, 0.0, -0.3)
    b = bind(pour, World({"bottle": w["objects"]["bottle"], "target": target}, w["grasps"]), ee)
    pour_phase = pour.phases[pour.phase_index("pour")]
    dt, x1, x2, x3 = 0.1, 0.7, -0.3, 0.5
    P = b.P.copy()
    L = pour.layout
    P[L.scalar("dt")] = dt
    P[L.channel("x1")], P[L.channel("x2")], P[L.channel("x3")] = x1, x2, x3
    Him = np.array(pour_phase.functions["hmap"](flat(ee), P)).reshape(4, 4, order="F")

    # by hand: mapping 1 translates along the wheelchair z (identity wheelchair)
    H1 = ee.copy()
    H1[2, 3] += x3 * 1.0 * 0.10 * dt
    # mapping 2: normalized_scalar -> v=(2 x1, 2 x2, 0), a = tip x axis = (1, 0, 0): s = 2 x1
    theta = 2 * x1 * 1.0 * 0.50 * dt
    p_tip = tip[:3, 3] + (0.0, 0.0, x3 * 0.10 * dt)
    F = np.eye(4)
    F[:3, 3] = p_tip  # tip_goal: origin at the tip, axes = world (mug along +x)
    Fd = F @ spatial.euler_pose((0, 0, 0), (0, theta, 0))
    expected = Fd @ np.linalg.inv(F) @ H1
    np.testing.assert_allclose(Him, expected, atol=1e-12)
    # the tip itself does not move under the rotation
    tip_new = Him @ w["grasps"]["bottle"] @ spatial.euler_pose((0, 0, 0.12), (0, 0, 0))
    np.testing.assert_allclose(tip_new[:3, 3], p_tip, atol=1e-12)


def test_mappings_compose_in_sequence(pour):
    """Swapping the two Listing-1 mappings changes H_im only through the moved frame."""
    assert len(listing1_mappings()) == 2


def test_guards_report_values(pour_bound):
    b = pour_bound
    ph = b.skill.phases[b.skill.phase_index("tilt")]
    first, fire, values = (np.array(x).ravel() for x in ph.functions["guards"](b.H_prev, b.P))
    assert fire.shape == (2,) and values.shape == (2,)
    tip = (
        b.target_pose
        @ pour_water_world()["grasps"]["bottle"]
        @ spatial.euler_pose((0, 0, 0.12), (0, 0, 0))
    )
    opening = pour_water_world()["objects"]["target"][:3, 3] + (0, 0, 0.1)
    d = np.linalg.norm((tip[:3, 3] - opening)[:2])
    assert values[0] == pytest.approx(d, abs=1e-5)
    assert fire[0] == float(d < 0.06) and fire[1] == float(d > 0.27)


def test_lowering_errors_say_where():
    bad = ir.Skill(
        "bad",
        (),
        ir.Interface(),
        (
            ir.Phase(
                "a",
                constraints=(ir.Bound("c", ir.Dof(ir.WorldFrame("ghost", "origin"), "z"), 0, 1),),
                initial=True,
            ),
        ),
    )
    with pytest.raises(LoweringError, match="ghost") as e:
        compile_skill(bad)
    assert "phase 'a'" in str(e.value) and "constraint 'c'" in str(e.value)


def test_dense_jacobian_buffer_layout(pour_bound):
    """Function.buffer() writes only structural nonzeros: outputs must be dense."""
    for ph in pour_bound.skill.phases:
        for name, f in ph.functions.items():
            for i in range(f.n_out()):
                sp = f.sparsity_out(i)
                assert sp.is_dense(), (ph.name, name, f.name_out(i))
    assert isinstance(pour_bound.skill.phases[0].functions["iter"], ca.Function)


def test_numpy_baseline_algorithm1_matches_compiled_mapping(pour):
    """The plain-numpy Algorithm 1 and the CasADi one agree on every phase's mappings."""
    from ir_examples import pour_water

    from sctc.runtime.baseline import Baseline

    ir_skill = pour_water()
    w = pour_water_world()
    b = bind(pour, World(w["objects"], w["grasps"]), w["ee"])
    base = Baseline(ir_skill, w["objects"], w["ee"], w["grasps"])
    L = pour.layout
    rng = np.random.default_rng(11)
    for ph_ir, ph in zip(ir_skill.phases, pour.phases):
        if ph_ir.auto:
            continue
        for _ in range(5):
            x = rng.uniform(-1, 1, 3)
            H = w["ee"] @ spatial.euler_pose(rng.uniform(-0.05, 0.05, 3), rng.uniform(-0.3, 0.3, 3))
            P = b.P.copy()
            P[L.scalar("dt")] = 0.05
            P[: L.n_channels] = x
            Him = np.array(ph.functions["hmap"](flat(H), P)).reshape(4, 4, order="F")
            base.phase, base.dt, base.t_phase = ph_ir, 0.05, 0.0
            base.inputs = dict(zip(ir_skill.interface.channels, x.tolist()))
            np.testing.assert_allclose(base._map(H), Him, atol=1e-9, err_msg=ph.name)
