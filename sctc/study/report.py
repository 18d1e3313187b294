"""``sctc study --report DIR``: one HTML page with the study's table beside the paper's
Table I, per-cell strip plots of completion times (failures drawn at their timeout),
outcome bars, the completion curves (Kaplan-Meier, failures censored) and the manual /
shared ratios. Plots are inline SVG: the page is one self-contained file."""

from __future__ import annotations

import html
import io
import json
from pathlib import Path

from sctc.stats import censored_times, kaplan_meier, trial_timeout
from sctc.study.results import _clean
from sctc.study.table import HEAD, PAPER, paper_note, rows
from sctc.study.trials import CONTROLS

_COLORS = {
    "success": "#2e7d32",
    "timeout": "#f9a825",
    "safety": "#c62828",
    "joint_limit": "#6a1b9a",
    "abort": "#37474f",
    "terminal": "#8d6e63",
    "error": "#000000",
    "simulation": "#1565c0",
}


def _svg(fig) -> str:
    import matplotlib.pyplot as plt

    buf = io.StringIO()
    fig.savefig(buf, format="svg", bbox_inches="tight")
    plt.close(fig)
    s = buf.getvalue()
    return s[s.index("<svg") :]


def _cells(result: dict) -> list[tuple[str, str, str, list[dict]]]:
    out = []
    recs = result.get("trials", [])
    for task in result["tasks"]:
        for control in CONTROLS:
            profs = sorted(
                {r["profile"] for r in recs if r["task"] == task and r["control"] == control}
            )
            for p in profs:
                rs = [
                    r
                    for r in recs
                    if r["task"] == task and r["control"] == control and r["profile"] == p
                ]
                out.append((task, control, p, rs))
    return out


def _strip(result: dict) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    cells = _cells(result)
    fig, ax = plt.subplots(figsize=(max(6, 0.9 * len(cells) + 2), 3.6))
    rng = np.random.default_rng(0)
    for i, (*_, rs) in enumerate(cells):
        times = censored_times(rs)
        for r, t in zip(rs, times):
            ok = bool(r.get("success"))
            x = i + rng.uniform(-0.18, 0.18)
            col = _COLORS.get(r["reason"], "#555")
            ax.scatter(x, t, s=22, color=col if ok else "none", edgecolors=col, linewidths=1.2)
        ok_t = [t for r, t in zip(rs, times) if r.get("success")]
        if ok_t:
            ax.hlines(np.median(ok_t), i - 0.3, i + 0.3, color="k", lw=1.5)
    ax.set_xticks(range(len(cells)))
    ax.set_xticklabels([f"{t}\n{c}\n{p}" for t, c, p, _ in cells], fontsize=7)
    ax.set_ylabel("completion time [s]")
    ax.set_title(
        "Every trial: filled = success (bar: median), hollow = failure at its timeout", fontsize=9
    )
    return _svg(fig)


def _outcomes(result: dict) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cells = _cells(result)
    reasons = sorted(
        {r["reason"] for *_, rs in cells for r in rs}, key=lambda k: (k != "success", k)
    )
    fig, ax = plt.subplots(figsize=(max(6, 0.9 * len(cells) + 2), 3.0))
    bottom = [0] * len(cells)
    for why in reasons:
        n = [sum(r["reason"] == why for r in rs) for *_, rs in cells]
        ax.bar(range(len(cells)), n, bottom=bottom, color=_COLORS.get(why, "#777"), label=why)
        bottom = [b + k for b, k in zip(bottom, n)]
    ax.set_xticks(range(len(cells)))
    ax.set_xticklabels([f"{t}\n{c}\n{p}" for t, c, p, _ in cells], fontsize=7)
    ax.set_ylabel("trials")
    ax.legend(fontsize=7, ncol=len(reasons), loc="upper center", bbox_to_anchor=(0.5, 1.18))
    return _svg(fig)


def _curves(result: dict) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tasks = list(result["tasks"])
    fig, axes = plt.subplots(1, len(tasks), figsize=(4 * len(tasks), 3.0), squeeze=False)
    for ax, task in zip(axes[0], tasks):
        for t, c, p, rs in _cells(result):
            if t != task:
                continue
            km = kaplan_meier(rs)
            xs = [x for x, _ in km]
            ys = [1.0 - y for _, y in km]
            cap = max([trial_timeout(r, 0.0) for r in rs] + xs)
            ax.step(
                [*xs, cap],
                [*ys, ys[-1]],
                where="post",
                ls="-" if c == "shared" else "--",
                label=f"{c} {p}",
            )
        ax.set_title(task, fontsize=9)
        ax.set_xlabel("time [s]")
        ax.set_ylim(0, 1.02)
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("share of trials done")
    return _svg(fig)


