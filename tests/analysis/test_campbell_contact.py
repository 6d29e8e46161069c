"""Campbell diagrams about the wall-contact state and with Greenhill's torque in the checked
modal basis, against the full sparse solve at every speed (1e-6 relative is the promise; the
basis is checked to 1e-7 at the top speed)."""

from __future__ import annotations

import numpy as np
import pytest

import drillstem as ds
from drillstem.analysis.build import bha_system
from drillstem.analysis.eigen import first_order_modes
from drillstem.analysis.reduced import CHECK_RTOL, ReducedLateral
from drillstem.examples import example_path

TOP = 300 * np.pi / 30  # rad/s


@pytest.mark.parametrize("name", ["jwell_directional.yaml", "C5-A-15deg"])
def test_the_basis_carries_the_wall_supports_and_the_torque(name):
    """The basis is built on the stiffness the full solve uses (wall supports, torque term):
    its roots agree with the full solve to CHECK_RTOL at the top speed and half of it."""
    case = ds.load_case(example_path(name))
    system = bha_system(case)
    assert system.support is not None
    assert (system.torque is not None) == name.startswith("jwell")  # its bit torque is given
    solver = ReducedLateral(system, 12, TOP)
    assert solver.cons is system.support.constraints
    for spin in (0.5 * TOP, TOP):
        lam, _ = solver.solve(spin, 12)
        exact, _ = first_order_modes(solver.K, solver.C + spin * solver.G, solver.M, 12)
        assert np.all(np.abs(lam - exact) <= CHECK_RTOL * np.abs(exact))


@pytest.mark.slow
def test_jwell_campbell_matches_the_full_solve():
    """J-well (wall contact, Greenhill torque), 31 speeds: branches and critical speeds of the
    reduced solve within 1e-6 (relative) of the full sparse solve at every speed."""
    rpm = np.arange(0, 301, 10.0)
    case = ds.load_case(example_path("jwell_directional.yaml"))
    reduced = ds.campbell(case, rpm)
    full = ds.campbell(case, rpm, full_solve=True)
    assert reduced.support == full.support == "contact"
    assert [(b.type, b.whirl) for b in reduced.branches] == [
        (b.type, b.whirl) for b in full.branches
    ]
    for a, b in zip(reduced.branches, full.branches, strict=True):
        assert np.allclose(a.frequency_hz, b.frequency_hz, rtol=1e-6, atol=0)
    lateral = [c for c in full.crossings if c["type"] == "lateral"]
    assert len(reduced.crossings) == len(full.crossings) and lateral
    for a, b in zip(reduced.crossings, full.crossings, strict=True):
        assert (a["type"], a["whirl"], a["order"]) == (b["type"], b["whirl"], b["order"])
        assert a["rpm"] == pytest.approx(b["rpm"], rel=1e-6)
