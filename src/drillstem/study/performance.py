"""Drilling performance (PERFORMANCE.md; diss. ch. 5, Eq. 118–120).

Rock strength from the sonic log, mechanical specific energy (Teale 1965), rate of penetration
(Warren 1987 with Hareland & Nygaard's wear and hydraulics functions; Bourgoyne & Young 1974) and
their calibration on a log interval.

Arguments are SI (N, N·m, m, m/s, Pa, kg/m³) with the rotary speed in rev/min. The published ROP
constants keep their field units (Warren: ROP ft/h, S psi, d_b in, N rpm, W klbf; Bourgoyne &
Young: ln ft/h); the functions convert their arguments and results.

Missing data: a NaN sample in gives NaN out for that sample (missing in, missing out); no function
makes a NaN of its own. A value for which a result is undefined raises ``CaseError`` (a
``ValueError``) naming the rows, except where a docstring says the rows are masked or reported.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd
from scipy import optimize, stats

from ..case.errors import CaseError

# --- exact unit factors (international inch, foot and avoirdupois pound; standard gravity) ---
INCH = 0.0254  # m
FOOT = 0.3048  # m
LBF = 0.45359237 * 9.80665  # N (4.4482216152605)
KLBF = 1000.0 * LBF  # N
PSI = LBF / INCH**2  # Pa (6894.757…)
FT_PER_H = FOOT / 3600.0  # m/s
FT_LBF = FOOT * LBF  # N·m
LBM_PER_GAL = 0.45359237 / 3.785411784e-3  # kg/m³ (119.826…)
KLBF_PER_IN = KLBF / INCH  # N/m (175 126.8…)
MPA = 1e6  # Pa

# --------------------------------------------------------------------------------------------
# small helpers
# --------------------------------------------------------------------------------------------


def _array(value: Any, name: str) -> np.ndarray:
    """``value`` as a float array; a clear error where it is not numeric."""
    try:
        return np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise CaseError(f"{name}: {value!r} is not a number or an array of numbers") from exc


def _rows(mask: np.ndarray, limit: int = 8) -> str:
    """The rows where ``mask`` holds, as text: ``row 3`` / ``rows 1, 4, 9 (and 12 more)``."""
    mask = np.asarray(mask, dtype=bool)
    if mask.ndim == 0:
        return "the value"
    idx = np.argwhere(mask)
    names = [str(int(i[0])) if len(i) == 1 else str(tuple(int(k) for k in i)) for i in idx]
    more = f" (and {len(names) - limit} more)" if len(names) > limit else ""
    head = "row" if len(names) == 1 else "rows"
    return f"{head} {', '.join(names[:limit])}{more}"


def _require(bad: np.ndarray, where: str, what: str) -> None:
    """Raise ``CaseError`` naming the rows where ``bad`` holds (NaN rows are never ``bad``)."""
    bad = np.asarray(bad, dtype=bool)
    if np.any(bad):
        raise CaseError(f"{where}: {what} ({_rows(bad)})")


def _positive(x: np.ndarray, where: str, unit: str, allow_zero: bool = False) -> None:
    """Finite values of ``x`` must be > 0 (≥ 0 with ``allow_zero``); NaN passes as missing."""
    with np.errstate(invalid="ignore"):
        bad = (x < 0) if allow_zero else (x <= 0)
    bad = bad | np.isinf(x)
    _require(bad, where, f"expected a finite value {'≥' if allow_zero else '>'} 0 {unit}".strip())


def _finite_constant(value: float, where: str, low: float | None = None, strict: bool = True):
    """A finite scalar constant, above ``low`` (strictly unless ``strict`` is False)."""
    try:
        v = float(value)
    except (TypeError, ValueError) as exc:
        raise CaseError(f"{where}: {value!r} is not a number") from exc
    if not math.isfinite(v):
        raise CaseError(f"{where}: {v!r} is not finite")
    if low is not None and (v <= low if strict else v < low):
        raise CaseError(f"{where}: {v:g}, expected {'>' if strict else '≥'} {low:g}")
    return v


def _out(x: np.ndarray) -> float | np.ndarray:
    """A 0-d result as a float, otherwise the array."""
    x = np.asarray(x)
    return float(x) if x.ndim == 0 else x


def bit_area(bit_diameter: float | np.ndarray) -> float | np.ndarray:
    """Bit face area π d_b²/4, m², from the bit diameter in m."""
    d = _array(bit_diameter, "bit_diameter")
    _positive(d, "bit_diameter", "m")
    return _out(0.25 * np.pi * d**2)


# --------------------------------------------------------------------------------------------
# rock strength from sonic (Eq. 118)
# --------------------------------------------------------------------------------------------

SONIC_VALIDITY: dict[str, dict[str, Any]] = {
    "onyia": {
        "lithology": "any, with constants fitted to the field (Onyia 1988 form)",
        "dt_us_per_ft": (40.0, 200.0),
        "defined": "Δt > k2 (singular at Δt = k2)",
    },
    "horsrud": {
        "lithology": "shale (Horsrud 2001, North Sea, mostly high-porosity Tertiary shale)",
        "dt_us_per_ft": (40.0, 200.0),
        "defined": "Δt > 0",
    },
    "lal": {
        "lithology": "shale (Lal 1999, North Sea, high-porosity Tertiary shale)",
        "dt_us_per_ft": (40.0, 200.0),
        "defined": "0 < Δt < 304.8 µs/ft (UCS ≤ 0 beyond)",
    },
    "mcnally": {
        "lithology": "sandstone (McNally 1987, fine-grained sandstones, Bowen Basin)",
        "dt_us_per_ft": (40.0, 200.0),
        "defined": "Δt > 0",
    },
}
"""Per correlation: its lithology and origin, a plausibility band for the compressional slowness
of sedimentary rock (about 40 µs/ft for a dense carbonate matrix to 200 µs/ft, near the 189 µs/ft
of water) and where the formula is defined. The band is this module's plausibility check, not
the authors' published data ranges, which are narrower and should be taken from the sources."""


def _check_constants(correlation: str, constants: Mapping[str, float], needed: Sequence[str]):
    """``constants`` must be exactly ``needed``; the message names the missing and the unknown."""
    missing = [k for k in needed if k not in constants]
    unknown = [k for k in constants if k not in needed]
    problems = []
    if missing:
        problems.append(f"missing constant(s) {', '.join(missing)}")
    if unknown:
        problems.append(f"unknown constant(s) {', '.join(unknown)}")
    if problems:
        raise CaseError(f"ucs_from_sonic({correlation!r}): " + "; ".join(problems))


