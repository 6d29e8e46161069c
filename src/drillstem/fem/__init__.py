"""Finite elements: sections, element matrices, mesh, sparse assembly, constraints.

The names load on first use (``drillstem check`` needs the sections, not scipy's assembly).
"""

from importlib import import_module
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .assembly import FULL_DOF, FEModel
    from .constraints import Constraints, nodal_constraints, plane_constraints
    from .mesh import Mesh, build_mesh
    from .sections import Section, case_sections, component_section

_LAZY = {
    "FULL_DOF": ".assembly",
    "FEModel": ".assembly",
    "Constraints": ".constraints",
    "nodal_constraints": ".constraints",
    "plane_constraints": ".constraints",
    "Mesh": ".mesh",
    "build_mesh": ".mesh",
    "Section": ".sections",
    "case_sections": ".sections",
    "component_section": ".sections",
}
__all__ = [
    "FULL_DOF",
    "Constraints",
    "FEModel",
    "Mesh",
    "Section",
    "build_mesh",
    "case_sections",
    "component_section",
    "nodal_constraints",
    "plane_constraints",
]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        value = getattr(import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
