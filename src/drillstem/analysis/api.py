"""Public entry points of the analysis package: each takes a ``Case``, a mapping or a path.

The door loads and validates the case once (:func:`~drillstem.case.load_case`) and hands the
``Case`` on; the solvers below it see a validated case only. SI units throughout, rotary
speeds in rpm (rev/min) at the interface. Each result has ``to_dict()`` (what the CLI's
``--json`` prints), ``to_json()`` / ``from_json()`` and ``plot(path)``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..case.loader import load_case
from ..case.model import Case
from . import assembled as _assembled
from . import campbell as _campbell
from . import modal as _modal
from . import response as _response
from . import statics as _statics

CaseSource = Case | dict | str | Path


def assemble(case: CaseSource, rpm: float | None = None) -> _assembled.AssembledSystem:
    """The full string assembled (all DOFs, boundary conditions removed) at ``rpm`` (rev/min;
    None: the case's): mass, stiffness and damping matrices in SI (kg, N/m, N·s/m per DOF)."""
    return _assembled.assemble(load_case(case), rpm)


def statics(case: CaseSource, **options) -> _statics.StaticsResult:
    """The static state at the case's operating point: effective axial force (N) along the
    string, neutral point (m from the top), hook load (N), buckling loads and state;
    ``to_dict(profile=True)`` is ``drillstem statics --json``."""
    return _statics.statics(load_case(case), **options)


def modal(case: CaseSource, **options) -> _modal.ModalResult:
    """Axial and torsional modes of the full string and lateral modes of the BHA sub-model:
    frequencies in Hz, critical rotary speeds in rpm, mode shapes over depth (m); keywords as
    :func:`drillstem.analysis.modal.modal` (``rpm``, ``all_lateral``, ``theory`` …);
    ``to_dict()`` is ``drillstem modal --json``."""
    return _modal.modal(load_case(case), **options)


def campbell(
    case: CaseSource, rpm: np.ndarray | list[float], **options
) -> _campbell.CampbellDiagram:
    """Campbell diagram over the rotary speeds ``rpm`` (rev/min, ascending): natural
    frequencies (Hz) against rpm, order lines and their crossings (rpm); ``to_dict()`` is
    ``drillstem campbell --json``."""
    return _campbell.campbell(load_case(case), rpm, **options)


def harmonic_response(case: CaseSource, rpm, probes=None) -> _response.ResponseResult:
    """Steady-state (harmonic) amplitudes at the probe depths (m from the top; None: the
    case's) over the rotary speeds ``rpm`` (rev/min): lateral displacement (m), axial (m) and
    torsional (rad) amplitudes and their peaks (rpm); ``to_dict()`` is
    ``drillstem response --json``.

    Examples:
        One value per rotary speed at each probe (the bit is always one), from a path:

        >>> from drillstem import harmonic_response
        >>> from drillstem.examples import example_path
        >>> result = harmonic_response(example_path("C4"), [20.0, 60.0, 100.0])
        >>> [len(probe.lateral_m) for probe in result.probes]
        [3, 3, 3]
    """
    return _response.harmonic_response(load_case(case), rpm, probes=probes)