def _onyia_mpa(dt: np.ndarray, k1: float, k2: float, k3: float) -> np.ndarray:
    """Onyia form ``k3 + 1/(k1 (Δt − k2)²)``, MPa; Δt in µs/ft, k1 1/(MPa (µs/ft)²), k2 µs/ft,
    k3 MPa. Δt ≤ k2 is refused: the formula is singular at k2 and not monotonic below it."""
    k1 = _finite_constant(k1, "ucs_from_sonic('onyia').k1", 0.0)
    k2 = _finite_constant(k2, "ucs_from_sonic('onyia').k2")
    k3 = _finite_constant(k3, "ucs_from_sonic('onyia').k3")
    with np.errstate(invalid="ignore"):
        _require(dt <= k2, "ucs_from_sonic('onyia')", f"Δt ≤ k2 = {k2:g} µs/ft is singular")
    return k3 + 1.0 / (k1 * (dt - k2) ** 2)


def _horsrud_mpa(dt: np.ndarray) -> np.ndarray:
    """Horsrud (2001), shale: ``0.77 (304.8/Δt)^2.93`` MPa, Δt in µs/ft."""
    return 0.77 * (304.8 / dt) ** 2.93


def _lal_mpa(dt: np.ndarray) -> np.ndarray:
    """Lal (1999), shale: ``10 (304.8/Δt − 1)`` MPa, Δt in µs/ft (< 304.8 for UCS > 0)."""
    with np.errstate(invalid="ignore"):
        _require(dt >= 304.8, "ucs_from_sonic('lal')", "Δt ≥ 304.8 µs/ft gives UCS ≤ 0")
    return 10.0 * (304.8 / dt - 1.0)


def _mcnally_mpa(dt: np.ndarray) -> np.ndarray:
    """McNally (1987), sandstone: ``1200 exp(−0.036 Δt)`` MPa, Δt in µs/ft."""
    return 1200.0 * np.exp(-0.036 * dt)


_SONIC: dict[str, tuple[Callable[..., np.ndarray], tuple[str, ...]]] = {
    "onyia": (_onyia_mpa, ("k1", "k2", "k3")),
    "horsrud": (_horsrud_mpa, ()),
    "lal": (_lal_mpa, ()),
    "mcnally": (_mcnally_mpa, ()),
}


def ucs_from_sonic(dt_us_per_ft, correlation: str, **constants: float) -> float | np.ndarray:
    """Unconfined compressive strength, Pa, from the compressional slowness Δt in µs/ft.

    Correlations (UCS in MPa inside, returned in Pa):

    - ``onyia``: ``k3 + 1/(k1 (Δt − k2)²)`` with k1 in 1/(MPa (µs/ft)²) (> 0), k2 in µs/ft and
      k3 in MPa, all three required; the most plausible reading of the dissertation's Eq. 118.
      Defined for Δt > k2 only: Δt ≤ k2 raises (singular at k2). Valid for the lithology and the
      Δt range of the data the constants were fitted to.
    - ``horsrud``: shale, ``0.77 (304.8/Δt)^2.93`` (Horsrud 2001, North Sea shales, mostly
      high-porosity Tertiary); defined for Δt > 0.
    - ``lal``: shale, ``10 (304.8/Δt − 1)`` (Lal 1999, North Sea high-porosity Tertiary shale);
      Δt ≥ 304.8 µs/ft gives UCS ≤ 0 and raises.
    - ``mcnally``: sandstone, ``1200 exp(−0.036 Δt)`` (McNally 1987, fine-grained sandstones);
      defined for Δt > 0.

    All four are empirical: use them in the lithology they were fitted to, for sedimentary rock
    with Δt of about 40–200 µs/ft (``SONIC_VALIDITY``; see ``outside_validity``). Δt ≤ 0 raises;
    a NaN sample (missing) gives NaN for that sample.
    """
    key = str(correlation).lower()
    if key not in _SONIC:
        raise CaseError(
            f"ucs_from_sonic: unknown correlation {correlation!r}; expected one of "
            + ", ".join(_SONIC)
        )
    func, needed = _SONIC[key]
    _check_constants(key, constants, needed)
    dt = _array(dt_us_per_ft, "dt_us_per_ft")
    _positive(dt, f"ucs_from_sonic({key!r}).dt_us_per_ft", "µs/ft")
    return _out(func(dt, **constants) * MPA)


def outside_validity(dt_us_per_ft, correlation: str) -> bool | np.ndarray:
    """True where Δt (µs/ft) lies outside the plausibility band of ``SONIC_VALIDITY``
    (NaN samples count as outside: they have no strength)."""
    key = str(correlation).lower()
    if key not in SONIC_VALIDITY:
        raise CaseError(f"outside_validity: unknown correlation {correlation!r}")
    low, high = SONIC_VALIDITY[key]["dt_us_per_ft"]
    dt = _array(dt_us_per_ft, "dt_us_per_ft")
    out = ~((dt >= low) & (dt <= high))
    return bool(out) if out.ndim == 0 else out


def lithology_from_gamma_ray(gamma_ray, cutoff: float = 65.0) -> np.ndarray:
    """``'shale'`` where the gamma ray (API) is at or above ``cutoff`` (diss.: 65 API), else
    ``'sand'``; a missing (NaN) sample raises, since it has no lithology."""
    gr = np.atleast_1d(_array(gamma_ray, "gamma_ray"))
    _require(~np.isfinite(gr), "lithology_from_gamma_ray", "gamma ray missing or not finite")
    return np.where(gr >= float(cutoff), "shale", "sand")


def lithology_from_tops(depth, tops: Sequence[tuple[float, str]]) -> np.ndarray:
    """The lithology at each depth (m) from formation tops ``[(top_m, lithology), …]``: a
    formation runs from its top to the next top. Depths above the shallowest top raise."""
    z = np.atleast_1d(_array(depth, "depth"))
    if not tops:
        raise CaseError("lithology_from_tops: no formation tops given")
    ordered = sorted(((float(t), str(name)) for t, name in tops), key=lambda p: p[0])
    top_depths = np.array([t for t, _ in ordered])
    names = np.array([name for _, name in ordered])
    _require(~np.isfinite(z), "lithology_from_tops", "depth missing or not finite")
    first = f"depth above the first top {top_depths[0]:g} m"
    _require(z < top_depths[0], "lithology_from_tops", first)
    return names[np.searchsorted(top_depths, z, side="right") - 1]


