"""Bit hydraulics (HYDRAULICS.md, Eq. 99): C6, SI against field units, zero flow, bad input."""

from __future__ import annotations

import math

import pytest

from drillstem.case.errors import CaseError
from drillstem.hydraulics.bit import BitHydraulics, bit_hydraulics, nozzle_area

LB, GAL, INCH, FT = 0.45359237, 3.785411784e-3, 0.0254, 0.3048
LBF = LB * 9.80665
PSI = LBF / INCH**2
PPG, GPM = LB / GAL, GAL / 60
HP = 550 * FT * LBF  # W

# exact field constants from the unit definitions; the textbook prints them rounded
BIT_CONST = 2 * PSI * INCH**4 / (PPG * GPM**2)  # 12031 printed; exactly 12033.93
HHP_CONST = HP / (PSI * GPM)  # 1714 printed; exactly 12000/7
IMPACT_CONST = math.sqrt(2) * GPM * math.sqrt(PPG * PSI) / LBF  # 0.01823
VEL_CONST = GPM / INCH**2 / FT  # 0.3208 ft/s per gpm/in²; exactly 3.85/12

EXACT = 1e-12  # the same arithmetic in another order: round-off only

C6_AREA = 3 * math.pi / 4 * (18 / 32 * INCH) ** 2


def test_nozzle_area():
    assert nozzle_area([18, 18, 18]) == pytest.approx(C6_AREA, rel=EXACT)
    assert nozzle_area([18, 18, 10]) == pytest.approx(
        math.pi / 4 * INCH**2 * (2 * 18**2 + 10**2) / 32**2, rel=EXACT
    )


def test_c6_bit_pressure_drop():
    # CASES.md C6: 49.74 bar, quoted to 0.01 bar
    bit = bit_hydraulics(0.04, 1298.0, nozzle_area([18, 18, 18]), 0.95)
    assert bit.pressure_drop_pa / 1e5 == pytest.approx(49.74, abs=0.01)
    assert bit.total_flow_area_m2 == pytest.approx(C6_AREA, rel=EXACT)


def test_field_constants_are_the_published_ones():
    assert HHP_CONST == pytest.approx(12000 / 7, rel=EXACT)
    assert VEL_CONST == pytest.approx(3.85 / 12, rel=EXACT)
    # printed to 4–5 digits: 1714 and 0.3208 and 0.01823 round the exact values; 12031 is
    # 2.4e-4 low (an older g or gallon), more than the brief's 1e-4
    assert HHP_CONST == pytest.approx(1714, abs=0.5)
    assert VEL_CONST == pytest.approx(0.3208, abs=0.00005)
    assert IMPACT_CONST == pytest.approx(0.01823, abs=0.000005)
    assert BIT_CONST == pytest.approx(12031, rel=2.5e-4)


@pytest.mark.parametrize(
    "q_gpm, rho_ppg, nozzles, cd",
    [
        (634.0, 10.83, [18, 18, 18], 0.95),
        (600.0, 13.77, [18, 18, 14, 14, 14, 14], 0.95),
        (350.0, 9.0, [12, 12, 12], 0.98),
    ],
)
def test_si_against_field_units(q_gpm, rho_ppg, nozzles, cd):
    area_in2 = sum(math.pi / 4 * (d / 32) ** 2 for d in nozzles)
    bit = bit_hydraulics(q_gpm * GPM, rho_ppg * PPG, nozzle_area(nozzles), cd)
    dp_psi = rho_ppg * q_gpm**2 / (BIT_CONST * cd**2 * area_in2**2)
    v_fts = VEL_CONST * q_gpm / area_in2
    hhp = dp_psi * q_gpm / HHP_CONST
    impact_lbf = IMPACT_CONST * cd * q_gpm * math.sqrt(rho_ppg * dp_psi)
    # exact constants: round-off only
    assert bit.pressure_drop_pa / PSI == pytest.approx(dp_psi, rel=EXACT)
    assert bit.nozzle_velocity_m_s / FT == pytest.approx(v_fts, rel=EXACT)
    assert bit.hydraulic_power_w / HP == pytest.approx(hhp, rel=EXACT)
    assert bit.impact_force_n / LBF == pytest.approx(impact_lbf, rel=EXACT)
    # the printed constants: within their rounding (12031 is 2.4e-4 off, see above)
    assert bit.pressure_drop_pa / PSI == pytest.approx(
        rho_ppg * q_gpm**2 / (12031 * cd**2 * area_in2**2), rel=2.5e-4
    )
    assert bit.hydraulic_power_w / HP == pytest.approx(dp_psi * q_gpm / 1714, rel=2e-4)
    assert bit.impact_force_n / LBF == pytest.approx(
        0.01823 * cd * q_gpm * math.sqrt(rho_ppg * dp_psi), rel=1e-4
    )


def test_zero_flow_gives_zeros():
    bit = bit_hydraulics(0.0, 1298.0, C6_AREA)
    assert (
        bit.pressure_drop_pa,
        bit.nozzle_velocity_m_s,
        bit.hydraulic_power_w,
        bit.impact_force_n,
    ) == (0.0, 0.0, 0.0, 0.0)


def test_to_dict():
    bit = bit_hydraulics(0.04, 1298.0, C6_AREA)
    assert isinstance(bit, BitHydraulics)
    assert bit.to_dict() == {
        "pressure_drop_pa": bit.pressure_drop_pa,
        "total_flow_area_m2": bit.total_flow_area_m2,
        "nozzle_velocity_m_s": bit.nozzle_velocity_m_s,
        "hydraulic_power_w": bit.hydraulic_power_w,
        "impact_force_n": bit.impact_force_n,
    }


@pytest.mark.parametrize("nozzles", [[], [18, 0, 18], [18, -2], [float("nan")], ["18"]])
def test_bad_nozzles(nozzles):
    with pytest.raises(CaseError, match="fluid.bit_nozzles"):
        nozzle_area(nozzles)


@pytest.mark.parametrize(
    "args, field",
    [
        ((-0.01, 1298.0, C6_AREA, 0.95), "fluid.flow_rate"),
        ((0.04, 0.0, C6_AREA, 0.95), "fluid.density"),
        ((0.04, 1298.0, 0.0, 0.95), "fluid.total_flow_area"),
        ((0.04, 1298.0, C6_AREA, 0.0), "fluid.discharge_coefficient"),
        ((0.04, 1298.0, C6_AREA, 1.2), "fluid.discharge_coefficient"),
    ],
)
def test_bad_bit_input(args, field):
    with pytest.raises(CaseError, match=field):
        bit_hydraulics(*args)
