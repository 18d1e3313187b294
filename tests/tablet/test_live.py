"""The live channel over a real socket: watchers, hostile messages, the update rate and the
origin check, with the control loop running all along."""

import json
import time

import pytest
from websockets.exceptions import ConnectionClosed, InvalidStatus
from websockets.sync.client import connect

from sctc.tablet import start_tablet


@pytest.fixture(scope="module")
def tablet():
    h = start_tablet("drawer", port=0, speed=1.0)
    yield h
    h.close()


def ws_url(h) -> str:
    return h.url.replace("http://", "ws://") + "live"


def recv_until(ws, kind: str, timeout: float = 5.0) -> dict:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        msg = json.loads(ws.recv(timeout=end - time.monotonic()))
        if msg["type"] == kind:
            return msg
    raise TimeoutError(kind)


def test_hostile_messages_are_refused_and_the_loop_goes_on(tablet):
    with connect(ws_url(tablet)) as a, connect(ws_url(tablet)) as b:
        me = recv_until(a, "hello")["id"]
        assert recv_until(a, "tasks")["tasks"]
        deadline = time.monotonic() + 5
        while tablet.tablet.controller != me and time.monotonic() < deadline:
            a.send(json.dumps({"type": "control"}))
            time.sleep(0.05)
        assert tablet.tablet.controller == me
        b.send(json.dumps({"type": "input", "channels": [1, 0, 0], "trigger": False}))
        assert "watches" in recv_until(b, "error")["reason"]
        bad = [b"\x00\xff binary", "{", "[]", '{"type": "input", "channels": [NaN, 0, 0]}',
               '{"type": "choose", "task": "rm -rf /"}', '{"type": "__proto__"}',
               json.dumps({"type": "input", "channels": [0, 0, 0], "x": 1})]  # fmt: skip
        cycles0, rejected0 = tablet.loop.cycles, tablet.tablet.rejected
        for raw in bad:
            a.send(raw)
            assert recv_until(a, "error")["reason"]
        for _ in range(600):  # a flood: rate limited, answered once a second at most
            a.send('{"type": "switch"}')
        assert "too many" in recv_until(a, "error")["reason"]
        time.sleep(0.3)
        assert tablet.tablet.rejected >= rejected0 + 6
        assert tablet.loop.cycles > cycles0 + 100 and tablet.loop.error is None
        with connect(ws_url(tablet)) as c:  # an oversized frame closes only that tab
            recv_until(c, "hello")
            c.send("x" * 100_000)
            with pytest.raises(ConnectionClosed):
                for _ in range(100):
                    c.recv(timeout=2)
        assert tablet.loop.error is None and tablet.thread.is_alive()


def test_state_arrives_at_the_publish_rate(tablet):
    with connect(ws_url(tablet)) as w:
        recv_until(w, "state")
        n, t0 = 0, time.monotonic()
        while time.monotonic() - t0 < 2.0:
            if json.loads(w.recv(timeout=2))["type"] == "state":
                n += 1
        assert n / 2.0 >= 10.0  # >= 10 Hz (20 Hz nominal)


def test_other_sites_cannot_open_the_live_channel(tablet):
    with pytest.raises(InvalidStatus) as e:
        connect(ws_url(tablet), origin="http://evil.example")
    assert e.value.response.status_code == 403


def test_a_leaving_controller_leaves_the_robot_holding(tablet):
    with connect(ws_url(tablet)) as a:
        me = recv_until(a, "hello")["id"]
        deadline = time.monotonic() + 5
        while tablet.tablet.controller != me and time.monotonic() < deadline:
            a.send(json.dumps({"type": "control"}))
            time.sleep(0.05)
        a.send(json.dumps({"type": "resume"}))
        time.sleep(0.2)
        assert not tablet.tablet.hold
    time.sleep(0.5)
    assert tablet.tablet.hold and tablet.tablet.controller is None