def ucs_by_lithology(
    dt_us_per_ft, lithology, correlations: Mapping[str, str | tuple[str, Mapping[str, float]]]
) -> np.ndarray:
    """UCS, Pa, per sample with the correlation chosen by its lithology.

    ``lithology``: one name per sample (from ``lithology_from_gamma_ray`` or
    ``lithology_from_tops``); ``correlations``: lithology → correlation name, or
    (name, constants) for ``onyia``; e.g. ``{"shale": "horsrud", "sand": "mcnally"}``.
    A lithology without a correlation raises, naming it and its rows.
    """
    dt = np.atleast_1d(_array(dt_us_per_ft, "dt_us_per_ft"))
    lith = np.atleast_1d(np.asarray(lithology, dtype=str))
    if lith.shape != dt.shape:
        raise CaseError(f"ucs_by_lithology: {lith.shape} lithologies for {dt.shape} samples")
    out = np.empty_like(dt)
    for name in np.unique(lith):
        rows = lith == name
        if name not in correlations:
            raise CaseError(
                f"ucs_by_lithology: no correlation for lithology {name!r} ({_rows(rows)})"
            )
        spec = correlations[name]
        corr, consts = (spec, {}) if isinstance(spec, str) else (spec[0], dict(spec[1]))
        out[rows] = ucs_from_sonic(dt[rows], corr, **consts)
    return out


# --------------------------------------------------------------------------------------------
# mechanical specific energy (Eq. 119)
# --------------------------------------------------------------------------------------------


def mechanical_specific_energy(wob, rpm, torque, rop, bit_diameter) -> float | np.ndarray:
    """Teale's mechanical specific energy, Pa: ``WOB/A_b + 2π N T/(A_b ROP)``.

    ``wob`` N (≥ 0), ``rpm`` rev/min (≥ 0; N = rpm/60 rev/s inside), ``torque`` N·m (≥ 0),
    ``rop`` m/s (> 0: with no penetration the energy per volume is undefined and raises),
    ``bit_diameter`` m; A_b = π d_b²/4. Divide by ``MPA`` or ``PSI`` for MPa or psi.
    """
    w, n = _array(wob, "wob"), _array(rpm, "rpm")
    t, r = _array(torque, "torque"), _array(rop, "rop")
    for x, name, unit in ((w, "wob", "N"), (n, "rpm", "rev/min"), (t, "torque", "N·m")):
        _positive(x, f"mechanical_specific_energy.{name}", unit, allow_zero=True)
    _positive(r, "mechanical_specific_energy.rop", "m/s (no penetration: MSE undefined)")
    area = _array(bit_area(bit_diameter), "bit_diameter")
    return _out(w / area + 2.0 * np.pi * (n / 60.0) * t / (area * r))


def adjusted_mse(mse, efficiency: float = 0.35) -> float | np.ndarray:
    """Adjusted MSE ``E_m · MSE``, Pa, from MSE in Pa; ``efficiency`` E_m in (0, 1] (field
    default 0.35; the dissertation uses 0.2)."""
    e = _finite_constant(efficiency, "adjusted_mse.efficiency", 0.0)
    if e > 1.0:
        raise CaseError(f"adjusted_mse.efficiency: {e:g}, expected a fraction in (0, 1]")
    m = _array(mse, "mse")
    _positive(m, "adjusted_mse.mse", "Pa", allow_zero=True)
    return _out(e * m)


def drilling_efficiency(ucs, mse_adj) -> float | np.ndarray:
    """Efficiency ``UCS / MSE_adj`` (dimensionless) from UCS and adjusted MSE in Pa; ≈ 1 is
    efficient drilling, 1/6–1/2 poor (diss. Fig. 5.5, which compares with UCS, not with the
    confined strength Dupriest uses)."""
    u, m = _array(ucs, "ucs"), _array(mse_adj, "mse_adj")
    _positive(u, "drilling_efficiency.ucs", "Pa")
    _positive(m, "drilling_efficiency.mse_adj", "Pa")
    return _out(u / m)


MSE_LOG_COLUMNS = ("wob", "rpm_surface", "torque", "rop")


def _ucs_column(frame: pd.DataFrame, ucs) -> np.ndarray:
    """UCS per row, Pa: a scalar, an array of the frame's length, or the name of a column."""
    if isinstance(ucs, str):
        if ucs not in frame.columns:
            raise CaseError(f"mse_profile.ucs: no column {ucs!r} in the log")
        values = frame[ucs].to_numpy(dtype=float)
    else:
        values = np.broadcast_to(_array(ucs, "ucs"), (len(frame),)).astype(float)
    _positive(values, "mse_profile.ucs", "Pa")
    return values


def _mse_reasons(columns: dict[str, np.ndarray]) -> np.ndarray:
    """Per row, why MSE is missing ('' where it is defined)."""
    reasons = np.full(len(columns["rop"]), "", dtype=object)
    for name, values in columns.items():
        lack = ~np.isfinite(values) & (reasons == "")
        reasons[lack] = f"missing {name}"
    with np.errstate(invalid="ignore"):
        for name in ("wob", "rpm_surface", "torque"):
            neg = (columns[name] < 0) & (reasons == "")
            reasons[neg] = f"negative {name}"
        stopped = (columns["rop"] <= 0) & (reasons == "")
    reasons[stopped] = "rop <= 0 (not drilling)"
    return reasons


