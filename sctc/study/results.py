"""Trial records streamed to a JSON Lines file as they finish, so that a study resumes
where it stopped: a trial whose record is in the file is not run again."""

from __future__ import annotations

import json
import math
from pathlib import Path

from sctc.study.trials import Trial, key_of


def _clean(x):
    if isinstance(x, float) and not math.isfinite(x):
        return None  # JSON has no NaN
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_clean(v) for v in x]
    return x


class ResultsFile:
    """``path``: one JSON object per line, a finished trial each (appended, flushed)."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)

    def done(self) -> dict[tuple, dict]:
        """Records already in the file, by trial key (a torn last line is ignored)."""
        out: dict[tuple, dict] = {}
        if not self.path.exists():
            return out
        for line in self.path.read_text().splitlines():
            try:
                rec = json.loads(line)
                out[key_of(rec)] = rec
            except (json.JSONDecodeError, KeyError, TypeError):
                continue
        return out

    def append(self, rec: dict) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        torn = False
        if self.path.exists() and self.path.stat().st_size:
            with self.path.open("rb") as f:
                f.seek(-1, 2)
                torn = f.read(1) != b"\n"  # a killed study's last line: start a new one
        with self.path.open("a") as f:
            if torn:
                f.write("\n")
            f.write(json.dumps(_clean(rec), sort_keys=True) + "\n")
            f.flush()


def pending(todo: list[Trial], done: dict[tuple, dict]) -> list[Trial]:
    return [t for t in todo if t.key not in done]
