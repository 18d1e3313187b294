"""The tablet's session logic without a network: head switch, drive and tablet modes,
who controls, and holding when the controlling tab leaves."""

import numpy as np
import pytest

from sctc.episode import Episode
from sctc.tablet.protocol import Message
from sctc.tablet.session import DRIVE_SPEED, Tablet


def run(tb: Tablet, seconds: float) -> None:
    tb.prepare()
    for _ in range(int(seconds * 1000)):
        tb.cycle()


def press(tb: Tablet, client: str, x=(0.0, 0.0, 0.0), trigger=False) -> None:
    assert tb.handle(client, Message("input", channels=tuple(x), trigger=trigger)) is None


@pytest.fixture
def drawer():
    tb = Tablet("drawer")
    tb.connect("a")
    tb.prepare()
    return tb


def test_the_first_tab_controls_and_the_others_watch(drawer):
    drawer.connect("b")
    assert drawer.controller == "a"
    assert "watches" in drawer.handle("b", Message("input"))
    assert "another tab" in drawer.handle("b", Message("control"))
    drawer.disconnect("a")
    assert drawer.controller is None and drawer.hold
    assert drawer.handle("b", Message("control")) is None and drawer.controller == "b"


def test_head_switch_cycles_arm_wheelchair_tablet(drawer):
    seen = [drawer.device]
    for _ in range(3):
        drawer.handle("a", Message("switch"))
        run(drawer, 0.02)
        seen.append(drawer.device)
    assert seen == ["arm", "wheelchair", "tablet", "arm"]


def test_drive_mode_moves_the_chair_and_the_arm_rides_along(drawer):
    drawer.handle("a", Message("device", device="wheelchair"))
    sim = drawer.robot.sim
    chair0, tcp0 = sim.state().H_chair.copy(), sim.tcp_pose()
    for _ in range(150):  # 1.5 s of full backwards (ahead is the cabinet), the page re-sending
        press(drawer, "a", (-1.0, 0.0, 0.0))
        run(drawer, 0.01)
    chair1, tcp1 = sim.state().H_chair, sim.tcp_pose()
    moved = chair1[:3, 3] - chair0[:3, 3]
    assert moved @ chair0[:3, 0] < -0.8 * DRIVE_SPEED * 1.0  # back, ramped up to full speed
    assert abs(moved @ chair0[:3, 1]) < 0.02  # non-holonomic: no sideways motion
    rel0 = np.linalg.inv(chair0) @ tcp0
    rel1 = np.linalg.inv(chair1) @ tcp1
    assert np.linalg.norm(rel1[:3, 3] - rel0[:3, 3]) < 0.03  # the arm held its pose on the chair


def test_driving_into_the_cabinet_trips_the_safety_and_stops_the_chair(drawer):
    drawer.handle("a", Message("device", device="wheelchair"))
    sim = drawer.robot.sim
    for _ in range(300):  # the hand meets the cabinet after about 0.2 m
        press(drawer, "a", (1.0, 0.0, 0.0))
        run(drawer, 0.01)
    assert drawer.robot.out.tripped
    x = sim.state().H_chair[0, 3]
    run(drawer, 0.5)
    assert abs(sim.state().H_chair[0, 3] - x) < 0.005  # stopped, although x1 is still held
    assert drawer.snapshot()["safety"]["tripped"]
    drawer.handle("a", Message("reset"))  # latched until reset
    press(drawer, "a", (-1.0, 0.0, 0.0))
    run(drawer, 0.5)
    assert not drawer.robot.out.tripped and sim.state().H_chair[0, 3] < x - 0.01


def test_tablet_mode_selects_and_chooses_a_task(drawer):
    drawer.handle("a", Message("device", device="tablet"))
    n = len(drawer.tasks)
    assert n >= 1
    start = drawer.selection
    press(drawer, "a", (-1.0, 0.0, 0.0))
    run(drawer, 0.02)
    assert drawer.selection == (start + 1) % n
    press(drawer, "a", (0.0, 0.0, 0.0))
    run(drawer, 0.02)
    i = next(k for k, t in enumerate(drawer.tasks) if t.skill == "open_drawer")
    while drawer.selection != i:
        drawer.handle("a", Message("select", delta=1))
    press(drawer, "a", trigger=True)
    run(drawer, 0.02)
    assert drawer.pending is not None and drawer.pending.skill == "open_drawer"
    run(drawer, 0.01)
    assert isinstance(drawer.robot, Episode) and drawer.status == "running"
    assert drawer.task_info["phases"][0]["name"] == drawer.robot.phase
    assert "svg" in drawer.task_info and "<svg" in drawer.task_info["svg"]


def test_a_disconnect_holds_the_robot_still(drawer):
    drawer.handle(
        "a", Message("choose", task=next(t.id for t in drawer.tasks if t.skill == "open_drawer"))
    )
    run(drawer, 0.01)
    ep = drawer.robot
    for _ in range(50):  # the user pushes forward, then the tab goes away mid-motion
        press(drawer, "a", (1.0, 0.0, 0.0))
        run(drawer, 0.01)
    drawer.disconnect("a")
    target_at_leave = ep.H_tar.copy()
    run(drawer, 1.0)  # the interpolator and the impedance come to rest on the frozen target
    assert np.allclose(ep.H_tar, target_at_leave)
    tcp0, target0, chair0 = ep.sim.tcp_pose(), ep.H_tar.copy(), ep.sim.state().H_chair
    run(drawer, 1.0)
    assert ep.hold
    assert np.allclose(ep.H_tar, target0)
    assert np.linalg.norm(ep.sim.tcp_pose()[:3, 3] - tcp0[:3, 3]) < 0.001
    assert np.linalg.norm(ep.sim.state().H_chair[:3, 3] - chair0[:3, 3]) < 0.001
    drawer.connect("b")
    assert drawer.controller == "b" and drawer.hold  # a new tab must resume explicitly
    drawer.handle("b", Message("resume"))
    assert not drawer.hold


def test_the_task_list_follows_the_world_file(tmp_path):
    src = tmp_path / "k.yaml"
    from sctc.objects.world import resolve_world_path

    text = resolve_world_path("kitchen").read_text()
    src.write_text(text)
    tb = Tablet(str(src))
    assert any(t.skill == "pour_water" for t in tb.tasks)
    lines = [ln for ln in text.splitlines() if not ln.strip().startswith("mug")]
    src.write_text("\n".join(lines) + "\n")
    import os

    os.utime(src, (1e9, 1e9))  # a different mtime, whatever the clock's resolution
    assert tb.reload_world()
    assert not any(t.skill == "pour_water" for t in tb.tasks)


class _Device:
    """A device on the robot's computer: its mode button is the head switch."""

    def __init__(self):
        self.presses = [False, True, False, True, False]

    def reset(self, *a):
        pass

    def act(self, obs):
        from sctc.episode import Command

        sw = self.presses.pop(0) if self.presses else False
        return Command((0.0, 0.0, 0.0), False, sw)


def test_a_device_button_is_the_head_switch(drawer):
    drawer.device_user = _Device()
    run(drawer, 0.06)  # the input is read every 10 ms
    assert drawer.device == "tablet"  # two presses: arm -> wheelchair -> tablet