def _j(xs) -> str:
    return html.escape(", ".join(str(x) for x in (xs or [])))


def _table(head, body) -> str:
    h = "".join(f"<th>{html.escape(c)}</th>" for c in head)
    b = "".join(
        "<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>" for r in body
    )
    return f"<table><thead><tr>{h}</tr></thead><tbody>{b}</tbody></table>"


def _timing(tm: dict | None) -> str:
    """The run's own cost, as a paragraph ('' for a result without it)."""
    if not tm:
        return ""
    return (
        f"<p>This run: {tm['trials_run']} trial(s) in {tm['wall_time_s'] / 60:.1f} min of wall"
        f" time, {tm['cpu_time_s']:.0f} s of CPU; the episodes themselves"
        f" {tm['episodes_wall_time_s']:.0f} s of wall time.</p>"
    )


def render(result: dict) -> str:
    """The report's HTML."""
    cfg = result.get("config", {})
    paper = [(t, c, paper_note(t, c)) for t in PAPER for c in CONTROLS]
    comps = []
    for task, by_prof in result.get("comparisons", {}).items():
        for prof, c in by_prof.items():
            ra, rs = c.get("time_ratio_all"), c.get("time_ratio_successes")
            comps.append(
                (
                    task,
                    prof,
                    "-" if not ra else f"{ra[0]:.2f}x [{ra[1]:.2f}-{ra[2]:.2f}]",
                    "-" if not rs else f"{rs[0]:.2f}x [{rs[1]:.2f}-{rs[2]:.2f}]",
                    f"{100 * c['success_rate_difference']:+.0f} pts",
                )
            )
    fails = []
    for task, by_control in result["tasks"].items():
        for control, s in by_control.items():
            for why, n in sorted(s.get("failures_by_phase", {}).items()):
                fails.append((task, control, why, n))
    style = (
        "body{font-family:sans-serif;max-width:1200px;margin:2em auto;color:#222}"
        "table{border-collapse:collapse;margin:1em 0;font-size:13px}"
        "td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
        "th{background:#f3f3f3}.row{display:flex;gap:2em;flex-wrap:wrap}"
    )
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'><title>sctc study</title>",
        f"<style>{style}</style></head><body>",
        "<h1>Pilot study in simulation</h1>",
        f"<p>{cfg.get('trials')} trial(s) per cell; users {_j(cfg.get('profiles'))};"
        f" controls {_j(cfg.get('controls'))}; seeds from {cfg.get('seed')};"
        f" vary {cfg.get('vary')}; backend {_j([cfg.get('backend')])}. Times are "
        "simulated seconds. Every trial counts: success rates carry 95 % Wilson intervals; "
        "<em>all</em> is the median with each failure counted at its timeout.</p>",
        _timing(result.get("timing")),
        "<div class='row'><div><h2>This study</h2>",
        _table(HEAD[:-1], [r[:-1] for r in rows(result)]),
        "</div><div><h2>The paper's Table I</h2>",
        _table(("task", "control", "reported"), paper),
        "</div></div>",
        "<h2>Manual against shared control</h2>",
        _table(
            (
                "task",
                "user",
                "time ratio, every trial [95 % CI]",
                "time ratio, successes [95 % CI]",
                "success rate difference",
            ),
            comps,
        ),
        "<h2>Completion times</h2>",
        _strip(result),
        "<h2>Outcomes</h2>",
        _outcomes(result),
        "<h2>Completion curves (Kaplan-Meier, failures censored at the timeout)</h2>",
        _curves(result),
        "<h2>Failures by phase</h2>",
        _table(("task", "control", "reason in phase", "trials"), fails),
        "</body></html>",
    ]
    return "\n".join(parts)


def write_report(result: dict, out_dir: str | Path) -> Path:
    """``DIR/index.html`` and ``DIR/study.json`` (every record); returns the page's path."""
    d = Path(out_dir)
    d.mkdir(parents=True, exist_ok=True)
    (d / "study.json").write_text(json.dumps(_clean(result), indent=1, default=float))
    page = d / "index.html"
    page.write_text(render(result))
    return page
