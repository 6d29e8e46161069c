"""Figures of the studies: critical speeds against depth, frequencies against a varied field."""

from __future__ import annotations

import numpy as np

from .._plotting import new_figure, save_figure

COLOURS = {"axial": "C2", "torsional": "C3", "lateral": "C0"}


def plot_critical_speeds(table, path=None, rpm_limit: float | None = None):
    """Critical rpm against bit depth, the applied rpm over it, the unsafe bands shaded
    (the dissertation's Fig. 3.11 / 5.6)."""
    fig, (ax,) = new_figure(1, 7, 7)
    rows = [r for r in table.rows if r["modes"]]
    applied_rpm = max((r["rpm"] for r in table.rows), default=100.0)
    limit = rpm_limit or max(300.0, 2.0 * applied_rpm)
    depths = np.array([r["depth_m"] for r in rows])
    for kind in table.mode_types:
        counts = [sum(1 for m in r["modes"] if m["type"] == kind) for r in rows]
        for k in range(max(counts, default=0)):
            series = []
            for r in rows:
                modes = [m for m in r["modes"] if m["type"] == kind]
                crit = modes[k]["critical_rpm"] if k < len(modes) else []
                series.append(crit[0] if crit else np.nan)
            series = np.array(series)
            if np.all(np.isnan(series)) or np.nanmin(series) > limit:
                continue
            ax.plot(
                series,
                depths,
                "-o",
                ms=3,
                color=COLOURS[kind],
                lw=1,
                label=kind if k == 0 else None,
            )
            ax.fill_betweenx(
                depths,
                series * (1 - table.margin),
                series * (1 + table.margin),
                color=COLOURS[kind],
                alpha=0.12,
                lw=0,
            )
    all_depths = np.array([r["depth_m"] for r in table.rows])
    ax.plot([r["rpm"] for r in table.rows], all_depths, "k-", lw=2, label="applied rpm")
    for r in table.rows:
        if r["unsafe"]:
            ax.plot(r["rpm"], r["depth_m"], "rx", ms=8)
        if r["error"]:
            ax.annotate(r["error"][:30], (0.02 * limit, r["depth_m"]), fontsize=6, color="C3")
    ax.set_xlim(0, limit)
    ax.invert_yaxis()
    ax.set_xlabel("rotary speed, rpm")
    ax.set_ylabel("bit depth, m")
    ax.set_title(f"Critical speeds — {table.case_name} (±{100 * table.margin:.0f} % shaded)")
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(True, alpha=0.3)
    return save_figure(fig, path)


def plot_study(result, path=None):
    """Frequency against the first varied field, one panel per mode type."""
    frame = result.to_frame()
    name = result.fields[0]
    kinds = [k for k in ("axial", "torsional", "lateral") if k in set(frame["type"].dropna())]
    fig, axes = new_figure(max(len(kinds), 1), 4.5 * max(len(kinds), 1), 4.5)
    for ax, kind in zip(axes, kinds, strict=False):
        part = frame[frame["type"] == kind]
        for (mode, scope), group in part.groupby(["mode", "scope"]):
            if mode > 5:
                continue
            ax.plot(group[name], group["frequency_hz"], "-o", ms=3, label=f"{scope} {mode}")
        ax.set_xlabel(name)
        ax.set_ylabel("frequency, Hz")
        ax.set_title(f"{kind} modes")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"{result.case_name}: frequencies against {name}")
    return save_figure(fig, path)


def plot_window(result, path=None):
    """Predicted ROP over WOB × RPM with the unsafe points hatched (diss. Fig. 5.7–5.8)."""
    fig, (ax,) = new_figure(1, 8, 6)
    rop = result.rop_m_s * 3600.0
    extent = (result.rpm[0], result.rpm[-1], result.wob_n[0] / 1e3, result.wob_n[-1] / 1e3)
    image = ax.imshow(rop, origin="lower", aspect="auto", extent=extent, cmap="viridis")
    fig.colorbar(image, ax=ax, label="predicted ROP, m/h")
    masked = np.ma.masked_where(~result.unsafe, np.ones_like(rop))
    ax.imshow(
        masked,
        origin="lower",
        aspect="auto",
        extent=extent,
        cmap="Greys",
        alpha=0.55,
        vmin=0,
        vmax=1.5,
    )
    if result.best is not None:
        ax.plot(result.best["rpm"], result.best["wob_n"] / 1e3, "r*", ms=14, label="best safe")
    d = result.drilled_average
    ax.plot(d["rpm"], d["wob_n"] / 1e3, "wo", ms=8, mec="k", label="drilled average")
    ax.set_xlabel("rotary speed, rpm")
    ax.set_ylabel("WOB, kN")
    ax.set_title(
        f"Operating window {result.zone[0]:g}–{result.zone[1]:g} m — {result.case_name}"
        " (grey: unsafe)"
    )
    ax.legend(fontsize=8, loc="upper left")
    return save_figure(fig, path)
