"""The per-cycle control algebra compiled to CasADi SX and evaluated through ``buffer()``.

Same laws as ``interpolator``, ``impedance``, ``whole_body``, ``hand`` and ``observer`` (those
numpy versions are the readable reference; tests check the two agree). Calling a CasADi
function from numpy costs ~40 us in conversions; binding numpy arrays once to a
``Function.buffer()`` brings a cycle down to ~1 us of evaluation.

Matrix inputs are bound as C-ordered numpy arrays, which CasADi (column-major) sees
transposed; the functions undo that, so callers simply copy numpy matrices in.
"""

from __future__ import annotations

import hashlib
import logging
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import casadi as ca
import numpy as np

from sctc.geometry.buffers import bind

_LOG = logging.getLogger("sctc.control.compiled")

N_BASE, N_ARM, N_HAND = 3, 7, 15

# index layout of the packed inputs
LIM = ("v_lin", "a_lin", "v_ang", "a_ang", "gain")
WB = (
    "lo_x",
    "lo_y",
    "lo_z",
    "hi_x",
    "hi_y",
    "hi_z",
    "enabled",
    "hold",
    "heading",
    "px",
    "py",
    "prev_v",
    "prev_w",
    "gain",
    "heading_gain",
    "v_max",
    "w_max",
    "a_max",
    "wa_max",
)


def _log3(R: ca.SX) -> ca.SX:
    w = ca.vertcat(R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1])
    s = 0.5 * ca.sqrt(ca.sumsqr(w))
    c = 0.5 * (R[0, 0] + R[1, 1] + R[2, 2] - 1.0)
    th = ca.atan2(s, c)
    return ca.if_else(s > 1e-9, th / (2.0 * ca.fmax(s, 1e-12)), 0.5) * w


def _exp3(w: ca.SX) -> ca.SX:
    th2 = ca.sumsqr(w)
    th = ca.sqrt(th2)
    K = ca.skew(w)
    a = ca.if_else(th > 1e-6, ca.sin(th) / ca.fmax(th, 1e-12), 1.0 - th2 / 6.0)
    b = ca.if_else(th > 1e-6, (1.0 - ca.cos(th)) / ca.fmax(th2, 1e-24), 0.5 - th2 / 24.0)
    return ca.SX.eye(3) + a * K + b * (K @ K)


def _approach(err, vel, vmax, amax, k, dt):
    dist = ca.sqrt(ca.sumsqr(err))
    speed = ca.fmin(vmax, ca.fmin(ca.sqrt(2.0 * amax * dist), k * dist))
    v_des = ca.if_else(dist > 1e-12, speed / ca.fmax(dist, 1e-12), 0.0) * err
    dv = v_des - vel
    n = ca.sqrt(ca.sumsqr(dv))
    lim = amax * dt
    return vel + ca.if_else(n > lim, lim / ca.fmax(n, 1e-12), 1.0) * dv


def _clip(x, lo, hi):
    return ca.fmin(ca.fmax(x, lo), hi)


def _hand_idx() -> list[int]:
    from sctc.robot import HAND_ACTUATED, ROBOT_JOINTS

    return [ROBOT_JOINTS.index(n) for n in HAND_ACTUATED]


