"""Matplotlib set-up shared by every figure: headless backend, atomic saving."""

from __future__ import annotations

from pathlib import Path

from ._atomic import write_atomically


def new_figure(ncols: int = 1, width: float = 6.0, height: float = 6.0, **kwargs):
    """A figure with ``ncols`` axes in one row (Agg backend: no display needed)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, ncols, figsize=(width, height), squeeze=False, **kwargs)
    return fig, axes[0]


def save_figure(fig, path: str | Path | None):
    """Save ``fig`` to ``path`` (format from the suffix) atomically, then close it."""
    import matplotlib.pyplot as plt

    if path is not None:
        write_atomically(path, lambda p: fig.savefig(p, dpi=120, bbox_inches="tight"))
        plt.close(fig)
    return fig
