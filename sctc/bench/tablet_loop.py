"""What the tablet costs the control loop: ``sctc bench --only tablet``.

The same episode (open drawer with a simulated spacemouse user, the loop unpaced) is run
for the same simulated time twice: with no tab watching, and with ``clients`` WebSocket
clients receiving every update (in this process, so their decoding competes with the loop
for the interpreter: a worst case; a browser is another process). Reported: cycle time
percentiles [us], wall time of the window, the slowdown, and the update rate each client got.
Then the loop is paced to real time with the clients on, and its late 10 ms chunks counted.
Last, ``browser``: paced to real time while a headless Chromium (another process) shows the
page with its WebGL 3D view, which draws a frame for every state it receives: the loop's
real-time factor, its cycle percentiles and the frames the view drew per second.
"""

from __future__ import annotations

import json
import threading
import time

import numpy as np

from sctc.tablet.loop import SWITCH_INTERVAL_S


def _clients(url: str, n: int, stop: threading.Event, counts: list) -> list[threading.Thread]:
    from websockets.sync.client import connect

    def run(i: int) -> None:
        with connect(url) as ws:
            while not stop.is_set():
                try:
                    raw = ws.recv(timeout=0.5)
                except TimeoutError:
                    continue
                msg = json.loads(raw)
                if msg.get("type") == "state":
                    counts[i][0] += 1
                    counts[i][1] += len(raw)

    ths = [threading.Thread(target=run, args=(i,), daemon=True) for i in range(n)]
    for t in ths:
        t.start()
    return ths


def _window(
    world: str, skill: str, sim_s: float, n_clients: int, speed: float, rate_hz: float
) -> dict:
    from sctc.tablet import start_tablet

    h = start_tablet(world, port=0, user="spacemouse", speed=speed, rate_hz=rate_hz)
    h.loop.cycle_ns = type(h.loop.cycle_ns)(maxlen=int(sim_s * 1000) + 100)
    stop = threading.Event()
    counts = [[0, 0] for _ in range(n_clients)]
    try:
        ths = _clients(h.url.replace("http://", "ws://") + "live", n_clients, stop, counts)
        deadline = time.monotonic() + 60
        while not h.tablet.tasks and time.monotonic() < deadline:
            time.sleep(0.05)
        h.tablet.pending = next(t for t in h.tablet.tasks if t.skill == skill)
        while h.tablet.status != "running" and time.monotonic() < deadline:
            time.sleep(0.01)
        c0, w0 = h.loop.cycles, time.perf_counter()
        h.loop.cycle_ns.clear()
        late0 = h.loop.late_chunks
        for c in counts:
            c[:] = [0, 0]
        while h.loop.cycles < c0 + sim_s * 1000 and time.monotonic() < deadline + 120:
            time.sleep(0.005)
        wall = time.perf_counter() - w0
        got = [c[0] / wall for c in counts]
        size = [c[1] / max(1, c[0]) for c in counts]
        us = np.asarray(h.loop.cycle_ns, dtype=float) / 1e3
        out = {
            "clients": n_clients,
            "sim_s": sim_s,
            "wall_s": round(wall, 3),
            "cycle_us": {
                "p50": round(float(np.percentile(us, 50)), 1),
                "p99": round(float(np.percentile(us, 99)), 1),
            },
            "publish_us_p50": h.loop.stats()["publish_us_p50"],
            "late_chunks": h.loop.late_chunks - late0,
        }
        if n_clients:
            out["update_hz_min"] = round(min(got), 1)
            out["message_bytes"] = round(float(np.mean(size)))
        stop.set()
        for t in ths:
            t.join(2)
        return out
    finally:
        h.close()


CHROMIUM_ARGS = (
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
)


