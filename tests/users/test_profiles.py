"""Device profiles: deadzone, reaction delay, noise, dropouts, reproducibility."""

from __future__ import annotations

import numpy as np
import pytest

from sctc.users import PROFILES, SEMG, SPACEMOUSE, get_profile
from sctc.users.interface import InputModel


def run(profile, signal, seconds=20.0, dt=0.001, seed=0):
    m = InputModel(profile, 3, np.random.default_rng(seed))
    ts = np.arange(0, seconds, dt)
    return ts, np.array([m(t, signal(t), False)[0] for t in ts])


def test_deadzone_zeroes_small_deflections():
    quiet = SPACEMOUSE.__class__(**{**SPACEMOUSE.__dict__, "noise_std": 0.0, "crosstalk": 0.0})
    _, out = run(quiet, lambda t: np.array([0.04, -0.03, 0.5]), seconds=1.0)
    assert np.all(out[:, :2] == 0) and np.all(out[-1, 2] > 0.4)


@pytest.mark.parametrize("profile", [SPACEMOUSE, SEMG])
def test_reaction_delay(profile):
    _, out = run(profile, lambda t: np.array([0, 0, 1.0 if t >= 1.0 else 0.0]), seconds=3.0)
    ts = np.arange(0, 3.0, 0.001)
    onset = ts[np.argmax(np.abs(out[:, 2]) > 0.2)]
    assert onset >= 1.0 + profile.delay_s - 0.011
    if profile is SPACEMOUSE:
        assert onset == pytest.approx(1.2, abs=0.02)


def test_spacemouse_noise_is_small_semg_strong():
    _, sm = run(SPACEMOUSE, lambda t: np.array([0.5, 0, 0]))
    _, se = run(SEMG, lambda t: np.array([0.5, 0, 0]))
    assert np.std(sm[2000:, 0]) < 0.03
    assert np.std(se[2000:, 0]) > 0.05
    # crosstalk: the other channels move under sEMG
    assert np.mean(np.abs(se[2000:, 1:])) > np.mean(np.abs(sm[2000:, 1:]))


def test_semg_dropouts_and_throughput():
    ts, out = run(SEMG, lambda t: np.array([1.0, 0, 0]), seconds=200.0, dt=0.005)
    lost = np.all(out == 0, axis=1)
    rate, dur = SEMG.dropout_rate_hz, SEMG.dropout_s
    expect = rate * dur / (1 + rate * dur)
    assert expect / 2 < lost.mean() < expect * 2
    assert np.max(out[:, 0]) < 1.0  # lower throughput than full deflection
    assert np.mean(out[~lost, 0]) == pytest.approx(SEMG.gain, abs=0.15)


def test_reproducible_from_seed():
    a = run(SEMG, lambda t: np.array([0.3, 0.1, -0.2]), seconds=2.0, seed=7)[1]
    b = run(SEMG, lambda t: np.array([0.3, 0.1, -0.2]), seconds=2.0, seed=7)[1]
    c = run(SEMG, lambda t: np.array([0.3, 0.1, -0.2]), seconds=2.0, seed=8)[1]
    assert np.array_equal(a, b) and not np.array_equal(a, c)


def test_outputs_stay_in_range():
    _, out = run(SEMG, lambda t: np.array([5.0, -5.0, 1.0]), seconds=5.0)
    assert np.all(np.abs(out) <= 1.0) and np.isfinite(out).all()


def test_profiles_registry():
    assert set(PROFILES) == {"spacemouse", "semg"}
    with pytest.raises(KeyError, match="spacemouse"):
        get_profile("joystick")
    with pytest.raises(ValueError, match="gain"):
        SPACEMOUSE.__class__(**{**SPACEMOUSE.__dict__, "gain": 0.0})
