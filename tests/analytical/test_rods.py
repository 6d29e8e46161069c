"""Tests of drillstem.analytical.rod_frequencies.

The independent second route written here is a linear finite-element rod model (series springs
as spring elements between duplicated joint nodes) on two meshes with Richardson extrapolation.
It checks that the determinant scan misses no root (counts) and finds the right values.
"""

import math

import numpy as np
import pytest
import scipy.sparse
import scipy.sparse.linalg
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from drillstem.analytical import RodSection, rod_frequencies

E, RHO = 2.1e11, 7850.0
C_BAR = math.sqrt(E / RHO)  # bar wave speed, m/s


def pipe(length: float, od: float, idia: float) -> RodSection:
    area = math.pi / 4.0 * (od**2 - idia**2)
    return RodSection(length, E * area, RHO * area)


# --------------------------------------------------------------------------------------------
# closed forms for uniform rods
# --------------------------------------------------------------------------------------------

L = 250.0
UNIFORM = pipe(L, 0.127, 0.095)


def test_uniform_fixed_fixed() -> None:
    # f_n = n c / (2 L); 1e-10 relative (brief): exact method, brentq rtol 1e-13
    f = rod_frequencies([UNIFORM], top="fixed", bottom="fixed", count=10)
    np.testing.assert_allclose(f, np.arange(1, 11) * C_BAR / (2 * L), rtol=1e-10)


@pytest.mark.parametrize(("top", "bottom"), [("fixed", "free"), ("free", "fixed")])
def test_uniform_fixed_free(top: str, bottom: str) -> None:
    # f_n = (2n - 1) c / (4 L); 1e-10 relative (brief)
    f = rod_frequencies([UNIFORM], top=top, bottom=bottom, count=10)
    np.testing.assert_allclose(f, (2 * np.arange(1, 11) - 1) * C_BAR / (4 * L), rtol=1e-10)


def test_uniform_free_free_has_rigid_body_mode() -> None:
    # 0 Hz rigid-body mode first, then n c / (2 L); 1e-10 relative
    f = rod_frequencies([UNIFORM], top="free", bottom="free", count=6)
    assert f[0] == 0.0
    np.testing.assert_allclose(f[1:], np.arange(1, 6) * C_BAR / (2 * L), rtol=1e-10)


def test_torsion_uses_same_equation() -> None:
    # torsion: GJ and rho J; f_n = n c_s / (2 L) with c_s = sqrt(G / rho); 1e-10 relative
    G = 8.0e10
    J = math.pi / 32.0 * (0.127**4 - 0.095**4)
    f = rod_frequencies([RodSection(L, G * J, RHO * J)], top="fixed", bottom="fixed", count=4)
    np.testing.assert_allclose(f, np.arange(1, 5) * math.sqrt(G / RHO) / (2 * L), rtol=1e-10)


@pytest.mark.parametrize(
    ("top", "bottom"), [("fixed", "fixed"), ("fixed", "free"), ("free", "free")]
)
def test_identical_sections_equal_uniform(top: str, bottom: str) -> None:
    # joints between identical sections are invisible; 1e-10 relative
    parts = [pipe(0.2 * L, 0.127, 0.095), pipe(0.5 * L, 0.127, 0.095), pipe(0.3 * L, 0.127, 0.095)]
    np.testing.assert_allclose(
        rod_frequencies(parts, top=top, bottom=bottom, count=10),
        rod_frequencies([UNIFORM], top=top, bottom=bottom, count=10),
        rtol=1e-10,
        atol=1e-12,
    )


# --------------------------------------------------------------------------------------------
# series springs
# --------------------------------------------------------------------------------------------

TWO = [pipe(120.0, 0.127, 0.095), pipe(60.0, 0.2286, 0.0762)]


@pytest.mark.parametrize(
    ("top", "bottom"), [("fixed", "fixed"), ("fixed", "free"), ("free", "free")]
)
def test_very_stiff_series_spring_is_rigid(top: str, bottom: str) -> None:
    # k_s = 1e15 N/m vs section stiffness EA / l ~ 1e7 N/m: relative compliance ~1e-8, so the
    # frequencies agree with the rigid joint to 1e-6 (brief)
    rigid = rod_frequencies(TWO, top=top, bottom=bottom, count=8)
    stiff = rod_frequencies(TWO, top=top, bottom=bottom, count=8, series_springs={0: 1e15})
    np.testing.assert_allclose(stiff, rigid, rtol=1e-6, atol=1e-12)
    infinite = rod_frequencies(TWO, top=top, bottom=bottom, count=8, series_springs={0: math.inf})
    np.testing.assert_array_equal(infinite, rigid)


