"""Finite elements: sections, element matrices, mesh, sparse assembly, constraints."""

from ..case.units import GRAVITY
from .assembly import FULL_DOF, FEModel
from .constraints import Constraints, nodal_constraints, plane_constraints
from .mesh import Mesh, build_mesh
from .sections import Section, case_sections, component_section

__all__ = [
    "FULL_DOF",
    "GRAVITY",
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
