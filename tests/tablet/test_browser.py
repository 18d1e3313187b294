"""The tablet page in a real browser: Debian's Chromium driven by Playwright.

`bash .ci/test` installs Chromium; Playwright is a dev extra. The page loads, pour water is
chosen, the phase changes while a simulated user works, the keyboard's head switch moves the
input between devices, and the task list follows the world file.
"""

import json
import os
import shutil
import time
from pathlib import Path

import playwright.sync_api as playwright  # noqa: E402  (a dev extra)
import pytest

from sctc.objects.world import resolve_world_path
from sctc.tablet import start_tablet

CHROMIUM = os.environ.get("SCTC_CHROMIUM", shutil.which("chromium") or "/usr/bin/chromium")
ARGS = [
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
DOCS = Path(__file__).resolve().parents[2] / "docs"
# generous bounds on waits for what the page shows: a loaded machine is slow, not wrong
WAIT_S = 90.0
WAIT_MS = int(WAIT_S * 1000)


@pytest.fixture(scope="module")
def browser():
    if not Path(CHROMIUM).exists():
        pytest.fail(f"no Chromium at {CHROMIUM}: apt-get install chromium (bash .ci/test does)")
    with playwright.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        yield b
        b.close()


@pytest.fixture
def kitchen(tmp_path):
    world = tmp_path / "kitchen.yaml"
    world.write_text(resolve_world_path("kitchen").read_text())
    h = start_tablet(str(world), port=0, user="spacemouse", speed=0)
    yield h, world
    h.close()


@pytest.fixture
def kitchen_paced(tmp_path):
    """The kitchen at real time: a person watches the phases go by."""
    world = tmp_path / "kitchen.yaml"
    world.write_text(resolve_world_path("kitchen").read_text())
    h = start_tablet(str(world), port=0, user="spacemouse", speed=1.0)
    yield h
    h.close()


def test_choose_pour_water_and_watch_the_phases(browser, kitchen_paced, tmp_path):
    h = kitchen_paced
    page = browser.new_page(viewport={"width": 1400, "height": 900})
    page.goto(h.url)
    pour = page.locator("#tasks li[data-skill=pour_water]")
    pour.wait_for(timeout=WAIT_MS)
    assert "after grasping thermos" in pour.inner_text()
    page.locator("#role[data-role=controller]").wait_for(timeout=WAIT_MS)
    pour.click()
    page.locator("#status[data-status=running]").wait_for(timeout=WAIT_MS)
    assert page.locator("#fsm svg").count() == 1
    # the lift is automatic, and the page says so while it lasts
    page.wait_for_function(
        "document.querySelector('#fsm .current[data-phase=lift]') !== null && "
        "document.querySelector('#mapping').innerText.includes('automatic')",
        timeout=WAIT_MS,
    )
    # the simulated user carries the thermos: the phase changes, the mapping follows
    page.locator("#phase", has_text="carry").or_(page.locator("#phase", has_text="tilt")).wait_for(
        timeout=WAIT_MS
    )
    page.wait_for_function(
        "document.querySelector('#mapping').innerText.includes('thermos')", timeout=WAIT_MS
    )
    page.locator("#fsm .current[data-phase=tilt]").or_(
        page.locator("#fsm .current[data-phase=pour]")
    ).wait_for(timeout=WAIT_MS)
    assert page.locator("#objects tr[data-object=mug]").count() == 1
    assert "in hand" in page.locator("#objects tr[data-object=thermos]").inner_text()
    page.locator("#tasks li[data-skill=pour_water][data-ready=true]").wait_for(timeout=WAIT_MS)
    bars = "[...document.querySelectorAll('#signals .bar i')]"
    page.wait_for_function(f"{bars}.some(e => parseFloat(e.style.width) > 0)", timeout=WAIT_MS)
    shot = tmp_path / "tablet.png"
    page.screenshot(path=str(shot))
    assert shot.stat().st_size > 10_000
    if os.environ.get("SCTC_UPDATE_DOCS"):  # SCTC_UPDATE_DOCS=1 pytest ... refreshes docs/
        shutil.copy(shot, DOCS / "tablet.png")
    page.locator("#fsm .current[data-phase=pour]").wait_for(timeout=WAIT_MS)


def test_head_switch_from_the_keyboard(browser, kitchen):
    h, _ = kitchen
    page = browser.new_page()
    page.goto(h.url)
    page.locator("#role[data-role=controller]").wait_for(timeout=WAIT_MS)
    arm = page.locator("#devices button[data-device=arm][aria-checked=true]")
    arm.wait_for(timeout=WAIT_MS)
    page.keyboard.press("h")
    page.locator("#devices button[data-device=wheelchair][aria-checked=true]").wait_for(
        timeout=WAIT_MS
    )
    x0 = h.tablet.robot.sim.state().H_chair[0, 3]
    page.keyboard.down("s")  # drive back, until the chair has moved 5 cm (however slowly)
    deadline = time.monotonic() + WAIT_S
    while h.tablet.robot.sim.state().H_chair[0, 3] > x0 - 0.05 and time.monotonic() < deadline:
        page.wait_for_timeout(50)
    page.keyboard.up("s")
    assert h.tablet.robot.sim.state().H_chair[0, 3] < x0 - 0.05
    page.keyboard.press("h")
    page.locator("#devices button[data-device=tablet][aria-checked=true]").wait_for(timeout=WAIT_MS)
    sel0 = page.locator("#tasks li.selected").get_attribute("data-index")
    page.keyboard.down("s")  # held until the selection moves
    page.wait_for_function(
        f"document.querySelector('#tasks li.selected').dataset.index !== '{sel0}'", timeout=WAIT_MS
    )
    page.keyboard.up("s")
    page.locator("#devices button[data-device=arm]").click()  # the page itself switches too
    arm.wait_for(timeout=WAIT_MS)


def test_the_task_list_changes_with_the_world(browser, kitchen):
    h, world = kitchen
    page = browser.new_page()
    page.goto(h.url)
    page.locator("#tasks li[data-skill=pour_water]").wait_for(timeout=WAIT_MS)
    text = world.read_text()
    world.write_text("\n".join(ln for ln in text.splitlines() if "mug" not in ln) + "\n")
    os.utime(world, (2e9, 2e9))
    page.locator("#tasks li[data-skill=pour_water]").wait_for(state="detached", timeout=WAIT_MS)
    assert page.locator("#tasks li[data-skill=grasp_object]").count() == 1  # the thermos only
    world.write_text(text)
    os.utime(world, (2.1e9, 2.1e9))
    page.locator("#tasks li[data-skill=pour_water]").wait_for(timeout=WAIT_MS)


@pytest.fixture
def drawer(tmp_path):
    world = tmp_path / "drawer.yaml"
    world.write_text(resolve_world_path("drawer").read_text())
    h = start_tablet(str(world), port=0, user="spacemouse", speed=1.0)
    yield h
    h.close()


def _pixels(page, path: Path):
    import numpy as np
    from PIL import Image

    page.locator("#scene").screenshot(path=str(path))
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.int16)