def build_law(
    dt: float,
    regularization: float,
    hand_damping: float,
    nv: int = N_BASE + N_ARM + 20,
    hand_idx: tuple[int, ...] | None = None,
) -> ca.Function:
    """Interpolator + impedance + whole-body + hand in one function (see module doc).

    ``q``, ``v`` and ``g`` are the robot's whole configuration [rad, m], velocity and gravity
    torques (``nv`` each, ``ROBOT_JOINTS`` order); the law picks the arm's and, at
    ``hand_idx``, the actuated hand joints' entries itself, so callers copy whole vectors.
    """
    hidx = list(hand_idx) if hand_idx is not None else _hand_idx()
    Ht = ca.SX.sym("Ht", 4, 4)
    Jt = ca.SX.sym("Jt", N_BASE + N_ARM, 6)
    vfull = ca.SX.sym("v", nv)
    v = vfull[: N_BASE + N_ARM]
    IPt = ca.SX.sym("IPt", 4, 4)
    ipv = ca.SX.sym("ipv", 6)
    HTt = ca.SX.sym("HTt", 4, 4)
    gains = ca.SX.sym("gains", 14)
    qfull = ca.SX.sym("q", nv)
    qa = qfull[N_BASE : N_BASE + N_ARM]
    qn = ca.SX.sym("qn", N_ARM)
    gfull = ca.SX.sym("g", nv)
    ga = gfull[N_BASE : N_BASE + N_ARM]
    lim = ca.SX.sym("lim", len(LIM) + N_ARM)
    HCt = ca.SX.sym("HCt", 4, 4)
    wb = ca.SX.sym("wb", len(WB))
    hand = ca.SX.sym("hand", 2 * N_HAND)  # joint targets [rad], stiffness [N*m/rad]
    hand_lim = ca.SX.sym("hand_lim", N_HAND)

    H, J, IP, HT, HC = Ht.T, Jt.T, IPt.T, HTt.T, HCt.T
    L = dict(zip(LIM, ca.vertsplit(lim[: len(LIM)]), strict=True))
    tau_lim = lim[len(LIM) :]
    # ---- interpolator
    vl = _approach(HT[:3, 3] - IP[:3, 3], ipv[:3], L["v_lin"], L["a_lin"], L["gain"], dt)
    R_ip = IP[:3, :3]
    wr = _approach(_log3(HT[:3, :3] @ R_ip.T), ipv[3:], L["v_ang"], L["a_ang"], L["gain"], dt)
    p_d = IP[:3, 3] + vl * dt
    R_d = _exp3(wr * dt) @ R_ip
    H_d = ca.vertcat(ca.horzcat(R_d, p_d), ca.DM([[0.0, 0.0, 0.0, 1.0]]))
    # ---- impedance
    e = ca.vertcat(p_d - H[:3, 3], _log3(R_d @ H[:3, :3].T))
    ev = ca.vertcat(vl, wr) - J @ v
    el = ca.vertcat(R_d.T @ e[:3], R_d.T @ e[3:])
    evl = ca.vertcat(R_d.T @ ev[:3], R_d.T @ ev[3:])
    fl = gains[:6] * el + gains[6:12] * evl
    F = ca.vertcat(R_d @ fl[:3], R_d @ fl[3:])
    Ja = J[:, N_BASE:]
    t0 = gains[12] * (qn - qa) - gains[13] * v[N_BASE:]
    A = Ja @ Ja.T + regularization * ca.SX.eye(6)
    tau = Ja.T @ F + t0 - Ja.T @ ca.solve(A, Ja @ t0) + ga
    tau = _clip(tau, -tau_lim, tau_lim)
    # ---- whole-body
    W = dict(zip(WB, ca.vertsplit(wb), strict=True))
    Rc = HC[:3, :3]
    pc = Rc.T @ (p_d - HC[:3, 3])
    lo = ca.vertcat(W["lo_x"], W["lo_y"], W["lo_z"])
    hi = ca.vertcat(W["hi_x"], W["hi_y"], W["hi_z"])
    exc = pc - _clip(pc, lo, hi)
    vx, vy = W["gain"] * exc[0], W["gain"] * exc[1]
    yaw = ca.atan2(Rc[1, 0], Rc[0, 0])
    dyaw = yaw - W["heading"]
    w_hold = -W["heading_gain"] * ca.atan2(ca.sin(dyaw), ca.cos(dyaw))
    w_free = vy / W["px"]
    w_des = ca.if_else(W["hold"] > 0.5, w_hold, w_free)
    v_des = ca.if_else(W["hold"] > 0.5, vx, vx + w_free * W["py"])
    w_des = W["enabled"] * _clip(w_des, -W["w_max"], W["w_max"])
    v_des = W["enabled"] * _clip(v_des, -W["v_max"], W["v_max"])
    dv, dw = W["a_max"] * dt, W["wa_max"] * dt
    base = ca.vertcat(
        W["prev_v"] + _clip(v_des - W["prev_v"], -dv, dv),
        W["prev_w"] + _clip(w_des - W["prev_w"], -dw, dw),
    )
    # ---- hand
    hq, hqd, hg = qfull[hidx], vfull[hidx], gfull[hidx]
    hqt, hk = ca.vertsplit(hand, [0, N_HAND, 2 * N_HAND])
    htau = _clip(hk * (hqt - hq) - hand_damping * hqd + hg, -hand_lim, hand_lim)
    return ca.Function(
        "sctc_law",
        [Ht, Jt, vfull, IPt, ipv, HTt, gains, qfull, qn, gfull, lim, HCt, wb, hand, hand_lim],
        [ca.densify(x) for x in (tau, H_d.T, ca.vertcat(vl, wr), base, htau, F)],
        [
            "Ht",
            "Jt",
            "v",
            "IPt",
            "ipv",
            "HTt",
            "gains",
            "q",
            "qn",
            "g",
            "lim",
            "HCt",
            "wb",
            "hand",
            "hand_lim",
        ],
        ["tau", "IPt_next", "ipv_next", "base", "hand_tau", "F"],
    )