def mse_profile(
    frame: pd.DataFrame, bit_diameter: float, efficiency: float = 0.35, ucs=None
) -> pd.DataFrame:
    """MSE along a log, on the frame's index.

    ``frame`` has columns ``wob`` (N), ``rpm_surface`` (rev/min), ``torque`` (N·m, as logged:
    surface torque overstates the bit's) and ``rop`` (m/s); ``bit_diameter`` m; ``efficiency``
    E_m; ``ucs`` Pa: a scalar, an array per row or the name of a column.

    Columns: ``mse_pa``, ``mse_mpa``, ``mse_psi``, ``mse_adj_pa`` and, with ``ucs``,
    ``mse_adj_over_ucs`` (≈ 1 efficient, 2–6 poor) and ``efficiency`` (UCS/MSE_adj), plus
    ``missing_reason``: '' where the row is defined, else why its values are missing (NaN):
    a missing or negative input, or ``rop <= 0`` (not drilling).
    """
    absent = [c for c in MSE_LOG_COLUMNS if c not in frame.columns]
    if absent:
        raise CaseError(f"mse_profile: the log has no column(s) {', '.join(absent)}")
    cols = {c: frame[c].to_numpy(dtype=float) for c in MSE_LOG_COLUMNS}
    reasons = _mse_reasons(cols)
    ok = reasons == ""
    mse = np.full(len(frame), np.nan)
    if np.any(ok):
        mse[ok] = mechanical_specific_energy(
            cols["wob"][ok],
            cols["rpm_surface"][ok],
            cols["torque"][ok],
            cols["rop"][ok],
            bit_diameter,
        )
    else:
        bit_area(bit_diameter)  # still check the diameter
    adj = np.full(len(frame), np.nan)
    adj[ok] = adjusted_mse(mse[ok], efficiency)
    out = pd.DataFrame(
        {"mse_pa": mse, "mse_mpa": mse / MPA, "mse_psi": mse / PSI, "mse_adj_pa": adj},
        index=frame.index,
    )
    if ucs is not None:
        strength = _ucs_column(frame, ucs)
        lack = ok & ~np.isfinite(strength)
        reasons[lack] = "missing ucs (ratio and efficiency only)"
        with np.errstate(invalid="ignore", divide="ignore"):
            out["mse_adj_over_ucs"] = adj / strength
            out["efficiency"] = np.where(adj > 0, strength / adj, np.nan)
        zero = ok & (adj == 0) & np.isfinite(strength)
        reasons[zero] = "mse_adj = 0 (efficiency only)"
    out["missing_reason"] = reasons.astype(str)
    return out


# --------------------------------------------------------------------------------------------
# Warren / Hareland–Nygaard ROP (Eq. 120)
# --------------------------------------------------------------------------------------------

WARREN_UNITS: dict[str, str] = {
    "rop": "ft/h",
    "S": "psi (rock strength)",
    "d_b": "in (bit diameter)",
    "N": "rpm",
    "W": "klbf (weight on bit)",
    "a": "h·rpm^b·klbf²/(ft·psi²·in³)  (a S² d_b³/(N^b W²) is in h/ft)",
    "b": "dimensionless (exponent of rpm)",
    "c": "h·rpm·in/ft  (c/(N d_b) is in h/ft)",
}
"""Warren's field units, in which the constants a, b, c are published and returned."""


def wear_function(wear) -> float | np.ndarray:
    """Hareland–Nygaard bit-wear function ``W_f = 1 − ΔBG/8`` from the IADC dull grade ΔBG
    (eighths worn, 0 ≤ ΔBG < 8; dimensionless)."""
    g = _array(wear, "wear")
    with np.errstate(invalid="ignore"):
        _require(
            (g < 0) | (g >= 8) | ~np.isfinite(g),
            "wear",
            "expected a dull grade ΔBG with 0 ≤ ΔBG < 8",
        )
    return _out(1.0 - g / 8.0)


def _hydraulics(f_hyd) -> np.ndarray:
    """The chip hold-down function, > 0 (Hareland–Nygaard: ≥ 1; 1 is perfect cleaning)."""
    f = _array(f_hyd, "f_hyd")
    with np.errstate(invalid="ignore"):
        _require(~(f > 0) | np.isinf(f), "f_hyd", "expected a finite hydraulics factor > 0")
    return f


def _warren_constants(a: float, b: float, c: float, where: str) -> tuple[float, float, float]:
    return (
        _finite_constant(a, f"{where}.a", 0.0),
        _finite_constant(b, f"{where}.b"),
        _finite_constant(c, f"{where}.c", 0.0, strict=False),
    )


def warren_rop_field(W_klbf, N_rpm, S_psi, d_in, a, b, c) -> np.ndarray:
    """Warren's perfect-cleaning ROP in ft/h, all in field units (``WARREN_UNITS``):
    ``[a S² d_b³/(N^b W²) + c/(N d_b)]⁻¹``."""
    with np.errstate(divide="ignore"):
        resist = a * S_psi**2 * d_in**3 / (N_rpm**b * W_klbf**2) + c / (N_rpm * d_in)
        return 1.0 / resist


def warren_rop(wob, rpm, ucs, bit_diameter, a, b, c, wear=0.0, f_hyd=1.0) -> float | np.ndarray:
    """Rate of penetration, m/s, by Warren's model with Hareland & Nygaard's functions:
    ``ROP = W_f/f_hyd · [a S² d_b³/(N^b W²) + c/(N d_b)]⁻¹``.

    ``wob`` N (≥ 0), ``rpm`` rev/min (≥ 0), ``ucs`` (rock strength S) Pa (≥ 0),
    ``bit_diameter`` m; ``a``, ``b``, ``c`` in Warren's field units (``WARREN_UNITS``; a > 0,
    c ≥ 0); ``wear`` the dull grade ΔBG in eighths (W_f = 1 − ΔBG/8); ``f_hyd`` the hydraulics
    (chip hold-down) divisor, 1 for perfect cleaning. No WOB or no rotation gives ROP 0.
    """
    a, b, c = _warren_constants(a, b, c, "warren_rop")
    w, n, s = _array(wob, "wob"), _array(rpm, "rpm"), _array(ucs, "ucs")
    d = _array(bit_diameter, "bit_diameter")
    _positive(w, "warren_rop.wob", "N", allow_zero=True)
    _positive(n, "warren_rop.rpm", "rev/min", allow_zero=True)
    _positive(s, "warren_rop.ucs", "Pa", allow_zero=True)
    _positive(d, "warren_rop.bit_diameter", "m")
    factor = _array(wear_function(wear), "wear") / _hydraulics(f_hyd)
    rop = warren_rop_field(w / KLBF, n, s / PSI, d / INCH, a, b, c)
    return _out(factor * rop * FT_PER_H)


