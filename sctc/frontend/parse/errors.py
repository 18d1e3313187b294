"""Named syntax errors, recognised from examples (Lark's ``match_examples``).

Each entry: code -> (message, hint, example sources that fail in the same parser state).
"""

from __future__ import annotations

_HEAD = "skill s(a: bottle)\n  phase p initial\n"

SYNTAX_EXAMPLES: dict[str, tuple[str, str, list[str]]] = {
    "missing-when": (
        "a transition's condition needs `when`",
        "write `-> target when <condition>`",
        [
            _HEAD + "    -> q time_in_phase > 2 s\n",
            _HEAD + "    -> q trigger\n",
            _HEAD + "    -> q success trigger\n",
            _HEAD + "    -> q distance(a, b, xy) < 3 cm\n",
        ],
    ),
    "missing-arrow": (
        "a mapping needs `->` between the input and the DoF it drives",
        "write `map x1 -> wheelchair.origin.x`",
        [
            _HEAD + "    map x1 wheelchair.origin.x\n",
            _HEAD + "    map x1 = wheelchair.origin.x\n",
            _HEAD + "    map -x1 wheelchair.origin.x\n",
        ],
    ),
    "missing-relation": (
        "a constraint needs a relation: `=`, `<=`, `>=`, `in [lo, hi]`, `inside`, `on` or "
        "`outside`",
        "for example `constrain ee.z >= 70 cm`",
        [
            _HEAD + "    constrain ee.z\n",
            _HEAD + "    constrain ee.z 70 cm\n",
            _HEAD + "    constrain ee.position cone(apex = a.tip)\n",
        ],
    ),
    "missing-param-type": (
        "a skill parameter needs an object class: `name: class`",
        "for example `skill pour(grasped: bottle in hand, target: container)`",
        [
            "skill s(a)\n",
            "skill s(a, b: mug)\n",
            "skill s(a bottle)\n",
        ],
    ),
    "missing-parens": (
        "a skill or block needs a parameter list in parentheses, even if empty",
        "write `skill name()` or `block name(f: frame)`",
        [
            "skill s\n",
            "skill s:\n",
            "block b\n",
        ],
    ),
    "missing-name": (
        "a name is missing here",
        "phases, skills and blocks are named: `phase approach initial`",
        [
            "skill s()\n  phase\n",
            "skill s()\n  phase initial\n",
            "skill (a: bottle)\n",
        ],
    ),
    "statement-outside-skill": (
        "this statement must be inside a phase or a block",
        "indent it under a `phase` (or `block`) of a skill",
        [
            "map x1 -> ee.x\n",
            "constrain ee.z >= 1 m\n",
            "phase p initial\n",
            "-> p when trigger\n",
        ],
    ),
    "unit-before-number": (
        "a unit follows its number: `10 cm`, not `cm 10`",
        "write the number first",
        [
            _HEAD + "    constrain ee.z >= cm 10\n",
        ],
    ),
    "double-operator": (
        "two operators in a row",
        "remove one of them",
        [
            _HEAD + "    constrain ee.z >= * 2\n",
            _HEAD + "    constrain ee.z <= <= 2\n",
            _HEAD + "    -> q when time_in_phase > > 2 s\n",
        ],
    ),
    "missing-comma": (
        "items in a list or call are separated by commas",
        "for example `distance(a.tip, b.opening, xy)`",
        [
            _HEAD + "    constrain distance(a.tip b.opening) < 2 cm\n",
            _HEAD + "    constrain ee.z in [1 m 2 m]\n",
            _HEAD + "    constrain distance(ee, a.tip xy) < 2 cm\n",
            _HEAD + "    constrain distance(ee, a.tip, xy weights = [1, 2]) < 2 cm\n",
            "skill s(a: bottle b: mug)\n",
        ],
    ),
    "unclosed-bracket": (
        "a `(` or `[` is never closed",
        "close it on the same statement",
        [
            _HEAD + "    constrain ee.y in [1 m,\n",
            _HEAD + "    constrain ee.y in [1 m, 2 m\n",
            _HEAD + "    map normalized_scalar(x1 -> ee.x\n",
            _HEAD + "    constrain distance(ee, a.tip < 2 cm\n",
        ],
    ),
    "unknown-unit": (
        "this is not a unit: units are m, cm, mm, rad, deg, s, ms, N, kg and their products "
        "(N*m/rad, m/s)",
        "write for example `10 cm` or `5 deg`",
        [
            _HEAD + "    constrain ee.z <= 4 inches\n",
            _HEAD + "    constrain ee.z in [1 m, 4 ft]\n",
            _HEAD + "    -> q when time_in_phase > 2 sec\n",
            _HEAD + "    safety force > 20 newton\n",
        ],
    ),
}
