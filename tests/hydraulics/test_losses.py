"""Frictional pressure losses (HYDRAULICS.md): exact laminar solutions, the Newtonian limit,
continuity of the power-law friction factor, API RP 13D field-unit forms, zero flow, bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from drillstem.case.errors import CaseError
from drillstem.hydraulics.losses import (
    FlowSection,
    annulus_flow,
    hb_annulus_laminar_gradient,
    hb_pipe_laminar_gradient,
    pipe_flow,
)
from drillstem.hydraulics.rheology import (
    PowerLawParameters,
    Rheology,
    rheology_from_parameters,
    rheology_from_readings,
)

C6 = {3: 8, 6: 10, 100: 32, 200: 46, 300: 58, 600: 92}
RHO = 1298.0
PIPE_ID = 0.109
HOLE, OD = 0.3, 0.127

# formulas that are algebraically identical evaluated in a different order: round-off only
EXACT = 1e-10


def power_law_rheology(n: float, k: float) -> Rheology:
    return Rheology(
        "power-law", 0.0, k, n, None, None, PowerLawParameters(n, k), PowerLawParameters(n, k)
    )


def pipe_area(d: float) -> float:
    return math.pi / 4 * d**2


def annulus_area() -> float:
    return math.pi / 4 * (HOLE**2 - OD**2)


# --------------------------------------------------------------------------- exact laminar HB


def c6_hb() -> tuple[float, float, float]:
    rh = rheology_from_readings(C6)
    return rh.yield_stress_pa, rh.consistency_pa_sn, rh.flow_index


def _moment(tau_y: float, k: float, n: float, tau_w: float, power: int) -> float:
    """∫_{τy}^{τw} τ^power γ̇(τ) dτ with γ̇ = ((τ − τy)/K)^{1/n}, integrated in s = τ − τy."""
    value, _ = quad(
        lambda s: (s + tau_y) ** power * (s / k) ** (1 / n),
        0.0,
        tau_w - tau_y,
        epsabs=0.0,
        epsrel=1e-12,
        limit=200,
    )
    return value


def exact_pipe_gradient(tau_y, k, n, q, d) -> float:
    """Exact laminar HB pipe flow: Q(τ_w) = π R³/τ_w³ ∫ τ² γ̇ dτ solved for τ_w; dP/dx = 2τ_w/R."""
    r = d / 2

    def excess(s_w: float) -> float:
        tw = tau_y + s_w
        return math.pi * r**3 / tw**3 * _moment(tau_y, k, n, tw, 2) - q

    s_w = brentq(excess, 1e-14, 1e5, xtol=1e-300, rtol=1e-13)
    return 2 * (tau_y + s_w) / r


def exact_slot_gradient(tau_y, k, n, q, hole, od) -> float:
    """Exact laminar HB narrow slot, width W = π(D_h + OD)/2, gap h = (D_h − OD)/2: flow per unit
    width q = h²/(2τ_w²) ∫ τ γ̇ dτ (stress linear across the gap, zero on the mid-plane);
    dP/dx = 2τ_w/h."""
    width = math.pi * (hole + od) / 2
    h = (hole - od) / 2

    def excess(s_w: float) -> float:
        tw = tau_y + s_w
        return width * h**2 / (2 * tw**2) * _moment(tau_y, k, n, tw, 1) - q

    s_w = brentq(excess, 1e-14, 1e5, xtol=1e-300, rtol=1e-13)
    return 2 * (tau_y + s_w) / h


FLOWS = np.logspace(-6, -0.5, 23)  # m³/s: 1 cm³/s to 0.32 m³/s


def _check_against_exact(merlo, exact) -> None:
    # spec: Merlo's laminar forms within 5 % of the exact solution at drilling flow rates
    # (Q ≥ 0.02 m³/s) and within 8 % at any flow (their C_c, C_a are approximations)
    errors = {q: merlo(q) / exact(q) - 1 for q in FLOWS}
    worst_all = max(abs(e) for e in errors.values())
    worst_drilling = max(abs(e) for q, e in errors.items() if q >= 0.02)
    assert worst_drilling < 0.05, errors
    assert worst_all < 0.08, errors


def test_hb_laminar_pipe_against_exact():
    ty, k, n = c6_hb()
    _check_against_exact(
        lambda q: hb_pipe_laminar_gradient(ty, k, n, q, PIPE_ID),
        lambda q: exact_pipe_gradient(ty, k, n, q, PIPE_ID),
    )


def test_hb_laminar_annulus_against_exact_slot():
    ty, k, n = c6_hb()
    _check_against_exact(
        lambda q: hb_annulus_laminar_gradient(ty, k, n, q, HOLE, OD),
        lambda q: exact_slot_gradient(ty, k, n, q, HOLE, OD),
    )


def test_exact_reference_reduces_to_hagen_poiseuille():
    # the exact reference itself, for a Newtonian fluid: quadrature and root to ~1e-12
    mu, q = 0.02, 1e-3
    assert exact_pipe_gradient(0.0, mu, 1.0, q, PIPE_ID) == pytest.approx(
        128 * mu * q / (math.pi * PIPE_ID**4), rel=1e-9
    )
    h, w = (HOLE - OD) / 2, math.pi * (HOLE + OD) / 2
    assert exact_slot_gradient(0.0, mu, 1.0, q, HOLE, OD) == pytest.approx(
        12 * mu * q / (w * h**3), rel=1e-9
    )


def test_hb_laminar_regime_uses_the_laminar_form():
    rh = rheology_from_readings(C6)
    ty, k, n = c6_hb()
    for q in (1e-4, 1e-3, 5e-3):
        s = pipe_flow(rh, q, PIPE_ID, RHO, "herschel-bulkley")
        assert s.regime == "laminar"
        assert s.gradient_pa_m == pytest.approx(
            hb_pipe_laminar_gradient(ty, k, n, q, PIPE_ID), rel=EXACT
        )
        a = annulus_flow(rh, q, HOLE, OD, RHO, "herschel-bulkley")
        assert a.regime == "laminar"
        assert a.gradient_pa_m == pytest.approx(
            hb_annulus_laminar_gradient(ty, k, n, q, HOLE, OD), rel=EXACT
        )


def test_hb_switch_is_the_larger_friction_factor():
    # Merlo switch: f = max(f_laminar, f_turbulent), so the gradient never falls below the laminar
    # form and the regime flips from laminar to turbulent once as Q rises
    rh = rheology_from_readings(C6)
    ty, k, n = c6_hb()
    regimes = []
    for q in np.logspace(-4, -0.5, 40):
        s = pipe_flow(rh, q, PIPE_ID, RHO, "herschel-bulkley")
        assert s.gradient_pa_m >= hb_pipe_laminar_gradient(ty, k, n, q, PIPE_ID) * (1 - 1e-12)
        v = q / pipe_area(PIPE_ID)
        assert s.gradient_pa_m == pytest.approx(
            2 * s.friction_factor * RHO * v**2 / PIPE_ID, rel=EXACT
        )
        regimes.append(s.regime)
    assert regimes[0] == "laminar" and regimes[-1] == "turbulent"
    assert regimes == sorted(regimes)  # "laminar" < "turbulent": one switch


def test_hb_turbulent_formula():
    # turbulent branch written out from the spec (pipe, C6 at 0.04 m³/s)
    rh = rheology_from_readings(C6)
    ty, k, n = c6_hb()
    q, d = 0.04, PIPE_ID
    r = d / 2
    v = q / (math.pi * r**2)
    cc = 1 - ty / ((2 * n + 1) * (ty + k * ((3 * n + 1) * q / (n * math.pi * r**3)) ** n))
    re = (
        2
        * (3 * n + 1)
        / n
        * RHO
        * v ** (2 - n)
        * r**n
        / (ty * (r / v) ** n + k * ((3 * n + 1) / (n * cc)) ** n)
    )
    c1 = (math.log10(n) + 3.93) / 50
    c2 = (1.75 - math.log10(n)) / 7
    f = c1 * (cc * re) ** (-c2)
    s = pipe_flow(rh, q, d, RHO, "herschel-bulkley")
    assert s.regime == "turbulent"
    assert s.reynolds == pytest.approx(re, rel=EXACT)
    assert s.friction_factor == pytest.approx(f, rel=EXACT)
    assert s.gradient_pa_m == pytest.approx(2 * f * RHO * v**2 / d, rel=EXACT)
    assert s.critical_reynolds == pytest.approx(
        (4 * (3 * n + 1) / (n * c1)) ** (1 / (1 - c2)), rel=EXACT
    )


def test_hb_newtonian_switches_at_re_c():
    # n = 1, τ_y = 0: Merlo = Hagen–Poiseuille below the crossing of 16/Re and 0.0786 Re^-0.25,
    # which is exactly Re_c = (16/0.0786)^(4/3) ≈ 1196
    mu = 0.01
    rh = rheology_from_parameters("newtonian", viscosity=mu)
    re_c = (16 / 0.0786) ** (4 / 3)
    for factor, regime in ((0.99, "laminar"), (1.01, "turbulent")):
        q = factor * re_c * mu / (RHO * PIPE_ID) * pipe_area(PIPE_ID)
        s = pipe_flow(rh, q, PIPE_ID, RHO, "herschel-bulkley")
        assert s.regime == regime
        assert s.reynolds == pytest.approx(factor * re_c, rel=EXACT)
        assert s.critical_reynolds == pytest.approx(re_c, rel=EXACT)


def test_bingham_goes_through_hb_forms():
    bi = rheology_from_parameters("bingham", plastic_viscosity=0.034, yield_point=12.27)
    hb = rheology_from_parameters(
        "herschel-bulkley", yield_stress=12.27, consistency=0.034, flow_index=1.0
    )
    for q in (1e-3, 0.04):
        assert pipe_flow(bi, q, PIPE_ID, RHO, "herschel-bulkley") == pipe_flow(
            hb, q, PIPE_ID, RHO, "herschel-bulkley"
        )
        assert annulus_flow(bi, q, HOLE, OD, RHO, "herschel-bulkley") == annulus_flow(
            hb, q, HOLE, OD, RHO, "herschel-bulkley"
        )


# --------------------------------------------------------------------------- Newtonian, power law


NEWTONIAN_MU = 0.02


def test_newtonian_laminar_pipe_is_hagen_poiseuille():
    rh = power_law_rheology(1.0, NEWTONIAN_MU)
    for q in (1e-5, 1e-4, 1e-3):
        s = pipe_flow(rh, q, PIPE_ID, RHO, "power-law")
        assert s.regime == "laminar"
        # identical algebra, different order of operations: 1e-10
        assert s.gradient_pa_m == pytest.approx(
            128 * NEWTONIAN_MU * q / (math.pi * PIPE_ID**4), rel=EXACT
        )


def test_newtonian_laminar_annulus_is_slot_flow():
    # 24/Re with the hydraulic diameter D_h − OD: dP/dx = 48 μ V/(D_h − OD)², the narrow slot
    rh = power_law_rheology(1.0, NEWTONIAN_MU)
    q = 1e-3
    s = annulus_flow(rh, q, HOLE, OD, RHO, "power-law")
    v = q / annulus_area()
    assert s.regime == "laminar"
    assert s.velocity_m_s == pytest.approx(v, rel=EXACT)
    assert s.gradient_pa_m == pytest.approx(48 * NEWTONIAN_MU * v / (HOLE - OD) ** 2, rel=EXACT)


def test_newtonian_turbulent_dodge_metzner():
    # Dodge–Metzner at n = 1: a = 3.93/50 = 0.0786, b = 0.25. (The brief asked for Blasius'
    # 0.0791; the spec's a(n) gives 0.0786 at n = 1, 0.63 % lower.)
    rh = power_law_rheology(1.0, NEWTONIAN_MU)
    for q in (0.05, 0.1, 0.3):
        s = pipe_flow(rh, q, PIPE_ID, RHO, "power-law")
        v = q / pipe_area(PIPE_ID)
        re = RHO * v * PIPE_ID / NEWTONIAN_MU
        assert s.regime == "turbulent" and re > 2900
        assert s.reynolds == pytest.approx(re, rel=EXACT)
        assert s.friction_factor == pytest.approx(0.0786 * re**-0.25, rel=EXACT)
        assert s.friction_factor == pytest.approx(0.0791 * re**-0.25, rel=0.007)


def _flow_for_reynolds(rh: Rheology, target: float, where: str) -> float:
    """Q giving a Metzner–Reed Re of ``target`` (Re ∝ V^(2−n) at fixed geometry)."""
    q0 = 0.01
    s = (
        pipe_flow(rh, q0, PIPE_ID, RHO, "power-law")
        if where == "pipe"
        else annulus_flow(rh, q0, HOLE, OD, RHO, "power-law")
    )
    return q0 * (target / s.reynolds) ** (1 / (2 - rh.pipe.n))


@pytest.mark.parametrize("where", ["pipe", "annulus"])
@pytest.mark.parametrize("n", [0.3, 0.5, 0.7, 1.0, 1.2])
def test_power_law_friction_continuous(n, where):
    rh = power_law_rheology(n, 0.3)
    re_l, re_t = 3470 - 1370 * n, 4270 - 1370 * n

    def section(re: float) -> FlowSection:
        q = _flow_for_reynolds(rh, re, where)
        return (
            pipe_flow(rh, q, PIPE_ID, RHO, "power-law")
            if where == "pipe"
            else annulus_flow(rh, q, HOLE, OD, RHO, "power-law")
        )

    for limit in (re_l, re_t):
        below, above = section(limit * (1 - 1e-9)), section(limit * (1 + 1e-9))
        # f is continuous: a 1e-9 step in Re moves f by ~1e-9; a jump would be percent-sized
        assert abs(above.friction_factor / below.friction_factor - 1) < 1e-6
    assert section(re_l * 0.99).regime == "laminar"
    assert section(0.5 * (re_l + re_t)).regime == "transitional"
    assert section(re_t * 1.01).regime == "turbulent"
    # the middle of the transition: f halfway between f_lam(Re_L) and f_turb(Re_T)
    laminar = 16 if where == "pipe" else 24
    a, b = (math.log10(n) + 3.93) / 50, (1.75 - math.log10(n)) / 7
    mid = section(0.5 * (re_l + re_t))
    assert mid.friction_factor == pytest.approx(0.5 * (laminar / re_l + a / re_t**b), rel=1e-8)


def test_hb_law_equals_power_law_only_at_n_1():
    # with τ_y = 0 the Merlo laminar forms equal the power-law laminar ones (the shear-rate
    # corrections are the same), but Merlo's Reynolds number carries 2(3n+1)/n in place of 8
    for n, same in ((1.0, True), (0.6, False)):
        rh = power_law_rheology(n, 0.3)
        pl = pipe_flow(rh, 1e-4, PIPE_ID, RHO, "power-law")
        hb = pipe_flow(rh, 1e-4, PIPE_ID, RHO, "herschel-bulkley")
        assert hb.gradient_pa_m == pytest.approx(pl.gradient_pa_m, rel=EXACT)
        assert (abs(hb.reynolds / pl.reynolds - 1) < EXACT) is same


# ----------------------------------------------------------------------- API RP 13D, field units

LB, GAL, INCH, FT = 0.45359237, 3.785411784e-3, 0.0254, 0.3048
PSI = LB * 9.80665 / INCH**2
PPG, GPM, CP = LB / GAL, GAL / 60, 1e-3
# exact field constants from the unit definitions; API RP 13D prints them rounded:
V_CONST = GPM / (math.pi / 4 * INCH**2) / FT  # ft/s from gpm and in²: 0.408
RE_CONST = PPG * FT * INCH / CP  # 928
DP_CONST = 1 / (2 * PPG * FT**2 / INCH * FT / PSI)  # 25.81
K_CONST = 10 * 1.0678 * 0.4788026  # dyne·sⁿ/cm² per dial unit: 5.11


def test_field_constants_are_the_published_ones():
    # each published constant is the exact one rounded to its printed digits
    assert V_CONST == pytest.approx(0.408, abs=0.0005)
    assert RE_CONST == pytest.approx(928, abs=0.5)
    assert DP_CONST == pytest.approx(25.81, abs=0.005)
    assert K_CONST == pytest.approx(5.11, abs=0.005)


def _field_friction(re: float, n: float, laminar: float) -> float:
    re_l, re_t = 3470 - 1370 * n, 4270 - 1370 * n
    a, b = (math.log10(n) + 3.93) / 50, (1.75 - math.log10(n)) / 7
    if re <= re_l:
        return laminar / re
    if re >= re_t:
        return a / re**b
    return laminar / re_l + (re - re_l) / (re_t - re_l) * (a / re_t**b - laminar / re_l)


def field_pipe_psi_ft(r: dict, q_gpm: float, d_in: float, rho_ppg: float) -> float:
    """API RP 13D pipe, field units (K in dyne·sⁿ/cm², μ in cP, V ft/s, D in), psi/ft."""
    n = 3.32 * math.log10(r[600] / r[300])
    k = K_CONST * r[600] / 1022**n
    v = V_CONST * q_gpm / d_in**2
    mu = 100 * k * (96 * v / d_in) ** (n - 1) * ((3 * n + 1) / (4 * n)) ** n
    re = RE_CONST * v * d_in * rho_ppg / mu
    return _field_friction(re, n, 16) * v**2 * rho_ppg / (DP_CONST * d_in)


def field_annulus_psi_ft(r: dict, q_gpm: float, d2: float, d1: float, rho_ppg: float) -> float:
    """API RP 13D annulus, field units, psi/ft."""
    n = 0.657 * math.log10(r[100] / r[3])
    k = K_CONST * r[100] / 170.2**n
    v = V_CONST * q_gpm / (d2**2 - d1**2)
    mu = 100 * k * (144 * v / (d2 - d1)) ** (n - 1) * ((2 * n + 1) / (3 * n)) ** n
    re = RE_CONST * v * (d2 - d1) * rho_ppg / mu
    return _field_friction(re, n, 24) * v**2 * rho_ppg / (DP_CONST * (d2 - d1))


@pytest.mark.parametrize("q", [0.002, 0.01, 0.02, 0.04, 0.1])  # all three pipe regimes
def test_power_law_si_against_field_units(q):
    rh = rheology_from_readings(C6, "power-law")
    q_gpm, rho_ppg = q / GPM, RHO / PPG
    psi_per_ft = PSI / FT
    pipe = pipe_flow(rh, q, PIPE_ID, RHO, "power-law")
    ann = annulus_flow(rh, q, HOLE, OD, RHO, "power-law")
    # same formulas with exact unit conversions: round-off only
    assert pipe.gradient_pa_m / psi_per_ft == pytest.approx(
        field_pipe_psi_ft(C6, q_gpm, PIPE_ID / INCH, rho_ppg), rel=EXACT
    )
    assert ann.gradient_pa_m / psi_per_ft == pytest.approx(
        field_annulus_psi_ft(C6, q_gpm, HOLE / INCH, OD / INCH, rho_ppg), rel=EXACT
    )
    assert ann.velocity_m_s / FT == pytest.approx(
        V_CONST * q_gpm / ((HOLE / INCH) ** 2 - (OD / INCH) ** 2), rel=EXACT
    )


def test_power_law_regimes_c6():
    rh = rheology_from_readings(C6, "power-law")
    regimes = {pipe_flow(rh, q, PIPE_ID, RHO, "power-law").regime for q in (0.01, 0.02, 0.04)}
    assert regimes == {"laminar", "transitional", "turbulent"}


# --------------------------------------------------------------------------- zero flow, bad input


@pytest.mark.parametrize("law", ["power-law", "herschel-bulkley"])
@pytest.mark.parametrize("model", ["herschel-bulkley", "bingham", "power-law"])
def test_zero_flow_no_friction_whatever_the_yield_stress(model, law):
    rh = rheology_from_readings(C6, model)
    assert rh.yield_stress_pa > 3
    for s in (pipe_flow(rh, 0.0, PIPE_ID, RHO, law), annulus_flow(rh, 0.0, HOLE, OD, RHO, law)):
        assert (s.velocity_m_s, s.reynolds, s.friction_factor, s.gradient_pa_m) == (0, 0, 0, 0)
        assert s.regime == "laminar"
    ty, k, n = c6_hb()
    assert hb_pipe_laminar_gradient(ty, k, n, 0.0, PIPE_ID) == 0.0
    assert hb_annulus_laminar_gradient(ty, k, n, 0.0, HOLE, OD) == 0.0


def test_bad_input_rejected():
    rh = rheology_from_readings(C6)
    with pytest.raises(CaseError, match="fluid.flow_rate.*negative"):
        pipe_flow(rh, -0.01, PIPE_ID, RHO, "power-law")
    with pytest.raises(CaseError, match="fluid.flow_rate"):
        annulus_flow(rh, -0.01, HOLE, OD, RHO, "herschel-bulkley")
    with pytest.raises(CaseError, match="inner diameter"):
        pipe_flow(rh, 0.01, 0.0, RHO, "herschel-bulkley")
    with pytest.raises(CaseError, match="wellbore: hole diameter 0.127 m is not larger"):
        annulus_flow(rh, 0.01, 0.127, 0.127, RHO, "herschel-bulkley")
    with pytest.raises(CaseError, match="wellbore: hole diameter"):
        annulus_flow(rh, 0.01, 0.1, 0.127, RHO, "power-law")
    with pytest.raises(CaseError, match="fluid.density"):
        pipe_flow(rh, 0.01, PIPE_ID, 0.0, "power-law")
    with pytest.raises(CaseError, match="fluid.model"):
        pipe_flow(rh, 0.01, PIPE_ID, RHO, "casson")
    given = rheology_from_parameters(
        "herschel-bulkley", yield_stress=3.2, consistency=0.32, flow_index=0.71
    )
    with pytest.raises(CaseError, match="power-law pipe parameters"):
        pipe_flow(given, 0.01, PIPE_ID, RHO, "power-law")