def warren_rock_strength(rop, wob, rpm, bit_diameter, a, b, c, wear=0.0, f_hyd=1.0):
    """Rock strength S, Pa, from drilling data by inverting Warren's model ("inverted ROP"):
    ``S = √((W_f/(f_hyd ROP) − c/(N d_b)) N^b W²/(a d_b³))`` in field units.

    ``rop`` m/s, ``wob`` N, ``rpm`` rev/min (all > 0), ``bit_diameter`` m, the rest as for
    ``warren_rop``. Undefined where ``W_f/(f_hyd ROP) ≤ c/(N d_b)``: the ROP is at or above what
    the c term alone allows, so no positive strength reproduces it.

    Scalars: returns a float, or raises ``CaseError`` (a ``ValueError``) where undefined.
    Arrays: returns a ``numpy.ma.MaskedArray`` in Pa, masked (data NaN, fill value NaN) on the
    rows where S is undefined or an input is missing (NaN); ``np.ma.getmaskarray`` gives them.
    """
    a, b, c = _warren_constants(a, b, c, "warren_rock_strength")
    r, w, n = _array(rop, "rop"), _array(wob, "wob"), _array(rpm, "rpm")
    d = _array(bit_diameter, "bit_diameter")
    for x, name, unit in (
        (r, "rop", "m/s"),
        (w, "wob", "N"),
        (n, "rpm", "rev/min"),
        (d, "bit_diameter", "m"),
    ):
        _positive(x, f"warren_rock_strength.{name}", unit)
    factor = _array(wear_function(wear), "wear") / _hydraulics(f_hyd)
    W, d_in = w / KLBF, d / INCH
    q = factor / (r / FT_PER_H) - c / (n * d_in)
    with np.errstate(invalid="ignore"):
        undefined = q <= 0
    scalar = np.ndim(q) == 0
    if scalar and bool(undefined):
        raise CaseError(
            "warren_rock_strength: undefined — W_f/(f_hyd ROP) = "
            f"{float(factor / (r / FT_PER_H)):.6g} h/ft ≤ c/(N d_b) = {float(c / (n * d_in)):.6g}"
            " h/ft (the ROP is at or above the c-term limit)"
        )
    with np.errstate(invalid="ignore"):
        s = np.sqrt(np.where(undefined, np.nan, q) * n**b * W**2 / (a * d_in**3)) * PSI
    if scalar:
        return float(s)
    mask = undefined | ~np.isfinite(s)
    return np.ma.masked_array(np.where(mask, np.nan, s), mask=mask, fill_value=np.nan)


# --------------------------------------------------------------------------------------------
# Bourgoyne & Young (1974), Applied Drilling Engineering form
# --------------------------------------------------------------------------------------------

BY_TERMS: dict[str, str] = {
    "a1": "1 (intercept; formation strength), ln(ft/h)",
    "a2": "x2 = 10000 − D, D true vertical depth in ft (normal compaction)",
    "a3": "x3 = D^0.69 (g_p − 9.0), g_p pore gradient in lbm/gal (undercompaction)",
    "a4": "x4 = D (g_p − ρ_c), ρ_c ECD in lbm/gal (pressure differential)",
    "a5": "x5 = ln[(W/d_b − (W/d_b)_t)/(4 − (W/d_b)_t)], W/d_b in klbf/in (bit weight)",
    "a6": "x6 = ln(N/60), N in rpm (rotary speed)",
    "a7": "x7 = −h, h fractional tooth dullness (tooth wear)",
    "a8": "x8 = F_j/1000, F_j jet impact force in lbf (bit hydraulics)",
}
"""The eight terms of ``ln ROP[ft/h] = a1 + Σ a_j x_j`` (Bourgoyne et al. 1986, ADE §5.8)."""

BY_NAMES = tuple(BY_TERMS)


def bourgoyne_young_features(
    depth,
    pore_gradient,
    ecd,
    bit_diameter,
    wob,
    rpm,
    tooth_wear,
    jet_impact_force,
    threshold_wob_per_in,
) -> np.ndarray:
    """The terms x2…x8 of ``BY_TERMS`` (field units), shape (…, 7), from SI inputs.

    ``depth`` true vertical depth m (≥ 0); ``pore_gradient`` pore pressure as an equivalent
    density kg/m³ (p_pore/(g D)); ``ecd`` equivalent circulating density kg/m³; ``bit_diameter``
    m; ``wob`` N; ``rpm`` rev/min (> 0); ``tooth_wear`` fractional tooth dullness h in [0, 1];
    ``jet_impact_force`` N (≥ 0); ``threshold_wob_per_in`` threshold WOB per unit bit diameter in
    N/m (SI; 1 klbf/in = ``KLBF_PER_IN`` N/m), below 4 klbf/in. WOB per diameter at or below
    the threshold makes x5 undefined and raises, naming the rows.
    """
    where = "bourgoyne_young"
    D, gp, rc = _array(depth, "depth"), _array(pore_gradient, "pore_gradient"), _array(ecd, "ecd")
    d, w, n = _array(bit_diameter, "bit_diameter"), _array(wob, "wob"), _array(rpm, "rpm")
    h, fj = _array(tooth_wear, "tooth_wear"), _array(jet_impact_force, "jet_impact_force")
    wt = _array(threshold_wob_per_in, "threshold_wob_per_in") / KLBF_PER_IN
    _positive(D, f"{where}.depth", "m", allow_zero=True)
    _positive(gp, f"{where}.pore_gradient", "kg/m³")
    _positive(rc, f"{where}.ecd", "kg/m³")
    _positive(d, f"{where}.bit_diameter", "m")
    _positive(w, f"{where}.wob", "N", allow_zero=True)
    _positive(n, f"{where}.rpm", "rev/min")
    _positive(fj, f"{where}.jet_impact_force", "N", allow_zero=True)
    with np.errstate(invalid="ignore"):
        _require((h < 0) | (h > 1), f"{where}.tooth_wear", "expected a fraction in [0, 1]")
        _require(
            (wt < 0) | (wt >= 4),
            f"{where}.threshold_wob_per_in",
            "expected 0 ≤ threshold < 4 klbf/in (700 kN/m)",
        )
    D_ft, gp_ppg, rc_ppg = D / FOOT, gp / LBM_PER_GAL, rc / LBM_PER_GAL
    wd = (w / KLBF) / (d / INCH)
    with np.errstate(invalid="ignore"):
        _require(wd <= wt, f"{where}.wob", "WOB per bit diameter at or below the threshold")
    x = np.broadcast_arrays(
        10000.0 - D_ft,
        D_ft**0.69 * (gp_ppg - 9.0),
        D_ft * (gp_ppg - rc_ppg),
        np.log((wd - wt) / (4.0 - wt)),
        np.log(n / 60.0),
        -h,
        (fj / LBF) / 1000.0,
    )
    return np.stack(x, axis=-1)