def build_observer(
    nv: int, dt: float, gain: float, damping: np.ndarray, eps: float = 1e-3
) -> ca.Function:
    """Momentum observer on the base and arm rows, and the tcp wrench from its arm residual.

    ``Mt``/``Mpt`` are the first ``N_BASE + N_ARM`` rows of the upper-triangular mass matrix
    (now and one step ago), as Pinocchio's ``crba`` leaves them.
    """
    nr = N_BASE + N_ARM
    Mt = ca.SX.sym("Mt", nv, nr)
    Mpt = ca.SX.sym("Mpt", nv, nr)
    v = ca.SX.sym("v", nv)
    tau = ca.SX.sym("tau", nr)
    nle = ca.SX.sym("nle", nr)
    state = ca.SX.sym("state", 2 * nr)
    Jt = ca.SX.sym("Jt", nr, 6)

    def rows(Xt):
        X = ca.triu(Xt.T, True)  # upper triangle of the first nr rows
        sq = X[:, :nr]
        return ca.horzcat(sq + ca.triu(sq, False).T, X[:, nr:])

    M, Mp = rows(Mt), rows(Mpt)
    integral, r = state[:nr], state[nr:]
    rhs = tau - ca.DM(damping[:nr]) * v[:nr] + (M - Mp) @ v / dt - nle + r
    integral = integral + rhs * dt
    r = gain * (M @ v - integral)
    Ja = Jt.T[:, N_BASE:]
    A = Ja @ Ja.T + eps * ca.SX.eye(6)
    F = ca.solve(A, Ja @ r[N_BASE:])
    return ca.Function(
        "sctc_observer",
        [Mt, Mpt, v, tau, nle, state, Jt],
        [ca.densify(ca.vertcat(integral, r)), ca.densify(F)],
        ["Mt", "Mpt", "v", "tau", "nle", "state", "Jt"],
        ["state_next", "F"],
    )


def native(f: ca.Function, cache_dir: Path | None = None) -> ca.Function:
    """``f`` generated to C and compiled with the system C compiler (about 5x faster).

    The shared library is cached under ``cache_dir`` (default: ``<tmp>/sctc-casadi``) by a
    hash of its source, so each law compiles once per machine. Falls back to ``f`` itself
    (interpreted, same results) when no C compiler is available.
    """
    lib = native_library(f, cache_dir)
    return f if lib is None else ca.external(f.name(), str(lib))


def native_library(f: ca.Function, cache_dir: Path | None = None) -> Path | None:
    """The shared library of ``f`` compiled to C (see ``native``), or None without a C
    compiler. It exports ``<name>`` and ``<name>_work``, CasADi's C calling convention."""
    cc = shutil.which("gcc") or shutil.which("cc")
    if cc is None:
        _LOG.info("no C compiler found: %s runs interpreted", f.name())
        return None
    cg = ca.CodeGenerator(f"{f.name()}.c", {"with_header": False})
    cg.add(f)
    source = cg.dump()
    digest = hashlib.sha1(source.encode()).hexdigest()[:16]
    folder = cache_dir or Path(tempfile.gettempdir()) / "sctc-casadi"
    lib = folder / f"{f.name()}_{digest}.so"
    try:
        if not lib.exists():
            folder.mkdir(parents=True, exist_ok=True)
            src = folder / f"{f.name()}_{digest}_{os.getpid()}.c"
            tmp = folder / f"{f.name()}_{digest}_{os.getpid()}.so"
            src.write_text(source)
            try:
                subprocess.run(
                    [cc, "-O1", "-fPIC", "-shared", str(src), "-o", str(tmp)],
                    check=True,
                    capture_output=True,
                )
            finally:
                src.unlink(missing_ok=True)
            os.replace(tmp, lib)  # atomic: parallel processes may compile the same law
        return lib
    except (OSError, subprocess.CalledProcessError) as exc:
        _LOG.info("compiling %s failed (%s): it runs interpreted", f.name(), exc)
        return None


class Buffered:
    """A CasADi function with numpy arrays bound to its inputs and outputs once.

    ``shared`` binds inputs to existing arrays (another function's inputs, say), so one copy
    feeds both.
    """

    def __init__(
        self,
        f: ca.Function,
        in_shapes: list[tuple[int, ...]] | None = None,
        shared: dict[int, np.ndarray] | None = None,
    ) -> None:
        self.f = f
        self.args = [
            np.zeros(in_shapes[i] if in_shapes else f.size_in(i)[::-1]) for i in range(f.n_in())
        ]
        self.res = []
        for i in range(f.n_out()):
            r, c = f.size_out(i)
            self.res.append(np.zeros((c, r)) if c > 1 else np.zeros(r))
        self.args = [a if a.ndim > 1 and a.shape[0] > 1 else a.reshape(-1) for a in self.args]
        for i, arr in (shared or {}).items():
            if arr.shape != self.args[i].shape or not arr.flags["C_CONTIGUOUS"]:
                raise ValueError(f"shared input {i} must be a C-contiguous {self.args[i].shape}")
            self.args[i] = arr
        self._buf, self._eval = bind(f, self.args, self.res)

    def __call__(self) -> list[np.ndarray]:
        self._eval()
        return self.res
