"""Plots of a run, like the paper's Fig. 6-8: end-effector paths, phase timeline, inputs.

They read the columnar ``log.npz`` an episode writes (``t`` [s], ``phase_index``,
``phase_names``, ``user`` (x1..x3, trigger), ``target_pos``, ``meas_pos`` [m], ...).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

PHASE_COLORS = (
    "#1f77b4",
    "#ff7f0e",
    "#2ca02c",
    "#d62728",
    "#9467bd",
    "#8c564b",
    "#e377c2",
    "#7f7f7f",
    "#bcbd22",
    "#17becf",
)


def load_log(path: str | Path) -> dict[str, np.ndarray]:
    with np.load(path, allow_pickle=False) as data:
        return {k: data[k] for k in data.files}


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _phase_segments(log: dict) -> list[tuple[int, int, int]]:
    """(start, end, phase index) runs of constant phase."""
    ph = log["phase_index"].astype(int)
    if ph.size == 0:
        return []
    cuts = np.flatnonzero(np.diff(ph)) + 1
    starts = np.concatenate([[0], cuts])
    ends = np.concatenate([cuts, [ph.size]])
    return [(int(a), int(b), int(ph[a])) for a, b in zip(starts, ends)]


def plot_paths(log: dict, out: Path, title: str = "") -> Path:
    """Top and side views of the commanded and measured end-effector paths (Fig. 6, 8)."""
    plt = _plt()
    names = [str(n) for n in log["phase_names"]]
    tgt, meas = log["target_pos"], log["meas_pos"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    for ax, (i, j, label) in zip(axes, ((0, 1, "top view (x, y)"), (0, 2, "side view (x, z)"))):
        for a, b, p in _phase_segments(log):
            c = PHASE_COLORS[p % len(PHASE_COLORS)]
            ax.plot(tgt[a : b + 1, i], tgt[a : b + 1, j], "--", color=c, lw=1.2)
            ax.plot(meas[a : b + 1, i], meas[a : b + 1, j], "-", color=c, lw=2.0)
        if len(tgt):
            ax.plot(*meas[0, [i, j]], "ko", ms=4)
            ax.annotate("start", meas[0, [i, j]], fontsize=8)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]" if j == 1 else "z [m]")
        ax.set_title(label, fontsize=10)
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
    handles = [
        plt.Line2D([], [], color="k", ls="--", label="commanded"),
        plt.Line2D([], [], color="k", ls="-", lw=2, label="measured"),
    ]
    seen = sorted({p for _, _, p in _phase_segments(log)})
    handles += [
        plt.Line2D([], [], color=PHASE_COLORS[p % len(PHASE_COLORS)], lw=3, label=names[p])
        for p in seen
    ]
    fig.legend(handles=handles, loc="lower center", ncol=min(8, len(handles)), fontsize=8)
    fig.suptitle(title or "end-effector paths")
    fig.tight_layout(rect=(0, 0.08, 1, 0.95))
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def plot_timeline(log: dict, out: Path, title: str = "") -> Path:
    """Phase timeline, the user's inputs and, for pouring, the liquid in the target (Fig. 7)."""
    plt = _plt()
    names = [str(n) for n in log["phase_names"]]
    t = log["t"]
    extra = "liquid_in_target" in log and np.any(log["liquid_in_target"] > 0)
    rows = 3 if extra else 2
    fig, axes = plt.subplots(
        rows,
        1,
        figsize=(11, 1.6 + 1.6 * rows),
        sharex=True,
        gridspec_kw={"height_ratios": [1] + [2] * (rows - 1)},
    )
    ax = axes[0]
    for a, b, p in _phase_segments(log):
        t0, t1 = t[a], t[min(b, len(t) - 1)]
        ax.barh(0, t1 - t0, left=t0, color=PHASE_COLORS[p % len(PHASE_COLORS)], height=0.8)
        if t1 - t0 > 0.04 * max(t[-1], 1e-9):
            ax.text((t0 + t1) / 2, 0, names[p], ha="center", va="center", fontsize=8, color="white")
    ax.set_yticks([])
    ax.set_title(title or "phases", fontsize=10)
    ax = axes[1]
    u = log["user"]
    for k in range(min(3, u.shape[1])):
        ax.plot(t, u[:, k], lw=1, label=f"x{k + 1}")
    if u.shape[1] > 3:
        ax.fill_between(t, 0, u[:, 3], step="post", color="k", alpha=0.15, label="trigger")
    ax.set_ylim(-1.1, 1.1)
    ax.set_ylabel("input")
    ax.legend(loc="upper right", fontsize=8, ncol=4)
    ax.grid(alpha=0.3)
    if extra:
        ax = axes[2]
        ax.plot(t, 100 * log["liquid_in_target"], color="#1f77b4")
        ax.set_ylabel("liquid in target [%]")
        ax.set_ylim(0, 100)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def phase_times(log: dict) -> dict[str, float]:
    """Seconds spent in each phase."""
    names = [str(n) for n in log["phase_names"]]
    t = log["t"]
    out: dict[str, float] = {}
    for a, b, p in _phase_segments(log):
        end = t[b] if b < len(t) else t[-1] + (t[1] - t[0] if len(t) > 1 else 0.0)
        out[names[p]] = out.get(names[p], 0.0) + float(end - t[a])
    return out
