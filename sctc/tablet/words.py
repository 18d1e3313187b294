"""A phase's input mapping in plain words, for the tablet: "x1 moves the thermos forward"."""

from __future__ import annotations

from sctc import describe, ir

_CHAIR = {"x": "forward", "y": "to the left", "z": "up"}
_TURN = {"roll": "rolls", "pitch": "tilts", "yaw": "turns"}


def subject(skill: ir.Skill, binding: dict[str, str]) -> str:
    """What the user moves: the held object (``the thermos``), else the hand."""
    for p in skill.parameters:
        if p.in_hand and p.name in binding:
            return f"the {binding[p.name]}"
    return "the hand"


def mapping_words(m: ir.Mapping, what: str) -> list[str]:
    """One sentence per driven DoF of mapping ``m``; ``what`` is the moved thing."""
    ref = describe.frame_name(m.ref)
    chair = ref.startswith("wheelchair")
    out = []
    for dof, term, k in zip(ir.DOFS, m.components, m.scaling):
        if term is None or k == 0:
            continue
        if isinstance(term, ir.NormalizedScalar):
            ch = ", ".join(c for c in term.channels if c) + " (towards the goal)"
        else:
            ch = describe.map_term(term)
        slow = "" if abs(k) == 1 else f", at {abs(k):g}× speed"
        if dof in _TURN:
            about = "" if chair else f" about {ref}"
            out.append(f"{ch} {_TURN[dof]} {what}{about}{slow}")
        elif chair:
            out.append(f"{ch} moves {what} {_CHAIR[dof]}{slow}")
        else:
            out.append(f"{ch} moves {what} along {ref} {dof}{slow}")
    return out


def auto_words(a: ir.AutoMotion, what: str) -> str:
    """An automatic motion: "automatic: moves the thermos up by 10 cm in 2 s"."""
    d = "length" if a.dof in ir.POSITION_DOFS else "angle"
    amount = describe.num(abs(a.amount), d)
    chair = describe.frame_name(a.ref).startswith("wheelchair")
    if a.dof in _TURN:
        how = f"{_TURN[a.dof]} {what} by {amount}"
    elif chair:
        words = {"x": ("forward", "back"), "y": ("left", "right"), "z": ("up", "down")}[a.dof]
        how = f"moves {what} {words[0] if a.amount >= 0 else words[1]} by {amount}"
    else:
        how = f"moves {what} along {describe.frame_name(a.ref)} {a.dof} by {amount}"
    return f"automatic: {how} in {a.duration:g} s, no input needed"


def phase_words(p: ir.Phase, what: str) -> list[str]:
    """The phase's mappings in words; automatic motions and trigger-only phases say so."""
    out = [auto_words(a, what) for a in p.auto]
    if p.drive is not None:
        out.append(
            f"automatic: the chair lines up at {describe.frame_name(p.drive.goal)}, "
            "the arm riding along; no input needed"
        )
    for m in p.mappings:
        out += mapping_words(m, what)
    if not out:
        out.append("the input moves nothing here" if not p.terminal else "done")
    return out
