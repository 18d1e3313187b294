"""The report of a run: one self-contained HTML file with the metrics, the FSM diagram with
the phases visited and the time spent in each, the plots and the events."""

from __future__ import annotations

import base64
import html
import json
from pathlib import Path

from sctc import ir
from sctc.plots import load_log, phase_times, plot_paths, plot_timeline

METRIC_UNITS = {
    "completion_time_s": "s",
    "input_effort": "",
    "max_constraint_violation": "m or rad",
}


def _img(path: Path) -> str:
    data = base64.b64encode(path.read_bytes()).decode()
    return f'<img alt="{html.escape(path.stem)}" src="data:image/png;base64,{data}">'


def write_report(
    out_dir: str | Path,
    skill: ir.Skill | None = None,
    title: str = "",
    source: str = "",
    source_name: str = "",
) -> Path:
    """Write ``paths.png``, ``timeline.png`` and ``report.html`` into ``out_dir``."""
    from sctc.viz import build_graph, to_html

    out = Path(out_dir)
    log = load_log(out / "log.npz")
    metrics = (
        json.loads((out / "metrics.json").read_text()) if (out / "metrics.json").exists() else {}
    )
    events = json.loads((out / "events.json").read_text()) if (out / "events.json").exists() else []
    paths = plot_paths(log, out / "paths.png", title)
    timeline = plot_timeline(log, out / "timeline.png", title)
    e = html.escape
    rows = "".join(f"<tr><th>{e(k)}</th><td>{e(_fmt(v))}</td></tr>" for k, v in metrics.items())
    ev_rows = "".join(
        f"<tr><td>{float(x.get('t', 0)):.3f}</td><td>{e(str(x.get('kind', '')))}</td>"
        f"<td>{e(str(x.get('phase', '')))}</td><td>{e(str(x.get('detail', '')))}</td></tr>"
        for x in events[:500]
    )
    extra = (
        f"<h2>Run</h2><table>{rows}</table>"
        f"<h2>End-effector paths</h2>{_img(paths)}"
        f"<h2>Timeline</h2>{_img(timeline)}"
        f"<h2>Events</h2><table><tr><th>t [s]</th><th>kind</th><th>phase</th>"
        f"<th>detail</th></tr>{ev_rows}</table>"
    )
    if skill is not None:
        times = metrics.get("phase_times_s") or phase_times(log)
        page = to_html(build_graph(skill, times), source, source_name, extra=extra)
    else:
        page = (
            f"<!doctype html><html><head><meta charset='utf-8'><title>{e(title)}</title>"
            f"</head><body><h1>{e(title)}</h1>{extra}</body></html>"
        )
    path = out / "report.html"
    path.write_text(page, encoding="utf-8")
    return path


def _fmt(v) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, dict):
        return ", ".join(f"{k}: {_fmt(x)}" for k, x in v.items())
    return str(v)
