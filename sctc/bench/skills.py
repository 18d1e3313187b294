"""``sctc bench``'s front-end and skill figures: ``frontend`` (the 200-line benchmark skill
checked cold) and ``skills.<name>`` (each bundled skill: parse, and from the runtime its
compile, load and step times, :mod:`sctc.bench.skill_steps`)."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from pathlib import Path

from sctc.frontend.analyze.program import _parse_cached
from sctc.paths import skills_dir
from sctc.verify import check_file

LONG_SKILL = "long_skill.sct"


def cold_parse_ms(path: Path, repeat: int = 15) -> float:
    """Median time [ms] to check a file with every cache cleared (the grammar excepted)."""
    check_file(path)  # build the Lark parser once: a process cost, not a per-file one
    ts = []
    for _ in range(repeat):
        _parse_cached.cache_clear()
        t0 = time.perf_counter()
        res = check_file(path)
        ts.append((time.perf_counter() - t0) * 1e3)
        assert res.ok, res.diagnostics
    return statistics.median(ts)


def frontend_bench(repeat: int = 15) -> dict:
    path = _long_skill()
    return {
        "file": path.name,
        "lines": len(path.read_text().splitlines()),
        "parse_ms": cold_parse_ms(path, repeat),
    }


def _long_skill() -> Path:
    here = Path(__file__).resolve().parents[2] / "tests" / "fixtures" / "valid" / LONG_SKILL
    return here if here.exists() else skills_dir() / "pour_water.sct"


def bundled() -> list[Path]:
    return sorted(p for p in skills_dir().glob("*.sct"))


def skills_bench(quick: bool = False, progress: Callable[[str], None] | None = None) -> dict:
    out: dict = {}
    bench_skill: Callable[..., dict] | None
    try:
        from sctc.bench.skill_steps import bench_skill
    except ImportError:  # the runtime is not installed: front-end numbers only
        bench_skill = None
    for path in bundled():
        if progress:
            progress(f"skills.{path.stem}")
        entry: dict = {
            "lines": len(path.read_text().splitlines()),
            "parse_ms": cold_parse_ms(path, 5 if quick else 15),
        }
        res = check_file(path)
        if bench_skill is not None and res.skill is not None:
            try:
                entry.update(bench_skill(res.skill, n_steps=600 if quick else 8000))
            except Exception as exc:  # noqa: BLE001 - a bench failure is reported, not fatal
                entry["error"] = f"{type(exc).__name__}: {exc}"
        out[path.stem] = entry
    return out
