"""Input model: case files, units and validation."""

from .errors import CaseError
from .loader import load_case, read_mapping
from .model import Case, Component

__all__ = ["Case", "CaseError", "Component", "load_case", "read_mapping"]
