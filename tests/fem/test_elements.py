"""Element matrices against their closed forms (exact polynomials: round-off tolerances)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from drillstem.fem.elements import bending_matrices, shape_functions

TIGHT = 1e-10  # relative: quadrature of polynomials is exact, only round-off remains


def hermite_stiffness(EI, l):
    return (
        EI
        / l**3
        * np.array(
            [
                [12, 6 * l, -12, 6 * l],
                [6 * l, 4 * l**2, -6 * l, 2 * l**2],
                [-12, -6 * l, 12, -6 * l],
                [6 * l, 2 * l**2, -6 * l, 4 * l**2],
            ]
        )
    )


def hermite_mass(m, l):
    return (
        m
        * l
        / 420
        * np.array(
            [
                [156, 22 * l, 54, -13 * l],
                [22 * l, 4 * l**2, 13 * l, -3 * l**2],
                [54, 13 * l, 156, -22 * l],
                [-13 * l, -3 * l**2, -22 * l, 4 * l**2],
            ]
        )
    )


def geometric_constant(N, l):
    return (
        N
        / (30 * l)
        * np.array(
            [
                [36, 3 * l, -36, 3 * l],
                [3 * l, 4 * l**2, -3 * l, -(l**2)],
                [-36, -3 * l, 36, -3 * l],
                [3 * l, -(l**2), -3 * l, 4 * l**2],
            ]
        )
    )


def _one(l, EI=3.0e7, rhoA=120.0, rhoI=0.0, rhoJ=0.0, kGA=None):
    arr = np.array
    return bending_matrices(
        arr([l]),
        arr([EI]),
        arr([rhoA]),
        arr([rhoI]),
        arr([rhoJ]),
        None if kGA is None else arr([kGA]),
    )


@given(st.floats(0.1, 60.0))
@settings(max_examples=25, deadline=None)
def test_euler_bernoulli_matches_hermite_closed_forms(l):
    b = _one(l)
    scale = np.abs(hermite_stiffness(3.0e7, l)).max()
    assert np.allclose(b.stiffness[0], hermite_stiffness(3.0e7, l), rtol=0, atol=TIGHT * scale)
    mscale = np.abs(hermite_mass(120.0, l)).max()
    assert np.allclose(b.mass[0], hermite_mass(120.0, l), rtol=0, atol=TIGHT * mscale)
    kg = b.geometric_top[0] + b.geometric_bottom[0]  # N ≡ 1 along the element
    assert np.allclose(kg, geometric_constant(1.0, l), rtol=0, atol=TIGHT * np.abs(kg).max())


def test_timoshenko_with_vanishing_shear_parameter_equals_euler_bernoulli():
    eb = _one(2.0, rhoI=0.5, rhoJ=1.0)
    tim = _one(2.0, rhoI=0.5, rhoJ=1.0, kGA=1e30)  # Φ ≈ 1e-22
    for name in ("stiffness", "mass", "polar_mass", "geometric_top", "geometric_bottom"):
        a, b = getattr(eb, name)[0], getattr(tim, name)[0]
        assert np.allclose(a, b, rtol=1e-9, atol=1e-9 * np.abs(a).max()), name


def test_shape_functions_interpolate_nodal_values_and_phi_zero_is_derivative():
    l, phi = np.array([3.0]), np.array([0.4])
    ends = shape_functions(l, phi, xi=np.array([0.0, 1.0]))
    # w at node 1 and 2, φ at node 1 and 2 (Kronecker property)
    assert np.allclose(ends.Nw[0, 0], [1, 0, 0, 0]) and np.allclose(ends.Nw[0, 1], [0, 0, 1, 0])
    assert np.allclose(ends.Nphi[0, 0], [0, 1, 0, 0]) and np.allclose(ends.Nphi[0, 1], [0, 0, 0, 1])
    eb = shape_functions(l, np.zeros(1))
    assert np.allclose(eb.Nphi, eb.dNw, atol=1e-14)


def test_element_matrices_symmetric_and_rigid_modes_free():
    b = _one(1.7, rhoI=0.3, rhoJ=0.6, kGA=2.0e8)
    for mat in (b.stiffness, b.mass, b.polar_mass, b.geometric_top + b.geometric_bottom):
        assert np.allclose(mat[0], mat[0].T, atol=1e-9 * np.abs(mat[0]).max())
    rigid_translation = np.array([1.0, 0.0, 1.0, 0.0])
    rigid_rotation = np.array([0.0, 1.0, 1.7, 1.0])  # w = s, φ = 1
    for vec in (rigid_translation, rigid_rotation):
        assert np.abs(b.stiffness[0] @ vec).max() < 1e-6 * np.abs(b.stiffness[0]).max()


@pytest.mark.parametrize("l", [0.5, 5.0])
def test_linear_axial_force_splits_into_top_and_bottom_parts(l):
    b = _one(l)
    # N(ξ) = 3 (1 − ξ) + 7 ξ: compare with a 1-point-per-ξ brute-force integral
    xi = np.linspace(0, 1, 20001)
    sf = shape_functions(np.array([l]), np.zeros(1), xi=xi)
    n = 3 * (1 - xi) + 7 * xi
    brute = (
        np.trapezoid(n[:, None, None] * sf.dNw[0][:, :, None] * sf.dNw[0][:, None, :], xi, axis=0)
        * l
    )
    kg = 3 * b.geometric_top[0] + 7 * b.geometric_bottom[0]
    assert np.allclose(kg, brute, rtol=1e-6, atol=1e-8 * np.abs(kg).max())  # trapezoid error
