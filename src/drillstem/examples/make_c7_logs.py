"""Generate the synthetic C7 logs (c7_zone1.las, c7_zone2.las) and formation tops (c7_tops.csv).

The dissertation does not print the C7 logs (docs/validation.md, C7), so these are synthetic,
built to its statistics: zone 1 (2900–3100 m) drilled at 8 m/h with 7 t and 160 rpm, zone 2
(3200–3360 m) at 5 m/h with 8 t and 190 rpm. Run once
(``python -m drillstem.examples.make_c7_logs``); the seeds are fixed, so the files come out the
same every time.

Construction (all constants below, also written into each file's ~Other section):
- depth step 0.5 m; WOB and surface rpm held per "stand" at random levels (WOB ±25 %, rpm ±30
  rpm, uniform) plus small row noise, then scaled (WOB) and shifted (rpm) so that the zone means
  are exactly the drilled values; the spread makes a Warren calibration (a, b, c) identifiable;
- sonic Δt per lithology with ±1 µs/ft noise; rock strength S = Horsrud UCS
  = 0.77 (304.8/Δt)^2.93 MPa, in psi (used for every lithology, shale correlation or not);
- ROP from Warren (1987), field units (ROP ft/h, S psi, d in, N rpm, W klbf):
  ROP = [a S² d³ / (N^b W²) + c / (N d)]⁻¹ with d = 12.25 in, a = 2.78e-8, b = 0.8, c = 12,
  times lognormal noise of 5 % (mean 1); a, b, c make ROP 8 m/h (zone 1) and 5 m/h (zone 2) at
  the zone means of WOB, rpm and S;
- lateral RMS (g) = base per lithology × (W̄/W)^1.5 × (N/N̄)^0.5 × lognormal(10 %): light WOB
  and high rpm shake the BHA, so ROP falls as lateral RMS rises (diss. Fig. 3.3); lateral peak
  = lateral RMS × 9 × lognormal(25 %);
- stick-slip ratio SS per lithology × lognormal(35 %); downhole min/max rpm = N (1 ∓ SS/2)
  (min clipped at 0, max = min + SS N); sandy beds (low GR) carry more lateral and torsional
  vibration (diss. 3.2);
- surface torque = T0 + 0.3 W (2/3) (d/2) with T0 = 5 kN·m (zone 1), 5.5 kN·m (zone 2), 3 %
  noise; flow 600 gal/min ± 4; a few −999.25 nulls (recorder gaps).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from drillstem._atomic import write_text_atomically

HERE = Path(__file__).resolve().parent

G = 9.80665  # m/s², kgf per kg
LBF = 4.4482216152605  # N
PSI = 6894.757293168  # Pa
FT = 0.3048  # m
GAL_PER_MIN = 3.785411784e-3 / 60.0  # m³/s
KFT_LBF = 1355.8179483314  # N·m

STEP_M = 0.5
BIT_IN = 12.25
WARREN_A = 2.78e-8
WARREN_B = 0.8
WARREN_C = 12.0
ROP_NOISE = 0.05  # lognormal sigma
LATERAL_NOISE = 0.10
PEAK_FACTOR = 9.0
PEAK_NOISE = 0.25
STICK_SLIP_NOISE = 0.35
TORQUE_FRICTION = 0.3
FLOW_GPM = 600.0


@dataclass(frozen=True)
class Lithology:
    """One formation (or bed) of a zone: depths in m, Δt µs/ft, GR API, lateral RMS g, SS."""

    name: str
    top_m: float
    bottom_m: float
    sonic: float
    gamma_ray: float
    lateral_rms: float
    stick_slip: float


@dataclass(frozen=True)
class Zone:
    """A drilled zone: mean WOB (tonne-force), mean rpm, target ROP (m/h), beds, seed."""

    name: str
    file: str
    top_m: float
    bottom_m: float
    wob_t: float
    rpm: float
    rop_m_per_h: float
    torque_off_bottom: float  # N·m
    beds: tuple[Lithology, ...]
    seed: int


ZONES = (
    Zone(
        "zone 1",
        "c7_zone1.las",
        2900.0,
        3100.0,
        7.0,
        160.0,
        8.0,
        5000.0,
        (
            Lithology("Grid (sand)", 2900.0, 2960.0, 104.0, 45.0, 1.6, 0.70),
            Lithology("Grid (shale)", 2960.0, 3020.0, 96.0, 95.0, 0.9, 0.35),
            Lithology("Balder", 3020.0, 3100.0, 100.0, 80.0, 1.0, 0.40),
        ),
        seed=20071,
    ),
    Zone(
        "zone 2",
        "c7_zone2.las",
        3200.0,
        3360.0,
        8.0,
        190.0,
        5.0,
        5500.0,
        (
            Lithology("Lista", 3200.0, 3290.0, 86.5, 100.0, 0.8, 0.30),
            Lithology("Vale", 3290.0, 3360.0, 82.5, 70.0, 1.2, 0.60),
        ),
        seed=20072,
    ),
)

#: formation tops of c7_tops.csv (name, top m, bottom m or None = next top)
TOPS = (
    ("Grid", 2900.0, None),
    ("Balder", 3020.0, None),
    ("Lista", 3200.0, None),
    ("Vale", 3290.0, 3360.0),
)


def horsrud_ucs_psi(sonic_us_per_ft: np.ndarray) -> np.ndarray:
    """Horsrud (2001) UCS = 0.77 (304.8/Δt)^2.93 MPa, returned in psi."""
    return 0.77 * (304.8 / sonic_us_per_ft) ** 2.93 * 1e6 / PSI


def warren_rop_ft_h(strength_psi, rpm, wob_klbf) -> np.ndarray:
    """Warren (1987) ROP in ft/h (S psi, N rpm, W klbf, d = BIT_IN in)."""
    inverse = WARREN_A * strength_psi**2 * BIT_IN**3 / (rpm**WARREN_B * wob_klbf**2)
    return 1.0 / (inverse + WARREN_C / (rpm * BIT_IN))


def _stands(rng: np.random.Generator, n: int, rows_per_stand: int, low: float, high: float):
    """Piecewise-constant levels, one uniform draw per stand of ``rows_per_stand`` rows."""
    levels = rng.uniform(low, high, size=n // rows_per_stand + 1)
    return np.repeat(levels, rows_per_stand)[:n]


def _lognormal(rng: np.random.Generator, sigma: float, n: int) -> np.ndarray:
    """Lognormal factors with mean 1 and log-standard deviation ``sigma``."""
    return np.exp(sigma * rng.standard_normal(n) - 0.5 * sigma**2)


def _bed_values(zone: Zone, depth: np.ndarray, attribute: str) -> np.ndarray:
    values = np.empty_like(depth)
    for bed in zone.beds:
        values[(depth >= bed.top_m) & (depth <= bed.bottom_m)] = getattr(bed, attribute)
    return values


def make_zone(zone: Zone) -> dict[str, np.ndarray]:
    """The curves of one zone, in the file's units (m, klbf, rpm, kft·lbf, m/h, API, µs/ft, g,
    gal/min), before nulls are put in."""
    rng = np.random.default_rng(zone.seed)
    depth = np.arange(zone.top_m, zone.bottom_m + STEP_M / 2, STEP_M)
    n = depth.size
    wob_mean = zone.wob_t * 1000.0 * G / LBF / 1000.0  # klbf
    wob = _stands(rng, n, 19, 0.75, 1.25) * (1 + 0.02 * rng.standard_normal(n))
    wob *= wob_mean / wob.mean()
    rpm = _stands(rng, n, 28, zone.rpm - 30, zone.rpm + 30) + 1.5 * rng.standard_normal(n)
    rpm += zone.rpm - rpm.mean()
    sonic = _bed_values(zone, depth, "sonic") + rng.standard_normal(n)
    rop = warren_rop_ft_h(horsrud_ucs_psi(sonic), rpm, wob) * FT * _lognormal(rng, ROP_NOISE, n)
    lateral = (
        _bed_values(zone, depth, "lateral_rms")
        * (wob_mean / wob) ** 1.5
        * (rpm / zone.rpm) ** 0.5
        * _lognormal(rng, LATERAL_NOISE, n)
    )
    peak = lateral * PEAK_FACTOR * _lognormal(rng, PEAK_NOISE, n)
    ss = _bed_values(zone, depth, "stick_slip") * _lognormal(rng, STICK_SLIP_NOISE, n)
    rpm_min = np.clip(rpm * (1 - ss / 2), 0.0, None)
    rpm_max = rpm_min + ss * rpm
    bit_radius = BIT_IN * 0.0254 / 2
    torque = zone.torque_off_bottom + TORQUE_FRICTION * wob * 1000 * LBF * 2 / 3 * bit_radius
    torque *= 1 + 0.03 * rng.standard_normal(n)
    gamma = _bed_values(zone, depth, "gamma_ray") + 7.0 * rng.standard_normal(n)
    return {
        "DEPT": depth,
        "WOB": wob,
        "RPM": rpm,
        "TORQ": torque / KFT_LBF,
        "ROP": rop,
        "GR": gamma,
        "DT": sonic,
        "DHRPM_MIN": rpm_min,
        "DHRPM_MAX": rpm_max,
        "LATRMS": lateral,
        "LATPK": peak,
        "FLOW": FLOW_GPM + 4.0 * rng.standard_normal(n),
    }


#: null rows per curve (recorder gaps): curve → number of rows set to −999.25
NULLS = {"LATRMS": 4, "LATPK": 4, "DHRPM_MIN": 3, "DHRPM_MAX": 3, "GR": 2, "ROP": 1}


def add_nulls(curves: dict[str, np.ndarray], seed: int) -> dict[str, np.ndarray]:
    """A copy with a few −999.25 nulls (never in the first or last row, never in DEPT)."""
    rng = np.random.default_rng(seed + 1)
    out = {k: v.copy() for k, v in curves.items()}
    n = out["DEPT"].size
    for name, count in NULLS.items():
        out[name][rng.choice(np.arange(1, n - 1), size=count, replace=False)] = -999.25
    return out


CURVE_INFO = {
    "DEPT": ("m", "Measured depth"),
    "WOB": ("klbf", "Weight on bit, surface"),
    "RPM": ("rpm", "Surface rotary speed"),
    "TORQ": ("kft.lbf", "Surface torque"),
    "ROP": ("m/h", "Rate of penetration"),
    "GR": ("API", "Gamma ray"),
    "DT": ("us/ft", "Compressional sonic slowness"),
    "DHRPM_MIN": ("rpm", "Downhole rpm, minimum per sample"),
    "DHRPM_MAX": ("rpm", "Downhole rpm, maximum per sample"),
    "LATRMS": ("g", "Lateral acceleration, RMS"),
    "LATPK": ("g", "Lateral acceleration, peak"),
    "FLOW": ("gal/min", "Flow rate in"),
}


def other_section(zone: Zone, check: dict[str, float]) -> str:
    """The ~Other text: what the file is and the constants it was built with."""
    lines = [
        f"SYNTHETIC LOG, not field data: C7 {zone.name} ({zone.top_m:g}-{zone.bottom_m:g} m) of",
        "the 12.25-in section (diss. Table 5.1). The dissertation gives only the drilled "
        "statistics,",
        f"{zone.rop_m_per_h:g} m/h with {zone.wob_t:g} t and {zone.rpm:g} rpm; this file was "
        "generated to them by",
        f"drillstem/examples/make_c7_logs.py (numpy seed {zone.seed}).",
        f"WOB mean {zone.wob_t:g} t and RPM mean {zone.rpm:g} rpm exactly; levels per stand:",
        "WOB x0.75-1.25, RPM +-30 rpm (uniform); row noise 2 % (WOB), 1.5 rpm (RPM).",
        "ROP: Warren (1987) ROP = 1/(a S^2 d^3/(N^b W^2) + c/(N d)) in ft/h, S psi, N rpm,",
        f"W klbf, d = {BIT_IN} in; a = {WARREN_A:g}, b = {WARREN_B:g}, c = {WARREN_C:g};",
        "S = Horsrud UCS = 0.77 (304.8/DT)^2.93 MPa, in psi; lognormal noise 5 % (mean 1).",
        f"Model ROP at the zone means of WOB, RPM and S: {check['rop_at_means']:.2f} m/h;",
        f"mean of the ROP curve: {check['rop_mean']:.2f} m/h.",
        "Lateral RMS = base x (Wmean/W)^1.5 x (N/Nmean)^0.5 x lognormal 10 %;",
        f"lateral peak = RMS x {PEAK_FACTOR:g} x lognormal 25 %;",
        "stick-slip SS = base x lognormal 35 %, DHRPM_MIN/MAX = N (1 -+ SS/2), min >= 0.",
        f"Torque = T0 + 0.3 W (2/3)(d/2), T0 = {zone.torque_off_bottom / 1000:g} kN.m, 3 % noise.",
        f"Flow {FLOW_GPM:g} gal/min +- 4. Nulls -999.25: "
        + ", ".join(f"{k} {v}" for k, v in NULLS.items())
        + ".",
        "Beds (DT us/ft, GR API, lateral RMS base g, stick-slip base):",
        *(
            f"  {b.name} {b.top_m:g}-{b.bottom_m:g} m: {b.sonic:g}, {b.gamma_ray:g}, "
            f"{b.lateral_rms:g}, {b.stick_slip:g}"
            for b in zone.beds
        ),
    ]
    return "\n".join(lines)


def las_text(zone: Zone, curves: dict[str, np.ndarray], check: dict[str, float]) -> str:
    """A LAS 2.0 file (unwrapped) with ~Version, ~Well, ~Curve, ~Parameter, ~Other, ~A."""
    depth = curves["DEPT"]
    well = [
        ("STRT", "m", f"{depth[0]:.2f}", "START DEPTH"),
        ("STOP", "m", f"{depth[-1]:.2f}", "STOP DEPTH"),
        ("STEP", "m", f"{STEP_M:.2f}", "STEP"),
        ("NULL", "", "-999.25", "NULL VALUE"),
        ("COMP", "", "drillstem (synthetic)", "COMPANY"),
        ("WELL", "", f"C7 synthetic {zone.name}", "WELL"),
        ("FLD", "", "none (synthetic)", "FIELD"),
        ("SRVC", "", "make_c7_logs.py", "SERVICE COMPANY"),
    ]
    out = [
        "~Version Information",
        " VERS.                 2.0 : CWLS LOG ASCII STANDARD - VERSION 2.0",
        " WRAP.                  NO : ONE LINE PER DEPTH STEP",
        "~Well Information",
    ]
    out += [f" {m:<5}.{u:<4} {v:>22} : {d}" for m, u, v, d in well]
    out.append("~Curve Information")
    out += [f" {m:<10}.{u:<8} : {d}" for m, (u, d) in CURVE_INFO.items()]
    out += [
        "~Parameter Information",
        f" BS   .in      {BIT_IN:>10} : Bit size",
        f" WAR_A.        {WARREN_A:>10g} : Warren a (field units), synthetic ROP",
        f" WAR_B.        {WARREN_B:>10g} : Warren b, synthetic ROP",
        f" WAR_C.        {WARREN_C:>10g} : Warren c, synthetic ROP",
        "~Other",
        other_section(zone, check),
        "~A  " + " ".join(f"{m:>10}" for m in CURVE_INFO),
    ]
    rows = np.column_stack([curves[m] for m in CURVE_INFO])
    out += [" " + " ".join(_cell(v) for v in row) for row in rows]
    return "\n".join(out) + "\n"


def _cell(value: float) -> str:
    return f"{value:>10.2f}" if value == -999.25 else f"{value:>10.4f}"


def tops_text() -> str:
    """c7_tops.csv: name, top, bottom (m); a blank bottom is the next top."""
    lines = ["name,top,bottom"]
    for name, top, bottom in TOPS:
        lines.append(f"{name},{top:g},{'' if bottom is None else f'{bottom:g}'}")
    return "\n".join(lines) + "\n"


def zone_check(zone: Zone, curves: dict[str, np.ndarray]) -> dict[str, float]:
    """Model ROP (m/h) at the zone means of WOB, rpm and S, and the ROP curve's mean (m/h)."""
    strength = horsrud_ucs_psi(curves["DT"]).mean()
    at_means = warren_rop_ft_h(strength, curves["RPM"].mean(), curves["WOB"].mean()) * FT
    return {"rop_at_means": float(at_means), "rop_mean": float(curves["ROP"].mean())}


def main(folder: Path = HERE) -> list[Path]:
    """Write the two LAS files and the tops CSV into ``folder``; returns the paths."""
    written = []
    for zone in ZONES:
        curves = make_zone(zone)
        check = zone_check(zone, curves)
        if not math.isclose(check["rop_at_means"], zone.rop_m_per_h, rel_tol=0.02):
            raise RuntimeError(f"{zone.name}: model ROP {check['rop_at_means']:.2f} m/h off target")
        text = las_text(zone, add_nulls(curves, zone.seed), check)
        written.append(write_text_atomically(folder / zone.file, text))
    written.append(write_text_atomically(folder / "c7_tops.csv", tops_text()))
    return written


if __name__ == "__main__":
    for path in main():
        print(path)
