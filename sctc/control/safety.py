"""Safety mechanism: trips when the estimated external force crosses the phase's threshold.

A trip latches until ``reset``: the arm falls back to gravity compensation alone and the base
stops. Every trip is logged (``logging`` channel ``sctc.control.safety``) and kept in
``events``.
"""

from __future__ import annotations

import logging
from typing import NamedTuple

_LOG = logging.getLogger("sctc.control.safety")


class SafetyEvent(NamedTuple):
    time: float  # [s] since the monitor's epoch (an episode's start: the clock of its log)
    force: float  # [N] estimated external force magnitude at the tcp
    threshold: float  # [N]
    phase: str


class SafetyMonitor:
    """Latched force threshold with a debounce of ``samples`` consecutive cycles."""

    def __init__(self, samples: int = 3) -> None:
        self.samples = samples
        self.epoch = 0.0  # [s] simulated time that trips are timed from (one clock per run)
        self.events: list[SafetyEvent] = []
        self._count = 0
        self.tripped = False

    def reset(self) -> None:
        """Clear the latch (the events stay)."""
        self.tripped = False
        self._count = 0

    @property
    def idle(self) -> bool:
        """Neither counting crossings nor latched: an estimate under the threshold changes
        nothing."""
        return self._count == 0 and not self.tripped

    def check(self, force: float, threshold: float, time: float, phase: str = "") -> bool:
        """Feed one estimate [N]; returns True while tripped."""
        if self.tripped:
            return True
        self._count = self._count + 1 if force > threshold else 0
        if self._count >= self.samples:
            self.tripped = True
            time = time - self.epoch
            event = SafetyEvent(time, force, threshold, phase)
            self.events.append(event)
            _LOG.warning(
                "safety trip at t=%.3f s in phase %r: external force %.1f N > %.1f N; arm in "
                "gravity compensation, base stopped until reset",
                time,
                phase,
                force,
                threshold,
            )
        return self.tripped
