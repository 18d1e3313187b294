"""The parametric object builders (sctc.objects.models) in EDAN's scene, with real physics."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from sctc.objects.models import builder, builders

ROOT = Path(__file__).resolve().parents[2]
EDAN_SCENE = ROOT / "models" / "edan" / "scene.xml"
FAR = np.array([1.6, 1.2, 0.0])  # out of EDAN's reach [m]

# per builder, a few changed parameters that must still build
CHANGED = {
    "cup": {"height": 0.12, "radius": 0.045, "inner_radius": 0.04, "handle": 0, "mass": 0.25},
    "bottle": {"height": 0.3, "radius": 0.035, "inner_radius": 0.03, "mass": 1.0},
    "bowl": {"height": 0.05, "inner_radius": 0.04, "slope": 0.3, "mass": 0.2},
    "plate": {"radius": 0.1, "rim": 0.01, "mass": 0.3},
    "table": {"length": 0.8, "width": 0.8, "height": 0.75},
    "counter": {"height": 0.85, "depth": 0.5},
    "shelf": {"boards": 3, "first": 0.3, "spacing": 0.5, "height": 1.5},
    "cabinet": {"travel": 0.3, "width": 0.6, "handle_height": 0.7},
    "door": {"width": 0.9, "stiffness": 8.0, "handle_y": 0.8},
    "doorway": {"width": 0.9, "height": 2.1},
    "cupboard": {"hinge_side": 1, "width": 0.5, "mount_height": 1.4},
    "box": {"size_x": 0.2, "size_y": 0.15, "size_z": 0.1, "mass": 0.5},
    "sponge": {"size_z": 0.04, "mass": 0.03},
    "spoon": {"handle_length": 0.1, "mass": 0.03},
    "switch": {  # models/objects/library.yaml's door-opener button
        "button_size": 0.08,
        "plate_size": 0.12,
        "button_depth": 0.03,
        "protrusion": 0.025,
        "travel": 0.008,
        "stiffness": 400.0,
    },
}


def yaw_quat(yaw: float) -> list[float]:
    return [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]


def build(
    name: str,
    params: dict | None = None,
    pos=FAR,  # noqa: ANN001
    quat=(1.0, 0.0, 0.0, 0.0),  # noqa: ANN001
    instance: str = "obj",
    spec: mujoco.MjSpec | None = None,
) -> tuple[mujoco.MjSpec, dict]:
    """Build ``name`` into EDAN's scene (or ``spec``) as the caller does."""
    spec = spec or mujoco.MjSpec.from_file(str(EDAN_SCENE))
    root = spec.worldbody.add_body(name=instance, pos=list(pos), quat=list(quat))
    b = builder(name)
    parts = b.build(spec, root, instance, b.values(params or {}))
    return spec, parts


def run(model: mujoco.MjModel, data: mujoco.MjData, seconds: float) -> None:
    for _ in range(round(seconds / model.opt.timestep)):
        mujoco.mj_step(model, data)


def pose(model: mujoco.MjModel, data: mujoco.MjData, body: str) -> tuple[np.ndarray, np.ndarray]:
    b = model.body(body).id
    return data.xpos[b].copy(), data.xmat[b].reshape(3, 3).copy()


def angle_between(R0: np.ndarray, R1: np.ndarray) -> float:
    c = (np.trace(R0.T @ R1) - 1) / 2
    return math.degrees(math.acos(np.clip(c, -1.0, 1.0)))


def qpos_of(model: mujoco.MjModel, data: mujoco.MjData, joint: str) -> float:
    return float(data.qpos[model.joint(joint).qposadr[0]])


def test_registry_has_every_builder():
    assert set(builders()) == set(CHANGED)
    for b in builders().values():
        assert b.parts[0] == "body" and b.frames_on in b.parts
        assert len({p.name for p in b.params}) == len(b.params)


