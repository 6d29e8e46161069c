"""Frictional pressure losses in the string bore and in the annulus (diss. 4.2.2;
docs/theory/hydraulics.md, Frictional pressure losses).

Two laws: ``power-law`` (API RP 13D, Metzner–Reed Reynolds number, Dodge–Metzner turbulence, the
pre-2006 laminar/transitional/turbulent limits) and ``herschel-bulkley`` (Merlo et al. 1995, as in
the dissertation's Appendix F; a Bingham plastic goes through it with n = 1, K = PV, τ_y = YP).
SI throughout: flow rate m³/s, diameters m, density kg/m³, gradients Pa/m, Fanning friction factors.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..case.errors import CaseError
from .rheology import PowerLawParameters, Rheology

LAWS = ("power-law", "herschel-bulkley")


@dataclass(frozen=True)
class FlowSection:
    """Flow in one section: mean velocity (m/s), Reynolds numbers, regime, Fanning friction factor
    and the frictional pressure gradient (Pa/m, ≥ 0).

    ``critical_reynolds``: the power law's laminar limit Re_L (transitional up to Re_T), or the
    Herschel–Bulkley Re_c of Merlo et al.
    """

    velocity_m_s: float
    reynolds: float
    critical_reynolds: float
    regime: str
    friction_factor: float
    gradient_pa_m: float


# --------------------------------------------------------------------------- input checks


def _check_flow(flow_rate: float, density: float) -> None:
    """CaseError for a negative or non-finite flow rate or a non-positive density."""
    if not math.isfinite(flow_rate) or flow_rate < 0:
        raise CaseError(
            f"fluid.flow_rate: {flow_rate!r} m³/s — expected a finite flow rate ≥ 0 "
            "(a negative flow rate is not supported)"
        )
    if not math.isfinite(density) or density <= 0:
        raise CaseError(f"fluid.density: {density!r} kg/m³ — expected a finite density > 0")


def _check_pipe(diameter: float) -> None:
    """CaseError unless the bore diameter (m) is positive and finite."""
    if not math.isfinite(diameter) or diameter <= 0:
        raise CaseError(f"string: inner diameter {diameter!r} m — expected a diameter > 0")


def _check_annulus(hole_diameter: float, outer_diameter: float) -> None:
    """CaseError unless 0 < OD < hole diameter (m)."""
    if not math.isfinite(outer_diameter) or outer_diameter <= 0:
        raise CaseError(f"string: outer diameter {outer_diameter!r} m — expected a diameter > 0")
    if not math.isfinite(hole_diameter) or hole_diameter <= outer_diameter:
        raise CaseError(
            f"wellbore: hole diameter {hole_diameter!r} m is not larger than the string OD "
            f"{outer_diameter!r} m (no annulus)"
        )


def _check_law(law: str) -> None:
    """CaseError unless ``law`` is one of LAWS."""
    if law not in LAWS:
        raise CaseError(f"fluid.model: loss law {law!r} — expected one of {', '.join(LAWS)}")


def _no_flow(critical: float) -> FlowSection:
    """A fluid at rest: no velocity, no friction, whatever its yield stress."""
    return FlowSection(0.0, 0.0, critical, "laminar", 0.0, 0.0)


# --------------------------------------------------------------------------- power law (API RP 13D)


def dodge_metzner(n: float) -> tuple[float, float]:
    """Dodge–Metzner turbulent ``f = a / Re^b``: ``a = (log10 n + 3.93)/50``, ``b = (1.75 −
    log10 n)/7``."""
    return (math.log10(n) + 3.93) / 50.0, (1.75 - math.log10(n)) / 7.0


def power_law_limits(n: float) -> tuple[float, float]:
    """Laminar and turbulent Reynolds limits ``Re_L = 3470 − 1370 n``, ``Re_T = 4270 − 1370 n``."""
    return 3470.0 - 1370.0 * n, 4270.0 - 1370.0 * n


def power_law_friction(reynolds: float, n: float, laminar: float) -> tuple[float, str]:
    """Fanning f and regime at a Metzner–Reed Reynolds number (> 0).

    ``laminar``: the constant of ``f = laminar/Re`` (16 pipe, 24 annulus). Between Re_L and Re_T,
    f is linear in Re from the laminar f at Re_L to the turbulent f at Re_T.
    """
    re_l, re_t = power_law_limits(n)
    a, b = dodge_metzner(n)
    if reynolds <= re_l:
        return laminar / reynolds, "laminar"
    if reynolds >= re_t:
        return a / reynolds**b, "turbulent"
    f_l = laminar / re_l
    f_t = a / re_t**b
    return f_l + (reynolds - re_l) / (re_t - re_l) * (f_t - f_l), "transitional"


def _power_law_section(
    params: PowerLawParameters,
    velocity: float,
    diameter: float,
    density: float,
    shear: float,
    shape: float,
    laminar: float,
) -> FlowSection:
    """Common power-law section: ``μ_e = K (shear V/D)^(n−1) shapeⁿ``, ``Re = ρ V D/μ_e``,
    ``dP/dx = 2 f ρ V²/D`` (D the hydraulic diameter, m)."""
    n, k = params.n, params.k_pa_sn
    re_l, _ = power_law_limits(n)
    if velocity == 0:
        return _no_flow(re_l)
    mu_e = k * (shear * velocity / diameter) ** (n - 1.0) * shape**n
    reynolds = density * velocity * diameter / mu_e
    f, regime = power_law_friction(reynolds, n, laminar)
    return FlowSection(
        velocity, reynolds, re_l, regime, f, 2.0 * f * density * velocity**2 / diameter
    )


def power_law_pipe(
    params: PowerLawParameters, flow_rate: float, diameter: float, density: float
) -> FlowSection:
    """Power-law flow in a pipe of inner diameter ``diameter`` (m):
    ``μ_e = K (8V/D)^(n−1) ((3n+1)/(4n))ⁿ``, laminar f = 16/Re."""
    n = params.n
    velocity = flow_rate / (math.pi / 4.0 * diameter**2)
    return _power_law_section(
        params, velocity, diameter, density, 8.0, (3.0 * n + 1.0) / (4.0 * n), 16.0
    )


def power_law_annulus(
    params: PowerLawParameters,
    flow_rate: float,
    hole_diameter: float,
    outer_diameter: float,
    density: float,
) -> FlowSection:
    """Power-law flow in an annulus (m): ``μ_e = K (12V/(D_h−OD))^(n−1) ((2n+1)/(3n))ⁿ``,
    laminar f = 24/Re."""
    n = params.n
    velocity = flow_rate / (math.pi / 4.0 * (hole_diameter**2 - outer_diameter**2))
    return _power_law_section(
        params,
        velocity,
        hole_diameter - outer_diameter,
        density,
        12.0,
        (2.0 * n + 1.0) / (3.0 * n),
        24.0,
    )


# ------------------------------------------------------------------ Herschel–Bulkley (Merlo)


def merlo_constants(n: float) -> tuple[float, float]:
    """``C1 = (log10 n + 3.93)/50``, ``C2 = (1.75 − log10 n)/7``."""
    return dodge_metzner(n)


def hb_pipe_laminar_gradient(
    tau_y: float, k: float, n: float, flow_rate: float, diameter: float
) -> float:
    """Laminar Herschel–Bulkley pipe gradient, Pa/m (Merlo):
    ``dP/dx = (4/D)[τ_y + K((3n+1)/(n C_c) · 8Q/(πD³))ⁿ]`` with ``C_c = 1 − τ_y/((2n+1)(τ_y +
    K((3n+1)Q/(nπR³))ⁿ))``; 0 at Q = 0."""
    if flow_rate == 0:
        return 0.0
    c_c = _pipe_cc(tau_y, k, n, flow_rate, diameter)
    shear = (3.0 * n + 1.0) / (n * c_c) * 8.0 * flow_rate / (math.pi * diameter**3)
    return 4.0 / diameter * (tau_y + k * shear**n)


def _pipe_cc(tau_y: float, k: float, n: float, flow_rate: float, diameter: float) -> float:
    """Merlo's pipe correction ``C_c`` (-)."""
    radius = diameter / 2.0
    stress = k * ((3.0 * n + 1.0) * flow_rate / (n * math.pi * radius**3)) ** n
    return 1.0 - tau_y / ((2.0 * n + 1.0) * (tau_y + stress))


