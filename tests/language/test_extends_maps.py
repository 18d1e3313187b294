"""`extends` replaces the parent's mapping of a channel the child maps itself (the tutorial's
"finer control near the face" really is finer), and a channel mapped twice is a warning."""

from __future__ import annotations

import textwrap

from sctc.verify import check_file

SKILL = """\
skill bring(cup: container in hand)
  interface: x1, x2, x3, trigger
  phase carry initial
    map x1 -> wheelchair.origin.x
    map x2 -> wheelchair.origin.y
    map x3 -> wheelchair.origin.z
    -> near when time_in_phase > 1 s
  phase near extends carry
    map x1 -> wheelchair.origin.x scale 0.3
    map x2 -> wheelchair.origin.y scale 0.3
    -> done success when trigger
"""


def _scales(phase) -> dict[str, float]:
    """channel -> the scale its mapping applies (every mapping of the phase)."""
    out: dict[str, list[float]] = {}
    for m in phase.mappings:
        for comp, k in zip(m.components, m.scaling):
            if comp is not None:
                out.setdefault(getattr(comp, "channel", str(comp)), []).append(k)
    return out


def test_extends_replaces_the_parents_mapping_of_a_channel(tmp_path):
    p = tmp_path / "bring.sct"
    p.write_text(SKILL)
    r = check_file(p)
    assert r.skill is not None and not [d for d in r.diagnostics if d.is_error], r.diagnostics
    near = _scales(r.skill.phase("near"))
    assert near == {"x1": [0.3], "x2": [0.3], "x3": [1.0]}  # x3 still comes from carry
    assert _scales(r.skill.phase("carry")) == {"x1": [1.0], "x2": [1.0], "x3": [1.0]}


def test_a_channel_mapped_twice_in_a_phase_is_a_warning(tmp_path):
    text = SKILL.replace(
        "    map x2 -> wheelchair.origin.y scale 0.3\n",
        "    map x2 -> wheelchair.origin.y scale 0.3\n    map x1 -> wheelchair.origin.z\n",
    )
    p = tmp_path / "twice.sct"
    p.write_text(textwrap.dedent(text))
    r = check_file(p)
    (w,) = [d for d in r.diagnostics if d.code == "channel-mapped-twice"]
    assert w.severity == "warning" and w.span.line == 11 and f"{p}:9" in w.message
