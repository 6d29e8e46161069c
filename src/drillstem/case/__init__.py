"""Input model: case files, units and validation."""

from importlib import import_module
from typing import TYPE_CHECKING, Any

from .errors import CaseError

if TYPE_CHECKING:  # pydantic and the schema load on first use
    from .loader import load_case, read_mapping
    from .model import Case
    from .string import Component

__all__ = ["Case", "CaseError", "Component", "load_case", "read_mapping"]
_LAZY = {
    "load_case": ".loader",
    "read_mapping": ".loader",
    "Case": ".model",
    "Component": ".string",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        value = getattr(import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
