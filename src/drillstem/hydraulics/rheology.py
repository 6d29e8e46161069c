"""Drilling-fluid rheology from Fann 35 viscometer readings (diss. Eq. 94–96, 107;
docs/theory/hydraulics.md, Rheology from viscometer readings).

A reading is a dial deflection θ (degrees) at a rotor speed N (rpm). With the R1-B1-F1 geometry the
wall shear stress is ``FANN_STRESS_PA · θ`` (Pa) and the shear rate ``FANN_SHEAR_RATE · N`` (1/s).
Everything returned is SI: stresses in Pa, viscosities in Pa·s, consistencies in Pa·sⁿ.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from ..case.errors import CaseError
from .viscometer import _FIELD, _dial_at, _show, _stress_and_rate
from .viscometer import FANN_SHEAR_RATE as FANN_SHEAR_RATE  # re-exported: the instrument
from .viscometer import FANN_STRESS_PA as FANN_STRESS_PA
from .viscometer import LBF_PER_100FT2_PA as LBF_PER_100FT2_PA
from .viscometer import check_readings as check_readings

MODELS = ("herschel-bulkley", "power-law", "bingham", "newtonian")
METHODS = ("dissertation", "api", "least-squares")

_PARAMETERS = "fluid.rheology"


@dataclass(frozen=True)
class PowerLawParameters:
    """Power-law fluid τ = K γ̇ⁿ: flow index n (-) and consistency K (Pa·sⁿ)."""

    n: float
    k_pa_sn: float

    def to_dict(self) -> dict:
        """``{"n", "k_pa_sn"}``."""
        return {"n": self.n, "k_pa_sn": self.k_pa_sn}


@dataclass(frozen=True)
class Rheology:
    """A drilling fluid's rheology, SI; ``model`` names the model meant for the losses.

    Herschel–Bulkley fields: yield stress (Pa), consistency (Pa·sⁿ), flow index (-). Bingham fields:
    plastic viscosity (Pa·s), yield point (Pa). ``pipe`` and ``annulus``: the API RP 13D power-law
    pair. A field is None where the readings (or the given parameters) do not determine it.
    """

    model: str
    yield_stress_pa: float | None
    consistency_pa_sn: float | None
    flow_index: float | None
    plastic_viscosity_pa_s: float | None
    yield_point_pa: float | None
    pipe: PowerLawParameters | None
    annulus: PowerLawParameters | None
    yield_stress_method: str | None = None
    notes: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        """The parameters as plain numbers (the power-law pair nested, or None if neither)."""
        power_law = None
        if self.pipe is not None or self.annulus is not None:
            power_law = {
                "pipe": None if self.pipe is None else self.pipe.to_dict(),
                "annulus": None if self.annulus is None else self.annulus.to_dict(),
            }
        return {
            "model": self.model,
            "yield_stress_pa": self.yield_stress_pa,
            "consistency_pa_sn": self.consistency_pa_sn,
            "flow_index": self.flow_index,
            "plastic_viscosity_pa_s": self.plastic_viscosity_pa_s,
            "yield_point_pa": self.yield_point_pa,
            "power_law": power_law,
        }


# --------------------------------------------------------------------------- readings


def bingham_fit(readings: Mapping[float | str, float]) -> tuple[float, float]:
    """Bingham plastic (Eq. 107): plastic viscosity (Pa·s) and yield point (Pa).

    ``PV = θ600 − θ300`` in cP, ``YP = θ300 − PV`` in dial units (× FANN_STRESS_PA for Pa).
    """
    rpm, dial = check_readings(readings)
    t600, t300 = _dial_at(rpm, dial, (600.0, 300.0), "the Bingham fit")
    pv_cp = t600 - t300
    return pv_cp * 1e-3, (t300 - pv_cp) * FANN_STRESS_PA


def _pipe_power_law(rpm: np.ndarray, dial: np.ndarray) -> PowerLawParameters:
    """API RP 13D pipe pair: ``n_p = 3.32 log10(θ600/θ300)``, ``K_p = τ600 / 1022^n_p``."""
    t600, t300 = _dial_at(rpm, dial, (600.0, 300.0), "the power-law pipe fit")
    n = 3.32 * math.log10(t600 / t300)
    return PowerLawParameters(n, FANN_STRESS_PA * t600 / 1022.0**n)


def _annulus_power_law(rpm: np.ndarray, dial: np.ndarray) -> PowerLawParameters:
    """API RP 13D annulus pair: ``n_a = 0.657 log10(θ100/θ3)``, ``K_a = τ100 / 170.2^n_a``."""
    t100, t3 = _dial_at(rpm, dial, (100.0, 3.0), "the power-law annulus fit")
    if t3 <= 0:
        raise CaseError(
            f"{_FIELD}: the power-law annulus fit needs a positive 3-rpm reading; "
            f"{_show(rpm, dial)} has {t3:g}"
        )
    n = 0.657 * math.log10(t100 / t3)
    return PowerLawParameters(n, FANN_STRESS_PA * t100 / 170.2**n)


def power_law_fit(
    readings: Mapping[float | str, float],
) -> tuple[PowerLawParameters, PowerLawParameters]:
    """API RP 13D power law: the (pipe, annulus) pairs (n, K Pa·sⁿ); needs 600, 300, 100, 3 rpm."""
    rpm, dial = check_readings(readings)
    return _pipe_power_law(rpm, dial), _annulus_power_law(rpm, dial)


# --------------------------------------------------------------------------- Herschel–Bulkley


def _log_fit(rate: np.ndarray, stress: np.ndarray, tau_y: float) -> tuple[float, float]:
    """(K Pa·sⁿ, n): straight line of log10(τ − τ_y) against log10 γ̇ over all readings."""
    slope, intercept = np.polyfit(np.log10(rate), np.log10(stress - tau_y), 1)
    return float(10.0**intercept), float(slope)


def dissertation_yield_stress(rate: np.ndarray, stress: np.ndarray) -> tuple[float | None, str]:
    """Eq. 95–96: τ_y (Pa) from the stress τ* at γ̇_m = √(γ̇_min γ̇_max), or (None, why not).

    τ* is interpolated linearly in γ̇ between the neighbouring readings; ``τ_y = (τ*² − τ_min
    τ_max)/(2τ* − τ_min − τ_max)``. None when the denominator is not negative, τ_y < 0 or
    τ_y ≥ τ_min. ``rate`` (1/s) and ``stress`` (Pa) sorted by rate.
    """
    t_min, t_max = float(stress[0]), float(stress[-1])
    rate_m = math.sqrt(float(rate[0]) * float(rate[-1]))
    t_star = float(np.interp(rate_m, rate, stress))
    denominator = 2.0 * t_star - t_min - t_max
    if denominator >= 0:
        return None, f"2τ* − τ_min − τ_max = {denominator:.6g} Pa is not negative"
    tau_y = (t_star**2 - t_min * t_max) / denominator
    if -1e-12 * t_max < tau_y < 0:  # round-off of a yield-free (e.g. Newtonian) curve
        tau_y = 0.0
    if tau_y < 0:
        return None, f"τ_y = {tau_y:.6g} Pa is negative"
    if tau_y >= t_min:
        return None, f"τ_y = {tau_y:.6g} Pa is not below the lowest stress {t_min:.6g} Pa"
    return tau_y, ""


def _hb_api(rpm: np.ndarray, dial: np.ndarray) -> tuple[float, float, float, tuple[str, ...]]:
    """API RP 13D: ``τ_y = 2θ3 − θ6``, ``n = 3.32 log10((θ600 − τ_y)/(θ300 − τ_y))``,
    ``K = (θ300 − τ_y)/511ⁿ`` (dial units → Pa, Pa·sⁿ). A negative τ_y is set to 0, with a note."""
    t3, t6, t300, t600 = _dial_at(rpm, dial, (3.0, 6.0, 300.0, 600.0), "the api yield stress")
    tau_y = 2.0 * t3 - t6
    notes: tuple[str, ...] = ()
    if tau_y < 0:
        notes = (f"api yield stress 2θ3 − θ6 = {tau_y:g} dial units is negative; set to 0",)
        tau_y = 0.0
    n = 3.32 * math.log10((t600 - tau_y) / (t300 - tau_y))
    k = (t300 - tau_y) / 511.0**n
    return tau_y * FANN_STRESS_PA, k * FANN_STRESS_PA, n, notes


def _hb_dissertation(
    rpm: np.ndarray, dial: np.ndarray
) -> tuple[float, float, float, str, tuple[str, ...]]:
    """Eq. 95–96 and the log-log fit of n and K; falls back to api (with a note) if Eq. 95 fails."""
    if rpm.size < 3:
        raise CaseError(
            f"{_FIELD}: the dissertation yield stress needs at least 3 readings; "
            f"{_show(rpm, dial)} has {rpm.size}"
        )
    rate, stress = _stress_and_rate(rpm, dial)
    tau_y, why = dissertation_yield_stress(rate, stress)
    if tau_y is not None:
        k, n = _log_fit(rate, stress, tau_y)
        return tau_y, k, n, "dissertation", ()
    note = f"dissertation method fell back to api: {why}"
    try:
        tau_y, k, n, notes = _hb_api(rpm, dial)
    except CaseError as error:
        raise CaseError(f"{note}, and {error}") from None
    return tau_y, k, n, "api", (note, *notes)


def _hb_least_squares(rpm: np.ndarray, dial: np.ndarray) -> tuple[float, float, float, tuple]:
    """Non-linear least squares of τ = τ_y + K γ̇ⁿ over all readings (Pa), τ_y ≥ 0, K, n > 0."""
    if rpm.size < 3:
        raise CaseError(
            f"{_FIELD}: the least-squares fit needs at least 3 readings; "
            f"{_show(rpm, dial)} has {rpm.size}"
        )
    rate, stress = _stress_and_rate(rpm, dial)
    guess_y = 0.5 * float(stress[0])
    above = stress > guess_y  # all but a zero lowest reading
    k0, n0 = _log_fit(rate[above], stress[above], guess_y)
    k0, n0 = max(k0, 1e-12), min(max(n0, 0.05), 5.0)

    def residual(x: np.ndarray) -> np.ndarray:
        return x[0] + x[1] * rate ** x[2] - stress

    def jacobian(x: np.ndarray) -> np.ndarray:
        power = rate ** x[2]
        return np.column_stack([np.ones_like(rate), power, x[1] * power * np.log(rate)])

    fit = least_squares(
        residual,
        x0=[guess_y, k0, n0],
        jac=jacobian,
        bounds=([0.0, 1e-300, 1e-6], [np.inf, np.inf, np.inf]),
        x_scale=[float(stress[-1]), k0, 1.0],
        method="trf",
        ftol=1e-15,
        xtol=1e-15,
        gtol=1e-15,
        max_nfev=20000,
    )
    tau_y, k, n = (float(v) for v in fit.x)
    notes: tuple[str, ...] = ()
    if tau_y <= 1e-12 * float(stress[-1]):
        tau_y = 0.0
        notes = ("least-squares yield stress at its bound 0",)
    return tau_y, k, n, notes


def herschel_bulkley_fit(
    readings: Mapping[float | str, float], method: str = "dissertation"
) -> tuple[float, float, float, str, tuple[str, ...]]:
    """Herschel–Bulkley τ = τ_y + K γ̇ⁿ (Eq. 94) from the readings.

    Returns (τ_y Pa, K Pa·sⁿ, n, the method used, notes). ``method``: ``dissertation`` (Eq. 95–96,
    falling back to ``api`` when Eq. 95 fails), ``api`` (API RP 13D) or ``least-squares``.
    """
    if method not in METHODS:
        raise CaseError(
            f"fluid.yield_stress_method: {method!r} — expected one of {', '.join(METHODS)}"
        )
    rpm, dial = check_readings(readings)
    if method == "dissertation":
        return _hb_dissertation(rpm, dial)
    if method == "api":
        tau_y, k, n, notes = _hb_api(rpm, dial)
        return tau_y, k, n, "api", notes
    tau_y, k, n, notes = _hb_least_squares(rpm, dial)
    return tau_y, k, n, "least-squares", notes


# --------------------------------------------------------------------------- Rheology builders


def _optional(fit, *args):
    """``fit(*args)``, or (None, the reason) where the readings do not allow it."""
    try:
        return fit(*args), None
    except CaseError as error:
        return None, str(error)


def rheology_from_readings(
    readings: Mapping[float | str, float],
    model: str = "herschel-bulkley",
    method: str = "dissertation",
) -> Rheology:
    """Every parameter the readings determine; ``model`` (herschel-bulkley, power-law, bingham)
    is the one meant for the losses and must be determined, the others are filled where possible
    (a note says why one is missing). ``method`` selects the Herschel–Bulkley yield stress.

    Examples:
        The Fann 35 readings of the C6 mud: the Bingham plastic viscosity is θ600 − θ300 =
        34 cP and the API pipe flow index 3.32 log₁₀(θ600/θ300):

        >>> import math
        >>> from drillstem.hydraulics import rheology_from_readings
        >>> readings = {3: 8, 6: 10, 100: 32, 200: 46, 300: 58, 600: 92}
        >>> mud = rheology_from_readings(readings)
        >>> mud.model, round(mud.plastic_viscosity_pa_s * 1e3, 6)
        ('herschel-bulkley', 34.0)
        >>> round(mud.pipe.n, 4), round(3.32 * math.log10(92 / 58), 4)
        (0.6652, 0.6652)
    """
    if model not in MODELS or model == "newtonian":
        raise CaseError(
            f"{_PARAMETERS}.model: {model!r} from viscometer readings — expected herschel-bulkley, "
            "power-law or bingham (a Newtonian fluid is given by its viscosity)"
        )
    rpm, dial = check_readings(readings)
    if model == "herschel-bulkley":
        hb, why_h = herschel_bulkley_fit(readings, method), None
    else:
        hb, why_h = _optional(herschel_bulkley_fit, readings, method)
    bingham, why_b = _optional(bingham_fit, readings)
    pipe, why_p = _optional(_pipe_power_law, rpm, dial)
    annulus, why_a = _optional(_annulus_power_law, rpm, dial)
    if model == "bingham":
        if bingham is None:
            raise CaseError(why_b)
        if bingham[1] < 0:
            raise CaseError(
                f"{_FIELD}: Bingham yield point θ300 − PV = {bingham[1] / FANN_STRESS_PA:g} dial "
                f"units is negative for {_show(rpm, dial)}; choose another model"
            )
    if model == "power-law" and (pipe is None or annulus is None):
        raise CaseError(why_p or why_a)
    missing = (
        ("herschel-bulkley", why_h),
        ("bingham", why_b),
        ("power-law pipe", why_p),
        ("power-law annulus", why_a),
    )
    notes = [f"{name} parameters not determined: {why}" for name, why in missing if why]
    tau_y, k, n, used, hb_notes = hb if hb is not None else (None, None, None, None, ())
    return Rheology(
        model=model,
        yield_stress_pa=tau_y,
        consistency_pa_sn=k,
        flow_index=n,
        plastic_viscosity_pa_s=None if bingham is None else bingham[0],
        yield_point_pa=None if bingham is None else bingham[1],
        pipe=pipe,
        annulus=annulus,
        yield_stress_method=used,
        notes=(*hb_notes, *notes),
    )


_REQUIRED = {
    "herschel-bulkley": ("yield_stress", "consistency", "flow_index"),
    "power-law": ("consistency", "flow_index"),
    "bingham": ("plastic_viscosity", "yield_point"),
    "newtonian": ("viscosity",),
}
_MAY_BE_ZERO = ("yield_stress", "yield_point")


def _parameter(params: dict, name: str) -> float:
    """A given rheology parameter as a float: finite, positive (≥ 0 for a yield stress)."""
    value = params[name]
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise CaseError(f"{_PARAMETERS}.{name}: {value!r} is not a number") from None
    low_ok = number >= 0 if name in _MAY_BE_ZERO else number > 0
    if not math.isfinite(number) or not low_ok:
        bound = "≥ 0" if name in _MAY_BE_ZERO else "> 0"
        raise CaseError(f"{_PARAMETERS}.{name}: {value!r} — expected a finite number {bound}")
    return number


def rheology_from_parameters(model: str, **params: float) -> Rheology:
    """A rheology given directly, SI (Pa, Pa·sⁿ, Pa·s).

    ``herschel-bulkley``: yield_stress, consistency, flow_index; ``power-law``: consistency,
    flow_index (the same pair in pipe and annulus, τ_y = 0); ``bingham``: plastic_viscosity,
    yield_point; ``newtonian``: viscosity (power law n = 1, K = μ; Bingham PV = μ, YP = 0).
    """
    if model not in MODELS:
        raise CaseError(f"{_PARAMETERS}.model: {model!r} — expected one of {', '.join(MODELS)}")
    required = _REQUIRED[model]
    unknown = sorted(set(params) - set(required))
    missing = [name for name in required if name not in params]
    if unknown or missing:
        parts = [f"unknown {', '.join(unknown)}"] if unknown else []
        parts += [f"missing {', '.join(missing)}"] if missing else []
        raise CaseError(
            f"{_PARAMETERS}: {'; '.join(parts)} for model {model!r} (expects {', '.join(required)})"
        )
    p = {name: _parameter(params, name) for name in required}
    if model == "herschel-bulkley":
        return Rheology(
            model, p["yield_stress"], p["consistency"], p["flow_index"], None, None, None, None
        )
    if model == "power-law":
        pair = PowerLawParameters(p["flow_index"], p["consistency"])
        return Rheology(model, 0.0, pair.k_pa_sn, pair.n, None, None, pair, pair)
    if model == "bingham":
        return Rheology(
            model, None, None, None, p["plastic_viscosity"], p["yield_point"], None, None
        )
    mu = p["viscosity"]
    pair = PowerLawParameters(1.0, mu)
    return Rheology(model, 0.0, mu, 1.0, mu, 0.0, pair, pair)
