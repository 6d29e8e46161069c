"""Rheology fits from Fann readings (HYDRAULICS.md): each method against values worked out here.

The reference values are written out from the formulas of the spec in plain Python (no call to the
module under test), so a slip in the module cannot hide in both.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from drillstem.case.errors import CaseError
from drillstem.hydraulics.rheology import (
    PowerLawParameters,
    bingham_fit,
    herschel_bulkley_fit,
    power_law_fit,
    rheology_from_parameters,
    rheology_from_readings,
)
from drillstem.hydraulics.viscometer import FANN_SHEAR_RATE, FANN_STRESS_PA, check_readings

C6 = {3: 8, 6: 10, 100: 32, 200: 46, 300: 58, 600: 92}
C7 = {3: 6, 6: 7, 100: 20, 200: 30, 300: 40, 600: 70}
CASES = {"C6": C6, "C7": C7}

PA = 1.0678 * 0.4788026  # Pa per dial degree, written out independently
RATE = 1.7034  # 1/s per rpm

# closed-form arithmetic of a few operations: agreement to round-off
EXACT = 1e-12


def rel(a: float, b: float) -> float:
    return abs(a - b) / abs(b)


# --------------------------------------------------------------------------- hand-worked fits


def hand_dissertation(readings: dict) -> tuple[float, float, float]:
    """Eq. 95–96 by hand: τ* by linear interpolation between the bracketing readings, then the
    least-squares line of log10(τ − τ_y) on log10 γ̇ by its normal equations."""
    speeds = sorted(readings)
    g = [RATE * s for s in speeds]
    t = [PA * readings[s] for s in speeds]
    gm = math.sqrt(g[0] * g[-1])
    i = max(j for j in range(len(g)) if g[j] <= gm)
    t_star = t[i] + (gm - g[i]) / (g[i + 1] - g[i]) * (t[i + 1] - t[i])
    tau_y = (t_star**2 - t[0] * t[-1]) / (2 * t_star - t[0] - t[-1])
    x = [math.log10(v) for v in g]
    y = [math.log10(v - tau_y) for v in t]
    m = len(x)
    sx, sy = sum(x), sum(y)
    sxx = sum(v * v for v in x)
    sxy = sum(a * b for a, b in zip(x, y, strict=True))
    n = (m * sxy - sx * sy) / (m * sxx - sx**2)
    k = 10 ** ((sy - n * sx) / m)
    return tau_y, k, n


def hand_api(r: dict) -> tuple[float, float, float]:
    """API RP 13D yield stress, n, K (dial units, then Pa and Pa·sⁿ)."""
    ty = 2 * r[3] - r[6]
    n = 3.32 * math.log10((r[600] - ty) / (r[300] - ty))
    k = (r[300] - ty) / 511**n
    return ty * PA, k * PA, n


def projected_least_squares(readings: dict) -> tuple[float, float, float]:
    """Least squares by variable projection, a method independent of the module's: for each n the
    model is linear in (τ_y, K), solved exactly (τ_y clipped to 0 with K refitted); the sum of
    squares is then minimised over n alone."""
    g = np.array([RATE * s for s in sorted(readings)])
    t = np.array([PA * readings[s] for s in sorted(readings)])

    def inner(n: float) -> tuple[float, float, float]:
        x = g**n
        xm, tm = x.mean(), t.mean()
        k = ((x - xm) * (t - tm)).sum() / ((x - xm) ** 2).sum()
        ty = tm - k * xm
        if ty < 0:
            ty, k = 0.0, (x * t).sum() / (x * x).sum()
        return ty, k, float(((ty + k * x - t) ** 2).sum())

    best = min(np.linspace(0.02, 3.0, 600), key=lambda n: inner(n)[2])
    res = minimize_scalar(
        lambda n: inner(n)[2],
        bounds=(best - 0.01, best + 0.01),
        method="bounded",
        options={"xatol": 1e-13},
    )
    ty, k, _ = inner(res.x)
    return ty, k, float(res.x)


# --------------------------------------------------------------------------- constants


def test_fann_constants():
    # one constant derived from the other (exact product); 0.51127 Pa is the spec's 5-digit value
    assert FANN_STRESS_PA == pytest.approx(1.0678 * 0.4788026, rel=1e-15)
    assert FANN_STRESS_PA == pytest.approx(0.51127, rel=1e-5)
    assert FANN_SHEAR_RATE == 1.7034


# --------------------------------------------------------------------------- C6 and C7 fits


@pytest.mark.parametrize("name", CASES)
def test_bingham_eq107(name):
    r = CASES[name]
    pv, yp = bingham_fit(r)
    pv_cp = r[600] - r[300]
    # PV in cP → Pa·s, YP in dial units → Pa: a subtraction and a product, round-off only
    assert pv == pytest.approx(pv_cp * 1e-3, rel=EXACT)
    assert yp == pytest.approx((r[300] - pv_cp) * PA, rel=EXACT)


def test_bingham_c6_numbers():
    # C6: PV = 34 cP, YP = 24 dial units = 12.27 Pa (the CASEFILE example rounds to 0.034, 12.3)
    pv, yp = bingham_fit(C6)
    assert pv == pytest.approx(0.034, rel=EXACT)
    assert yp == pytest.approx(24 * PA, rel=EXACT)


@pytest.mark.parametrize("name", CASES)
def test_power_law_api(name):
    r = CASES[name]
    pipe, annulus = power_law_fit(r)
    n_p = 3.32 * math.log10(r[600] / r[300])
    n_a = 0.657 * math.log10(r[100] / r[3])
    # a log and a power: round-off only
    assert pipe.n == pytest.approx(n_p, rel=EXACT)
    assert pipe.k_pa_sn == pytest.approx(PA * r[600] / 1022**n_p, rel=EXACT)
    assert annulus.n == pytest.approx(n_a, rel=EXACT)
    assert annulus.k_pa_sn == pytest.approx(PA * r[100] / 170.2**n_a, rel=EXACT)


@pytest.mark.parametrize("name", CASES)
def test_herschel_bulkley_dissertation(name):
    ty, k, n, used, notes = herschel_bulkley_fit(CASES[name], "dissertation")
    hty, hk, hn = hand_dissertation(CASES[name])
    assert used == "dissertation" and notes == ()
    # the module uses np.interp and np.polyfit, the hand version loops and normal equations:
    # the same arithmetic up to round-off (the log fit is well conditioned), 1e-10
    assert ty == pytest.approx(hty, rel=1e-10)
    assert k == pytest.approx(hk, rel=1e-10)
    assert n == pytest.approx(hn, rel=1e-10)


def test_herschel_bulkley_dissertation_c6_numbers():
    # the CASEFILE example quotes the C6 fit to 2 digits: 3.2 Pa, 0.32 Pa·sⁿ, 0.71
    ty, k, n, _, _ = herschel_bulkley_fit(C6)
    assert (round(ty, 1), round(k, 2), round(n, 2)) == (3.2, 0.32, 0.71)


@pytest.mark.parametrize("name", CASES)
def test_herschel_bulkley_api(name):
    ty, k, n, used, notes = herschel_bulkley_fit(CASES[name], "api")
    hty, hk, hn = hand_api(CASES[name])
    assert used == "api" and notes == ()
    # closed-form arithmetic: round-off only
    assert ty == pytest.approx(hty, rel=EXACT)
    assert k == pytest.approx(hk, rel=EXACT)
    assert n == pytest.approx(hn, rel=EXACT)


LS_CASES = {
    **CASES,
    "convex": {3: 1, 6: 2, 100: 40, 200: 90, 300: 145, 600: 330},
    "bound": {3: 20, 6: 40, 100: 60, 200: 62, 300: 64, 600: 66},
    "zero-at-3-rpm": {3: 0, 6: 1, 100: 20, 200: 33, 300: 45, 600: 80},
}


@pytest.mark.parametrize("name", LS_CASES)
def test_herschel_bulkley_least_squares(name):
    ty, k, n, used, _ = herschel_bulkley_fit(LS_CASES[name], "least-squares")
    hty, hk, hn = projected_least_squares(LS_CASES[name])
    assert used == "least-squares"
    # two different optimisers on the same smooth problem agree to their stopping tolerances
    # (xatol 1e-13 on n; the sum of squares is flat near its minimum, so parameters to ~1e-6)
    assert ty == pytest.approx(hty, rel=1e-6, abs=1e-9)
    assert k == pytest.approx(hk, rel=1e-6)
    assert n == pytest.approx(hn, rel=1e-6)
    assert ty >= 0


def test_least_squares_at_its_bound_says_so():
    ty, _, _, _, notes = herschel_bulkley_fit(LS_CASES["bound"], "least-squares")
    assert ty == 0.0
    assert any("bound" in note for note in notes)


def test_string_keys_read_as_numbers():
    as_strings = {str(k): v for k, v in C6.items()}
    assert herschel_bulkley_fit(as_strings) == herschel_bulkley_fit(C6)
    assert power_law_fit(as_strings) == power_law_fit(C6)
    assert bingham_fit(as_strings) == bingham_fit(C6)


# --------------------------------------------------------------------------- synthetic HB curves


def synthetic(speeds, tau_y, k, n) -> dict:
    """Dial readings lying exactly on τ = τ_y + K γ̇ⁿ (Pa, 1/s)."""
    return {s: (tau_y + k * (RATE * s) ** n) / PA for s in speeds}


# 6 and 600 rpm: γ̇_m = √(6·600) RATE = 60 RATE, so a reading at 60 rpm makes τ* lie on the curve
EQ95_SPEEDS = (6.0, 60.0, 200.0, 600.0)


@pytest.mark.parametrize(
    "tau_y, k, n", [(4.0, 0.3, 0.7), (3.19, 0.32, 0.71), (10.0, 0.05, 1.0), (1.0, 0.01, 1.3)]
)
def test_eq95_exact_on_the_curve(tau_y, k, n):
    ty, kk, nn, used, notes = herschel_bulkley_fit(synthetic(EQ95_SPEEDS, tau_y, k, n))
    assert used == "dissertation" and notes == ()
    # τ* on the curve: Eq. 95 is an identity; only round-off of a few operations remains
    assert ty == pytest.approx(tau_y, rel=EXACT)
    # then log10(τ − τ_y) is exactly linear in log10 γ̇; the line fit amplifies τ_y's round-off by
    # at most τ/(τ − τ_y) per point: 1e-10
    assert kk == pytest.approx(k, rel=1e-10)
    assert nn == pytest.approx(n, rel=1e-10)


def test_eq95_fallback_when_denominator_not_negative():
    r = {3: 20, 6: 40, 100: 60, 200: 62, 300: 64, 600: 66}
    gm = math.sqrt(3 * 600)  # rpm
    t_star = 40 + (gm - 6) / (100 - 6) * (60 - 40)  # dial units, linear in N (∝ γ̇)
    assert 2 * t_star - 20 - 66 >= 0  # the condition of the fall-back
    ty, k, n, used, notes = herschel_bulkley_fit(r)
    assert used == "api"
    assert notes[0].startswith("dissertation method fell back to api:")
    assert (ty, k, n) == pytest.approx(hand_api(r), rel=EXACT)  # closed form, round-off only


def test_eq95_fallback_when_yield_stress_negative():
    r = {3: 1, 6: 1.5, 100: 70, 200: 150, 300: 250, 600: 600}
    gm = math.sqrt(3 * 600)
    t_star = 1.5 + (gm - 6) / (100 - 6) * (70 - 1.5)
    assert (t_star**2 - 1 * 600) / (2 * t_star - 1 - 600) < 0  # Eq. 95 gives τ_y < 0
    ty, k, n, used, notes = herschel_bulkley_fit(r)
    assert used == "api"
    assert "negative" in notes[0] and "fell back to api" in notes[0]
    assert (ty, k, n) == pytest.approx(hand_api(r), rel=EXACT)


def test_fallback_needs_the_api_readings():
    # Eq. 95 fails (as above) and there is no 3/6-rpm pair for api: a clear error, not a guess
    r = {10: 20, 20: 40, 100: 60, 300: 64, 600: 66}
    with pytest.raises(CaseError, match="fell back to api.*3, 6, 300, 600"):
        herschel_bulkley_fit(r)


@pytest.mark.parametrize("tau_y, k, n", [(3.19, 0.32, 0.71), (5.0, 0.08, 0.95), (0.0, 0.47, 0.67)])
def test_least_squares_recovers_exact_curve(tau_y, k, n):
    speeds = (3, 6, 100, 200, 300, 600)
    ty, kk, nn, _, _ = herschel_bulkley_fit(synthetic(speeds, tau_y, k, n), "least-squares")
    # zero residual at the answer: the optimiser converges to its tolerances (1e-15), the
    # parameters to ~1e-8 (the Jacobian's conditioning)
    assert ty == pytest.approx(tau_y, rel=1e-7, abs=1e-8)
    assert kk == pytest.approx(k, rel=1e-7)
    assert nn == pytest.approx(n, rel=1e-7)


def test_api_negative_yield_stress_set_to_zero_with_note():
    r = {3: 1, 6: 3, 300: 40, 600: 70}
    ty, k, n, _, notes = herschel_bulkley_fit(r, "api")
    assert ty == 0.0 and "negative" in notes[0]
    assert n == pytest.approx(3.32 * math.log10(70 / 40), rel=EXACT)
    assert k == pytest.approx(PA * 40 / 511**n, rel=EXACT)


# --------------------------------------------------------------------------- Rheology objects


def test_rheology_from_readings_fills_every_field():
    rh = rheology_from_readings(C6)
    d = rh.to_dict()
    assert set(d) == {
        "model",
        "yield_stress_pa",
        "consistency_pa_sn",
        "flow_index",
        "plastic_viscosity_pa_s",
        "yield_point_pa",
        "power_law",
    }
    assert set(d["power_law"]) == {"pipe", "annulus"}
    assert set(d["power_law"]["pipe"]) == {"n", "k_pa_sn"}
    assert d["model"] == "herschel-bulkley" and rh.yield_stress_method == "dissertation"
    assert (rh.yield_stress_pa, rh.consistency_pa_sn, rh.flow_index) == herschel_bulkley_fit(C6)[:3]
    assert (rh.plastic_viscosity_pa_s, rh.yield_point_pa) == bingham_fit(C6)
    assert (rh.pipe, rh.annulus) == power_law_fit(C6)
    assert rh.warnings == ()


@pytest.mark.parametrize("method", ["dissertation", "api", "least-squares"])
def test_rheology_from_readings_method(method):
    rh = rheology_from_readings(C7, "power-law", method)
    assert rh.model == "power-law" and rh.yield_stress_method == method
    assert rh.yield_stress_pa == herschel_bulkley_fit(C7, method)[0]


def test_rheology_from_readings_partial():
    # 100/300/600 only: Bingham and the pipe pair exist, the annulus pair does not (a note says)
    rh = rheology_from_readings({100: 32, 300: 58, 600: 92}, "bingham")
    assert rh.annulus is None and rh.pipe is not None
    assert any("annulus" in note for note in rh.warnings)
    assert rh.to_dict()["power_law"]["annulus"] is None
    with pytest.raises(CaseError, match="fluid.viscometer.*100, 3"):
        rheology_from_readings({100: 32, 300: 58, 600: 92}, "power-law")
    with pytest.raises(CaseError, match="fluid.rheology.model"):
        rheology_from_readings(C6, "newtonian")


def test_rheology_from_parameters():
    hb = rheology_from_parameters(
        "herschel-bulkley", yield_stress=3.2, consistency=0.32, flow_index=0.71
    )
    assert (hb.yield_stress_pa, hb.consistency_pa_sn, hb.flow_index) == (3.2, 0.32, 0.71)
    assert hb.pipe is None and hb.to_dict()["power_law"] is None
    pl = rheology_from_parameters("power-law", consistency=0.47, flow_index=0.67)
    assert pl.pipe == pl.annulus == PowerLawParameters(0.67, 0.47)
    bi = rheology_from_parameters("bingham", plastic_viscosity=0.034, yield_point=12.3)
    assert (bi.plastic_viscosity_pa_s, bi.yield_point_pa) == (0.034, 12.3)
    nw = rheology_from_parameters("newtonian", viscosity=0.001)
    assert nw.pipe == nw.annulus == PowerLawParameters(1.0, 0.001)
    assert nw.to_dict()["power_law"]["pipe"] == {"n": 1.0, "k_pa_sn": 0.001}


@pytest.mark.parametrize(
    "model, params, match",
    [
        ("bingham", {"plastic_viscosity": 0.03}, "missing yield_point"),
        ("newtonian", {"viscosity": 0.001, "density": 1000}, "unknown density"),
        ("newtonian", {"viscosity": -1.0}, "fluid.rheology.viscosity"),
        ("herschel-bulkley", {"yield_stress": -1, "consistency": 1, "flow_index": 1}, "yield_st"),
        ("power-law", {"consistency": 1, "flow_index": 0}, "fluid.rheology.flow_index"),
        ("casson", {}, "fluid.rheology.model"),
    ],
)
def test_rheology_from_parameters_rejects(model, params, match):
    with pytest.raises(CaseError, match=match):
        rheology_from_parameters(model, **params)


# --------------------------------------------------------------------------- bad readings


@pytest.mark.parametrize(
    "readings, match",
    [
        ({3: 8, 6: 10, 100: 9, 600: 92}, r"not increasing with speed \(10 at 6 rpm, 9 at 100"),
        ({3: 8, 6: 8, 600: 92}, "not increasing with speed"),
        ({3: -1, 6: 10, 600: 92}, "must not be negative"),
        ({600: 92}, "at least 2"),
        ({"six hundred": 92, 300: 58}, "not a number"),
        ({0: 1, 300: 58}, "positive"),
    ],
)
def test_bad_readings_rejected(readings, match):
    with pytest.raises(CaseError, match=match) as info:
        check_readings(readings)
    assert "fluid.viscometer" in str(info.value)


def test_fits_name_missing_readings():
    with pytest.raises(CaseError, match="fluid.viscometer.*600, 300.*lacks 600"):
        bingham_fit({3: 8, 6: 10, 300: 58})
    with pytest.raises(CaseError, match="at least 3 readings"):
        herschel_bulkley_fit({300: 58, 600: 92}, "least-squares")
    with pytest.raises(CaseError, match="fluid.yield_stress_method"):
        herschel_bulkley_fit(C6, "guess")


def test_check_readings_sorts():
    rpm, dial = check_readings({"600": 92, 3: 8, 300: 58})
    assert rpm.tolist() == [3.0, 300.0, 600.0] and dial.tolist() == [8.0, 58.0, 92.0]
