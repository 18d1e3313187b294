"""User object classes on the search path, typed properties that skills read, and world
files whose every problem is a located diagnostic."""

from __future__ import annotations

import math
import re
import textwrap
from pathlib import Path

import pytest

from sctc.objects.db import load_db_checked, parse_quantity
from sctc.objects.world import load_world, scene_objects
from sctc.paths import skills_dir
from sctc.verify import check_file

CUP_CLASSES = """\
tea_cup:
  is: container
  doc: A drinking cup with a handle.
  properties:
    rim_height: 9.5 cm
    max_tilt: 35 deg
    handles: 1
  frames:
    opening: {xyz: [0, 0, 0.095]}
    grasp: {xyz: [-0.05, 0, 0.05], rpy: [-1.5707963, 0, -1.5707963]}
"""

SKILL = """\
skill lift_cup(cup: tea_cup in hand)
  interface: x1, x2, x3, trigger
  phase carry initial
    map x1 -> world.origin.x
    map x2 -> world.origin.y
    map x3 -> world.origin.z
    constrain cup.opening.z <= {expr}
    constrain ee.pitch in [-cup.max_tilt, cup.max_tilt]
    -> done success when trigger
"""


def _write(d: Path, rel: str, text: str) -> Path:
    p = d / rel
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(textwrap.dedent(text))
    return p


@pytest.fixture
def user_root(tmp_path, monkeypatch):
    """A user's folder on SCTC_PATH with its own class file."""
    _write(tmp_path, "objects/cups.yaml", CUP_CLASSES)
    monkeypatch.setenv("SCTC_PATH", str(tmp_path))
    return tmp_path


def test_quantities_are_read_in_si_units():
    assert parse_quantity("65 cm")[0] == pytest.approx(0.65)
    assert parse_quantity("80 deg")[0] == pytest.approx(math.radians(80))
    assert parse_quantity(3)[0] == 3.0
    for bad in ("65 parsecs", "tall", True, None):
        with pytest.raises(ValueError):
            parse_quantity(bad)


def test_a_user_class_on_the_search_path_is_a_class_skills_can_use(user_root):
    db, diags = load_db_checked()
    assert not diags and db.is_a("tea_cup", "container")
    props = db.properties("tea_cup")
    assert props["rim_height"].value == pytest.approx(0.095)
    assert props["max_tilt"].value == pytest.approx(math.radians(35))
    skill = _write(user_root, "lift_cup.sct", SKILL.format(expr="1 m + cup.rim_height"))
    r = check_file(skill)
    assert r.skill is not None, r.diagnostics
    (bound, tilt) = r.skill.phase("carry").constraints
    assert bound.hi == pytest.approx(1.095)  # the property, in SI units
    assert (tilt.lo, tilt.hi) == pytest.approx((-math.radians(35), math.radians(35)))


def test_property_mistakes_are_diagnostics_at_their_place(user_root):
    typo = _write(user_root, "typo.sct", SKILL.format(expr="cup.rim_heigth"))
    (d,) = [d for d in check_file(typo).diagnostics if d.is_error]
    assert d.code == "unknown-frame" and (d.span.line, d.span.column) == (7, 32)
    assert "rim_height" in d.hint
    wrong_unit = _write(user_root, "unit.sct", SKILL.format(expr="cup.handles"))
    (d,) = [d for d in check_file(wrong_unit).diagnostics if d.is_error]
    assert d.code == "unit-mismatch" and d.span.line == 7
    as_frame = _write(user_root, "frame.sct", SKILL.format(expr="cup.max_tilt.z"))
    (d,) = [d for d in check_file(as_frame).diagnostics if d.is_error]
    assert d.code == "property-not-frame" and "35 deg" in d.message


def test_a_broken_class_file_is_located_and_never_a_traceback(tmp_path, monkeypatch):
    _write(
        tmp_path,
        "objects/bad.yaml",
        """\
        mug:
          is: container
        kettle:
          is: kettel
          colour: red
          properties:
            capacity: 1.7 litres
            x: 3 cm
        """,
    )
    monkeypatch.setenv("SCTC_PATH", str(tmp_path))
    db, diags = load_db_checked()
    got = {(d.code, d.span.line, d.span.column) for d in diags}
    assert ("duplicate-class", 1, 1) in got  # mug is a bundled class
    assert ("unknown-class", 3, 1) in got  # kettel
    assert ("class-format", 5, 3) in got  # colour
    assert ("property-value", 7, 15) in got  # litres
    assert ("class-format", 8, 5) in got  # x is a DoF
    dup = next(d for d in diags if d.code == "duplicate-class")
    assert "classes.yaml" in dup.hint and "is: mug" in dup.hint
    assert db.has("thermos")  # the rest still loads
    skill = skills_dir() / "pour_water.sct"
    r = check_file(skill)  # the skill check reports the class file's errors
    assert any(d.code == "duplicate-class" for d in r.diagnostics)


def test_the_door_skill_reads_its_radius_from_the_door(tmp_path, monkeypatch):
    r = check_file(skills_dir() / "open_door.sct")
    (cyl,) = [c for c in r.skill.phase("push").constraints if getattr(c, "kind", "") == "cylinder"]
    assert cyl.param("radius") == pytest.approx(0.65)
    _write(
        tmp_path,
        "objects/wide.yaml",
        "wide_door: {is: door, properties: {grasp_radius: 72 cm}}\n",
    )
    monkeypatch.setenv("SCTC_PATH", str(tmp_path))
    r = check_file(
        skills_dir() / "open_door.sct", instance_classes={"door": "wide_door"}, run_lint=False
    )
    (cyl,) = [c for c in r.skill.phase("push").constraints if getattr(c, "kind", "") == "cylinder"]
    assert cyl.param("radius") == pytest.approx(0.72)


