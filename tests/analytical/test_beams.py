"""Tests of drillstem.analytical.beam_frequencies.

Besides closed forms, an independent second route is written here: a Hermite-cubic finite-element
model (consistent mass and rotary inertia) solved with scipy.linalg.eigh. It is used to check that
the determinant scan misses no root (counts, including 0 Hz rigid-body modes) and finds the
right values.
"""

import math

import numpy as np
import pytest
import scipy.sparse
import scipy.sparse.linalg
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from drillstem.analytical import (
    BeamSection,
    beam_frequencies,
    simply_supported_euler_bernoulli,
    simply_supported_rayleigh,
    simply_supported_timoshenko,
)

E, RHO, G, K_SHEAR = 2.0e11, 7850.0, 2.0e11 / 2.6, 0.9


def tube(length: float, od: float, idia: float, *, rotary: bool = False, e: float = E):
    area = math.pi / 4.0 * (od**2 - idia**2)
    inertia = math.pi / 64.0 * (od**4 - idia**4)
    return BeamSection(length, e * inertia, RHO * area, RHO * inertia if rotary else 0.0)


# --------------------------------------------------------------------------------------------
# independent route: Hermite-cubic finite elements
# --------------------------------------------------------------------------------------------


def fe_beam_frequencies(sections, supports, top, bottom, count, elements=160):
    """Lowest ``count`` frequencies (Hz) of an Euler-Bernoulli/Rayleigh FE model.

    Sparse assembly and shift-invert Lanczos (scipy.sparse.linalg.eigsh): a dense eigensolver
    loses ~eps * lambda_max / lambda_min relative accuracy, which is ~1e-3 for the 1600 m span.
    """
    ends = np.cumsum([s.length for s in sections])
    total = float(ends[-1])
    cuts = sorted(set([0.0, *ends.tolist(), *supports]))
    nodes = [0.0]
    elem_sec = []
    for x0, x1 in zip(cuts[:-1], cuts[1:], strict=True):
        sec = sections[min(int(np.searchsorted(ends, 0.5 * (x0 + x1))), len(sections) - 1)]
        # near-uniform element size: short elements would inflate lambda_max and round-off
        ne = max(1, round(elements * (x1 - x0) / total))
        for j in range(1, ne + 1):
            nodes.append(x0 + (x1 - x0) * j / ne)
            elem_sec.append(sec)
    nodes = np.array(nodes)
    ndof = 2 * len(nodes)
    rows, cols, kval, mval = [], [], [], []
    for e, sec in enumerate(elem_sec):
        h = nodes[e + 1] - nodes[e]
        k = (
            sec.bending_stiffness
            / h**3
            * np.array(
                [
                    [12, 6 * h, -12, 6 * h],
                    [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                    [-12, -6 * h, 12, -6 * h],
                    [6 * h, 2 * h * h, -6 * h, 4 * h * h],
                ]
            )
        )
        m = (
            sec.mass_per_length
            * h
            / 420.0
            * np.array(
                [
                    [156, 22 * h, 54, -13 * h],
                    [22 * h, 4 * h * h, 13 * h, -3 * h * h],
                    [54, 13 * h, 156, -22 * h],
                    [-13 * h, -3 * h * h, -22 * h, 4 * h * h],
                ]
            )
        )
        m = m + sec.rotary_inertia / (30.0 * h) * np.array(
            [
                [36, 3 * h, -36, 3 * h],
                [3 * h, 4 * h * h, -3 * h, -h * h],
                [-36, -3 * h, 36, -3 * h],
                [3 * h, -h * h, -3 * h, 4 * h * h],
            ]
        )
        idx = np.arange(2 * e, 2 * e + 4)
        rows.append(np.repeat(idx, 4))
        cols.append(np.tile(idx, 4))
        kval.append(k.ravel())
        mval.append(m.ravel())
    rows, cols = np.concatenate(rows), np.concatenate(cols)
    K = scipy.sparse.csc_matrix((np.concatenate(kval), (rows, cols)), shape=(ndof, ndof))
    M = scipy.sparse.csc_matrix((np.concatenate(mval), (rows, cols)), shape=(ndof, ndof))
    fixed = set()
    for end, node in ((top, 0), (bottom, len(nodes) - 1)):
        if end in ("clamped", "pinned"):
            fixed.add(2 * node)
        if end == "clamped":
            fixed.add(2 * node + 1)
    for s in supports:
        fixed.add(2 * int(np.argmin(np.abs(nodes - s))))
    keep = np.array([i for i in range(ndof) if i not in fixed])
    K = K[keep][:, keep]
    M = M[keep][:, keep]
    # negative shift: K + shift M is positive definite even with rigid-body modes
    shift = min(s.bending_stiffness for s in sections) / (
        max(s.mass_per_length for s in sections) * total**4
    )
    lam = scipy.sparse.linalg.eigsh(
        K, k=count, M=M, sigma=-shift, which="LM", return_eigenvectors=False
    )
    return np.sort(np.sqrt(np.abs(lam))) / (2.0 * math.pi)


def fe_timoshenko_frequencies(sections, supports, top, bottom, count, elements):
    """Lowest ``count`` frequencies (Hz) of a Timoshenko FE model, Richardson-extrapolated.

    Two-node elements, linear w and phi, one-point (reduced) shear integration, consistent mass;
    the error is O(h^2), so the meshes with ``elements`` and ``2 * elements`` are combined.
    """

    def solve(n_total):
        ends = np.cumsum([s.length for s in sections])
        total = float(ends[-1])
        cuts = sorted(set([0.0, *ends.tolist(), *supports]))
        nodes = [0.0]
        elem_sec = []
        for x0, x1 in zip(cuts[:-1], cuts[1:], strict=True):
            sec = sections[min(int(np.searchsorted(ends, 0.5 * (x0 + x1))), len(sections) - 1)]
            ne = max(1, round(elements * (x1 - x0) / total)) * (n_total // elements)
            for j in range(1, ne + 1):
                nodes.append(x0 + (x1 - x0) * j / ne)
                elem_sec.append(sec)
        nodes = np.array(nodes)
        ndof = 2 * len(nodes)
        rows, cols, kval, mval = [], [], [], []
        lumped = np.array([[2.0, 1.0], [1.0, 2.0]]) / 6.0
        for e, sec in enumerate(elem_sec):
            h = nodes[e + 1] - nodes[e]
            k = (
                sec.bending_stiffness
                / h
                * np.array([[0, 0, 0, 0], [0, 1, 0, -1], [0, 0, 0, 0], [0, -1, 0, 1.0]])
            )
            b_shear = np.array([-1.0 / h, -0.5, 1.0 / h, -0.5])
            k = k + sec.shear_stiffness * h * np.outer(b_shear, b_shear)
            m = np.zeros((4, 4))
            m[np.ix_([0, 2], [0, 2])] = sec.mass_per_length * h * lumped
            m[np.ix_([1, 3], [1, 3])] = sec.rotary_inertia * h * lumped
            idx = np.arange(2 * e, 2 * e + 4)
            rows.append(np.repeat(idx, 4))
            cols.append(np.tile(idx, 4))
            kval.append(k.ravel())
            mval.append(m.ravel())
        rows, cols = np.concatenate(rows), np.concatenate(cols)
        K = scipy.sparse.csc_matrix((np.concatenate(kval), (rows, cols)), shape=(ndof, ndof))
        M = scipy.sparse.csc_matrix((np.concatenate(mval), (rows, cols)), shape=(ndof, ndof))
        fixed = set()
        for end, node in ((top, 0), (bottom, len(nodes) - 1)):
            if end in ("clamped", "pinned"):
                fixed.add(2 * node)
            if end == "clamped":
                fixed.add(2 * node + 1)
        for s in supports:
            fixed.add(2 * int(np.argmin(np.abs(nodes - s))))
        keep = np.array([i for i in range(ndof) if i not in fixed])
        K = K[keep][:, keep]
        M = M[keep][:, keep]
        shift = min(s.bending_stiffness for s in sections) / (
            max(s.mass_per_length for s in sections) * total**4
        )
        lam = scipy.sparse.linalg.eigsh(
            K, k=count, M=M, sigma=-shift, which="LM", return_eigenvectors=False
        )
        return np.sort(np.sqrt(np.abs(lam))) / (2.0 * math.pi)

    coarse, fine = solve(elements), solve(2 * elements)
    return fine + (fine - coarse) / 3.0


# --------------------------------------------------------------------------------------------
# uniform single spans against closed forms
# --------------------------------------------------------------------------------------------

# stocky solid bar (L / r_g = 40) so that rotary inertia and shear matter, while the five lowest
# flexural modes stay below the Timoshenko cut-off frequency
L, D = 2.0, 0.2
A = math.pi * D**2 / 4.0
II = math.pi * D**4 / 64.0
EI, RHO_A, RHO_I, KGA = E * II, RHO * A, RHO * II, K_SHEAR * G * A


def test_pinned_pinned_euler_bernoulli() -> None:
    # exact method vs exact formula: 1e-8 relative (brief); observed ~1e-14
    f = beam_frequencies([BeamSection(L, EI, RHO_A)], top="pinned", bottom="pinned", count=5)
    np.testing.assert_allclose(f, simply_supported_euler_bernoulli(L, EI, RHO_A), rtol=1e-8)


def test_pinned_pinned_rayleigh() -> None:
    # 1e-8 relative (brief)
    sec = BeamSection(L, EI, RHO_A, RHO_I)
    f = beam_frequencies([sec], top="pinned", bottom="pinned", count=5)
    np.testing.assert_allclose(f, simply_supported_rayleigh(L, EI, RHO_A, RHO_I), rtol=1e-8)


def test_pinned_pinned_timoshenko() -> None:
    # 1e-8 relative (brief); the shear correction is ~10 % at mode 5, so this is a real check
    sec = BeamSection(L, EI, RHO_A, RHO_I, KGA)
    f = beam_frequencies([sec], top="pinned", bottom="pinned", count=5)
    ref = simply_supported_timoshenko(L, EI, RHO_A, RHO_I, KGA)
    np.testing.assert_allclose(f, ref, rtol=1e-8)
    assert ref[-1] < 0.97 * simply_supported_rayleigh(L, EI, RHO_A, RHO_I)[-1]


def test_timoshenko_both_branches_and_cutoff_mode() -> None:
    # Above the cut-off sqrt(kGA / rhoI) the second wavenumber pair is oscillatory too. For a
    # pinned-pinned span every mode is sin(n pi x / L) on either branch of the 2x2 quadratic,
    # plus the n = 0 pure-rotation mode (w = 0, phi = const) exactly at the cut-off. Checks
    # that no root near or above the cut-off is missed; 1e-8 relative as for the other closed forms.
    sec = BeamSection(1.0, EI, RHO_A, RHO_I, KGA)
    n = np.arange(0, 40)
    k2 = (n * math.pi / 1.0) ** 2
    bb = RHO_A * (EI * k2 + KGA) + RHO_I * KGA * k2
    cc = KGA * EI * k2**2
    disc = np.sqrt(bb * bb - 4.0 * RHO_A * RHO_I * cc)
    lower = 2.0 * cc[1:] / (bb[1:] + disc[1:])
    upper = (bb + disc) / (2.0 * RHO_A * RHO_I)
    expected = np.sort(np.sqrt(np.concatenate((lower, upper)))) / (2.0 * math.pi)
    f = beam_frequencies([sec], top="pinned", bottom="pinned", count=20)
    np.testing.assert_allclose(f, expected[:20], rtol=1e-8)
    cutoff_hz = math.sqrt(KGA / RHO_I) / (2.0 * math.pi)
    assert np.any(np.abs(f / cutoff_hz - 1.0) < 1e-8)


@pytest.mark.parametrize(
    ("top", "bottom", "beta_l"),
    [
        ("clamped", "free", [1.8751040687, 4.6940911330, 7.8547574382]),
        ("free", "clamped", [1.8751040687, 4.6940911330, 7.8547574382]),
        ("clamped", "clamped", [4.7300407449, 7.8532046241]),
        ("clamped", "pinned", [3.9266023120, 7.0685827500]),
    ],
)
def test_uniform_euler_bernoulli_tabulated(top: str, bottom: str, beta_l: list[float]) -> None:
    # tabulated beta*l to 11 digits: omega = (beta l / L)^2 sqrt(EI / rhoA); 1e-8 relative
    f = beam_frequencies([BeamSection(L, EI, RHO_A)], top=top, bottom=bottom, count=len(beta_l))
    expected = (np.array(beta_l) / L) ** 2 * math.sqrt(EI / RHO_A) / (2.0 * math.pi)
    np.testing.assert_allclose(f, expected, rtol=1e-8)


def test_free_free_has_two_rigid_body_modes() -> None:
    # two 0 Hz modes, then the free-free beta*l = 4.7300407449 (1e-8 relative)
    f = beam_frequencies([BeamSection(L, EI, RHO_A)], top="free", bottom="free", count=3)
    assert f[0] == 0.0 and f[1] == 0.0
    expected = (4.7300407449 / L) ** 2 * math.sqrt(EI / RHO_A) / (2.0 * math.pi)
    assert f[2] == pytest.approx(expected, rel=1e-8)


def test_two_equal_spans_first_mode_is_single_span() -> None:
    # pinned-pinned-pinned with equal spans: the antisymmetric mode equals one pinned-pinned span
    # of length L (1e-8 relative); the second mode is the pinned-clamped span (beta l = 3.9266)
    sec = BeamSection(2 * L, EI, RHO_A)
    f = beam_frequencies([sec], supports=[L], top="pinned", bottom="pinned", count=2)
    assert f[0] == pytest.approx(simply_supported_euler_bernoulli(L, EI, RHO_A, 1)[0], rel=1e-8)
    expected = (3.9266023120 / L) ** 2 * math.sqrt(EI / RHO_A) / (2.0 * math.pi)
    assert f[1] == pytest.approx(expected, rel=1e-8)


@pytest.mark.parametrize("theory", ["eb", "rayleigh", "timoshenko"])
@pytest.mark.parametrize(("top", "bottom"), [("clamped", "free"), ("pinned", "clamped")])
def test_identical_sections_equal_uniform_beam(theory: str, top: str, bottom: str) -> None:
    # a joint between identical sections must be invisible (continuity of w, phi, M, V);
    # 1e-9 relative: both are exact, only root-finding tolerances differ
    rot = 0.0 if theory == "eb" else RHO_I
    shear = KGA if theory == "timoshenko" else None
    whole = beam_frequencies(
        [BeamSection(L, EI, RHO_A, rot, shear)], top=top, bottom=bottom, count=6
    )
    parts = beam_frequencies(
        [BeamSection(0.3 * L, EI, RHO_A, rot, shear), BeamSection(0.7 * L, EI, RHO_A, rot, shear)],
        top=top,
        bottom=bottom,
        count=6,
    )
    np.testing.assert_allclose(parts, whole, rtol=1e-9)


def test_support_at_joint_same_as_inside_section() -> None:
    # a support at a section joint and the same support inside one equivalent section agree
    # (1e-9 relative)
    sec = BeamSection(3.0, EI, RHO_A)
    one = beam_frequencies([sec], supports=[1.2], top="clamped", bottom="free", count=5)
    two = beam_frequencies(
        [BeamSection(1.2, EI, RHO_A), BeamSection(1.8, EI, RHO_A)],
        supports=[1.2],
        top="clamped",
        bottom="free",
        count=5,
    )
    np.testing.assert_allclose(two, one, rtol=1e-9)


def test_joint_between_timoshenko_and_rayleigh_sections() -> None:
    # Sign conventions of phi, M, V must agree between theories at a joint: a Timoshenko section
    # with kGA -> inf joined to a Rayleigh section equals the all-Rayleigh beam (1e-7 relative:
    # the shear correction ~EI k^2 / kGA is ~1e-9 with kGA * 1e8)
    ray = [BeamSection(1.3, EI, RHO_A, RHO_I), BeamSection(2.1, 0.3 * EI, 0.6 * RHO_A, 0.3 * RHO_I)]
    mixed = [BeamSection(1.3, EI, RHO_A, RHO_I, KGA * 1e8), ray[1]]
    for top, bottom in (("clamped", "free"), ("free", "pinned"), ("pinned", "clamped")):
        f_ray = beam_frequencies(ray, supports=[2.0], top=top, bottom=bottom, count=6)
        f_mix = beam_frequencies(mixed, supports=[2.0], top=top, bottom=bottom, count=6)
        np.testing.assert_allclose(f_mix, f_ray, rtol=1e-7)


def timo_tube(length: float, od: float, idia: float, e: float = E) -> BeamSection:
    area = math.pi / 4.0 * (od**2 - idia**2)
    inertia = math.pi / 64.0 * (od**4 - idia**4)
    return BeamSection(length, e * inertia, RHO * area, RHO * inertia, 0.6 * G * area * e / E)


@pytest.mark.parametrize(
    ("sections", "supports", "top", "bottom"),
    [
        # stocky collar sections of different size and modulus, support at the joint
        ([timo_tube(0.6, 0.3, 0.1), timo_tube(1.0, 0.2, 0.0, 0.5 * E)], [0.6], "clamped", "free"),
        # three sections, support inside a section, free top
        (
            [timo_tube(0.4, 0.25, 0.05), timo_tube(0.8, 0.35, 0.2), timo_tube(0.5, 0.2, 0.1)],
            [1.0],
            "free",
            "pinned",
        ),
    ],
)
def test_timoshenko_multi_section_against_finite_elements(sections, supports, top, bottom):
    # Timoshenko joints and supports between different sections, with modes past the cut-off
    # frequency. Extrapolated FE (1000/2000 elements) error is ~1e-7 here; 1e-6 relative.
    f = beam_frequencies(sections, supports=supports, top=top, bottom=bottom, count=12)
    fe = fe_timoshenko_frequencies(sections, supports, top, bottom, 12, 1000)
    cutoff = min(math.sqrt(s.shear_stiffness / s.rotary_inertia) for s in sections) / (2 * math.pi)
    assert f[-1] > cutoff
    rigid = fe < 1e-4 * fe[-1]
    assert np.array_equal(f == 0.0, rigid)
    np.testing.assert_allclose(f[~rigid], fe[~rigid], rtol=1e-6)


# --------------------------------------------------------------------------------------------
# the long-span case C1
# --------------------------------------------------------------------------------------------

C1 = [tube(1600.0, 0.127, 0.095), tube(200.0, 0.2286, 0.0762)]


def test_case_c1_long_span_no_overflow() -> None:
    with np.errstate(over="raise", invalid="raise"):
        f = beam_frequencies(C1, supports=[1600.0], top="clamped", bottom="clamped", count=5)
    assert f.shape == (5,)
    assert np.all(np.isfinite(f)) and np.all(f > 0.0) and np.all(np.diff(f) > 0.0)
    # second route: FE with 400 elements (1e-6 relative: FE error observed ~3e-8 here)
    fe = fe_beam_frequencies(C1, [1600.0], "clamped", "clamped", 5, elements=400)
    np.testing.assert_allclose(f, fe, rtol=1e-6)


def test_case_c1_higher_modes_stay_finite() -> None:
    # beta * l of the 1600 m span reaches ~110 at mode 60: exponentials must not overflow. FE
    # with 800 elements: 2e-5 relative (observed 2.5e-6: discretisation error at mode 60 and
    # round-off ~eps * lambda_max / lambda_min at mode 1 both limit the FE accuracy)
    with np.errstate(over="raise", invalid="raise"):
        f = beam_frequencies(C1, supports=[1600.0], top="clamped", bottom="clamped", count=60)
    assert np.all(np.isfinite(f)) and np.all(np.diff(f) > 0.0)
    fe = fe_beam_frequencies(C1, [1600.0], "clamped", "clamped", 60, elements=800)
    np.testing.assert_allclose(f, fe, rtol=2e-5)


# --------------------------------------------------------------------------------------------
# property test: no root missed
# --------------------------------------------------------------------------------------------

ENDS = ["clamped", "pinned", "free"]


@st.composite
def beams(draw):
    n = draw(st.integers(1, 3))
    sections = []
    for _ in range(n):
        length = draw(st.floats(1.0, 10.0))
        od = draw(st.floats(0.05, 0.3))
        idia = od * draw(st.floats(0.0, 0.8))
        sections.append((length, od, idia))
    rotary = draw(st.booleans())
    secs = [tube(*s, rotary=rotary) for s in sections]
    total = sum(s.length for s in secs)
    fractions = draw(st.lists(st.floats(0.05, 0.95), max_size=2))
    supports = sorted(f * total for f in fractions)
    if n > 1 and draw(st.booleans()):
        supports = sorted([*supports, secs[0].length])  # a support at a joint
    gaps = np.diff([0.0, *supports, total])
    assume(np.all(gaps > 0.02 * total))
    top = draw(st.sampled_from(ENDS))
    bottom = draw(st.sampled_from(ENDS))
    return secs, supports, top, bottom


@settings(
    max_examples=40,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow],
)
@given(beams())
def test_no_root_missed_against_finite_elements(case) -> None:
    secs, supports, top, bottom = case
    count = 6
    f = beam_frequencies(secs, supports=supports, top=top, bottom=bottom, count=count)
    fe = fe_beam_frequencies(secs, supports, top, bottom, count, elements=120)
    assert f.shape == (count,)
    # Rigid-body modes: exactly 0 from beam_frequencies; FE round-off leaves them at ~1e-6 of
    # the 6th frequency, elastic modes of these beams are far above 1e-4 of it.
    rigid = fe < 1e-4 * fe[-1]
    assert np.array_equal(f == 0.0, rigid)
    # Elastic modes: 2e-5 relative. Two FE errors limit this: discretisation (h^4, ~1e-6 at
    # mode 6 on 120 elements) and round-off ~eps * lambda_max / lambda (largest for a low first
    # mode; finer meshes make it worse). Observed worst 7e-6 over ~400 random cases; a missed or
    # spurious root shifts the sorted lists by a whole mode, far beyond this tolerance.
    np.testing.assert_allclose(f[~rigid], fe[~rigid], rtol=2e-5)


def test_invalid_supports_and_ends() -> None:
    sec = BeamSection(L, EI, RHO_A)
    with pytest.raises(ValueError):
        beam_frequencies([sec], supports=[0.0])
    with pytest.raises(ValueError):
        beam_frequencies([sec], supports=[L])
    with pytest.raises(ValueError):
        beam_frequencies([sec], supports=[3 * L])
    with pytest.raises(ValueError):
        beam_frequencies([sec], top="hinged")
    with pytest.raises(ValueError):
        BeamSection(L, -EI, RHO_A)
    with pytest.raises(ValueError):
        BeamSection(L, EI, RHO_A, shear_stiffness=0.0)
