"""Statics, modal analysis, critical speeds and Campbell diagrams."""

from .assembled import AssembledSystem, assemble
from .campbell import CampbellDiagram, campbell
from .modal import ModalResult, Mode, modal
from .statics import StaticsResult, statics
from .system import StringSystem, bha_system, full_system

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
