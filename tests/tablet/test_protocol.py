"""The live channel rejects anything malformed before it reaches the tablet."""

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sctc.tablet.protocol import MAX_BYTES, Message, Rejected, parse_message


def test_input_is_parsed_and_clipped():
    m = parse_message(json.dumps({"type": "input", "channels": [2, -0.5, -7], "trigger": True}))
    assert m == Message("input", channels=(1.0, -0.5, -1.0), trigger=True)


@pytest.mark.parametrize(
    "raw, words",
    [
        (b'{"type": "input"}', "binary"),
        ("x" * (MAX_BYTES + 1), "longer"),
        ("{not json", "not JSON"),
        ("[1, 2, 3]", "object"),
        ('{"type": "reboot"}', "unknown message type"),
        ('{"type": "input", "channels": [0, 0], "trigger": false}', "3 numbers"),
        ('{"type": "input", "channels": [0, NaN, 0]}', "finite"),
        ('{"type": "input", "channels": [0, Infinity, 0]}', "finite"),
        ('{"type": "input", "channels": [0, true, 0]}', "finite"),
        ('{"type": "input", "channels": [0, 0, 0], "trigger": 1}', "true or false"),
        ('{"type": "input", "channels": [0, 0, 0], "exec": "rm -rf"}', "unknown fields"),
        ('{"type": "device", "device": "gripper"}', "device must be"),
        ('{"type": "select", "delta": 5}', "-1 or 1"),
        ('{"type": "choose", "task": 3}', "task id"),
        # the last key would win: a page could hide a press behind a harmless first value
        (
            '{"type": "input", "channels": [0, 0, 0], "trigger": false, "trigger": true}',
            "appears twice",
        ),
        ('{"type": "input", "type": "choose", "channels": [0, 0, 0]}', "appears twice"),
        ("[" * 100000 + "]" * 100000, "longer"),
    ],
)
def test_malformed_messages_are_rejected_with_a_reason(raw, words):
    m = parse_message(raw)
    assert isinstance(m, Rejected) and words in m.reason


def test_deep_nesting_within_the_size_limit_is_rejected():
    assert isinstance(parse_message("[" * 1000 + "]" * 1000), Rejected)


@settings(max_examples=300, deadline=None)
@given(
    st.one_of(
        st.text(max_size=300),
        st.binary(max_size=100),
        st.recursive(
            st.none() | st.booleans() | st.floats() | st.text(max_size=8),
            lambda c: (
                st.lists(c, max_size=4)
                | st.dictionaries(
                    st.sampled_from(["type", "channels", "trigger", "device", "task", "delta"]),
                    c,
                    max_size=4,
                )
            ),
            max_leaves=12,
        ).map(json.dumps),
    )
)
def test_no_input_raises(raw):
    m = parse_message(raw)
    assert isinstance(m, (Message, Rejected))
    if isinstance(m, Message) and m.type == "input":
        assert all(-1.0 <= c <= 1.0 for c in m.channels)