def _chromium() -> str | None:
    import os
    import shutil

    path = os.environ.get("SCTC_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
    return path if os.path.exists(path) else None


def browser_window(
    world: str = "drawer", skill: str = "open_drawer", sim_s: float = 5.0, rate_hz: float = 20.0
) -> dict:
    """The loop paced to real time (``speed`` 1) while Chromium shows the page's 3D view.
    ``{"measured": False, "why": ...}`` when Playwright or Chromium is missing."""
    try:
        import playwright.sync_api as pw
    except ImportError:
        return {"measured": False, "why": "playwright is missing: pip install 'sctc[dev]'"}
    exe = _chromium()
    if exe is None:
        return {"measured": False, "why": "no Chromium: apt-get install chromium"}
    from sctc.tablet import start_tablet

    h = start_tablet(world, port=0, user="spacemouse", speed=1.0, rate_hz=rate_hz)
    h.loop.cycle_ns = type(h.loop.cycle_ns)(maxlen=int(sim_s * 1000) + 100)
    try:
        with pw.sync_playwright() as p:
            b = p.chromium.launch(executable_path=exe, args=list(CHROMIUM_ARGS))
            page = b.new_page(viewport={"width": 1280, "height": 800})
            page.goto(h.url)
            ms = 120_000
            page.locator(f"#tasks li[data-skill={skill}]").wait_for(timeout=ms)
            page.locator("#role[data-role=controller]").wait_for(timeout=ms)
            page.locator(f"#tasks li[data-skill={skill}]").click()
            page.locator("#status[data-status=running]").wait_for(timeout=ms)
            frames = "Number(document.querySelector('#scene').dataset.frames)"
            page.wait_for_function(f"{frames} > 2", timeout=ms)
            f0, c0, w0 = page.evaluate(frames), h.loop.cycles, time.perf_counter()
            h.loop.cycle_ns.clear()
            late0 = h.loop.late_chunks
            while h.loop.cycles < c0 + sim_s * 1000 and h.tablet.status == "running":
                page.wait_for_timeout(20)
            wall = time.perf_counter() - w0
            f1 = page.evaluate(frames)
            geoms = page.evaluate("Number(document.querySelector('#scene').dataset.geoms)")
            b.close()
        cycles = h.loop.cycles - c0
        us = np.asarray(h.loop.cycle_ns, dtype=float) / 1e3
        return {
            "measured": True,
            "sim_s": round(cycles * 0.001, 3),
            "wall_s": round(wall, 3),
            "realtime": round(cycles * 0.001 / wall, 3),
            "cycle_us": {
                "p50": round(float(np.percentile(us, 50)), 1),
                "p99": round(float(np.percentile(us, 99)), 1),
            },
            "late_chunks": h.loop.late_chunks - late0,
            "view_frames_hz": round((f1 - f0) / wall, 1),
            "view_geoms": int(geoms),
            "publish_us_p50": h.loop.stats()["publish_us_p50"],
        }
    finally:
        h.close()


def tablet_bench(
    quick: bool = False, clients: int = 3, rate_hz: float = 20.0, browser: bool = True
) -> dict:
    import sys

    sim_s = 1.5 if quick else 5.0
    old = sys.getswitchinterval()
    sys.setswitchinterval(SWITCH_INTERVAL_S)  # as `sctc tablet` runs
    try:
        out = _bench(sim_s, clients, rate_hz)
        if browser:
            out["browser"] = browser_window(sim_s=sim_s, rate_hz=rate_hz)
        return out
    finally:
        sys.setswitchinterval(old)


def _bench(sim_s: float, clients: int, rate_hz: float) -> dict:
    _window("drawer", "open_drawer", 0.5, 0, 0.0, rate_hz)  # warm-up: first compile, caches
    alone = _window("drawer", "open_drawer", sim_s, 0, 0.0, rate_hz)
    watched = _window("drawer", "open_drawer", sim_s, clients, 0.0, rate_hz)
    paced = _window("drawer", "open_drawer", sim_s, clients, 1.0, rate_hz)
    return {
        "alone": alone,
        "watched": watched,
        "paced": paced,
        "slowdown": round(watched["wall_s"] / alone["wall_s"], 3),
        "update_hz_min": watched.get("update_hz_min"),
        "paced_update_hz_min": paced.get("update_hz_min"),
    }
