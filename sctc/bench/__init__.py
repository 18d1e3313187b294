"""`sctc bench`: sctc's speed and accuracy figures and their targets, measured in one process.

One entry, :func:`run` (sections -> :class:`BenchReport`); a module per section:
``episodes`` (each bundled task's full episode: the headline), ``skills`` (``frontend`` and
``skills``), ``controller``, ``scenes`` (the sine-tracking proxy), ``tablet_loop``
(``tablet``), ``startup`` (``cli``); ``table`` writes the figures as text.


* ``skills.<name>``: ``parse_ms`` (read, parse, resolve imports, lower and lint, cold:
  nothing cached), ``lines``, and from the runtime ``compile_ms``, ``load_ms``,
  ``step_us {p50, p99}``, ``baseline_step_us``, ``max_violation``,
  ``baseline_max_violation``.
* ``frontend``: ``parse_ms`` of the 200-line benchmark skill (target ≤ 100 ms).
* ``controller``: ``step_us`` of interpolator + impedance + whole-body law.
* ``scenes.<kitchen|drawer|door>``: ``realtime_factor`` with the controller in the loop (the
  kitchen also with its liquid moving), the spread over 1 s windows, the bare ``mj_step``
  time measured just before (the machine's speed at the time), the ``cycle`` that ran
  (``compiled``: ``sctc.native``) and, for comparison, ``python_cycle_realtime_factor``.
* ``cli``: how long the ``sctc`` command takes to start and finish, each run a fresh
  interpreter (a subprocess of this Python): ``commands.<name>`` with its ``argv``, median
  ``wall_s`` over ``runs`` runs (after one untimed run: disk caches warm), ``ratio`` to
  ``python -c pass`` (``commands.python``, the reference) and ``target_s``; ``bytecode_cache``
  says whether Python may write ``.pyc`` files (``PYTHONDONTWRITEBYTECODE`` unset: without
  them every run compiles sctc's sources again).
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from typing import NamedTuple

SECTIONS = ("episodes", "frontend", "skills", "controller", "scenes", "tablet", "cli")


class BenchReport(NamedTuple):
    """The figures of one ``sctc bench`` run (``figures``: the JSON of ``--json``)."""

    figures: dict

    def table(self) -> str:
        """The figures as text, each with its target."""
        from sctc.bench.table import format_table

        return format_table(self.figures)


def run(
    sections: tuple[str, ...] = SECTIONS,
    quick: bool = False,
    progress: Callable[[str], None] | None = None,
) -> BenchReport:
    """Measure ``sections`` (of :data:`SECTIONS`); ``quick``: short runs (a smoke test)."""
    unknown = set(sections) - set(SECTIONS)
    if unknown:
        raise ValueError(f"unknown bench sections {sorted(unknown)}; use {', '.join(SECTIONS)}")

    def say(msg: str) -> None:
        if progress:
            progress(msg)

    result: dict = {}
    if "episodes" in sections:
        from sctc.bench.episodes import episodes_section

        result["episodes"] = episodes_section(quick, progress)
    if "frontend" in sections:
        from sctc.bench.skills import frontend_bench

        say("frontend")
        result["frontend"] = frontend_bench(5 if quick else 15)
    if "skills" in sections:
        from sctc.bench.skills import skills_bench

        result["skills"] = skills_bench(quick, progress)
    if "controller" in sections:
        from sctc.bench.controller import controller_section

        say("controller")
        result["controller"] = controller_section(quick)
    if "scenes" in sections:
        from sctc.bench.scenes import scenes_section

        result["scenes"] = scenes_section(quick, progress)
    if "tablet" in sections:
        from sctc.bench.tablet_loop import tablet_bench

        say("tablet")
        result["tablet"] = tablet_bench(quick)
    if "cli" in sections:
        from sctc.bench.startup import cli_bench

        say("cli")
        result["cli"] = cli_bench(quick)
    result["machine"] = {"python": sys.version.split()[0], "quick": quick}
    return BenchReport(result)