@pytest.mark.parametrize("changed", [False, True], ids=["defaults", "changed"])
@pytest.mark.parametrize("name", sorted(CHANGED))
def test_builds_into_edan_scene(name: str, changed: bool):
    b = builder(name)
    spec, parts = build(name, CHANGED[name] if changed else None, instance="blue_thing")
    model = spec.compile()
    assert set(parts) == set(b.parts)
    assert parts["body"].name == "blue_thing"
    for part in b.parts[1:]:
        assert parts[part].name == f"blue_thing_{part}"
        body = model.body(f"blue_thing_{part}")
        assert model.body_parentid[body.id] == model.body("blue_thing").id
        assert np.allclose(model.body_pos[body.id], 0) and np.allclose(
            model.body_quat[body.id], [1, 0, 0, 0]
        )
        assert model.body_mass[body.id] > 0  # a moving part has a mass
    for j in b.joints:
        model.joint(f"blue_thing_{j}")  # raises KeyError if absent
    root = model.body("blue_thing").id
    free = [
        j
        for j in range(model.njnt)
        if model.jnt_bodyid[j] == root and model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE
    ]
    assert len(free) == (1 if b.free else 0)
    if b.free:
        assert model.joint(free[0]).name == "blue_thing"
    assert model.nsite == mujoco.MjSpec.from_file(str(EDAN_SCENE)).compile().nsite  # no sites
    # every body of the object is named after the instance
    for i in range(model.nbody):
        n = model.body(i).name
        if model.body_rootid[i] == root:
            assert n == "blue_thing" or n.startswith("blue_thing_")


FREE = sorted(n for n, b in builders().items() if b.free)


@pytest.mark.parametrize("name", FREE)
def test_free_object_rests_on_the_floor_with_its_mass(name: str):
    spec, _ = build(name, quat=yaw_quat(0.7))
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    p0, R0 = pose(model, data, "obj")
    run(model, data, 1.0)
    p1, R1 = pose(model, data, "obj")
    assert np.linalg.norm(p1 - p0) < 0.003, (name, p1 - p0)
    assert angle_between(R0, R1) < 2.0
    mass = builder(name).values({})["mass"]
    assert model.body_subtreemass[model.body("obj").id] == pytest.approx(mass, rel=0.05)


def test_cup_and_box_rest_on_a_table_built_alongside():
    spec, _ = build("table", pos=[1.6, -1.0, 0.0], instance="table")
    build("cup", {"liquid": 10}, pos=[1.7, -1.1, 0.72], instance="blue_cup", spec=spec)
    build("box", pos=[1.45, -0.9, 0.72], quat=yaw_quat(0.3), instance="parcel", spec=spec)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    start = {n: pose(model, data, n) for n in ("blue_cup", "parcel")}
    run(model, data, 1.0)
    for n, (p0, R0) in start.items():
        p1, R1 = pose(model, data, n)
        assert np.linalg.norm(p1 - p0) < 0.003, (n, p1 - p0)
        assert angle_between(R0, R1) < 2.0


def liquid_inside(
    model: mujoco.MjModel, data: mujoco.MjData, name: str, r_in: float, height: float
):
    """Per sphere: within ``r_in`` of the container's axis and below its rim."""
    p, R = pose(model, data, "obj")
    out = []
    for i in range(model.nbody):
        if model.body(i).name.startswith(f"{name}_liquid"):
            local = R.T @ (data.xpos[i] - p)
            out.append(math.hypot(local[0], local[1]) < r_in and 0.0 < local[2] < height)
    return np.array(out)


CONTAINERS = {  # name: changed params, tilt simulation time [s]
    "cup": ({}, 1.0),
    "bottle": ({"height": 0.18}, 1.0),
    "bowl": ({}, 1.0),
}