def hb_annulus_laminar_gradient(
    tau_y: float, k: float, n: float, flow_rate: float, hole_diameter: float, outer_diameter: float
) -> float:
    """Laminar Herschel–Bulkley annulus gradient, Pa/m (Merlo, slot):
    ``dP/dx = (4/(D_h−OD))[τ_y + K(16(2n+1)/(n C_a (D_h−OD)) · Q/(π(D_h²−OD²)))ⁿ]``; 0 at Q = 0."""
    if flow_rate == 0:
        return 0.0
    c_a = _annulus_ca(tau_y, k, n, flow_rate, hole_diameter, outer_diameter)
    gap2 = hole_diameter - outer_diameter
    shear = (
        16.0
        * (2.0 * n + 1.0)
        / (n * c_a * gap2)
        * flow_rate
        / (math.pi * (hole_diameter**2 - outer_diameter**2))
    )
    return 4.0 / gap2 * (tau_y + k * shear**n)


def _annulus_ca(
    tau_y: float, k: float, n: float, flow_rate: float, hole_diameter: float, outer_diameter: float
) -> float:
    """Merlo's annulus correction ``C_a`` (-)."""
    r_h, r_o = hole_diameter / 2.0, outer_diameter / 2.0
    rate = (2.0 * n + 1.0) * 2.0 * flow_rate / (n * math.pi * (r_h - r_o) * (r_h**2 - r_o**2))
    return 1.0 - tau_y / ((n + 1.0) * (tau_y + k * rate**n))


