"""The modes of a case as results: one :class:`Mode` (frequency, critical speeds, shape, where it
lives) and the :class:`ModalResult` of ``modal`` with its JSON, table and plot."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._saved import Saved
from ..case.operating_point import OperatingPoint
from .statics import StaticsResult


@dataclass
class Mode:
    """One mode: frequency in Hz, critical rotary speeds in rpm, shape on its model's nodes.

    ``shape`` has one row per node and the six DOFs ``(u, v, φv, w, φw, θ)`` (complex), normalised
    by its translational entry of largest modulus; ``depth_m`` are the node depths from the top.
    """

    type: str
    scope: str
    frequency_hz: float
    critical_rpm: list[float]
    damping_ratio: float
    multiplicity: int
    whirl: str | None
    stable: bool
    growth_rate_1_s: float
    bha_energy_share: float
    peak_depth_m: float
    depth_m: np.ndarray
    shape: np.ndarray
    boundary_sensitive: bool = False
    index: int = 0
    peak_tvd_m: float | None = None  # None: a vertical well (TVD = MD)
    family: str | None = None  # see mode_families: where the mode lives and what kind it is
    component: str | None = None  # the component at the mode's energy peak
    lives_m: tuple[float, float] | None = None  # depth range with 80 % of its kinetic energy
    on_wall: bool = False  # its span lies on the wall in the contact state
    trough_frequency_hz: float | None = None  # on the wall: (1/2π)√(N/(m c)) of its span

    @property
    def energy_share(self) -> dict[str, float]:
        """Kinetic-energy share per DOF group (the blocks do not couple: docs/theory/model.md,
        Modes)."""
        return {t: (1.0 if t == self.type else 0.0) for t in ("axial", "torsional", "lateral")}

    def to_dict(self) -> dict:
        return {
            "index": self.index,
            "type": self.type,
            "scope": self.scope,
            "frequency_hz": self.frequency_hz,
            "critical_rpm": list(self.critical_rpm),
            "damping_ratio": self.damping_ratio,
            "multiplicity": self.multiplicity,
            "whirl": self.whirl,
            "stable": self.stable,
            "boundary_sensitive": self.boundary_sensitive,
            "bha_energy_share": self.bha_energy_share,
            "peak_depth_m": self.peak_depth_m,
            "peak_tvd_m": self.peak_depth_m if self.peak_tvd_m is None else self.peak_tvd_m,
            "energy_share": self.energy_share,
            "family": self.family,
            "component": self.component,
            "lives_from_m": None if self.lives_m is None else self.lives_m[0],
            "lives_to_m": None if self.lives_m is None else self.lives_m[1],
            "on_wall": self.on_wall,
            "trough_frequency_hz": self.trough_frequency_hz,
        }


@dataclass
class ModalResult(Saved):
    """Modes of a case with its static state; ``modes`` sorted by frequency."""

    case_name: str
    theory: str
    rpm: float
    statics: StaticsResult
    modes: list[Mode]
    warnings: list[str] = field(default_factory=list)
    # about the contact state: the amplitude (m) at which a node's preload must hold the wall
    reference_amplitude_m: float | None = None
    point: OperatingPoint | None = None  # the operating point it was solved at

    def of_type(self, kind: str, scope: str | None = None) -> list[Mode]:
        return [m for m in self.modes if m.type == kind and (scope is None or m.scope == scope)]

    def frequencies(self, kind: str, scope: str | None = None) -> np.ndarray:
        """Frequencies (Hz) of one mode type (and scope), ascending."""
        return np.array([m.frequency_hz for m in self.of_type(kind, scope)])

    def to_dict(self) -> dict:
        """The JSON object of ``drillstem modal --json``."""
        out = {
            "case": self.case_name,
            "theory": self.theory,
            "support": self.statics.support,
            "statics": self.statics.to_dict(),
            "modes": [m.to_dict() for m in self.modes],
        }
        if self.statics.support == "contact":
            out["contact_reference_amplitude_m"] = self.reference_amplitude_m
        return out

    def to_frame(self):
        """One row per mode (pandas DataFrame); critical speeds joined as text."""
        import pandas as pd

        rows = []
        for m in self.modes:
            row = m.to_dict()
            row.pop("energy_share")
            row["critical_rpm"] = ", ".join(f"{r:.1f}" for r in m.critical_rpm)
            rows.append(row)
        return pd.DataFrame(rows)

    def plot(self, path=None, kinds=("axial", "torsional", "lateral"), count: int = 4):
        """Mode shapes against depth, one panel per mode type."""
        from .plots import plot_mode_shapes

        return plot_mode_shapes(self, path=path, kinds=kinds, count=count)