@pytest.mark.parametrize("name", sorted(CONTAINERS))
def test_container_holds_its_liquid_and_spills_it_tipped(name: str):
    params, t_tilt = CONTAINERS[name]
    p = builder(name).values({**params, "liquid": 20})
    spec, _ = build(name, {**params, "liquid": 20})
    model = spec.compile()
    names = [model.body(i).name for i in range(model.nbody) if "_liquid" in model.body(i).name]
    assert names == [f"obj_liquid{k:02d}" for k in range(20)]
    for n in names:  # top-level, free, one sphere of water
        b = model.body(n).id
        assert model.body_parentid[b] == 0 and model.body_jntnum[b] == 1
        assert model.jnt_type[model.body_jntadr[b]] == mujoco.mjtJoint.mjJNT_FREE
        assert model.body_mass[b] == pytest.approx(1000 * 4 / 3 * math.pi * 0.0055**3)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    assert liquid_inside(model, data, "obj", p["inner_radius"], p["height"]).all()
    run(model, data, 1.0)
    assert liquid_inside(model, data, "obj", p["inner_radius"], p["height"]).all()

    # held tipped by 100 deg about x (the rim 10 deg below the base), the liquid with it
    spec, _ = build(
        name,
        {**params, "liquid": 20},
        pos=FAR + [0, 0, 0.3],
        quat=[math.cos(math.radians(50)), math.sin(math.radians(50)), 0, 0],
    )
    model = spec.compile()
    data = mujoco.MjData(model)
    adr = model.joint("obj").qposadr[0]
    held = data.qpos[adr : adr + 7].copy()
    for _ in range(round(t_tilt / model.opt.timestep)):
        data.qpos[adr : adr + 7] = held
        data.qvel[model.joint("obj").dofadr[0] : model.joint("obj").dofadr[0] + 6] = 0
        mujoco.mj_step(model, data)
    inside = liquid_inside(model, data, "obj", p["inner_radius"], p["height"])
    assert inside.sum() == 0, inside.sum()


def test_liquid_is_split_off_by_the_cosimulation():
    from sctc.sim.liquid import compile_liquid, split_liquid

    spec, _ = build("cup", {"liquid": 12})
    spec.body("obj").add_site(name="obj.origin")
    liq = split_liquid(spec)
    assert liq is not None
    spec.compile()
    lm = compile_liquid(liq)
    assert lm.spheres == tuple(f"obj_liquid{k:02d}" for k in range(12))
    assert lm.driven == ("obj",)
    # in the liquid's own model (the cup a mocap body), the liquid stays in the cup
    data = mujoco.MjData(lm.model)
    run(lm.model, data, 0.5)
    p, R = pose(lm.model, data, "obj")
    for n in lm.spheres:
        local = R.T @ (data.xpos[lm.model.body(n).id] - p)
        assert math.hypot(local[0], local[1]) < 0.035 and 0 < local[2] < 0.1


def test_cup_height_moves_its_rim():
    def rim(height: float) -> float:
        spec, _ = build("cup", {"height": height})
        model = spec.compile()
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        root = model.body("obj").id
        top = [
            data.geom_xpos[g][2] + model.geom_aabb[g][5]  # upright staves: aabb half-z = size z
            for g in range(model.ngeom)
            if model.geom_bodyid[g] == root and model.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX
        ]
        return max(top) - FAR[2]

    assert rim(0.10) == pytest.approx(0.10, abs=1e-6)
    assert rim(0.14) == pytest.approx(0.14, abs=1e-6)


def test_shelf_boards_and_counter_hold_things():
    spec, _ = build("shelf", CHANGED["shelf"], pos=[1.6, -1.0, 0.0], instance="shelf")
    build("counter", pos=[1.6, 1.0, 0.0], instance="counter", spec=spec)
    build("box", pos=[1.75, -1.0, 0.8], instance="on_shelf", spec=spec)
    build("sponge", pos=[1.9, 1.0, 0.9], instance="on_counter", spec=spec)
    model = spec.compile()
    shelf = model.body("shelf").id
    tops = sorted(
        round(model.geom_pos[g][2] + model.geom_size[g][2], 6)
        for g in range(model.ngeom)
        if model.geom_bodyid[g] == shelf and model.geom_size[g][2] < 0.05
    )
    assert tops == pytest.approx([0.3, 0.8, 1.3])
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    start = {n: pose(model, data, n)[0] for n in ("on_shelf", "on_counter")}
    run(model, data, 1.0)
    for n, p0 in start.items():
        assert np.linalg.norm(pose(model, data, n)[0] - p0) < 0.003, n


