"""The coupled run with contact and coupling off is the linear one-way run (issue 12, point 4)."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from drillstem.dynamics.coupled import coupled_run
from drillstem.dynamics.simulation import simulate
from drillstem.examples import example_path


def _case(**simulation) -> dict:
    data = yaml.safe_load(example_path("c4_tools.yaml").read_text())
    data["simulation"].update(
        {"duration": 1.0, "dt": 0.001, "spin_up": 0.0, "summary_start": 0.5}, **simulation
    )
    return data


def _scale(a: np.ndarray) -> float:
    return float(np.max(np.abs(a))) or 1.0


@pytest.mark.parametrize("law", ["velocity-weakening", None])
def test_contact_and_coupling_off_is_the_linear_run(law):
    """Same dt, same method (Newmark): displacements, speeds and twist agree to 1e-6 of their
    range. Both solve the same two-step recurrence; the bit law by the same Newton iteration,
    so only rounding and the Newton tolerance (1e-12) separate them."""
    data = _case()
    if law is None:
        data["simulation"].pop("torque_on_bit")
    linear = simulate(data)
    coupled = coupled_run(data, contact=False, coupling=False)
    assert coupled.stopped is None
    assert coupled.t.shape == linear.t.shape
    for a, b in zip(linear.probes, coupled.probes, strict=True):
        assert a.depth_m == b.depth_m
        for name in ("lateral_m", "rpm", "axial_m"):
            x, y = getattr(a, name), getattr(b, name)
            assert np.max(np.abs(x - y)) <= 1e-6 * _scale(x), name
    # accelerations: equilibrium (linear run) against central differences (coupled run), which
    # differ by O(Δt²) of the signal's fourth derivative: 1e-3 of the range is what that allows
    for a, b in zip(linear.probes, coupled.probes, strict=True):
        x, y = a.lateral_g[2:-2], b.lateral_g[2:-2]
        assert np.max(np.abs(x - y)) <= 1e-3 * _scale(x)
