"""Figures of the analysis results (matplotlib, Agg); files are written atomically."""

from __future__ import annotations

import numpy as np

from .._plotting import new_figure as _figure
from .._plotting import save_figure


def plot_statics(result, path=None, ax=None):
    """Effective axial force (kN) against depth (m, down)."""
    if ax is None:
        fig, (ax,) = _figure(1, 5, 7)
    else:
        fig = ax.figure
    ax.plot(result.axial_force_n / 1e3, result.depth_m, color="C0", label="effective axial force N")
    ax.axvline(0.0, color="0.5", lw=0.8)
    if result.neutral_point_depth_m is not None:
        ax.axhline(
            result.neutral_point_depth_m,
            color="C1",
            ls="--",
            lw=1,
            label=f"neutral point {result.neutral_point_depth_m:.0f} m",
        )
    if result.bha_top_depth_m > 0:
        ax.axhline(result.bha_top_depth_m, color="C2", ls=":", lw=1, label="top of BHA")
    ax.invert_yaxis()
    ax.set_xlabel("axial force, kN (tension > 0)")
    ax.set_ylabel("depth, m")
    title = f"{result.case_name}: WOB {result.wob_n / 1e3:.1f} kN"
    if result.buckled:
        title += " — BUCKLED"
    ax.set_title(title)
    ax.legend(loc="best", fontsize=8)
    ax.grid(True, alpha=0.3)
    return save_figure(fig, path)


def plot_mode_shapes(result, path=None, kinds=("axial", "torsional", "lateral"), count: int = 4):
    """Mode shapes (real part, normalised) against depth, one panel per mode type."""
    panels = [k for k in kinds if result.of_type(k)]
    if not panels:
        panels = list(kinds[:1])
    fig, axes = _figure(len(panels), 4.0 * len(panels), 7)
    column = {"axial": 0, "torsional": 5, "lateral": 1}
    for ax, kind in zip(axes, panels, strict=False):
        modes = result.of_type(kind)
        if kind == "lateral":
            modes = [m for m in modes if m.scope == "bha"] or modes
            modes = [m for m in modes if m.whirl != "backward"] or modes  # one of each pair
        for mode in modes[:count]:
            if kind == "lateral":
                # the plane holding the normalising entry (a whirling mode's other plane is ±i)
                v, w = mode.shape[:, 1], mode.shape[:, 3]
                amp = (v if np.abs(v).max() >= np.abs(w).max() else w).real
            else:
                amp = mode.shape[:, column[kind]].real
            label = f"{mode.frequency_hz:.3g} Hz"
            if mode.whirl and mode.whirl != "planar":
                label += f" {mode.whirl[0]}w"
            ax.plot(amp, mode.depth_m, label=label)
        ax.axvline(0, color="0.6", lw=0.6)
        ax.invert_yaxis()
        ax.set_title(f"{kind} modes")
        ax.set_xlabel("normalised amplitude")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    axes[0].set_ylabel("depth, m")
    fig.suptitle(f"{result.case_name} — {result.theory}, {result.rpm:.1f} rpm")
    return save_figure(fig, path)


def plot_campbell(diagram, path=None):
    """Campbell diagram: frequency against rotary speed with order lines and crossings."""
    fig, (ax,) = _figure(1, 7, 5)
    rpm = diagram.rpm
    styles = {"forward": "-", "backward": "--", "planar": "-.", None: "-"}
    for branch in diagram.branches:
        ax.plot(
            rpm,
            branch.frequency_hz,
            styles.get(branch.whirl, "-"),
            lw=1.2,
            color={"lateral": "C0", "axial": "C2", "torsional": "C3"}[branch.type],
            label=f"{branch.type} {branch.whirl or ''}".strip(),
        )
    top = max((np.nanmax(b.frequency_hz) for b in diagram.branches), default=1.0) * 1.1
    for order in diagram.orders:
        ax.plot(rpm, order * rpm / 60, color="0.4", lw=0.8, ls=":")
        ax.annotate(f"{order:g}×", (rpm[-1], min(order * rpm[-1] / 60, top)), fontsize=8)
    for c in diagram.crossings:
        ax.plot(c["rpm"], c["frequency_hz"], "o", color="C1", ms=5)
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles, strict=True))
    ax.legend(unique.values(), unique.keys(), fontsize=8, loc="upper left")
    ax.set_ylim(0, top)
    ax.set_xlabel("rotary speed, rpm")
    ax.set_ylabel("frequency, Hz")
    ax.set_title(f"Campbell diagram — {diagram.case_name}")
    ax.grid(True, alpha=0.3)
    return save_figure(fig, path)


def plot_response(result, path=None):
    """Bode-type plot: amplitude against rotary speed at each probe, one panel per type."""
    kinds = [
        ("lateral_m", "lateral orbit, m"),
        ("axial_m", "axial, m"),
        ("torsional_rad", "twist, rad"),
    ]
    present = [
        (k, label) for k, label in kinds if any(np.any(getattr(p, k) > 0) for p in result.probes)
    ] or kinds[:1]
    fig, axes = _figure(len(present), 5.0 * len(present), 4.5)
    for ax, (key, label) in zip(axes, present, strict=False):
        for probe in result.probes:
            values = getattr(probe, key)
            if np.any(values > 0):
                ax.semilogy(
                    result.rpm, np.where(values > 0, values, np.nan), label=f"{probe.depth_m:.0f} m"
                )
        ax.set_xlabel("rotary speed, rpm")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"Forced response — {result.case_name}")
    return save_figure(fig, path)


def plot_simulation(result, path=None):
    """Time series at each probe: lateral acceleration (g) and rotary speed (rpm)."""
    fig, axes = _figure(2, 11, 4.5)
    for probe in result.probes:
        axes[0].plot(result.t, probe.lateral_g, lw=0.8, label=f"{probe.depth_m:.0f} m")
        axes[1].plot(result.t, probe.rpm, lw=0.8, label=f"{probe.depth_m:.0f} m")
    for ax in axes:
        ax.axvline(result.summary_start_s, color="0.6", ls=":", lw=1)
        ax.set_xlabel("time, s")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("lateral acceleration, g")
    axes[1].set_ylabel("rotary speed, rpm")
    fig.suptitle(f"{result.case_name} — {result.method}, Δt = {result.dt_s:.3g} s")
    return save_figure(fig, path)
