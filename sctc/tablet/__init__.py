"""The wheelchair's tablet: a local web page showing the task list, the running skill's FSM,
its input mapping in words, the input signals, safety, progress and perceived objects, and
taking the 3-D input and the head switch (arm, wheelchair, tablet).

``sctc tablet`` runs it; :func:`start_tablet` starts it in the background (tests, notebooks).
"""

from __future__ import annotations

import threading
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

if TYPE_CHECKING:
    from sctc.tablet.loop import ControlLoop
    from sctc.tablet.server import TabletServer
    from sctc.tablet.session import Tablet

__all__ = ["ControlLoop", "Tablet", "TabletHandle", "TabletServer", "start_tablet"]

# imported on first use: `sctc --help` lists `sctc tablet` (sctc.cli.cmd_tablet), and
# the session, loop and server load the simulation, numpy and websockets
_LAZY = {
    "ControlLoop": "sctc.tablet.loop",
    "TabletServer": "sctc.tablet.server",
    "Tablet": "sctc.tablet.session",
}


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


class TabletHandle(NamedTuple):
    url: str
    tablet: Tablet
    loop: ControlLoop
    server: TabletServer
    thread: threading.Thread

    def close(self, timeout: float = 5.0) -> None:
        """Stop the server and the control loop."""
        aloop = getattr(self.server, "aloop", None)
        if aloop is not None:
            aloop.call_soon_threadsafe(self.server.shutdown)
        self.thread.join(timeout)
        self.loop.stop()
        self.loop.join(timeout)


def start_tablet(
    world: str = "kitchen",
    port: int = 0,
    host: str = "127.0.0.1",
    user: str = "page",
    speed: float = 1.0,
    rate_hz: float = 20.0,
    seed: int = 0,
    out_dir: str | Path | None = None,
    timeout: float = 60.0,
) -> TabletHandle:
    """Start the simulation and the server in background threads; returns once it serves."""
    import asyncio

    from sctc.tablet.loop import ControlLoop
    from sctc.tablet.server import TabletServer
    from sctc.tablet.session import Tablet

    tablet = Tablet(world, user=user, seed=seed, out_dir=out_dir)
    tablet.reload_requested = True  # the loop builds the idle robot
    loop = ControlLoop(tablet, speed=speed, publish_hz=rate_hz)
    server = TabletServer(tablet, loop, host, port, rate_hz)
    failed: list[BaseException] = []
    ready = threading.Event()

    def serve() -> None:
        async def main() -> None:
            server.aloop = asyncio.get_running_loop()  # type: ignore[attr-defined]
            task = asyncio.create_task(server.run())
            await server.started.wait()
            ready.set()
            await task

        try:
            asyncio.run(main())
        except BaseException as e:  # noqa: BLE001 - reported to the caller
            failed.append(e)
            ready.set()

    th = threading.Thread(target=serve, name="sctc-tablet-server", daemon=True)
    th.start()
    if not ready.wait(timeout) or failed:
        raise RuntimeError(f"the tablet server did not start: {failed[0] if failed else 'timeout'}")
    loop.start()
    return TabletHandle(f"http://{host}:{server.port}/", tablet, loop, server, th)