def test_bowl_slope_widens_its_rim():
    def rim_radius(slope: float) -> float:
        spec, _ = build("bowl", {"slope": slope})
        model = spec.compile()
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        root = model.body("obj").id
        return max(
            np.linalg.norm(data.geom_xpos[g][:2] - FAR[:2])
            for g in range(model.ngeom)
            if model.geom_bodyid[g] == root
        )

    assert rim_radius(0.6) > rim_radius(0.2) + 0.01


def hinge_run(
    name: str, part: str, params: dict, push: float, seconds: float, q0: float = 0.0
) -> float:
    """The hinge's angle [rad] after ``seconds`` with ``push`` [N] along the part's +x."""
    spec, _ = build(name, params, quat=yaw_quat(0.4))
    model = spec.compile()
    data = mujoco.MjData(model)
    data.qpos[model.joint("obj_hinge").qposadr[0]] = q0
    b = model.body(f"obj_{part}").id
    for _ in range(round(seconds / model.opt.timestep)):
        data.xfrc_applied[b, :3] = push * data.xmat[b].reshape(3, 3)[:, 0]
        mujoco.mj_step(model, data)
    return qpos_of(model, data, "obj_hinge")


@pytest.mark.parametrize(
    ("name", "part", "params", "push"),
    [
        ("door", "leaf", {}, 25.0),
        ("cupboard", "door", {}, 2.0),
        ("cupboard", "door", {"hinge_side": 1}, 2.0),
    ],
    ids=["door", "cupboard-left", "cupboard-right"],
)
def test_hinge_opens_under_a_push_and_closes_on_its_spring(
    name: str, part: str, params: dict, push: float
):
    assert abs(hinge_run(name, part, params, 0.0, 0.5)) < 1e-3  # the closer holds it shut
    assert hinge_run(name, part, params, push, 2.0) > math.radians(30)
    q = hinge_run(name, part, params, 0.0, 1.0, q0=1.0)
    assert q < 1.0 - 0.3  # it swings back towards closed
    assert q >= -1e-3


def test_cupboard_door_opens_towards_the_front():
    for side in (-1, 1):
        spec, _ = build("cupboard", {"hinge_side": side})
        model = spec.compile()
        data = mujoco.MjData(model)
        data.qpos[model.joint("obj_hinge").qposadr[0]] = 1.0
        mujoco.mj_forward(model, data)
        handle = model.geom("obj_handle").id
        closed_x = FAR[0] + builder("cupboard").values({})["handle_offset"]
        assert data.geom_xpos[handle][0] > closed_x + 0.1  # the free edge swung out along +x


def test_door_opens_away_along_x():
    spec, _ = build("door")
    model = spec.compile()
    data = mujoco.MjData(model)
    data.qpos[model.joint("obj_hinge").qposadr[0]] = 0.5
    mujoco.mj_forward(model, data)
    leaf = model.geom("obj_leaf").id
    assert data.geom_xpos[leaf][0] > FAR[0] + 0.15


def test_cabinet_drawer_slides_out_within_its_range():
    spec, _ = build("cabinet", quat=yaw_quat(2.0))
    model = spec.compile()
    data = mujoco.MjData(model)
    b = model.body("obj_drawer").id
    travel = builder("cabinet").values({})["travel"]
    run(model, data, 0.5)
    assert abs(qpos_of(model, data, "obj_slide")) < 1e-4  # friction holds it shut
    top = 0.0
    for _ in range(1500):
        data.xfrc_applied[b, :3] = 15.0 * data.xmat[model.body("obj").id].reshape(3, 3)[:, 0]
        mujoco.mj_step(model, data)
        top = max(top, qpos_of(model, data, "obj_slide"))
    q = qpos_of(model, data, "obj_slide")
    assert q > 0.2
    assert top < travel + 0.01  # the end stop is soft (drawer.xml's)
    data.xfrc_applied[:] = 0
    run(model, data, 0.5)
    assert qpos_of(model, data, "obj_slide") == pytest.approx(q, abs=0.02)  # no spring: it stays


