"""The ``--units si|field`` option shared by every command, and markup-free messages."""

from __future__ import annotations

import functools
import inspect
from typing import Annotated

import typer

from ..case.errors import shown
from ..case.output_units import (
    ENVIRONMENT_VARIABLE,
    SYSTEMS,
    active_units,
    output_units,
    use_units,
)
from .common import fail, output_failures

UNITS_HELP = (
    "Units of tables, CSV, JSON and figures: si (m, N, Pa …) or field (ft, in, klbf, ft·lbf, "
    f"psi, ppg, gpm, ft/h). Default: ${ENVIRONMENT_VARIABLE}, else si. Bare numbers in "
    "ranges are read in these units."
)
UnitsOpt = Annotated[
    str | None,
    typer.Option("--units", envvar=ENVIRONMENT_VARIABLE, help=UNITS_HELP, show_envvar=False),
]


def with_units(command):
    """Give a typer command the ``--units`` option; its body runs with those units active
    (``active_units()`` in tables, JSON, CSV and figures), and an output that cannot be
    written ends in one message and exit 2 (:func:`.common.output_failures`)."""
    signature = inspect.signature(command, eval_str=True)
    parameter = inspect.Parameter(
        "units", inspect.Parameter.KEYWORD_ONLY, default=None, annotation=UnitsOpt
    )
    parameters = list(signature.parameters.values())

    @functools.wraps(command)
    def wrapper(*args, units: str | None = None, **kwargs):
        try:
            system = output_units(units)
        except ValueError:
            fail(f"--units: {shown(units)} — expected one of {', '.join(SYSTEMS)}")
        with use_units(system), output_failures():
            return command(*args, **kwargs)

    wrapper.__signature__ = signature.replace(parameters=[*parameters, parameter])
    wrapper.__annotations__ = {
        p.name: p.annotation for p in wrapper.__signature__.parameters.values()
    }
    return wrapper


def vary_in_si(spec: str) -> str:
    """``FIELD=START:STOP:STEP [UNIT]``: a range with a unit, or a bare one under
    ``--units field`` for a field whose quantity is known, becomes SI values ``FIELD=a,b,c``."""
    from ..case.output_units import field_name, split_unit

    if "=" not in spec:
        return spec  # the study reports it
    name, values = spec.split("=", 1)
    numbers, unit = split_unit(values)
    quantity = field_name(name.strip())[1]
    if quantity is None or ":" not in numbers or (not unit and not active_units().is_field):
        return spec
    grid = active_units().parse(values, quantity, f"--vary {name.strip()}")
    return f"{name}=" + ",".join(repr(float(v)) for v in grid)


def series_in_units(frame):
    """The time series with per-probe columns (``lateral_m_1500m``) in the active units."""
    import re

    units = active_units()
    if not units.is_field:
        return frame
    renamed = {}
    for column in frame.columns:
        match = re.fullmatch(r"(.*?)(_m)?_(-?[0-9.e+]+)m", column)
        if match is None:
            continue
        stem, metres, depth = match.groups()
        tag = f"{units.to(float(depth), 'length'):.1f}ft"
        if metres:
            frame[column] = units.to(frame[column].to_numpy(float), "diameter", display=False)
            stem += "_in"
        renamed[column] = f"{stem}_{tag}"
    return frame.rename(columns=renamed)