def bourgoyne_young_rop(
    depth,
    pore_gradient,
    ecd,
    bit_diameter,
    wob,
    rpm,
    tooth_wear,
    jet_impact_force,
    threshold_wob_per_in,
    a1,
    a2,
    a3,
    a4,
    a5,
    a6,
    a7,
    a8,
) -> float | np.ndarray:
    """Rate of penetration, m/s, by Bourgoyne & Young's eight-term model,
    ``ROP[ft/h] = exp(a1 + Σ_{j=2..8} a_j x_j)`` with the x_j of ``BY_TERMS`` (Applied Drilling
    Engineering form; x6 = ln(N/60)).

    Inputs in SI as documented in ``bourgoyne_young_features``: depth m (TVD), pore_gradient and
    ecd kg/m³ (equivalent densities), bit_diameter m, wob N, rpm rev/min, tooth_wear fraction,
    jet_impact_force N, threshold_wob_per_in N/m. ``a1`` … ``a8`` are the published constants
    (a1 in ln(ft/h), a2…a8 per unit of their field-unit x_j).
    """
    coeffs = [
        _finite_constant(v, f"bourgoyne_young_rop.{k}")
        for k, v in zip(BY_NAMES, (a1, a2, a3, a4, a5, a6, a7, a8), strict=True)
    ]
    x = bourgoyne_young_features(
        depth,
        pore_gradient,
        ecd,
        bit_diameter,
        wob,
        rpm,
        tooth_wear,
        jet_impact_force,
        threshold_wob_per_in,
    )
    return _out(np.exp(coeffs[0] + x @ np.array(coeffs[1:])) * FT_PER_H)


# --------------------------------------------------------------------------------------------
# calibration
# --------------------------------------------------------------------------------------------

MIN_POINTS = 10
MIN_SPREAD = 1e-3  # coefficient of variation below which a variable has "no spread"


@dataclass
class Calibration:
    """A fitted ROP model.

    ``model``: ``'warren'`` or ``'bourgoyne_young'``; ``constants``: the fitted (and fixed)
    constants in their published field units; ``intervals``: two-sided ``confidence`` intervals
    (95 % by default; a fixed constant has the interval (v, v)); ``r2`` and ``residual_std``: of
    the fit on ln ROP (residual_std ≈ the relative scatter of ROP; dimensionless); ``n``: points
    used; ``settings``: inputs held fixed by the fit (e.g. the threshold WOB); ``notes``: rows
    left out and why.
    """

    model: str
    constants: dict[str, float]
    intervals: dict[str, tuple[float, float]]
    r2: float
    n: int
    residual_std: float
    confidence: float = 0.95
    settings: dict[str, float] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)

    def predict(self, *args, **kwargs) -> float | np.ndarray:
        """ROP, m/s, from the calibrated model. Warren: ``(wob, rpm, ucs, bit_diameter,
        wear=0, f_hyd=1)``; Bourgoyne–Young: ``(depth, pore_gradient, ecd, bit_diameter, wob,
        rpm, tooth_wear, jet_impact_force)``, the threshold WOB from ``settings`` unless given.
        Units as for ``warren_rop`` / ``bourgoyne_young_rop``."""
        func, inputs = _MODELS[self.model]
        if len(args) > len(inputs):
            raise CaseError(f"Calibration.predict: at most {len(inputs)} inputs: {inputs}")
        bound = dict(zip(inputs, args, strict=False))
        clash = set(bound) & set(kwargs)
        if clash:
            raise CaseError(f"Calibration.predict: {', '.join(sorted(clash))} given twice")
        values = {**self.settings, **bound, **kwargs}
        return func(**values, **self.constants)

    def to_dict(self) -> dict:
        """A JSON-ready mapping (intervals as [low, high] lists)."""
        units = WARREN_UNITS if self.model == "warren" else BY_TERMS
        return {
            "model": self.model,
            "constants": {k: float(v) for k, v in self.constants.items()},
            "intervals": {k: [float(lo), float(hi)] for k, (lo, hi) in self.intervals.items()},
            "confidence": float(self.confidence),
            "r2": float(self.r2),
            "n": int(self.n),
            "residual_std": float(self.residual_std),
            "units": {k: units[k] for k in self.constants},
            "settings": {k: float(v) for k, v in self.settings.items()},
            "notes": list(self.notes),
        }


_MODELS: dict[str, tuple[Callable[..., Any], tuple[str, ...]]] = {
    "warren": (warren_rop, ("wob", "rpm", "ucs", "bit_diameter", "wear", "f_hyd")),
    "bourgoyne_young": (
        bourgoyne_young_rop,
        (
            "depth",
            "pore_gradient",
            "ecd",
            "bit_diameter",
            "wob",
            "rpm",
            "tooth_wear",
            "jet_impact_force",
            "threshold_wob_per_in",
        ),
    ),
}


def _confidence(confidence: float, where: str) -> float:
    q = _finite_constant(confidence, f"{where}.confidence", 0.0)
    if q >= 1.0:
        raise CaseError(f"{where}.confidence: {q:g}, expected a fraction in (0, 1)")
    return q


def _calibration_rows(where: str, positive: dict[str, Any], others: dict[str, Any]):
    """Broadcast the inputs to 1-D; leave out rows with a missing (non-finite) value or a
    non-positive value of a ``positive`` input, returning the kept arrays and a note."""
    names = list(positive) + list(others)
    try:
        arrays = np.broadcast_arrays(
            *(np.atleast_1d(_array(v, k)) for k, v in {**positive, **others}.items())
        )
    except ValueError as exc:
        raise CaseError(f"{where}: the inputs do not have matching lengths") from exc
    arrays = [np.ravel(a).astype(float) for a in arrays]
    drop = np.zeros(arrays[0].shape, dtype=bool)
    reasons = []
    for name, x in zip(names, arrays, strict=True):
        missing = ~np.isfinite(x) & ~drop
        if np.any(missing):
            reasons.append(f"{int(missing.sum())} missing {name}")
        drop |= missing
        if name in positive:
            bad = (x <= 0) & ~drop
            if np.any(bad):
                reasons.append(f"{int(bad.sum())} with {name} ≤ 0")
            drop |= bad
    notes = []
    if np.any(drop):
        notes.append(f"{int(drop.sum())} row(s) left out ({'; '.join(reasons)}): {_rows(drop)}")
    kept = dict(zip(names, (x[~drop] for x in arrays), strict=True))
    return kept, notes


def _refuse_thin(
    where: str,
    kept: dict[str, np.ndarray],
    spread: Sequence[str],
    notes: list[str],
    labels: Mapping[str, str],
) -> None:
    """Refuse fewer than ``MIN_POINTS`` rows or no spread (CV < ``MIN_SPREAD``) in ``spread``."""
    n = len(next(iter(kept.values())))
    if n < MIN_POINTS:
        extra = f"; {notes[0]}" if notes else ""
        raise CaseError(f"{where}: {n} usable point(s), at least {MIN_POINTS} needed{extra}")
    flat = []
    for name in spread:
        x = kept[name]
        cv = float(np.std(x) / abs(np.mean(x)))
        if cv < MIN_SPREAD:
            flat.append(f"{labels.get(name, name)} (coefficient of variation {cv:.2g})")
    if flat:
        raise CaseError(
            f"{where}: no spread in {', '.join(flat)}, below {MIN_SPREAD:g}: the interval "
            "cannot separate its effect"
        )