@pytest.mark.parametrize("changed", [False, True], ids=["defaults", "door-opener"])
def test_switch_button_presses_in_and_springs_back(changed: bool):
    params = CHANGED["switch"] if changed else {}
    spec, _ = build("switch", params, pos=FAR + [0, 0, 1.1], quat=yaw_quat(-0.5))
    model = spec.compile()
    data = mujoco.MjData(model)
    b = model.body("obj_button").id
    travel = builder("switch").values(params)["travel"]
    run(model, data, 0.2)
    assert abs(qpos_of(model, data, "obj_press")) < 1e-4
    inward = -data.xmat[model.body("obj").id].reshape(3, 3)[:, 0]
    data.xfrc_applied[b, :3] = 10.0 * inward
    run(model, data, 0.2)
    assert 0.9 * travel < qpos_of(model, data, "obj_press") < travel + 0.001
    face = data.xpos[b] - data.xpos[model.body("obj").id]
    assert face @ inward == pytest.approx(qpos_of(model, data, "obj_press"), abs=1e-6)
    data.xfrc_applied[:] = 0
    run(model, data, 0.2)
    assert abs(qpos_of(model, data, "obj_press")) < 2e-4


def object_geoms(model: mujoco.MjModel, data: mujoco.MjData, root: str) -> list[tuple]:
    """(type, size, position in the root's frame) of every geom under ``root``."""
    r = model.body(root).id
    p, R = data.xpos[r], data.xmat[r].reshape(3, 3)
    return [
        (int(model.geom_type[g]), model.geom_size[g].copy(), R.T @ (data.geom_xpos[g] - p))
        for g in range(model.ngeom)
        if model.body_rootid[model.geom_bodyid[g]] == r
    ]


def same_geoms(ours: list[tuple], theirs: list[tuple], tol: float) -> None:
    for t, size, pos in theirs:
        best = min(
            (np.abs(size - s).max() + np.abs(pos - q).max() for u, s, q in ours if u == t),
            default=math.inf,
        )
        assert best < tol, (t, size, pos)


def test_cabinet_defaults_are_drawer_xml():
    ref = mujoco.MjModel.from_xml_path(str(ROOT / "models" / "scenes" / "drawer.xml"))
    rd = mujoco.MjData(ref)
    mujoco.mj_forward(ref, rd)
    spec, _ = build("cabinet")
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    same_geoms(object_geoms(model, data, "obj"), object_geoms(ref, rd, "drawer"), 0.008)
    a, b = ref.joint("drawer_slide"), model.joint("obj_slide")
    for f in ("range", "damping", "frictionloss", "armature"):
        assert np.allclose(getattr(a, f), getattr(b, f)), f
    assert model.body("obj_drawer").mass == pytest.approx(ref.body("drawer_box").mass)
    # the class frames: the handle bar's axis and the drawer's front
    assert object_geoms(model, data, "obj")[-1][2] == pytest.approx([0.05, 0, 0.68])


def test_door_and_doorway_defaults_are_door_xml():
    ref = mujoco.MjModel.from_xml_path(str(ROOT / "models" / "scenes" / "door.xml"))
    rd = mujoco.MjData(ref)
    mujoco.mj_forward(ref, rd)
    spec, _ = build("door", pos=[0.97, -0.38, 0])
    build("doorway", pos=[0.97, -0.38, 0], instance="way", spec=spec)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    same_geoms(object_geoms(model, data, "obj"), object_geoms(ref, rd, "door"), 1e-6)
    same_geoms(object_geoms(model, data, "way"), object_geoms(ref, rd, "doorway"), 1e-6)
    a, b = ref.joint("door_hinge"), model.joint("obj_hinge")
    for f in ("axis", "range", "stiffness", "damping", "frictionloss"):
        assert np.allclose(getattr(a, f), getattr(b, f)), f
    assert np.allclose(ref.qpos_spring, model.qpos_spring[: ref.nq])  # the closer's rest angle
    assert model.qpos_spring[model.joint("obj_hinge").qposadr[0]] == pytest.approx(-0.3)
    for f in ("mass", "inertia", "ipos"):
        assert np.allclose(getattr(ref.body("door"), f), getattr(model.body("obj_leaf"), f)), f