def _hb_section(
    velocity: float,
    reynolds: float,
    critical: float,
    correction: float,
    laminar_gradient: float,
    diameter: float,
    density: float,
    n: float,
) -> FlowSection:
    """Laminar or turbulent, whichever Fanning f is larger (they switch where they cross)."""
    c1, c2 = merlo_constants(n)
    f_turbulent = c1 * (correction * reynolds) ** (-c2)
    f_laminar = laminar_gradient * diameter / (2.0 * density * velocity**2)
    if f_laminar >= f_turbulent:
        return FlowSection(velocity, reynolds, critical, "laminar", f_laminar, laminar_gradient)
    gradient = 2.0 * f_turbulent * density * velocity**2 / diameter
    return FlowSection(velocity, reynolds, critical, "turbulent", f_turbulent, gradient)


def hb_pipe(
    tau_y: float, k: float, n: float, flow_rate: float, diameter: float, density: float
) -> FlowSection:
    """Herschel–Bulkley (Merlo) pipe flow: generalised ``Re = 2(3n+1)/n · ρ V^(2−n) Rⁿ /
    [τ_y (R/V)ⁿ + K((3n+1)/(n C_c))ⁿ]``, ``Re_c = (4(3n+1)/(n C1))^(1/(1−C2))``, turbulent
    ``f = C1 (C_c Re)^(−C2)``."""
    c1, c2 = merlo_constants(n)
    critical = (4.0 * (3.0 * n + 1.0) / (n * c1)) ** (1.0 / (1.0 - c2))
    if flow_rate == 0:
        return _no_flow(critical)
    radius = diameter / 2.0
    velocity = flow_rate / (math.pi * radius**2)
    c_c = _pipe_cc(tau_y, k, n, flow_rate, diameter)
    denominator = tau_y * (radius / velocity) ** n + k * ((3.0 * n + 1.0) / (n * c_c)) ** n
    reynolds = 2.0 * (3.0 * n + 1.0) / n * density * velocity ** (2.0 - n) * radius**n / denominator
    laminar = hb_pipe_laminar_gradient(tau_y, k, n, flow_rate, diameter)
    return _hb_section(velocity, reynolds, critical, c_c, laminar, diameter, density, n)


