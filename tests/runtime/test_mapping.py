"""The phase's input mapping shown to the user: one compiled call gives the finite
differences of ``hmap`` (one unit of each channel) that the mapping is defined by."""

from __future__ import annotations

import numpy as np
import pytest

from sctc.geometry.buffers import bind as bind_buffers
from sctc.runtime import UserInput
from sctc.runtime.mapping import phase_mapping, twist


def _by_hand(rt) -> np.ndarray:
    """The definition: ``hmap`` with each channel at 1 in turn, against all at 0, as twists."""
    fn = rt.skill.phases[rt.phase_index].functions["hmap"]
    H, P, out = rt.H_prev.copy(), rt.P.copy(), np.zeros(16)
    _, call = bind_buffers(fn, (H, P), (out,))
    n = rt.layout.n_channels
    P[:n] = 0.0
    call()
    base = out.reshape(4, 4, order="F").copy()
    M = np.zeros((6, n))
    for i in range(n):
        P[:n] = 0.0
        P[i] = 1.0
        call()
        M[:, i] = twist(base, out.reshape(4, 4, order="F").copy(), rt.cfg.dt)
    return M


@pytest.mark.parametrize("which", ["pour_bound", "door_bound"])
def test_the_compiled_mapping_is_the_finite_differences(which, request):
    """In every phase, from poses about the start and along a run."""
    rt = request.getfixturevalue(which)
    rng = np.random.default_rng(2)
    peak = 0.0
    H0 = rt.H_prev.copy()
    for k in range(60):
        rt.step(UserInput(tuple(rng.uniform(-1, 1, rt.layout.n_channels)), False))
        rt.phase_index = k % len(rt.skill.phases)  # each phase's mapping, wherever it is
        if k % 2:  # a pose turned and moved about the start
            H = exp6(H0, rng.normal(scale=(0.05,) * 3 + (0.4,) * 3))
            rt.H_prev[:] = H.ravel(order="F")
        M = phase_mapping(rt)
        assert M.shape == (6, rt.layout.n_channels)
        np.testing.assert_allclose(M, _by_hand(rt), rtol=1e-12, atol=1e-9)
        peak = max(peak, float(np.abs(M).max()))
    assert peak > 0.01  # channels that move the hand


def exp6(H: np.ndarray, d: np.ndarray) -> np.ndarray:
    """``H`` moved by ``d[:3]`` [m] and turned by the rotation vector ``d[3:]`` [rad]."""
    from sctc.geometry.spatial import retract

    return retract(H.reshape(4, 4, order="F"), d)