def test_the_3d_view_draws_the_robot_and_the_constraint(browser, drawer, tmp_path):
    import numpy as np

    h = drawer
    page = browser.new_page(viewport={"width": 1400, "height": 900})
    page.goto(h.url)
    page.locator("#role[data-role=controller]").wait_for(timeout=WAIT_MS)
    page.locator("#tasks li[data-skill=open_drawer]").click()
    page.locator("#status[data-status=running]").wait_for(timeout=WAIT_MS)
    # hold the scene still in the approach phase, whose cone is drawn
    deadline = time.monotonic() + WAIT_S
    while time.monotonic() < deadline:
        snap = h.loop.latest or {}
        if snap.get("phase") == "approach" and snap.get("scene", {}).get("lines"):
            break
        time.sleep(0.05)
    h.loop.stop()
    h.loop.join(10)
    last = h.loop.latest
    assert last["phase"] == "approach" and last["scene"]["lines"], last.get("phase")
    n_geoms = len(json.loads(h.tablet.scene_json)["geoms"])
    frames = "Number(document.querySelector('#scene').dataset.frames)"
    page.wait_for_function(
        f"document.querySelector('#phase').innerText === 'approach' && {frames} > 0 && "
        f"Number(document.querySelector('#scene').dataset.geoms) === {n_geoms}",
        timeout=WAIT_MS,
    )
    shown = _pixels(page, tmp_path / "scene.png")
    f0 = page.evaluate(frames)
    page.evaluate("sctcScene.showRobot(false)")
    page.wait_for_function(f"{frames} > {f0}", timeout=WAIT_MS)
    hidden = _pixels(page, tmp_path / "scene_no_robot.png")
    page.evaluate("sctcScene.showRobot(true)")
    background = np.array([237, 242, 247])  # the clear colour (0.93, 0.95, 0.97)
    drawn = np.abs(shown - background).sum(axis=2) > 30
    assert drawn.mean() > 0.3, drawn.mean()  # the floor, the room, the robot
    robot = np.abs(shown - hidden).sum(axis=2) > 30
    assert robot.mean() > 0.02, robot.mean()  # EDAN covers a real part of the view
    r, g, b = shown[..., 0], shown[..., 1], shown[..., 2]
    orange = (r > 200) & (g > 100) & (g < 180) & (b < 60)  # the cone, (1.0, 0.55, 0.0)
    assert orange.sum() > 50, orange.sum()
    if os.environ.get("SCTC_UPDATE_DOCS"):
        shutil.copy(tmp_path / "scene.png", DOCS / "tablet-scene.png")
