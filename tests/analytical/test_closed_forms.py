"""Consistency checks of the simply supported closed forms in drillstem.analytical."""

import math

import numpy as np
import pytest

from drillstem.analytical import (
    rotating_shaft_rayleigh,
    simply_supported_euler_bernoulli,
    simply_supported_rayleigh,
    simply_supported_timoshenko,
)

# steel pipe, OD 0.127 m, ID 0.095 m, 9 m between supports
E, RHO, NU, K_SHEAR = 2.0e11, 7850.0, 0.3, 0.5
OD, ID, L = 0.127, 0.095, 9.0
AREA = math.pi / 4.0 * (OD**2 - ID**2)
INERTIA = math.pi / 64.0 * (OD**4 - ID**4)
EI, RHO_A, RHO_I = E * INERTIA, RHO * AREA, RHO * INERTIA
KGA = K_SHEAR * E / (2.0 * (1.0 + NU)) * AREA
RHO_J = 2.0 * RHO_I


def test_euler_bernoulli_formula() -> None:
    # exact arithmetic of the textbook formula; 1e-13 allows rounding only
    f = simply_supported_euler_bernoulli(L, EI, RHO_A, count=4)
    n = np.arange(1, 5)
    expected = (n * math.pi / L) ** 2 * math.sqrt(EI / RHO_A) / (2 * math.pi)
    np.testing.assert_allclose(f, expected, rtol=1e-13)
    assert f.shape == (4,)


def test_rayleigh_tends_to_euler_bernoulli() -> None:
    # rhoI -> 0: relative correction ~ rhoI k^2 / rhoA ~ 1e-12 here, so 1e-10 is a safe margin
    eb = simply_supported_euler_bernoulli(L, EI, RHO_A, count=8)
    ray = simply_supported_rayleigh(L, EI, RHO_A, RHO_I * 1e-9, count=8)
    np.testing.assert_allclose(ray, eb, rtol=1e-10)
    np.testing.assert_allclose(
        simply_supported_rayleigh(L, EI, RHO_A, 0.0, count=8), eb, rtol=1e-14
    )
    # with real rotary inertia the Rayleigh frequencies are lower
    assert np.all(simply_supported_rayleigh(L, EI, RHO_A, RHO_I, count=8) < eb)


def test_timoshenko_tends_to_rayleigh() -> None:
    # kGA -> inf: the relative shear correction of omega is ~ EI k^2 / (2 kGA) ~ 3e-12 for
    # kGA * 1e10 and mode 8, so the 1e-9 relative tolerance holds with a wide margin
    ray = simply_supported_rayleigh(L, EI, RHO_A, RHO_I, count=8)
    tim = simply_supported_timoshenko(L, EI, RHO_A, RHO_I, KGA * 1e10, count=8)
    np.testing.assert_allclose(tim, ray, rtol=1e-9)
    # finite shear stiffness lowers the frequencies further
    assert np.all(simply_supported_timoshenko(L, EI, RHO_A, RHO_I, KGA, count=8) < ray)


def test_timoshenko_solves_its_determinant() -> None:
    # the returned omega makes the 2x2 determinant vanish; tolerance relative to the size of the
    # products in the determinant (1e-10: rounding of a difference of large terms)
    f = simply_supported_timoshenko(L, EI, RHO_A, RHO_I, KGA, count=6)
    for n, fn in enumerate(f, start=1):
        k, w2 = n * math.pi / L, (2 * math.pi * fn) ** 2
        a11, a12 = RHO_A * w2 - KGA * k**2, KGA * k
        a22 = RHO_I * w2 - EI * k**2 - KGA
        det = a11 * a22 - a12 * a12
        assert abs(det) <= 1e-10 * (abs(a11 * a22) + a12 * a12)


def test_timoshenko_without_rotary_inertia() -> None:
    # rhoI = 0 leaves a linear equation: omega^2 = kGA EI k^4 / (rhoA (EI k^2 + kGA)); 1e-13
    f = simply_supported_timoshenko(L, EI, RHO_A, 0.0, KGA, count=5)
    k = np.arange(1, 6) * math.pi / L
    w2 = KGA * EI * k**4 / (RHO_A * (EI * k**2 + KGA))
    np.testing.assert_allclose(f, np.sqrt(w2) / (2 * math.pi), rtol=1e-13)


def test_rotating_shaft_at_rest_equals_rayleigh() -> None:
    # Omega = 0: both whirl directions reduce to the Rayleigh frequency (1e-13: rounding only)
    fwd, bwd = rotating_shaft_rayleigh(L, EI, RHO_A, RHO_I, RHO_J, 0.0, count=6)
    ray = simply_supported_rayleigh(L, EI, RHO_A, RHO_I, count=6)
    np.testing.assert_allclose(fwd, ray, rtol=1e-13)
    np.testing.assert_allclose(bwd, ray, rtol=1e-13)


@pytest.mark.parametrize("spin", [1.0, 30.0, 500.0])
def test_rotating_shaft_whirl_split_and_vieta(spin: float) -> None:
    fwd, bwd = rotating_shaft_rayleigh(L, EI, RHO_A, RHO_I, RHO_J, spin, count=6)
    ray = simply_supported_rayleigh(L, EI, RHO_A, RHO_I, count=6)
    assert np.all(fwd > ray) and np.all(bwd < ray) and np.all(bwd > 0.0)
    # Vieta: omega_f * omega_b = kk / m for the pair of quadratics (1e-12: rounding only)
    k = np.arange(1, 7) * math.pi / L
    m = RHO_A + RHO_I * k**2
    kk = EI * k**4
    np.testing.assert_allclose(fwd * bwd * (2 * math.pi) ** 2, kk / m, rtol=1e-12)
    # each root solves its own quadratic (relative to kk; 1e-12: rounding only)
    g = RHO_J * k**2 * spin
    wf, wb = 2 * math.pi * fwd, 2 * math.pi * bwd
    np.testing.assert_allclose(m * wf**2 - g * wf, kk, rtol=1e-12)
    np.testing.assert_allclose(m * wb**2 + g * wb, kk, rtol=1e-12)


def test_forward_whirl_rises_with_spin() -> None:
    spins = [0.0, 10.0, 100.0, 1000.0]
    pairs = [rotating_shaft_rayleigh(L, EI, RHO_A, RHO_I, RHO_J, s, count=3) for s in spins]
    fwd = np.array([p[0] for p in pairs])
    bwd = np.array([p[1] for p in pairs])
    assert np.all(np.diff(fwd, axis=0) > 0.0)
    assert np.all(np.diff(bwd, axis=0) < 0.0)


def test_invalid_input() -> None:
    with pytest.raises(ValueError):
        simply_supported_euler_bernoulli(-1.0, EI, RHO_A)
    with pytest.raises(ValueError):
        simply_supported_timoshenko(L, EI, RHO_A, RHO_I, 0.0)
    with pytest.raises(ValueError):
        rotating_shaft_rayleigh(L, EI, RHO_A, RHO_I, RHO_J, -1.0)
