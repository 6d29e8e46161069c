"""Public entry points of the dynamics package: each takes a ``Case``, a mapping or a path."""

from __future__ import annotations

from pathlib import Path

from ..case.loader import load_case
from ..case.model import Case

CaseSource = Case | dict | str | Path


def simulate(case: CaseSource, **options):
    """The time run of the case's ``simulation`` section (linear, or coupled with
    ``model: coupled``): a result with the time series at the probes (time in s, displacements
    in m, rotations in rad, velocities in m/s and rad/s, forces in N, torques in N·m), their
    summaries and verdicts; ``to_dict()`` is ``drillstem simulate --json``, ``write(path)`` the
    series file. Keywords as :func:`drillstem.dynamics.simulation.simulate`."""
    from .simulation import simulate as run

    return run(load_case(case), **options)


def coupled_run(case: CaseSource, **options):
    """The case's ``simulation`` section as a coupled run (axial, torsional and lateral with
    wall contact), whatever its ``model``; the same result and units as :func:`simulate`.
    Keywords as :func:`drillstem.dynamics.coupled.coupled_run`."""
    from .coupled import coupled_run as run

    return run(load_case(case), **options)
