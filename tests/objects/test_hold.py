"""A class says how the hand holds its objects (`hold:`); an in-hand start uses it."""

from __future__ import annotations

from sctc.objects.db import load_db, load_db_checked

CLASSES = """\
tea_cup:
  is: container
  hold: pinch
small_tea_cup:
  is: tea_cup
bad_cup:
  is: container
  hold: squeeze
"""


def test_hold_is_inherited_and_defaults_to_power(tmp_path):
    (tmp_path / "cups.yaml").write_text(CLASSES)
    db, diags = load_db_checked(extra=(str(tmp_path),))
    (d,) = [d for d in diags if "hold" in d.message]
    assert d.code == "class-format" and "squeeze" in d.message and d.span.line == 8
    assert db.hold("tea_cup") == "pinch" and db.hold("small_tea_cup") == "pinch"
    assert db.hold("bad_cup") == "power"  # the bad value is reported, not used


def test_the_bundled_bottle_is_held_with_a_power_grasp():
    db = load_db()
    assert db.hold("thermos") == "power"


def test_an_in_hand_start_keeps_the_class_preset():
    from sctc.episode.episode import Episode
    from sctc.users import make_user

    ep = Episode("pour_water", make_user("semg", 0))
    assert ep._hand_kept.configuration == "power" and ep._hand_kept.grasp == "grasped"
