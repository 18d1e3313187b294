"""Progress of a study on stderr: a bar on a terminal, one line per trial elsewhere."""

from __future__ import annotations

import math
import sys
import time


class ProgressBar:
    """``progress(done, total, record)`` callback; ``stream`` defaults to stderr."""

    def __init__(self, stream=None, width: int = 30) -> None:
        self.stream = stream or sys.stderr
        self.width = width
        self.t0 = time.perf_counter()
        self.ok = 0
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self._costs: dict[tuple, float] = {}
        self._left = 0.0  # the expected cost of the trials still to run

    def planned(self, costs: dict[tuple, float]) -> None:
        """The trials about to run and their expected costs (``Trial.key`` -> weight,
        ``sctc.study.trials.expected_costs``): the ETA weighs what is left by them, as the
        longest trials run first."""
        self._costs = dict(costs)
        self._left = sum(self._costs.values())

    def __call__(self, done: int, total: int, rec: dict) -> None:
        from sctc.study.trials import key_of

        self.ok += bool(rec.get("success"))
        el = time.perf_counter() - self.t0
        eta = el / done * (total - done) if done else math.nan
        if self._costs:
            all_ = sum(self._costs.values())
            self._left -= self._costs.get(key_of(rec), 0.0)
            if all_ > self._left > 0.0:
                eta = el * self._left / (all_ - self._left)
            elif self._left <= 0.0:
                eta = 0.0
        t = rec.get("time_s")
        ts = "-" if t is None or (isinstance(t, float) and math.isnan(t)) else f"{t:.1f} s"
        what = (
            f"{rec['task']} {rec['control']} {rec['profile']} seed {rec['seed']}: "
            f"{rec['reason']} {ts}"
        )
        if self.tty:
            n = int(self.width * done / max(1, total))
            bar = "#" * n + "." * (self.width - n)
            print(
                f"\r[{bar}] {done}/{total} ({self.ok} ok) ETA {eta / 60:4.1f} min  {what:60.60s}",
                end="\n" if done == total else "",
                file=self.stream,
                flush=True,
            )
        else:
            print(f"[{done}/{total}] {what} (ETA {eta / 60:.1f} min)", file=self.stream, flush=True)


def print_progress(done: int, total: int, rec: dict) -> None:
    """One line per finished trial to stderr."""
    t = rec.get("time_s")
    ts = "-" if t is None or (isinstance(t, float) and math.isnan(t)) else f"{t:.1f} s"
    print(
        f"[{done}/{total}] {rec['task']} {rec['control']} {rec['profile']} seed {rec['seed']}: "
        f"{rec['reason']} {ts}",
        file=sys.stderr,
        flush=True,
    )
