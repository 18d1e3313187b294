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


# Generous bounds on waits for events, never on durations: a loaded machine is slow, not wrong.
WAIT_S = 60.0


def wait_for(cond, timeout: float = WAIT_S) -> bool:
    """Poll ``cond()`` until true or ``timeout`` [s] of wall time has passed."""
    end = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > end:
            return False
        time.sleep(0.02)
    return True


def take_control(tablet, ws, me) -> None:
    def asked() -> bool:
        ws.send(json.dumps({"type": "control"}))
        time.sleep(0.05)
        return tablet.tablet.controller == me

    assert wait_for(asked)


def recv_until(ws, kind: str, timeout: float = WAIT_S) -> dict:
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
        take_control(tablet, a, me)
        b.send(json.dumps({"type": "input", "channels": [1, 0, 0], "trigger": False}))
        assert "watches" in recv_until(b, "error")["reason"]
        bad = [
            b"\x00\xff binary",
            "{",
            "[]",
            '{"type": "input", "channels": [NaN, 0, 0]}',
            '{"type": "choose", "task": "rm -rf /"}',
            '{"type": "__proto__"}',
            json.dumps({"type": "input", "channels": [0, 0, 0], "x": 1}),
        ]
        cycles0, rejected0 = tablet.loop.cycles, tablet.tablet.rejected
        for raw in bad:
            a.send(raw)
            assert recv_until(a, "error")["reason"]
        for _ in range(600):  # a flood: rate limited, answered once a second at most
            a.send('{"type": "switch"}')
        assert "too many" in recv_until(a, "error")["reason"]
        assert wait_for(lambda: tablet.tablet.rejected >= rejected0 + 6)
        # the loop goes on: 100 more cycles (100 ms simulated), however slow the machine
        assert wait_for(lambda: tablet.loop.cycles > cycles0 + 100)
        assert tablet.loop.error is None
        with connect(ws_url(tablet)) as c:  # an oversized frame closes only that tab
            recv_until(c, "hello")
            c.send("x" * 100_000)
            with pytest.raises(ConnectionClosed):
                for _ in range(100):
                    c.recv(timeout=WAIT_S)
        assert tablet.loop.error is None and tablet.thread.is_alive()


def test_state_arrives_at_most_at_the_publish_rate_and_moves_on(tablet):
    """Snapshots come at most at 20 Hz of the loop's clock (the page is never flooded)
    and each is new (simulated time advances between them); how many arrive per wall second
    depends on the machine, and is `sctc bench --only tablet`'s business."""
    with connect(ws_url(tablet)) as w:
        states = [recv_until(w, "state") for _ in range(12)]
    walls = [s["wall"] for s in states]
    # on a fixed 20 Hz grid, each snapshot at the end of the first control chunk past its slot
    assert walls[-1] - walls[0] >= (len(walls) - 1) * 0.05 - 0.02
    assert all(b - a >= 0.02 for a, b in zip(walls, walls[1:]))
    times = [s["t"] for s in states if "t" in s]  # simulated [s], once a robot is loaded
    assert len(times) == len(states) and all(b > a for a, b in zip(times, times[1:]))


def test_other_sites_cannot_open_the_live_channel(tablet):
    with pytest.raises(InvalidStatus) as e:
        connect(ws_url(tablet), origin="http://evil.example")
    assert e.value.response.status_code == 403


def test_a_leaving_controller_leaves_the_robot_holding(tablet):
    with connect(ws_url(tablet)) as a:
        me = recv_until(a, "hello")["id"]
        take_control(tablet, a, me)
        a.send(json.dumps({"type": "resume"}))
        assert wait_for(lambda: not tablet.tablet.hold)
    assert wait_for(lambda: tablet.tablet.hold and tablet.tablet.controller is None)


def test_the_scene_geometry_matches_the_live_poses(tablet):
    """/api/scene holds the model's visible geoms once; each state carries the poses of the
    bodies they hang on, which are MuJoCo's own."""
    import urllib.request

    import numpy as np

    with connect(ws_url(tablet)) as w:
        st = recv_until(w, "state")
    with urllib.request.urlopen(tablet.url + "api/scene", timeout=WAIT_S) as r:
        scene = json.loads(r.read())
    assert scene["type"] == "scene" and scene["id"] == st["scene"]["id"]
    bodies = scene["body_ids"]
    assert len(st["scene"]["pose"]) == 7 * len(bodies)
    assert all(0 <= g["row"] < len(bodies) for g in scene["geoms"])
    m = tablet.tablet.robot.sim.model
    names = {m.body(b).name: i for i, b in enumerate(bodies)}
    robot = {g["row"] for g in scene["geoms"] if g["robot"]}
    assert names["arm_link4"] in robot and names["hand"] in robot
    assert names["wheelchair"] in robot
    # the arm stands still at home: its link's pose in the state is MuJoCo's, to 0.1 mm
    d = tablet.tablet.robot.sim.data
    row = names["arm_link4"]
    pose = np.array(st["scene"]["pose"][7 * row : 7 * row + 7])
    assert np.allclose(pose[:3], d.xpos[bodies[row]], atol=1e-3)
    assert abs(abs(float(pose[3:] @ d.xquat[bodies[row]])) - 1.0) < 1e-3