def test_soft_series_spring_mass_on_spring() -> None:
    # Fixed top section, soft spring, free bottom section. Exact frequency equation, derived
    # independently (u1 = A sin k1 s, u2 = B cos k2 (l2 - s), force continuity and u jump):
    #   1/k_s + tan(k1 l1) / (EA1 k1) = cot(k2 l2) / (EA2 k2)
    # multiplied through to remove the poles. Its lowest root is close to the mass-on-spring
    # value omega^2 = 1 / (m2 (1/k_s + l1/EA1)).
    top, bottom = TWO
    k_s = 2.0e4  # N/m, far softer than EA / l of either section (~1e7 N/m)

    def g(omega: float) -> float:
        k1 = omega * math.sqrt(top.inertia / top.stiffness)
        k2 = omega * math.sqrt(bottom.inertia / bottom.stiffness)
        c1, s1 = math.cos(k1 * top.length), math.sin(k1 * top.length)
        c2, s2 = math.cos(k2 * bottom.length), math.sin(k2 * bottom.length)
        ea1k1, ea2k2 = top.stiffness * k1, bottom.stiffness * k2
        return ea1k1 * k_s * c1 * c2 - ea2k2 * k_s * s1 * s2 - ea1k1 * ea2k2 * c1 * s2

    m2 = bottom.inertia * bottom.length
    omega_ms = math.sqrt(1.0 / (m2 * (1.0 / k_s + top.length / top.stiffness)))
    omega_exact = brentq(g, 0.9 * omega_ms, 1.1 * omega_ms, xtol=1e-14, rtol=1e-14)
    # nothing below it: g keeps its sign on a fine grid from ~0 to 0.9 omega_ms
    grid = np.linspace(1e-6, 0.9, 2000) * omega_ms
    assert np.all(np.sign([g(w) for w in grid]) == np.sign(g(grid[0])))

    f = rod_frequencies(TWO, top="fixed", bottom="free", count=3, series_springs={0: k_s})
    # exact vs exact: 1e-9 relative
    assert f[0] == pytest.approx(omega_exact / (2 * math.pi), rel=1e-9)
    # the physics: mass on spring within 1e-3 (distributed mass correction ~ k_s l2 / EA2)
    assert f[0] == pytest.approx(omega_ms / (2 * math.pi), rel=1e-3)
    # the next modes are those of the top section nearly fixed-free, bottom nearly free-free
    assert f[1] > 5.0 * f[0]


def test_spring_direction_irrelevant_to_frequencies() -> None:
    # a spring is symmetric: reversing the rod (top <-> bottom) gives the same spectrum (1e-10)
    k_s = 3.0e6
    f = rod_frequencies(TWO, top="fixed", bottom="free", count=6, series_springs={0: k_s})
    g = rod_frequencies(TWO[::-1], top="free", bottom="fixed", count=6, series_springs={0: k_s})
    np.testing.assert_allclose(f, g, rtol=1e-10)


@pytest.mark.parametrize(("ratio", "rtol"), [(1e-6, 1e-10), (1e-12, 1e-7)])
def test_near_degenerate_pairs_are_not_missed(ratio: float, rtol: float) -> None:
    # Two identical sections, fixed at the outer ends, joined by a very soft spring: every mode
    # comes as a close pair. In the in-phase mode the spring is not stretched (fixed-free,
    # f = (2n - 1) c / 4l); in the anti-phase mode each half is fixed with a spring 2 k_s to
    # ground: EA k cos(kl) + 2 k_s sin(kl) = 0. The relative split is ~ratio, far below the scan
    # step (~1.6 % here), so only the pair search finds them. ratio 1e-6: resolved by sign,
    # 1e-10 relative; ratio 1e-12: below round-off, reported as a double root, 1e-7 relative.
    sec = pipe(100.0, 0.127, 0.095)
    k_s = ratio * sec.stiffness / sec.length
    c = math.sqrt(sec.stiffness / sec.inertia)
    in_phase = (2 * np.arange(1, 4) - 1) * c / (4 * sec.length)

    def g(omega: float) -> float:
        k = omega / c
        return sec.stiffness * k * math.cos(k * sec.length) + 2 * k_s * math.sin(k * sec.length)

    anti = [
        brentq(g, 2 * math.pi * f * (1 - 1e-12), 2 * math.pi * f * 1.1, xtol=1e-14, rtol=1e-15)
        / (2 * math.pi)
        for f in in_phase
    ]
    expected = np.sort(np.concatenate((in_phase, anti)))
    f = rod_frequencies([sec, sec], top="fixed", bottom="fixed", series_springs={0: k_s}, count=6)
    np.testing.assert_allclose(f, expected, rtol=rtol)


# --------------------------------------------------------------------------------------------
# published check: case C1, axial
# --------------------------------------------------------------------------------------------