def test_scenes_declare_the_objects_a_world_places():
    assert scene_objects("kitchen") == {"thermos": "thermos", "mug": "mug"}
    assert scene_objects("door") == {"door": "door", "doorway": "doorway"}
    for name in ("kitchen", "drawer", "door"):
        world, diags = load_world(name)
        assert world is not None and diags == [], (name, diags)


def test_world_mistakes_are_located_and_furniture_stays_put(tmp_path):
    w = _write(
        tmp_path,
        "w.yaml",
        """\
        scene: kitchen
        wheelchair: {xyz: [0, 0, 0], rpy: [0, 0]}
        objects:
          thermos: {class: thermos, xyz: [0.8, -0.3, 0.72]}
          table: {class: object, xyz: [0.95, -0.3, 0.72]}
          mug: {class: mugg, xyz: [0.85, -0.05, 0.72]}
          tea: {class: object}
        chiar: {}
        """,
    )
    world, diags = load_world(str(w))
    got = {(d.code, d.span.line, d.span.column) for d in diags}
    assert ("world-pose", 2, 35) in got
    assert ("name-taken", 5, 3) in got  # the table is the kitchen's furniture
    assert ("unknown-class", 6, 16) in got
    assert ("no-model", 7, 16) in got  # not the kitchen's, and `object` cannot be built
    assert ("world-format", 8, 1) in got  # chiar
    table = next(d for d in diags if "table" in d.message)
    assert "mug, thermos" in table.hint
    assert [i.name for i in world.instances] == ["thermos"]  # nothing else was placed
    wrong = _write(tmp_path, "x.yaml", "scene: kitchn\n")
    _, diags = load_world(str(wrong))
    assert [(d.code, d.hint) for d in diags] == [("unknown-scene", "did you mean `kitchen`?")]
    cls = _write(tmp_path, "c.yaml", "scene: door\nobjects:\n  door: {class: mug}\n")
    _, diags = load_world(str(cls))
    assert [d.code for d in diags] == ["wrong-class"]
    for text in ("objects: [", "- 1\n- 2\n", "objects: 3\n"):
        bad = _write(tmp_path, "b.yaml", text)
        world, diags = load_world(str(bad))
        assert diags and all(d.span is not None and d.span.line >= 1 for d in diags)


def test_the_docs_class_and_world_examples_load(tmp_path, monkeypatch):
    doc = (Path(__file__).resolve().parents[2] / "docs" / "language.md").read_text()
    classes, world, built = re.findall(r"```yaml\n(.*?)```", doc, re.S)
    _write(tmp_path, "objects/cups.yaml", classes)
    monkeypatch.setenv("SCTC_PATH", str(tmp_path))
    db, diags = load_db_checked()
    assert not diags and db.properties("tea_cup")["max_tilt"].value == pytest.approx(0.6109, 1e-3)
    w, diags = load_world(str(_write(tmp_path, "w.yaml", world)), db)
    assert not diags and [i.name for i in w.instances] == ["thermos", "mug"]
    w, diags = load_world(str(_write(tmp_path, "b.yaml", built)), db)
    assert not diags and [(i.name, i.cls, i.built) for i in w.instances] == [
        ("table1", "table@table1", True),
        ("tall", "cup@tall", True),
    ]


def test_roles_bind_by_class_and_an_ambiguous_choice_is_a_diagnostic(tmp_path):
    from sctc.objects.binding import bind_roles, parse_binds
    from sctc.objects.db import load_db

    db = load_db()
    pour = check_file(skills_dir() / "pour_water.sct").skill
    world, _ = load_world("kitchen", db)
    b = bind_roles(pour, world, db)
    assert b.ok and b.roles == (("grasped", "thermos"), ("target", "mug"))
    door = check_file(skills_dir() / "open_door.sct").skill
    world, _ = load_world("door", db)
    assert bind_roles(door, world, db).roles == (("door", "door"), ("doorway", "doorway"))
    # a skill for any container, in the kitchen: the thermos and the mug both fit
    grasp = _write(
        tmp_path,
        "reach.sct",
        """\
        import "lib/motion.sct"

        skill reach(thing: container)
          interface: x1, x2, x3, trigger
          phase go initial
            use translate()
            -> done success when trigger
        """,
    )
    skill = check_file(grasp).skill
    world, _ = load_world("kitchen", db)
    b = bind_roles(skill, world, db)
    (d,) = b.diagnostics
    assert d.code == "ambiguous-binding" and "thermos, mug" in d.message
    assert d.hint == "choose one with --bind thing=thermos"
    chosen, diags = parse_binds(["thing=mug"])
    assert bind_roles(skill, world, db, chosen).roles == (("thing", "mug"),) and not diags
    for bad, codes in (
        (["thing=kettle"], ["bad-bind"]),
        (["cup=mug"], ["bad-bind", "ambiguous-binding"]),
    ):
        chosen, _ = parse_binds(bad)
        assert [d.code for d in bind_roles(skill, world, db, chosen).diagnostics] == codes
    assert parse_binds(["thing"])[1][0].code == "bad-bind"
    world, _ = load_world("drawer", db)
    (d,) = bind_roles(skill, world, db).diagnostics
    assert d.code == "unbound-role" and "drawer (drawer)" in d.hint
