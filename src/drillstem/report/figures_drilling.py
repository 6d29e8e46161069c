"""Interactive figures of the drilling side: pressures, the operating window, the time run."""

from __future__ import annotations

import numpy as np

from .figures import MAX_POINTS, _floats, _layout
from .units import SI, Units


def hydraulics_figure(result, u: Units = SI) -> dict:
    """Pressure inside the string and in the annulus against depth."""
    depth = np.linspace(0.0, result.depth_m, 200)
    p = u.pressure[0]
    d = u.length[0]
    data = [
        {
            "type": "scatter",
            "mode": "lines",
            "name": name,
            "x": _floats(values / p),
            "y": _floats(depth / d),
        }
        for name, values in (
            ("inside the string", result.inside_pressure(depth)),
            ("annulus", result.outside_pressure(depth)),
        )
    ]
    layout = _layout(
        f"{result.case_name}: pressures (pump {u.show('pressure', result.pump_pressure_pa, 0)})",
        f"pressure, {u.label('pressure')} (gauge)",
        f"depth, {u.label('length')}",
        depth_axis=True,
    )
    return {"data": data, "layout": layout}


def window_figure(result) -> dict:
    """Predicted ROP over WOB × RPM, the unsafe cells hatched out (shown blank)."""
    rop = np.where(result.unsafe, np.nan, result.rop_m_s * 3600.0)
    data = [
        {
            "type": "heatmap",
            "x": _floats(result.rpm),
            "y": _floats(result.wob_n / 1e3),
            "z": [_floats(row) for row in np.atleast_2d(rop)],
            "colorbar": {"title": {"text": "ROP m/h"}},
            "name": "ROP (safe cells)",
        }
    ]
    if result.best:
        data.append(
            {
                "type": "scatter",
                "mode": "markers",
                "name": "best",
                "x": [result.best.get("rpm")],
                "y": [(result.best.get("wob_n") or 0) / 1e3],
                "marker": {
                    "color": "white",
                    "size": 12,
                    "symbol": "star",
                    "line": {"color": "black", "width": 1},
                },
            }
        )
    layout = _layout(
        f"{result.case_name}: operating window (blank: unsafe)", "rotary speed, rpm", "WOB, kN"
    )
    return {"data": data, "layout": layout}


def simulation_figure(result) -> dict:
    """Lateral acceleration and rotary speed against time at each probe (two panels)."""
    step = max(1, len(result.t) // MAX_POINTS)
    t = _floats(result.t[::step])
    data = []
    for probe in result.probes:
        tag = f"{probe.depth_m:.0f} m"
        data.append(
            {
                "type": "scatter",
                "mode": "lines",
                "name": f"lateral g, {tag}",
                "x": t,
                "y": _floats(probe.lateral_g[::step]),
            }
        )
        data.append(
            {
                "type": "scatter",
                "mode": "lines",
                "name": f"rpm, {tag}",
                "x": t,
                "y": _floats(probe.rpm[::step]),
                "xaxis": "x2",
                "yaxis": "y2",
            }
        )
    layout = _layout(f"{result.case_name}: time run ({result.method})", "", "")
    layout["xaxis"] = {"domain": [0, 0.46], "title": {"text": "time, s"}}
    layout["yaxis"] = {"title": {"text": "lateral acceleration, g"}}
    layout["xaxis2"] = {"domain": [0.54, 1], "title": {"text": "time, s"}, "anchor": "y2"}
    layout["yaxis2"] = {"title": {"text": "rotary speed, rpm"}, "anchor": "x2"}
    return {"data": data, "layout": layout}
