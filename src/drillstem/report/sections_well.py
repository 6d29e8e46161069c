"""Report section of the well path: survey stations, torque and drag of each operation."""

from __future__ import annotations

import base64
import tempfile
from pathlib import Path

from ..case.errors import CaseError
from ..case.model import Case
from . import plotly_style as style
from .units import Units

_NAMES = {
    "trip_out": "pick-up (trip out)",
    "trip_in": "slack-off (trip in)",
    "rotating_off_bottom": "rotating off bottom",
    "drilling": "drilling",
}


def _png(result) -> str | None:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "figure.png"
        result.plot(path)
        return base64.b64encode(path.read_bytes()).decode("ascii")


def _figure(result, u: Units) -> dict:
    """Effective tension against MD, one trace per operation (plotly spec)."""
    traces = []
    for name, op in result.operations.items():
        if op.locked_up:
            continue
        traces.append(
            {
                "type": "scatter",
                "mode": "lines",
                "name": _NAMES[name],
                "x": [u.number("force", float(t)) for t in op.tension_n],
                "y": [u.number("length", float(m)) for m in op.md_m],
            }
        )
    spec = style.layout(
        "Torque and drag: effective tension along the string",
        f"effective tension ({u.label('force')})",
        f"MD ({u.label('length')})",
        depth_axis=True,
    )
    spec["legend"]["orientation"] = "h"
    return {"data": traces, "layout": spec}


def well_section(case: Case, u: Units) -> dict | None:
    """Survey and torque and drag; None for a case without a survey (a vertical well)."""
    from ..well.survey_io import trajectory
    from ..well.torque_drag import torque_drag
    from .sections import section, table

    title = "Survey and torque and drag"
    if case.wellbore.survey is None and case.wellbore.survey_file is None:
        return None
    try:
        path = trajectory(case)
        result = torque_drag(case)
    except CaseError as exc:
        return section("survey", title, reason="; ".join(exc.messages))
    stations = table(
        "survey stations (minimum curvature)",
        [
            f"MD {u.label('length')}",
            "inc °",
            "azi °",
            f"TVD {u.label('length')}",
            f"north {u.label('length')}",
            f"east {u.label('length')}",
            "DLS °/30 m",
        ],
        [
            [
                f"{u.number('length', r['md_m']):.1f}",
                f"{r['inclination_deg']:.2f}",
                f"{r['azimuth_deg']:.2f}",
                f"{u.number('length', r['tvd_m']):.1f}",
                f"{u.number('length', r['north_m']):.1f}",
                f"{u.number('length', r['east_m']):.1f}",
                f"{r['dls_deg_per_30m']:.2f}",
            ]
            for r in path.stations_table()
        ],
    )
    operations = table(
        f"torque and drag, bit at {u.show('length', result.bit_md_m, 1)} MD "
        f"({u.show('length', result.bit_tvd_m, 1)} TVD)",
        ["operation", "hook load", "surface torque (kN·m)", "max side force (N/m)"],
        [
            [
                _NAMES[name],
                "locked up" if op.locked_up else u.show("force", op.hook_load_n, 1),
                "—" if op.surface_torque_nm is None else f"{op.surface_torque_nm / 1e3:.2f}",
                "—" if op.locked_up else f"{float(op.side_force_n_per_m.max()):.0f}",
            ]
            for name, op in result.operations.items()
        ],
    )
    return section(
        "survey",
        title,
        tables=[stations, operations],
        figure=_figure(result, u),
        image=_png(result),
        notes=list(result.warnings),
    )
