"""Torque and drag against bit depth (the broomstick): the drill pipe grows with the depth."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..case.depth import case_at_depth
from ..case.loader import load_case
from ..case.model import Case
from .grid import DEFAULT_STEP
from .survey_io import check_depths_within_survey, portable_mapping
from .torque_drag import OPERATIONS, TorqueDragResult, torque_drag


@dataclass
class Broomstick:
    """Hook load (N) and surface torque (N·m) of each operation at each bit depth (MD, m)."""

    case_name: str
    md_m: np.ndarray
    tvd_m: np.ndarray
    results: list[TorqueDragResult]
    measured: dict | None = None  # {"md_m", "hook_load_n", "torque_nm"} from a log
    calibration: object | None = None  # FrictionFit
    notes: list[str] = field(default_factory=list)

    @property
    def operations(self) -> tuple[str, ...]:
        return tuple(self.results[0].operations) if self.results else ()

    def hook_load_n(self, operation: str) -> np.ndarray:
        """Hook load against depth (NaN where the string locks up)."""
        values = [r.operations[operation].hook_load_n for r in self.results]
        return np.array([np.nan if v is None else v for v in values])

    def surface_torque_nm(self, operation: str) -> np.ndarray:
        values = [r.operations[operation].surface_torque_nm for r in self.results]
        return np.array([np.nan if v is None else v for v in values])

    def to_dict(self) -> dict:
        rows = []
        for md, tvd, result in zip(self.md_m, self.tvd_m, self.results, strict=True):
            rows.append(
                {
                    "md_m": float(md),
                    "tvd_m": float(tvd),
                    "operations": {
                        k: v.to_dict(profile=False) for k, v in result.operations.items()
                    },
                }
            )
        out = {"case": self.case_name, "depths": rows, "notes": list(self.notes)}
        if self.calibration is not None:
            out["calibration"] = self.calibration.to_dict()
        return out

    def to_frame(self):
        """One row per depth: md_m, tvd_m, then hook load and torque of each operation."""
        import pandas as pd

        data = {"md_m": self.md_m, "tvd_m": self.tvd_m}
        for op in self.operations:
            data[f"{op}_hook_load_n"] = self.hook_load_n(op)
            data[f"{op}_surface_torque_nm"] = self.surface_torque_nm(op)
        return pd.DataFrame(data)

    def plot(self, path=None):
        from .plots import plot_broomstick

        return plot_broomstick(self, path=path)


def broomstick(case: Case, depths, operations=OPERATIONS, step: float = DEFAULT_STEP) -> Broomstick:
    """Torque and drag at each bit depth (m): the top-most drill pipe grows as in the sweeps.

    A depth below the survey's last station is refused (CaseError naming the survey).
    """
    check_depths_within_survey(case, depths, "--depths")
    data = portable_mapping(case)
    results = []
    notes: list[str] = []
    for depth in np.asarray(depths, float):
        at = load_case(case_at_depth(data, float(depth), case.operation.wob, case.operation.rpm))
        result = torque_drag(at, operations, step)
        for note in result.notes:
            if note.startswith("drilling: no bit torque") and note in notes:
                continue
            notes.append(note if "lock-up" not in note else f"bit at {depth:.0f} m: {note}")
        results.append(result)
    md = np.array([r.bit_md_m for r in results])
    tvd = np.array([r.bit_tvd_m for r in results])
    return Broomstick(case.name, md, tvd, results, notes=notes)