def _r2(y: np.ndarray, residual: np.ndarray) -> float:
    sst = float(np.sum((y - y.mean()) ** 2))
    return 1.0 - float(np.sum(residual**2)) / sst


# --- Warren ----------------------------------------------------------------------------------


def _warren_logs(theta: np.ndarray, L: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """ln of the two resistance terms (h/ft): a S² d³/(N^b W²) and c/(N d)."""
    ln_u = theta[0] + L["s2d3w2"] - theta[1] * L["ln_n"]
    ln_v = theta[2] + L["ln_nd"]
    return ln_u, ln_v


def _warren_residual(theta: np.ndarray, L: dict[str, np.ndarray]) -> np.ndarray:
    ln_u, ln_v = _warren_logs(theta, L)
    return L["offset"] - np.logaddexp(ln_u, ln_v) - L["y"]


def _warren_jacobian(theta: np.ndarray, L: dict[str, np.ndarray]) -> np.ndarray:
    ln_u, ln_v = _warren_logs(theta, L)
    ln_s = np.logaddexp(ln_u, ln_v)
    fu, fv = np.exp(ln_u - ln_s), np.exp(ln_v - ln_s)
    return np.column_stack([-fu, fu * L["ln_n"], -fv])


def _warren_start(L: dict[str, np.ndarray]) -> np.ndarray:
    """A start for (ln a, b, ln c): for b on a grid, 1/ROP is linear in a and c, solved by
    non-negative least squares with relative weights; the best b by the log residual. A term
    the NNLS drops is given a small share (10⁻³ of the other) so that its log exists."""
    target = np.exp(L["y"] - L["offset"])  # ROP/(W_f/f_hyd), ft/h
    best: tuple[float, np.ndarray] | None = None
    for b in np.linspace(0.05, 2.95, 59):
        terms = np.column_stack([np.exp(L["s2d3w2"] - b * L["ln_n"]), np.exp(L["ln_nd"])])
        cols = terms * target[:, None]
        scale = np.linalg.norm(cols, axis=0)
        coef = optimize.nnls(cols / scale, np.ones_like(target))[0] / scale
        if not np.any(coef > 0):
            continue
        share = np.median(terms, axis=0)  # typical size of each term per unit constant
        for k in (0, 1):
            if coef[k] <= 0:
                coef[k] = 1e-3 * coef[1 - k] * share[1 - k] / share[k]
        theta = np.array([np.log(coef[0]), b, np.log(coef[1])])
        cost = float(np.sum(_warren_residual(theta, L) ** 2))
        if best is None or cost < best[0]:
            best = (cost, theta)
    if best is None:
        raise CaseError("calibrate_warren: no start found (the log's ROP cannot be matched)")
    return best[1]


def _jacobian_cov(J: np.ndarray, s2: float, names: Sequence[str], where: str) -> np.ndarray:
    """``s² (JᵀJ)⁻¹``, refusing a constant the data do not determine."""
    sv, vt = np.linalg.svd(J, full_matrices=False)[1:]
    if sv[-1] <= 1e-10 * sv[0]:
        weak = [name for name, v in zip(names, vt[-1], strict=True) if abs(v) > 0.3]
        raise CaseError(
            f"{where}: the data do not determine {', '.join(weak)} (the fit's Jacobian is singular)"
        )
    vs = vt.T / sv
    return s2 * vs @ vs.T


def calibrate_warren(
    rop, wob, rpm, ucs, bit_diameter, wear=0.0, f_hyd=1.0, confidence: float = 0.95
) -> Calibration:
    """Fit Warren's a, b, c (field units, ``WARREN_UNITS``) to a log interval.

    ``rop`` m/s, ``wob`` N, ``rpm`` rev/min, ``ucs`` Pa, ``bit_diameter`` m, ``wear`` ΔBG and
    ``f_hyd`` as in ``warren_rop`` (scalars or per row). Least squares on ln ROP
    (``scipy.optimize.least_squares``) in (ln a, b, ln c), so a, c > 0, with b bounded to (0, 3);
    confidence intervals from the Jacobian, ``s² (JᵀJ)⁻¹`` with a t quantile on n − 3 degrees of
    freedom, taken on ln a and ln c (so they stay positive) and on b.

    Rows with a missing value, or with ROP, WOB, RPM or UCS ≤ 0, are left out and listed in
    ``notes``. Refused (``CaseError``): fewer than 10 usable points; no spread (coefficient of
    variation < 1e-3) in WOB, RPM or ROP; b running to a bound of (0, 3); a constant the data do
    not determine.
    """
    where = "calibrate_warren"
    q = _confidence(confidence, where)
    kept, notes = _calibration_rows(
        where,
        {"rop": rop, "wob": wob, "rpm": rpm, "ucs": ucs, "bit_diameter": bit_diameter},
        {"wear": wear, "f_hyd": f_hyd},
    )
    _refuse_thin(
        where, kept, ("wob", "rpm", "rop"), notes, {"wob": "WOB", "rpm": "RPM", "rop": "ROP"}
    )
    factor = np.asarray(wear_function(kept["wear"])) / _hydraulics(kept["f_hyd"])
    W, N = kept["wob"] / KLBF, kept["rpm"]
    S, d = kept["ucs"] / PSI, kept["bit_diameter"] / INCH
    L = {
        "y": np.log(kept["rop"] / FT_PER_H),
        "offset": np.log(factor),
        "s2d3w2": 2 * np.log(S) + 3 * np.log(d) - 2 * np.log(W),
        "ln_n": np.log(N),
        "ln_nd": -np.log(N * d),
    }
    theta0 = _warren_start(L)
    theta0[1] = float(np.clip(theta0[1], 1e-3, 3 - 1e-3))
    fit = optimize.least_squares(
        _warren_residual,
        theta0,
        jac=_warren_jacobian,
        args=(L,),
        method="trf",
        bounds=([-np.inf, 0.0, -np.inf], [np.inf, 3.0, np.inf]),
        xtol=1e-15,
        ftol=1e-15,
        gtol=1e-15,
        max_nfev=2000,
        x_scale="jac",
    )
    theta = fit.x
    if theta[1] <= 1e-6 or theta[1] >= 3 - 1e-6:
        raise CaseError(
            f"{where}: b ran to the bound of (0, 3) (b = {theta[1]:.4g}); the "
            "interval does not determine Warren's rpm exponent"
        )
    n = len(L["y"])
    residual = _warren_residual(theta, L)
    s2 = float(np.sum(residual**2)) / (n - 3)
    cov = _jacobian_cov(_warren_jacobian(theta, L), s2, ("a", "b", "c"), where)
    half = stats.t.ppf(0.5 + q / 2, n - 3) * np.sqrt(np.diag(cov))
    a, b, c = float(np.exp(theta[0])), float(theta[1]), float(np.exp(theta[2]))
    intervals = {
        "a": (float(np.exp(theta[0] - half[0])), float(np.exp(theta[0] + half[0]))),
        "b": (float(theta[1] - half[1]), float(theta[1] + half[1])),
        "c": (float(np.exp(theta[2] - half[2])), float(np.exp(theta[2] + half[2]))),
    }
    return Calibration(
        "warren",
        {"a": a, "b": b, "c": c},
        intervals,
        _r2(L["y"], residual),
        n,
        math.sqrt(s2),
        q,
        {},
        notes,
    )


# --- Bourgoyne & Young -------------------------------------------------------------------------


def _no_spread(x: np.ndarray) -> bool:
    """A design column with no spread: std ≤ 1e-3 · mean |x| (all-zero included)."""
    return float(np.std(x)) <= MIN_SPREAD * float(np.mean(np.abs(x)))


def calibrate_bourgoyne_young(
    rop,
    depth,
    pore_gradient,
    ecd,
    bit_diameter,
    wob,
    rpm,
    tooth_wear,
    jet_impact_force,
    threshold_wob_per_in,
    fixed: Mapping[str, float] | None = None,
    confidence: float = 0.95,
) -> Calibration:
    """Fit Bourgoyne & Young's a1…a8 by linear least squares on ln ROP[ft/h].

    Inputs in SI as for ``bourgoyne_young_rop`` (``rop`` m/s); ``threshold_wob_per_in`` (N/m) is
    held fixed and kept in ``settings``. ``fixed``: constants to hold at given values (e.g.
    ``{"a7": 0.4}`` where the tooth wear does not vary); their interval is (v, v). Intervals
    ``s² (XᵀX)⁻¹`` with a t quantile on n − p degrees of freedom (p free constants).

    Rows with a missing value or ROP ≤ 0 are left out and listed in ``notes``. Refused
    (``CaseError``): fewer than 10 usable points; no spread (coefficient of variation < 1e-3)
    in WOB or RPM; a free term x_j with no spread (fix its constant instead) or terms the interval
    cannot tell apart (collinear); no degrees of freedom left.
    """
    where = "calibrate_bourgoyne_young"
    q = _confidence(confidence, where)
    fixed = {k: _finite_constant(v, f"{where}.fixed.{k}") for k, v in (fixed or {}).items()}
    unknown = sorted(set(fixed) - set(BY_NAMES))
    if unknown:
        raise CaseError(f"{where}.fixed: unknown constant(s) {', '.join(unknown)}")
    kept, notes = _calibration_rows(
        where,
        {
            "rop": rop,
            "rpm": rpm,
            "bit_diameter": bit_diameter,
            "pore_gradient": pore_gradient,
            "ecd": ecd,
        },
        {
            "depth": depth,
            "wob": wob,
            "tooth_wear": tooth_wear,
            "jet_impact_force": jet_impact_force,
            "threshold_wob_per_in": threshold_wob_per_in,
        },
    )
    _refuse_thin(where, kept, ("wob", "rpm"), notes, {"wob": "WOB", "rpm": "RPM"})
    thresholds = np.unique(kept["threshold_wob_per_in"])
    if len(thresholds) != 1:
        raise CaseError(f"{where}.threshold_wob_per_in: expected one value for the interval")
    x = bourgoyne_young_features(*(kept[k] for k in _MODELS["bourgoyne_young"][1]))
    X = np.column_stack([np.ones(len(x)), x])
    y = np.log(kept["rop"] / FT_PER_H)
    free = [j for j, k in enumerate(BY_NAMES) if k not in fixed]
    flat = [BY_NAMES[j] for j in free if j > 0 and _no_spread(X[:, j])]
    if flat:
        raise CaseError(
            f"{where}: no spread in the term(s) of {', '.join(flat)} over the interval; give "
            "their values in `fixed`"
        )
    n, p = len(y), len(free)
    if n - p < 1:
        raise CaseError(f"{where}: {n} points for {p} free constants; no degrees of freedom")
    known = sum(fixed[BY_NAMES[j]] * X[:, j] for j in range(8) if BY_NAMES[j] in fixed)
    target = y - known
    A = X[:, free]
    scale = np.std(A, axis=0)
    scale[scale == 0] = 1.0  # the intercept
    As = A / scale
    U, sv, Vt = np.linalg.svd(As, full_matrices=False)
    if sv[-1] <= 1e-10 * sv[0]:
        weak = [BY_NAMES[free[i]] for i in np.flatnonzero(np.abs(Vt[-1]) > 0.3)]
        raise CaseError(
            f"{where}: the terms of {', '.join(weak)} are collinear over the "
            "interval; fix some of them"
        )
    coef_s = Vt.T @ ((U.T @ target) / sv)
    coef = coef_s / scale
    residual = target - A @ coef
    s2 = float(np.sum(residual**2)) / (n - p)
    vs = Vt.T / sv
    se = np.sqrt(np.diag(s2 * vs @ vs.T)) / scale
    half = stats.t.ppf(0.5 + q / 2, n - p) * se
    constants, intervals = {}, {}
    for name in BY_NAMES:
        if name in fixed:
            constants[name] = fixed[name]
            intervals[name] = (fixed[name], fixed[name])
    for i, j in enumerate(free):
        constants[BY_NAMES[j]] = float(coef[i])
        intervals[BY_NAMES[j]] = (float(coef[i] - half[i]), float(coef[i] + half[i]))
    constants = {k: constants[k] for k in BY_NAMES}
    intervals = {k: intervals[k] for k in BY_NAMES}
    return Calibration(
        "bourgoyne_young",
        constants,
        intervals,
        _r2(y, residual),
        n,
        math.sqrt(s2),
        q,
        {"threshold_wob_per_in": float(thresholds[0])},
        notes,
    )
