"""drillstem: drill-string vibration analysis.

Finite-element statics, modal analysis and critical speeds of drill strings, verified against
exact solutions and published cases. SI units inside; rotary speeds in rpm at the interface.
"""

from . import study  # the subpackage; calling it is the deprecated alias of parameter_study
from .analysis import assemble, campbell, modal, statics
from .case import Case, CaseError, load_case
from .study.sweep import critical_speeds
from .study.vary import parameter_study
from .well.api import broomstick, survey, torque_drag

__version__ = "0.1.0"

__all__ = [
    "Case",
    "CaseError",
    "assemble",
    "broomstick",
    "campbell",
    "critical_speeds",
    "load_case",
    "modal",
    "parameter_study",
    "statics",
    "study",
    "survey",
    "torque_drag",
]
