"""Pressure profiles inside and outside the string against depth."""

from __future__ import annotations

import numpy as np

from .._plotting import new_figure, save_figure


def plot_pressures(result, path=None):
    depth = np.linspace(0.0, result.depth_m, 400)
    fig, (ax, ax2) = new_figure(2, 9, 6, sharey=True)
    ax.plot(result.inside_pressure(depth) / 1e5, depth, label="inside the string P_i")
    ax.plot(result.outside_pressure(depth) / 1e5, depth, label="annulus P_o")
    ax.plot(result.density * 9.80665 * depth / 1e5, depth, ":", color="0.5", label="hydrostatic")
    ax.set_xlabel("pressure, bar (gauge)")
    ax.set_ylabel("depth, m")
    ax.invert_yaxis()
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    ax2.plot(result.ecd(depth[1:]), depth[1:], color="C3")
    ax2.set_xlabel("ECD, kg/m³")
    ax2.grid(True, alpha=0.3)
    fig.suptitle(
        f"{result.case_name}: {result.flow_rate * 1e3:.1f} L/s, "
        f"pump {result.pump_pressure_pa / 1e5:.1f} bar"
    )
    return save_figure(fig, path)
