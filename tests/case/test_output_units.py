"""The output-unit layer against the exact oilfield definitions (an independent second route:
international foot and inch, avoirdupois pound, standard gravity, US gallon)."""

import numpy as np
import pytest

from drillstem.case.output_units import active_units, output_units, use_units
from drillstem.field_data.oilfield_units import FOOT, FT_LBF, FT_PER_H, INCH, KLBF, LBF, PSI

GALLON = 3.785411784e-3  # m³, exact
EXACT = {  # quantity -> SI value of one field unit
    "length": FOOT,
    "diameter": INCH,
    "force": KLBF,
    "torque": FT_LBF,
    "force_per_length": LBF / FOOT,
    "pressure": PSI,
    "stress": PSI,
    "yield_stress": LBF / (100 * FOOT**2),
    "viscosity": 1e-3,
    "density": 0.45359237 / GALLON,
    "flow_rate": GALLON / 60,
    "rop": FT_PER_H,
    "velocity": FOOT,
    "dogleg": np.pi / 180 / (100 * FOOT) / (np.pi / 180 / 30),  # °/100 ft in °/30 m
    "area": INCH**2,
    "power": 745.6998715822702,  # mechanical horsepower, W
    "mass": 0.45359237,
}


@pytest.mark.parametrize("quantity", sorted(EXACT))
def test_field_factors_are_the_exact_definitions(quantity):
    # 1e-12: pint's definitions are the same exact numbers; only rounding differs
    assert output_units("field").to(EXACT[quantity], quantity) == pytest.approx(1.0, rel=1e-12)


def test_si_files_stay_in_base_si_and_tables_in_scaled_si():
    si = output_units("si")
    assert si.to(1234.5, "force", display=False) == 1234.5
    assert si.to(1234.5, "force") == pytest.approx(1.2345)  # kN in tables
    assert si.label("force") == "kN" and si.key("hook_load_n") == "hook_load_n"


def test_keys_are_renamed_to_their_unit():
    field = output_units("field")
    for si_key, field_key in {
        "hook_load_n": "hook_load_klbf",
        "depth_m": "depth_ft",
        "od_m": "od_in",
        "hole_diameter_m": "hole_diameter_in",
        "surface_torque_nm": "surface_torque_ft_lbf",
        "side_force_n_per_m": "side_force_lbf_per_ft",
        "pump_pressure_pa": "pump_pressure_psi",
        "yield_point_pa": "yield_point_lbf_per_100ft2",
        "plastic_viscosity_pa_s": "plastic_viscosity_cp",
        "ecd_at_bit_kg_m3": "ecd_at_bit_ppg",
        "flow_rate_m3_s": "flow_rate_gpm",
        "rop_m_per_h": "rop_ft_per_h",
        "dls_deg_per_30m": "dls_deg_per_100ft",
        "frequency_hz": "frequency_hz",
        "critical_rpm": "critical_rpm",
    }.items():
        assert field.key(si_key) == field_key


def test_records_nested_lists_none_and_bare_quantity_names():
    field = output_units("field")
    record = {
        "depth_m": [FOOT, None, 2 * FOOT],
        "mean": {"wob": KLBF, "sonic": 90.0, "lateral_rms": 1.5},
        "missing_by_quantity": {"wob": 3},
        "values": {"operation.wob": 2 * KLBF},
        "type": "axial",
        "buckled": True,
    }
    converted = field.convert_record(record)
    assert converted["depth_ft"] == pytest.approx([1.0, None, 2.0])
    assert converted["mean"] == pytest.approx(
        {"wob_klbf": 1.0, "sonic_us_per_ft": 90.0, "lateral_rms_g": 1.5}
    )
    assert converted["missing_by_quantity"] == {"wob": 3}  # counts keep their names
    assert converted["values"] == pytest.approx({"operation.wob_klbf": 2.0})
    assert converted["type"] == "axial" and converted["buckled"] is True


def test_ranges_with_and_without_units():
    field, si = output_units("field"), output_units("si")
    assert field.parse("10:40:10 klbf", "force") == pytest.approx(np.array([10, 20, 30, 40]) * KLBF)
    assert field.parse("5000:5200:100", "length") == pytest.approx(
        np.array([5000, 5100, 5200]) * FOOT
    )
    assert si.parse("5000:5200:100 ft", "length") == pytest.approx(
        np.array([5000, 5100, 5200]) * FOOT
    )
    assert si.parse("1e3:2e3:5e2", "force") == pytest.approx([1000, 1500, 2000])
    assert si.parse("120", "rotary_speed") == pytest.approx([120])


def test_range_errors_name_the_option_and_print_dimensions():
    with pytest.raises(ValueError, match=r"--wob.*\[mass\].*\[length\]"):
        output_units("si").parse("1:2:1 kg", "force", "--wob")
    with pytest.raises(ValueError, match="STEP > 0"):
        output_units("si").parse("5:1:1", "length", "--depths")
    with pytest.raises(ValueError, match="not a unit"):
        output_units("si").parse("1:2:1 blorb", "length", "--depths")


def test_system_from_the_environment_and_the_active_block(monkeypatch):
    monkeypatch.setenv("DRILLSTEM_UNITS", "field")
    assert output_units().system == "field"
    monkeypatch.delenv("DRILLSTEM_UNITS")
    assert active_units().system == "si"
    with use_units("field"):
        assert active_units().is_field
    assert not active_units().is_field
    with pytest.raises(ValueError, match="si, field"):
        output_units("imperial")
