"""drillstem: drill-string vibration analysis.

Finite-element statics, modal analysis and critical speeds of drill strings, verified against
exact solutions and published cases. SI units inside; rotary speeds in rpm at the interface.
"""

from importlib import import_module
from typing import TYPE_CHECKING, Any

from .case.errors import CaseError

if TYPE_CHECKING:  # imported on first use (``drillstem --help`` stays fast)
    from .analysis import assemble, campbell, modal, statics
    from .case import Case, load_case
    from .study.sweep import critical_speeds
    from .study.vary import study

__version__ = "0.1.0"

_LAZY = {
    "assemble": ".analysis",
    "campbell": ".analysis",
    "modal": ".analysis",
    "statics": ".analysis",
    "Case": ".case",
    "load_case": ".case",
    "critical_speeds": ".study.sweep",
    "study": ".study.vary",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        value = getattr(import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = [
    "Case",
    "CaseError",
    "assemble",
    "campbell",
    "critical_speeds",
    "load_case",
    "modal",
    "statics",
    "study",
]
