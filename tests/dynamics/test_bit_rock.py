"""The RGD bit–rock law and its bottom-hole profile (WELLBORE.md §6)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numba import njit

from drillstem.dynamics.bit_rock import (
    ELL,
    EPS,
    GAMMA,
    MU,
    SIGMA,
    ZETA,
    A,
    depth_of_cut,
    initial_profile,
    profile_advance,
    rgd_axial,
    rgd_torque,
)

# Richard, Germay and Detournay (2007) orders of magnitude; a = 0.108 m (8½ in bit), 4 blades
PARAMS = np.array([0.108, 4, 60e6, 0.6, 60e6, 1.0, 0.6, 1.2e-3, 1e-4, 0.1 * math.pi / 30])


@njit(cache=True)
def _drill(profile, state, params, speed, omega, dt, steps, x0, phi0):
    """Prescribed motion x = x0 + V t, φ = φ0 + Ω t: depth of cut, W and T at every step."""
    out = np.zeros((steps, 3))
    x_old, phi_old = x0, phi0
    for n in range(1, steps + 1):
        x = x0 + speed * n * dt
        phi = phi0 + omega * n * dt
        d, _ = depth_of_cut(profile, params[1], phi, x, int(state[0]), state[1])
        weight, _, _, w_f = rgd_axial(d, speed, params)
        torque, _ = rgd_torque(d, w_f, omega, params)
        out[n - 1] = d, weight, torque
        profile_advance(profile, params[1], phi_old, phi, x_old, x, state)
        x_old, phi_old = x, phi
    return out


@pytest.mark.parametrize("speed, rpm", [(0.005, 60.0), (0.02, 120.0), (0.001, 200.0)])
def test_steady_drilling(speed, rpm):
    """Constant V and Ω, started from a flat bottom: after the first revolution the depth of cut
    is 2πV/Ω (to rounding: the profile is linear in angle and both interpolations are exact),
    and E = 2T/(a²d), S = W/(ad) satisfy E = (1 − μγζ)ε + μγS to 1e-6."""
    omega = rpm * math.pi / 30
    dt = 1e-4
    profile = np.zeros(720)
    steps = int(3 * 2 * math.pi / omega / dt)
    out = _drill(profile, np.array([-1.0, 0.0]), PARAMS, speed, omega, dt, steps, 0.0, 0.0)
    late = out[steps // 2 :]
    d = 2 * math.pi * speed / omega
    assert np.max(np.abs(late[:, 0] - d)) <= 1e-9 * d
    a = PARAMS[A]
    E = 2 * late[:, 2] / (a * a * late[:, 0])
    S = late[:, 1] / (a * late[:, 0])
    mgz = PARAMS[MU] * PARAMS[GAMMA] * PARAMS[ZETA]
    expected = (1 - mgz) * PARAMS[EPS] + PARAMS[MU] * PARAMS[GAMMA] * S
    assert np.max(np.abs(E - expected) / expected) <= 1e-6


def test_initial_profile_is_steady_drilling():
    """The profile the run starts from: steady drilling at d₀ with the bit at x = 0, angle 0."""
    d0 = 0.004
    omega = 10.0
    speed = d0 * omega / (2 * math.pi)
    profile, state = initial_profile(PARAMS, d0)
    d, _ = depth_of_cut(profile, PARAMS[1], 0.0, 0.0, int(state[0]), state[1])
    assert d == pytest.approx(d0, rel=1e-12)
    out = _drill(profile, state, PARAMS, speed, omega, 1e-4, 4000, 0.0, 0.0)
    assert np.max(np.abs(out[:, 0] - d0)) <= 1e-9 * d0


def test_bit_bounce_and_stick():
    """The bit lifted above the rock (d ≤ 0): no force, no torque (bounce). At rest on the rock
    the wear flats carry ½σaℓ (the regularised step at V = 0) and the torque vanishes."""
    assert rgd_axial(-1e-4, 0.01, PARAMS) == (0.0, 0.0, 0.0, 0.0)
    assert rgd_torque(0.0, 1.0, 10.0, PARAMS) == (0.0, 0.0)
    weight, _, _, w_f = rgd_axial(1e-3, 0.0, PARAMS)
    contact = PARAMS[SIGMA] * PARAMS[A] * PARAMS[ELL]
    assert w_f == pytest.approx(0.5 * contact)
    assert weight == pytest.approx(PARAMS[ZETA] * PARAMS[EPS] * PARAMS[A] * 1e-3 + 0.5 * contact)
    assert rgd_torque(1e-3, w_f, 0.0, PARAMS)[0] == 0.0


def test_profile_keeps_the_rock_after_a_bounce():
    """After the bit lifts, the rock surface (not its old position) counts: a blade passing
    above the rock leaves it as it was."""
    profile = np.full(720, 0.01)
    state = np.array([-1.0, 0.0])
    sector = 2 * math.pi / PARAMS[1]
    profile_advance(profile, PARAMS[1], 0.0, sector, 0.0, 0.0, state)  # bit above: rock stays
    assert np.all(profile == 0.01)
    profile_advance(profile, PARAMS[1], sector, 2 * sector, 0.02, 0.02, state)  # cuts deeper
    assert np.all(profile == 0.02)
