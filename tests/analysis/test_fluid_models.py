"""The five fluid models and the two bit-pressure loads on C6 (MODEL.md §7, CASES.md C6)."""

import copy

import numpy as np
import pytest

import drillstem as ds
from drillstem.case import read_mapping
from drillstem.examples import example_path

MODELS = ("none", "added-mass", "reference", "dynamic-power-law", "dynamic-herschel-bulkley")


@pytest.fixture(scope="module")
def c6():
    return read_mapping(example_path("C6"))


def variant(base, **fluid):
    data = copy.deepcopy(base)
    data["fluid"].update(fluid)
    return data


def modes(data):
    return ds.modal(data, rpm=0, all_lateral=True)


def mean_lateral(result, count=10):
    return float(np.mean(result.frequencies("lateral", "string")[:count]))


@pytest.fixture(scope="module")
def by_model(c6):
    return {m: modes(variant(c6, model=m)) for m in MODELS}


def test_axial_and_torsional_barely_move_between_models(by_model):
    ref = by_model["none"]
    for name, result in by_model.items():
        for kind in ("axial", "torsional"):
            change = np.abs(result.frequencies(kind)[:10] / ref.frequencies(kind)[:10] - 1)
            assert np.all(change < 0.01), (name, kind)  # diss. 4.4, MODEL.md §7: < 1 %


def test_added_mass_lowers_lateral_string_modes_by_about_a_third(by_model):
    change = mean_lateral(by_model["added-mass"]) / mean_lateral(by_model["none"]) - 1
    assert change == pytest.approx(-0.36, abs=0.03)  # CASES.md C6: ≈ 36 %


def test_zero_flow_models_equal_added_mass(c6):
    base = modes(variant(c6, model="added-mass", flow_rate=0.0))
    for model in ("reference", "dynamic-power-law", "dynamic-herschel-bulkley"):
        for load in ("effective-tension", "dissertation"):
            result = modes(variant(c6, model=model, flow_rate=0.0, bit_pressure_load=load))
            for kind, scope in (("lateral", "string"), ("lateral", "bha"), ("axial", None)):
                a = result.frequencies(kind, scope)
                b = base.frequencies(kind, scope)
                assert np.allclose(a, b, rtol=1e-8, atol=0), (model, load, kind, scope)


def test_lateral_frequencies_fall_as_density_rises(c6):
    means = [mean_lateral(modes(variant(c6, density=rho))) for rho in (1000, 1300, 1600, 1900)]
    assert np.all(np.diff(means) < 0)


def test_default_effective_tension_flow_changes_lateral_by_about_one_percent(c6):
    still = mean_lateral(modes(variant(c6, flow_rate=0.0)))
    flowing = mean_lateral(modes(c6))
    assert abs(flowing / still - 1) < 0.02  # CASES.md C6: about 1 %


@pytest.mark.parametrize("model", ["dynamic-herschel-bulkley", "dynamic-power-law"])
def test_dissertation_bit_pressure_load(c6, model):
    """CASES.md C6: −18 ± 3 % at 0.04 m³/s; stable at 0.057, buckled at 0.07 m³/s."""
    still = mean_lateral(
        modes(variant(c6, model=model, flow_rate=0.0, bit_pressure_load="dissertation"))
    )
    loaded = modes(variant(c6, model=model, flow_rate=0.04, bit_pressure_load="dissertation"))
    assert not loaded.statics.buckled
    assert mean_lateral(loaded) / still - 1 == pytest.approx(-0.18, abs=0.03)
    assert not ds.statics(
        variant(c6, model=model, flow_rate=0.057, bit_pressure_load="dissertation")
    ).buckled
    buckled = modes(variant(c6, model=model, flow_rate=0.07, bit_pressure_load="dissertation"))
    assert buckled.statics.buckled
    assert not buckled.of_type("lateral")
    assert all(np.isfinite(m.frequency_hz) for m in buckled.modes)


def test_dissertation_load_needs_a_flowing_model(c6):
    with pytest.raises(ds.CaseError, match="bit_pressure_load"):
        ds.statics(variant(c6, model="added-mass", bit_pressure_load="dissertation"))


def test_statics_reports_both_forces_with_the_dissertation_load(c6):
    state = ds.statics(variant(c6, bit_pressure_load="dissertation"))
    frame = state.to_frame()
    assert {"axial_force_n", "effective_tension_n"} <= set(frame.columns)
    assert not np.allclose(frame["axial_force_n"], frame["effective_tension_n"])
    plain = ds.statics(c6)
    assert state.hook_load_n == pytest.approx(plain.hook_load_n)
    assert plain.true_tension_top_n > plain.hook_load_n  # bore pressure on the top joint
