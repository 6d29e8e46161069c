"""drillstem: drill-string vibration analysis.

Finite-element statics, modal analysis and critical speeds of drill strings, verified against
exact solutions and published cases. SI units inside; rotary speeds in rpm at the interface.
"""

from importlib import import_module
from typing import TYPE_CHECKING, Any

from .case.errors import CaseError

if TYPE_CHECKING:  # imported on first use (``drillstem --help`` stays fast)
    from . import study  # the subpackage of studies
    from .analysis import assemble, campbell, modal, statics
    from .case import Case, load_case
    from .dynamics.coupled import coupled_run
    from .dynamics.simulation import simulate
    from .study.sweep import critical_speeds
    from .study.vary import parameter_study
    from .well.api import broomstick, survey, torque_drag

__version__ = "0.1.0"

_LAZY = {
    "assemble": ".analysis",
    "campbell": ".analysis",
    "modal": ".analysis",
    "statics": ".analysis",
    "Case": ".case",
    "load_case": ".case",
    "critical_speeds": ".study.sweep",
    "parameter_study": ".study.vary",
    "broomstick": ".well.api",
    "survey": ".well.api",
    "torque_drag": ".well.api",
    "simulate": ".dynamics.simulation",
    "coupled_run": ".dynamics.coupled",
}


def __getattr__(name: str) -> Any:
    if name == "study":  # the subpackage itself
        return import_module(".study", __name__)
    if name in _LAZY:
        value = getattr(import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = [
    "Case",
    "CaseError",
    "assemble",
    "broomstick",
    "campbell",
    "coupled_run",
    "critical_speeds",
    "load_case",
    "modal",
    "parameter_study",
    "simulate",
    "statics",
    "study",
    "survey",
    "torque_drag",
]
