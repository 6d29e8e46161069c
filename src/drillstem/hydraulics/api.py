"""Public entry point of the hydraulics package: takes a ``Case``, a mapping or a path."""

from __future__ import annotations

from pathlib import Path

from ..case.loader import load_case
from ..case.model import Case
from . import profile as _profile


def hydraulic_analysis(case: Case | dict | str | Path) -> _profile.HydraulicsResult:
    """The circulating system at the case's flow rate: pressure loss per string and annulus
    section (Pa), bit pressure drop (Pa), jet velocity (m/s) and hydraulic power (W), pump
    pressure (Pa), ECD (kg/m³) and the pressures against depth (m); ``to_dict()`` is
    ``drillstem hydraulics --json``."""
    return _profile.hydraulics(load_case(case))


#: the package's own name for it (``drillstem.hydraulics.hydraulics``)
hydraulics = hydraulic_analysis
