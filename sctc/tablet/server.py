"""The tablet's web server: the page and its live channel on one local port.

``websockets`` serves both. Plain HTTP requests get the page's static files and three JSON
endpoints (``/api/state``, ``/api/tasks``, ``/api/scene``: the 3D view's geometry) through
``process_request``; ``/live`` is the WebSocket. Each tab gets a ``hello`` (its id), the task
list, the running task's diagram and then the state at ``rate_hz``. Messages from tabs go through
:func:`sctc.tablet.protocol.parse_message`; rejected ones are answered with an ``error`` and
counted, a flood is rate limited, and none of it reaches the control loop.
"""

from __future__ import annotations

import asyncio
import http
import json
import secrets
import time
from importlib import resources

from websockets.asyncio.server import ServerConnection, broadcast, serve
from websockets.http11 import Request, Response

from sctc.tablet.loop import ControlLoop
from sctc.tablet.protocol import MAX_BYTES, Rejected, parse_message
from sctc.tablet.session import Tablet

STATIC = {
    "/": ("index.html", "text/html; charset=utf-8"),
    "/index.html": ("index.html", "text/html; charset=utf-8"),
    "/app.js": ("app.js", "text/javascript; charset=utf-8"),
    "/style.css": ("style.css", "text/css; charset=utf-8"),
    "/scene.js": ("scene.js", "text/javascript; charset=utf-8"),
}
RATE_PER_S = 100.0  # messages a tab may send per second (burst: twice that)


def _page(name: str) -> bytes:
    return resources.files("sctc.tablet").joinpath("page", name).read_bytes()


def _response(conn: ServerConnection, status: int, body: bytes, ctype: str) -> Response:
    r = conn.respond(status, "")
    del r.headers["Content-Type"]
    del r.headers["Content-Length"]
    r.headers["Content-Type"] = ctype
    r.headers["Content-Length"] = str(len(body))
    r.headers["Cache-Control"] = "no-store"
    r.headers["X-Content-Type-Options"] = "nosniff"
    r.body = body
    return r


class TabletServer:
    """Serves ``tablet`` (stepped by ``loop``) on ``host:port`` (``port`` 0: any free port)."""

    def __init__(
        self,
        tablet: Tablet,
        loop: ControlLoop,
        host: str = "127.0.0.1",
        port: int = 8765,
        rate_hz: float = 20.0,
    ) -> None:
        self.tablet, self.loop = tablet, loop
        self.host, self.port, self.rate_hz = host, port, rate_hz
        self.conns: dict[ServerConnection, str] = {}
        self.sent = 0
        self.started = asyncio.Event()
        self._stop: asyncio.Future | None = None
        self._allowed: set[str] = set()

    # ------------------------------------------------------------------ HTTP
    def _process_request(self, conn: ServerConnection, request: Request) -> Response | None:
        path = request.path.split("?", 1)[0]
        if path == "/live":
            origin = request.headers.get("Origin")
            if origin is not None and origin not in self._allowed:
                # another site's page must not drive the robot through the user's browser
                return _response(
                    conn, http.HTTPStatus.FORBIDDEN, b"origin not allowed\n", "text/plain"
                )
            return None  # the WebSocket handshake goes on
        if path in STATIC:
            name, ctype = STATIC[path]
            return _response(conn, 200, _page(name), ctype)
        if path == "/api/state":
            body = json.dumps(self.loop.latest or {}).encode()
            return _response(conn, 200, body, "application/json")
        if path == "/api/scene":  # the 3D view's geometry, once per model
            return _response(conn, 200, self.tablet.scene_json, "application/json")
        if path == "/api/tasks":
            body = json.dumps(self.tablet.tasks_message()).encode()
            return _response(conn, 200, body, "application/json")
        return _response(conn, http.HTTPStatus.NOT_FOUND, b"not found\n", "text/plain")

    # ------------------------------------------------------------------ live channel
    async def _handler(self, ws: ServerConnection) -> None:
        cid = secrets.token_hex(4)
        self.tablet.connect(cid)
        self.conns[ws] = cid
        tokens, last, last_err = 2 * RATE_PER_S, time.monotonic(), 0.0
        try:
            await ws.send(json.dumps({"type": "hello", "id": cid}))
            await ws.send(json.dumps(self.tablet.tasks_message()))
            if self.tablet.task_info:
                await ws.send(json.dumps(self.tablet.task_info))
            async for raw in ws:
                now = time.monotonic()
                tokens = min(2 * RATE_PER_S, tokens + (now - last) * RATE_PER_S)
                last = now
                if tokens < 1.0:
                    self.tablet.rejected += 1
                    if now - last_err > 1.0:
                        last_err = now
                        await ws.send(json.dumps({"type": "error", "reason": "too many messages"}))
                    continue
                tokens -= 1.0
                msg = parse_message(raw)
                reason = msg.reason if isinstance(msg, Rejected) else self.tablet.handle(cid, msg)
                if reason is not None:
                    self.tablet.rejected += isinstance(msg, Rejected)
                    await ws.send(json.dumps({"type": "error", "reason": reason}))
        except Exception:  # noqa: BLE001, S110 - a broken connection ends only this tab
            pass
        finally:
            self.conns.pop(ws, None)
            self.tablet.disconnect(cid)

    async def _broadcast(self) -> None:
        tasks_v, info, snap = -1, None, None
        period = 1.0 / self.rate_hz
        while True:
            await asyncio.sleep(period)
            conns = list(self.conns)
            tb = self.tablet
            if tb.tasks_version != tasks_v:
                tasks_v = tb.tasks_version
                broadcast(conns, json.dumps(tb.tasks_message()))
            if tb.task_info is not info:
                info = tb.task_info
                if info:
                    broadcast(conns, json.dumps(info))
            latest = self.loop.latest
            if latest is not None and latest is not snap:
                snap = latest
                broadcast(conns, json.dumps(latest))
                self.sent += len(conns)

    async def _watch_world(self) -> None:
        loop = asyncio.get_running_loop()
        while True:
            await asyncio.sleep(0.5)
            await loop.run_in_executor(None, self.tablet.reload_world)

    async def run(self) -> None:
        """Serve until :meth:`shutdown`."""
        self._stop = asyncio.get_running_loop().create_future()
        async with serve(
            self._handler,
            self.host,
            self.port,
            max_size=MAX_BYTES,
            process_request=self._process_request,
            ping_interval=5,
            ping_timeout=5,
        ) as server:
            self.port = server.sockets[0].getsockname()[1]
            hosts = {"127.0.0.1", "localhost", self.host}
            self._allowed = {f"http://{h}:{self.port}" for h in hosts}
            self.started.set()
            jobs = [
                asyncio.create_task(self._broadcast()),
                asyncio.create_task(self._watch_world()),
            ]
            try:
                await self._stop
            finally:
                for j in jobs:
                    j.cancel()

    def shutdown(self) -> None:
        if self._stop is not None and not self._stop.done():
            self._stop.set_result(None)
