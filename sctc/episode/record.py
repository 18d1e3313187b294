"""Episode recording: the 100 Hz columnar log, the event list and the metrics files."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from sctc.geometry.spatial import rpy, yaw_of

LOG_COLUMNS: tuple[str, ...] = (
    "t",
    "phase_index",
    "user",
    "target_pos",
    "target_rpy",
    "ipol_pos",
    "ipol_rpy",
    "meas_pos",
    "meas_rpy",
    "base",
    "wrench",
    "mode",
    "liquid_in_target",
    "switch_mode",
)


class Recorder:
    """Collects rows at the log rate and writes ``log.npz``, ``events.json``, ``metrics.json``.
    ``keep=False``: :meth:`row` keeps nothing (no one reads the rows); events are kept."""

    def __init__(self, phase_names: tuple[str, ...], keep: bool = True) -> None:
        self.phase_names = phase_names
        self.keep = keep
        self.rows: dict[str, list] = {k: [] for k in LOG_COLUMNS}
        self.events: list[dict] = []

    def row(
        self,
        t: float,
        phase_index: int,
        user: tuple[float, ...],
        H_tar: np.ndarray,
        H_cmd: np.ndarray,
        H_tcp: np.ndarray,
        H_chair: np.ndarray,
        wrench: np.ndarray,
        mode: int,
        liquid: float,
        switch_mode: bool = False,
    ) -> None:
        if not self.keep:
            return
        r = self.rows
        r["t"].append(t)
        r["phase_index"].append(phase_index)
        r["user"].append(user)
        for key, H in (("target", H_tar), ("ipol", H_cmd), ("meas", H_tcp)):
            r[f"{key}_pos"].append(H[:3, 3].copy())
            r[f"{key}_rpy"].append(tuple(rpy(H[:3, :3]).tolist()))
        r["base"].append((H_chair[0, 3], H_chair[1, 3], yaw_of(H_chair)))
        r["wrench"].append(np.asarray(wrench, dtype=float).copy())
        r["mode"].append(mode)
        r["liquid_in_target"].append(liquid)
        r["switch_mode"].append(int(switch_mode))

    def event(self, t: float, kind: str, phase: str, detail: str = "") -> None:
        self.events.append(
            {"t": round(float(t), 4), "kind": kind, "phase": phase, "detail": detail}
        )

    def arrays(self) -> dict[str, np.ndarray]:
        out = {}
        for k, v in self.rows.items():
            dtype = int if k in ("phase_index", "mode", "switch_mode") else float
            shape: tuple[int, ...] = {"user": (0, 4), "wrench": (0, 6), "base": (0, 3)}.get(
                k, (0, 3)
            )
            if k in ("t", "phase_index", "mode", "liquid_in_target", "switch_mode"):
                shape = (0,)
            out[k] = np.asarray(v, dtype=dtype) if v else np.zeros(shape, dtype=dtype)
        out["phase_names"] = np.asarray(self.phase_names, dtype=str)
        return out

    def write(self, out_dir: Path, metrics: dict) -> Path:
        out_dir.mkdir(parents=True, exist_ok=True)
        log = out_dir / "log.npz"
        # by name, each a keyword of its own (savez's stubs would match them to allow_pickle)
        arrays: dict[str, Any] = self.arrays()
        np.savez_compressed(log, **arrays)
        (out_dir / "events.json").write_text(json.dumps(self.events, indent=1) + "\n")
        (out_dir / "metrics.json").write_text(json.dumps(metrics, indent=2) + "\n")
        return log
