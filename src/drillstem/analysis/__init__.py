"""Statics, modal analysis, critical speeds and Campbell diagrams."""

from .api import assemble, campbell, harmonic_response, modal, statics
from .assembled import AssembledSystem
from .build import bha_system, full_system
from .campbell import CampbellDiagram
from .modal import ModalResult, Mode
from .response import ResponseResult
from .statics import StaticsResult
from .system import StringSystem

__all__ = [
    "AssembledSystem",
    "CampbellDiagram",
    "ModalResult",
    "Mode",
    "ResponseResult",
    "StaticsResult",
    "StringSystem",
    "assemble",
    "bha_system",
    "campbell",
    "full_system",
    "harmonic_response",
    "modal",
    "statics",
]
