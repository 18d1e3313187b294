"""Manual control's per-cycle law, compiled: the target rides with the chair, then the
current mode moves it (or the chair) by the user's channels.

One CasADi function, ``sctc_manual``, evaluated by ``ManualControl.step``
(``sctc.episode.manual``) through ``Function.buffer()`` and by the compiled manual cycle
(``sctc/native/cycle.cpp``) through its generated C: the two paths run the same code and
agree to the last bit.
"""

from __future__ import annotations

import casadi as ca

from sctc.control.compiled import _clip, _exp3

# the packed ``cfg`` input, in order
MANUAL_CFG = (
    "live",  # 1: the channels act (no dead time, no mode switch this cycle)
    "ride",  # 1: the target rides with the chair from HCpt to HCt
    "translation",  # the mode, one-hot (``fingers`` moves nothing)
    "rotation",
    "wheelchair",
    "linear_rate",  # [m/s] per unit channel
    "angular_rate",  # [rad/s]
    "drive_rate",  # [m/s] the chair, forward
    "yaw_rate",  # [rad/s] the chair, turning
    "dt",  # [s]
)


def build_manual() -> ca.Function:
    """``sctc_manual(Ht, HCt, HCpt, u, cfg) -> (Hn, base)``.

    ``Ht``: the target, ``HCt``/``HCpt``: the chair now and one cycle ago (4x4 world poses,
    bound as C-ordered numpy arrays, which CasADi sees transposed); ``u``: the 3 channels
    (clipped to [-1, 1] here); ``cfg``: :data:`MANUAL_CFG`. ``Hn``: the new target (numpy's
    order), ``base``: the chair's command (forward [m/s], yaw rate [rad/s]); zero unless
    the wheelchair mode is live.
    """
    Ht = ca.SX.sym("Ht", 4, 4)
    HCt = ca.SX.sym("HCt", 4, 4)
    HCpt = ca.SX.sym("HCpt", 4, 4)
    u = ca.SX.sym("u", 3)
    cfg = ca.SX.sym("cfg", len(MANUAL_CFG))
    c = {n: cfg[i] for i, n in enumerate(MANUAL_CFG)}
    H, HC, HCp = Ht.T, HCt.T, HCpt.T
    R, p = H[:3, :3], H[:3, 3]
    Rc = HC[:3, :3]
    # the ride: H <- HC inv(HCp) H, the inverse of a rigid motion written out
    dR = Rc @ HCp[:3, :3].T
    dp = HC[:3, 3] - dR @ HCp[:3, 3]
    ride = c["ride"] > 0.5
    R = ca.if_else(ride, dR @ R, R)
    p = ca.if_else(ride, dR @ p + dp, p)
    uc = _clip(u, -1.0, 1.0)
    live = c["live"] > 0.5
    dt = c["dt"]
    moved = p + (Rc @ uc) * (c["linear_rate"] * dt)
    p = ca.if_else(ca.logic_and(live, c["translation"] > 0.5), moved, p)
    w = (Rc @ uc) * (c["angular_rate"] * dt)
    R = ca.if_else(ca.logic_and(live, c["rotation"] > 0.5), _exp3(w) @ R, R)
    drive = ca.vertcat(uc[0] * c["drive_rate"], uc[1] * c["yaw_rate"])
    base = ca.if_else(ca.logic_and(live, c["wheelchair"] > 0.5), drive, ca.DM.zeros(2))
    Hn = ca.vertcat(ca.horzcat(R, p), ca.DM([[0.0, 0.0, 0.0, 1.0]]))
    return ca.Function(
        "sctc_manual",
        [Ht, HCt, HCpt, u, cfg],
        [ca.densify(Hn.T), ca.densify(base)],
        ["Ht", "HCt", "HCpt", "u", "cfg"],
        ["Hn", "base"],
    )
