"""Statics, modal analysis, critical speeds and Campbell diagrams."""

from .assembled import AssembledSystem, assemble
from .build import bha_system, full_system
from .campbell import CampbellDiagram, campbell
from .modal import ModalResult, Mode, modal
from .statics import StaticsResult, statics
from .system import StringSystem

__all__ = [
    "AssembledSystem",
    "CampbellDiagram",
    "ModalResult",
    "Mode",
    "StaticsResult",
    "StringSystem",
    "assemble",
    "bha_system",
    "campbell",
    "full_system",
    "modal",
    "statics",
]
