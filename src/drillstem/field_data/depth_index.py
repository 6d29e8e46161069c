"""The depth index of a log: sorted when it decreases, split into sections where it restarts.

A log written bottom-up (negative LAS ``STEP``) is sorted to increasing depth, with a note. A
log holding several runs or passes has its depth restart (drop) between them: each stretch
where the depth does not decrease is a *section*, analysed on its own. A drop starts a new
section only when at least ``MIN_SECTION_ROWS`` rows follow it that all stay above (shallower
than) the depth before the drop; otherwise the depth goes back and forth, which is refused.
A repeated depth (monotonic, not back and forth) is kept with a note; binned on a depth grid
(``bin_m``) the rows of a bin are combined.
"""

from __future__ import annotations

import numpy as np

from ..case.errors import CaseError

#: rows after a depth drop for it to start a new section (fewer: back-and-forth, refused)
MIN_SECTION_ROWS = 5


def depth_order(
    depth: np.ndarray, curve: str, file: str, allow_repeats: bool
) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """(row order, section number 1… per ordered row, notes) of a depth index in m."""
    n = depth.size
    order = np.arange(n)
    notes: list[str] = []
    steps = np.diff(depth)
    if n >= 2 and np.all(steps <= 0) and np.any(steps < 0):
        order = order[::-1].copy()
        depth = depth[order]
        steps = np.diff(depth)
        notes.append(
            f"{file}: depth curve {curve} decreases down the file (negative STEP); rows sorted "
            "to increasing depth"
        )
    drops = np.flatnonzero(steps < 0) + 1  # first row of each later section
    starts = np.concatenate(([0], drops, [n]))
    for k in range(1, len(starts) - 1):
        rows = starts[k + 1] - starts[k]
        if (
            rows < MIN_SECTION_ROWS
            or depth[starts[k] + MIN_SECTION_ROWS - 1] >= depth[starts[k] - 1]
        ):
            r = int(order[starts[k]])
            raise CaseError(
                f"{file}: depth curve {curve}, row {r + 1}: {depth[starts[k]]:g} m after "
                f"{depth[starts[k] - 1]:g} m, and within {MIN_SECTION_ROWS} rows it turns again "
                "or passes the depth before — expected depth increasing within each section (a "
                f"new section restarts shallower for at least {MIN_SECTION_ROWS} rows)"
            )
    sections = np.repeat(np.arange(1, len(starts)), np.diff(starts))
    same = np.flatnonzero((steps == 0) & (sections[1:] == sections[:-1]))
    if same.size and not allow_repeats:
        k = int(same[0]) + 1
        notes.append(
            f"{file}: depth curve {curve}: {same.size} row(s) repeat the depth of the row before "
            f"(first: row {int(order[k]) + 1}, {depth[k]:g} m); kept as they are — a depth bin "
            "(--bin) takes the median per bin"
        )
    if len(starts) > 2:
        spans = ", ".join(
            f"{k}: {depth[a]:g}–{depth[b - 1]:g} m"
            for k, (a, b) in enumerate(zip(starts[:-1], starts[1:], strict=True), start=1)
        )
        notes.append(
            f"{file}: the depth restarts {len(starts) - 2} time(s); "
            f"{len(starts) - 1} sections analysed separately ({spans})"
        )
    return order, sections, notes
