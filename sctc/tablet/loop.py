"""The 1 kHz control loop of the tablet, in its own thread, paced to real time.

It steps the tablet's robot one 1 ms cycle at a time, in chunks of 10, sleeping when it is
ahead of the wall clock (``speed`` 1: real time; 0: as fast as it can). Every
``1 / publish_hz`` [s] it stores a snapshot for the server to send; the server never touches
the simulation. Cycle times are kept so the page (and ``sctc bench``) can show what the loop
costs with and without watchers.
"""

from __future__ import annotations

import itertools
import threading
import time
from collections import deque

import numpy as np

from sctc.tablet.session import Tablet

SWITCH_INTERVAL_S = 0.0005  # [s] `sctc tablet` lets threads swap the interpreter this often
CHUNK = 10  # cycles between pacing checks (10 ms of simulated time)
MAX_LAG_S = 0.25  # [s] behind by more than this: give up catching up, restart the clock


class ControlLoop(threading.Thread):
    def __init__(
        self, tablet: Tablet, speed: float = 1.0, publish_hz: float = 20.0, history: int = 2000
    ) -> None:
        super().__init__(name="sctc-control", daemon=True)
        self.tablet = tablet
        self.speed = float(speed)
        self.publish_period = 1.0 / publish_hz
        self.cycle_ns: deque[int] = deque(maxlen=history)
        self.late_chunks = 0  # paced: 10-cycle chunks that ended behind the wall clock
        self.publish_ns: deque[int] = deque(maxlen=200)
        self.cycles = 0
        self.latest: dict | None = None
        self.error: str | None = None
        self._halt = threading.Event()
        self._rt: deque[tuple[float, int]] = deque(maxlen=100)  # (wall, cycles), last second

    def stop(self) -> None:
        self._halt.set()

    def stats(self) -> dict:
        # the last second of cycles is enough for the page (and keeps publishing cheap)
        c = np.fromiter(itertools.islice(reversed(self.cycle_ns), 1000), float) / 1e3
        p = np.fromiter(itertools.islice(reversed(self.publish_ns), 50), float) / 1e3
        rt = 0.0
        if len(self._rt) >= 2:
            (w0, n0), (w1, n1) = self._rt[0], self._rt[-1]
            dt = self.tablet.robot.dt if self.tablet.robot is not None else 0.001
            rt = (n1 - n0) * dt / max(1e-9, w1 - w0)
        return {
            "cycle_us_p50": round(float(np.percentile(c, 50)), 1) if c.size else None,
            "cycle_us_p99": round(float(np.percentile(c, 99)), 1) if c.size else None,
            "publish_us_p50": round(float(np.percentile(p, 50)), 1) if p.size else None,
            "realtime": round(rt, 2),
            "cycles": self.cycles,
        }

    def run(self) -> None:
        tb = self.tablet
        seg_wall, seg_cycles = time.perf_counter(), 0
        next_pub = seg_wall
        try:
            while not self._halt.is_set():
                busy = (
                    tb.pending is not None
                    or tb.stop_requested
                    or tb.reload_requested
                    or (tb.reset_requested)
                )
                if busy:
                    tb.prepare()
                    seg_wall, seg_cycles = time.perf_counter(), 0
                robot = tb.robot
                if robot is None:
                    time.sleep(0.05)
                    self._publish()
                    continue
                done = 0
                while done < CHUNK:
                    t0 = time.perf_counter_ns()
                    n = tb.advance(CHUNK - done)
                    # a compiled stretch of n cycles: each counted at its share of the call
                    per = (time.perf_counter_ns() - t0) // max(n, 1)
                    self.cycle_ns.extend([per] * n)
                    done += n
                    if tb.robot is not robot:
                        break
                self.cycles += done
                seg_cycles += done
                now = time.perf_counter()
                self._rt.append((now, self.cycles))
                if now >= next_pub:
                    next_pub += self.publish_period
                    if next_pub <= now:  # behind after a stall: a whole period from now
                        next_pub = now + self.publish_period
                    self._publish()
                if self.speed > 0:
                    ahead = seg_cycles * robot.dt / self.speed - (now - seg_wall)
                    if ahead > 0:
                        time.sleep(ahead)
                    elif ahead < -0.002:
                        self.late_chunks += 1
                    elif ahead < -MAX_LAG_S:
                        seg_wall, seg_cycles = now, 0
        except Exception as e:  # noqa: BLE001 - shown on the page; the server keeps serving
            self.error = f"control loop stopped: {type(e).__name__}: {e}"
            self.tablet.status, self.tablet.message = "error", self.error
            self._publish()

    def _publish(self) -> None:
        t0 = time.perf_counter_ns()
        snap = self.tablet.snapshot()
        snap["loop"] = self.stats()
        snap["wall"] = time.time()
        self.latest = snap
        self.publish_ns.append(time.perf_counter_ns() - t0)