def test_case_c1_axial_fixed_fixed() -> None:
    # Dissertation Maple values; 1e-4 relative (brief). Observed agreement ~1e-6.
    c1 = [pipe(1600.0, 0.127, 0.095), pipe(200.0, 0.22886, 0.0762)]
    expected = [
        1.58455,
        3.15749,
        4.68477,
        5.99101,
        6.93948,
        8.24571,
        9.77299,
        11.34594,
        12.93049,
        14.51504,
    ]
    f = rod_frequencies(c1, top="fixed", bottom="fixed", count=10)
    np.testing.assert_allclose(f, expected, rtol=1e-4)


# --------------------------------------------------------------------------------------------
# property test against finite elements: no root missed
# --------------------------------------------------------------------------------------------


def fe_rod_frequencies(sections, springs, top, bottom, count, elements, refine=1):
    """Lowest ``count`` frequencies (Hz) of a linear-element rod model.

    About ``elements`` elements in all, each of them split into ``refine`` equal parts.
    """
    total = sum(s.length for s in sections)
    nodes = 0
    elems = []  # (node_i, node_j, stiffness, mass)
    for i, sec in enumerate(sections):
        ne = refine * max(2, round(elements * sec.length / total))
        h = sec.length / ne
        for _ in range(ne):
            elems.append((nodes, nodes + 1, sec.stiffness / h, sec.inertia * h))
            nodes += 1
        if i in springs:
            elems.append((nodes, nodes + 1, springs[i], 0.0))
            nodes += 1
    ndof = nodes + 1
    a, b, k, m = (np.array(v) for v in zip(*elems, strict=True))
    rows = np.concatenate((a, a, b, b))
    cols = np.concatenate((a, b, a, b))
    K = scipy.sparse.csc_matrix((np.concatenate((k, -k, -k, k)), (rows, cols)), (ndof, ndof))
    M = scipy.sparse.csc_matrix(
        (np.concatenate((m / 3, m / 6, m / 6, m / 3)), (rows, cols)), (ndof, ndof)
    )
    keep = np.arange(ndof)[(1 if top == "fixed" else 0) : (ndof - 1 if bottom == "fixed" else ndof)]
    K = K[keep][:, keep]
    M = M[keep][:, keep]
    # shift-invert about a negative shift (K + shift M is definite even with a rigid-body mode)
    shift = min(s.stiffness / s.inertia for s in sections) / total**2
    lam = scipy.sparse.linalg.eigsh(
        K, k=count, M=M, sigma=-shift, which="LM", return_eigenvectors=False
    )
    return np.sort(np.sqrt(np.abs(lam))) / (2 * math.pi)


@st.composite
def rods(draw):
    n = draw(st.integers(1, 3))
    sections = [
        pipe(
            draw(st.floats(10.0, 500.0)),
            od := draw(st.floats(0.08, 0.3)),
            od * draw(st.floats(0.0, 0.8)),
        )
        for _ in range(n)
    ]
    springs = {}
    for i in range(n - 1):
        if draw(st.booleans()):
            # spring stiffness relative to the adjacent section stiffness EA / l
            ratio = 10.0 ** draw(st.floats(-2.0, 2.0))
            springs[i] = ratio * sections[i].stiffness / sections[i].length
    top = draw(st.sampled_from(["fixed", "free"]))
    bottom = draw(st.sampled_from(["fixed", "free"]))
    return sections, springs, top, bottom


@settings(max_examples=40, deadline=None, derandomize=True, database=None)
@given(rods())
def test_no_root_missed_against_finite_elements(case) -> None:
    sections, springs, top, bottom = case
    count = 6
    f = rod_frequencies(sections, top=top, bottom=bottom, count=count, series_springs=springs)
    coarse = fe_rod_frequencies(sections, springs, top, bottom, count, 200)
    fine = fe_rod_frequencies(sections, springs, top, bottom, count, 200, refine=2)
    fe = fine + (fine - coarse) / 3.0  # Richardson: linear elements converge as h^2
    assert f.shape == (count,)
    # rigid-body mode only for free-free: exactly 0 here, round-off level in FE
    assert (f[0] == 0.0) == (top == bottom == "free")
    if f[0] == 0.0:
        assert fe[0] < 1e-5 * fe[-1]
    # 1e-6 relative: the extrapolated FE error (h^4) is ~1e-8 at mode 6 with >= 200 elements;
    # a missed or spurious root shifts the sorted list by a whole mode
    np.testing.assert_allclose(f[f > 0], fe[f > 0], rtol=1e-6)


def test_invalid_input() -> None:
    with pytest.raises(ValueError):
        rod_frequencies([UNIFORM], top="clamped")
    with pytest.raises(ValueError):
        rod_frequencies(TWO, series_springs={1: 1e6})
    with pytest.raises(ValueError):
        rod_frequencies(TWO, series_springs={0: 0.0})
    with pytest.raises(ValueError):
        RodSection(1.0, -1.0, 1.0)
    assert rod_frequencies([UNIFORM], count=0).shape == (0,)
