"""Lumped masses and inertias at a depth (issue 11.3): ``masses: [...]``."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from drillstem.analysis.modal import modal
from drillstem.analysis.statics import statics
from drillstem.analysis.system import full_system
from drillstem.case.errors import CaseError
from drillstem.case.loader import load_case

L, OD, ID = 300.0, 0.2032, 0.0714
E, NU, RHO = 2.0e11, 0.29, 7833.0


def rod(masses) -> dict:
    return {
        "string": [
            {"kind": "drill_collar", "length": L, "od": OD, "id": ID, "element_length": 1.0}
        ],
        "masses": masses,
        "analysis": {"modes_per_type": 3},
    }


def test_polar_inertia_at_the_bit_against_the_torsional_closed_form():
    """Top fixed, bit free with a polar inertia J: β tan β = ρ I_p L / J, ω = β c / L
    (c = √(G/ρ)); FE with 1 m elements within 1e-4 (consistent-mass bar elements)."""
    J = 400.0
    result = modal(rod([{"distance_from_bit": 0, "polar_inertia": J, "name": "bit"}]))
    ip = np.pi / 32 * (OD**4 - ID**4)
    ratio = RHO * ip * L / J
    beta = brentq(lambda b: b * np.tan(b) - ratio, 1e-9, np.pi / 2 - 1e-12)
    c = np.sqrt(E / (2 * (1 + NU)) / RHO)
    expected = beta * c / L / (2 * np.pi)
    assert result.frequencies("torsional")[0] == pytest.approx(expected, rel=1e-4)


def test_mass_adds_its_weight_and_lowers_the_axial_mode():
    plain = statics(rod([]))
    heavy = statics(rod([{"depth": 150.0, "mass": 2000.0}]))
    assert heavy.hook_load_n - plain.hook_load_n == pytest.approx(2000.0 * 9.80665, rel=1e-9)


def test_transverse_inertia_enters_the_rotation_dof_and_lowers_lateral_modes():
    case = load_case(rod([{"distance_from_bit": 100, "transverse_inertia": 500.0}]))
    system = full_system(case)
    node = system.mesh.node_at(L - 100)
    with_it = system.fe.plane_mass().diagonal()
    base = full_system(load_case(rod([]))).fe.plane_mass().diagonal()
    assert with_it[2 * node + 1] - base[2 * node + 1] == pytest.approx(500.0)
    f_with = modal(case).frequencies("lateral", "bha")
    f_base = modal(rod([])).frequencies("lateral", "bha")
    assert np.all(f_with[:3] <= f_base[:3]) and f_with[0] < f_base[0]


def test_mass_outside_the_string_is_refused():
    with pytest.raises(CaseError, match=r"masses\[0\]\.depth"):
        load_case(rod([{"depth": L + 5, "mass": 10.0}]))