def hb_annulus(
    tau_y: float,
    k: float,
    n: float,
    flow_rate: float,
    hole_diameter: float,
    outer_diameter: float,
    density: float,
) -> FlowSection:
    """Herschel–Bulkley (Merlo, slot) annular flow: ``Re = 4(2n+1)/n · ρ V^(2−n) hⁿ / [τ_y (h/V)ⁿ
    + K(2(2n+1)/(n C_a))ⁿ]``, h = (D_h − OD)/2, ``Re_c = (8(2n+1)/(n C1))^(1/(1−C2))``, turbulent
    ``f = C1 (C_a Re)^(−C2)``."""
    c1, c2 = merlo_constants(n)
    critical = (8.0 * (2.0 * n + 1.0) / (n * c1)) ** (1.0 / (1.0 - c2))
    if flow_rate == 0:
        return _no_flow(critical)
    gap2 = hole_diameter - outer_diameter
    h = gap2 / 2.0
    velocity = flow_rate / (math.pi / 4.0 * (hole_diameter**2 - outer_diameter**2))
    c_a = _annulus_ca(tau_y, k, n, flow_rate, hole_diameter, outer_diameter)
    denominator = tau_y * (h / velocity) ** n + k * (2.0 * (2.0 * n + 1.0) / (n * c_a)) ** n
    reynolds = 4.0 * (2.0 * n + 1.0) / n * density * velocity ** (2.0 - n) * h**n / denominator
    laminar = hb_annulus_laminar_gradient(tau_y, k, n, flow_rate, hole_diameter, outer_diameter)
    return _hb_section(velocity, reynolds, critical, c_a, laminar, gap2, density, n)


# ------------------------------------------------------------------ dispatch on the rheology


def _power_law_pair(rheology: Rheology, where: str) -> PowerLawParameters:
    """The rheology's power-law pair for ``where`` ("pipe" or "annulus"), or a CaseError."""
    pair = rheology.pipe if where == "pipe" else rheology.annulus
    if pair is None:
        raise CaseError(
            f"fluid: power-law losses need the power-law {where} parameters (viscometer readings "
            f"at 600/300 and 100/3 rpm, or a power-law or newtonian rheology); the "
            f"{rheology.model} rheology given has none"
        )
    return pair


def hb_parameters(rheology: Rheology, where: str) -> tuple[float, float, float]:
    """(τ_y Pa, K Pa·sⁿ, n) for the Herschel–Bulkley forms in ``where`` ("pipe" or "annulus").

    Bingham: (YP, PV, 1); power law: (0, K, n) of that section's pair; Herschel–Bulkley and
    Newtonian: their own fields.
    """
    if rheology.model == "bingham":
        values = (rheology.yield_point_pa, rheology.plastic_viscosity_pa_s, 1.0)
    elif rheology.model == "power-law":
        pair = _power_law_pair(rheology, where)
        values = (0.0, pair.k_pa_sn, pair.n)
    else:
        values = (rheology.yield_stress_pa, rheology.consistency_pa_sn, rheology.flow_index)
    if any(v is None for v in values):
        raise CaseError(f"fluid: the {rheology.model} rheology lacks the parameters for its losses")
    tau_y, k, n = (float(v) for v in values)  # type: ignore[arg-type]
    if tau_y < 0 or k <= 0 or n <= 0:
        raise CaseError(
            f"fluid: rheology τ_y = {tau_y:g} Pa, K = {k:g} Pa·sⁿ, n = {n:g} — expected "
            "τ_y ≥ 0, K > 0, n > 0"
        )
    return tau_y, k, n


def pipe_flow(
    rheology: Rheology, flow_rate: float, diameter: float, density: float, law: str
) -> FlowSection:
    """Flow inside the string (bore ``diameter``, m) at ``flow_rate`` (m³/s), fluid ``density``
    (kg/m³), by ``law`` (power-law with ``rheology.pipe``, or herschel-bulkley)."""
    _check_law(law)
    _check_flow(flow_rate, density)
    _check_pipe(diameter)
    if law == "power-law":
        return power_law_pipe(_power_law_pair(rheology, "pipe"), flow_rate, diameter, density)
    tau_y, k, n = hb_parameters(rheology, "pipe")
    return hb_pipe(tau_y, k, n, flow_rate, diameter, density)


def annulus_flow(
    rheology: Rheology,
    flow_rate: float,
    hole_diameter: float,
    outer_diameter: float,
    density: float,
    law: str,
) -> FlowSection:
    """Flow in the annulus between the hole (or casing ID) and the string OD (m), by ``law``
    (power-law with ``rheology.annulus``, or herschel-bulkley)."""
    _check_law(law)
    _check_flow(flow_rate, density)
    _check_annulus(hole_diameter, outer_diameter)
    if law == "power-law":
        pair = _power_law_pair(rheology, "annulus")
        return power_law_annulus(pair, flow_rate, hole_diameter, outer_diameter, density)
    tau_y, k, n = hb_parameters(rheology, "annulus")
    return hb_annulus(tau_y, k, n, flow_rate, hole_diameter, outer_diameter, density)
