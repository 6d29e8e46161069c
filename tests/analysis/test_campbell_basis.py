"""Campbell diagrams in a modal basis and modal's shift-invert first-order solve (issue 15),
checked against the full solves they replace (1e-6 relative is the promise; both reach ~1e-7
or better because the basis is checked against the full solve and ARPACK converges to machine
precision)."""

from __future__ import annotations

import numpy as np
import pytest

import drillstem as ds
from drillstem.analysis import eigen
from drillstem.analysis.build import bha_system
from drillstem.analysis.eigen import first_order_modes
from drillstem.analysis.reduced import CHECK_RTOL, MIN_BASIS, ReducedLateral
from drillstem.examples import example_path

RPM = np.arange(0, 301, 10.0)


@pytest.fixture(scope="module")
def well_a():
    return ds.load_case(example_path("C5-A"))


def test_campbell_in_the_modal_basis_matches_the_full_solve(well_a):
    reduced = ds.campbell(well_a, RPM)
    full = ds.campbell(well_a, RPM, full_solve=True)
    assert [(b.type, b.whirl) for b in reduced.branches] == [
        (b.type, b.whirl) for b in full.branches
    ]
    for a, b in zip(reduced.branches, full.branches, strict=True):
        assert np.allclose(a.frequency_hz, b.frequency_hz, rtol=1e-6, atol=0)
    assert len(reduced.crossings) == len(full.crossings) > 0
    for a, b in zip(reduced.crossings, full.crossings, strict=True):
        assert (a["type"], a["whirl"], a["order"]) == (b["type"], b["whirl"], b["order"])
        assert a["rpm"] == pytest.approx(b["rpm"], rel=1e-6)


@pytest.mark.parametrize("name", ["C5-A", "C8", "C3"])
def test_the_basis_grows_until_it_agrees_with_the_full_solve(name):
    case = ds.load_case(example_path(name))
    system = bha_system(case)
    top = 300 * np.pi / 30
    solver = ReducedLateral(system, 12, top)
    assert solver.size >= MIN_BASIS
    for spin in (0.5 * top, top):
        lam, _ = solver.solve(spin, 12)
        exact, _ = first_order_modes(solver.K, solver.C + spin * solver.G, solver.M, 12)
        assert np.all(np.abs(lam - exact) <= CHECK_RTOL * np.abs(exact))


def test_modal_shift_invert_matches_the_dense_qz(well_a, monkeypatch):
    sparse = ds.modal(well_a)
    monkeypatch.setattr(eigen, "FIRST_ORDER_DENSE_LIMIT", 400)  # the former dense QZ
    dense = ds.modal(well_a)
    key = [(m.type, m.whirl, m.multiplicity) for m in sparse.modes]
    assert key == [(m.type, m.whirl, m.multiplicity) for m in dense.modes]
    for a, b in zip(sparse.modes, dense.modes, strict=True):
        assert a.frequency_hz == pytest.approx(b.frequency_hz, rel=1e-6)
        assert a.critical_rpm == pytest.approx(b.critical_rpm, rel=1e-6)
        assert a.boundary_sensitive == b.boundary_sensitive
