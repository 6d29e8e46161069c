"""Pressure profiles inside and outside the string against depth, and the ECD."""

from __future__ import annotations

import numpy as np

from .._plotting import new_figure, save_figure
from ..case.output_units import active_units


def plot_pressures(result, path=None):
    """Pressures (gauge) and the ECD against depth, in the active output units."""
    from matplotlib.ticker import MaxNLocator

    u = active_units()
    depth = np.linspace(0.0, result.depth_m, 400)
    shown = u.to(depth, "length")
    fig, (ax, ax2) = new_figure(2, 10, 6.5, sharey=True, width_ratios=[2, 1])
    ax.plot(u.to(result.inside_pressure(depth), "pressure"), shown, label="inside the string P_i")
    ax.plot(u.to(result.outside_pressure(depth), "pressure"), shown, label="annulus P_o")
    hydrostatic = result.density * 9.80665 * depth
    ax.plot(u.to(hydrostatic, "pressure"), shown, ":", color="0.5", label="hydrostatic")
    ax.set_xlabel(u.axis("pressure (gauge)", "pressure"))
    ax.set_ylabel(u.axis("depth", "length"))
    ax.invert_yaxis()
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    ecd = u.to(np.asarray(result.ecd(depth[1:]), dtype=float), "density")
    ax2.plot(ecd, shown[1:], color="C3", label="ECD")
    ax2.axvline(u.to(result.density, "density"), color="0.5", ls=":", label="mud density")
    ax2.xaxis.set_major_locator(MaxNLocator(4))  # few ticks: the numbers stay readable
    ax2.ticklabel_format(axis="x", useOffset=False, style="plain")
    ax2.set_xlabel(u.axis("ECD", "density"))
    ax2.legend(fontsize=8)
    ax2.grid(True, alpha=0.3)
    fig.suptitle(
        f"{result.case_name}\n{u.format(result.flow_rate, 'flow_rate', 0)}, "
        f"pump {u.format(result.pump_pressure_pa, 'pressure', 0 if u.is_field else 1)}",
        fontsize=10,
    )
    fig.tight_layout()
    return save_figure(fig, path)
