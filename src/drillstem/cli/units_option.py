"""The ``--units si|field`` option shared by every command, and markup-free messages."""

from __future__ import annotations

import functools
import inspect
from typing import Annotated

import typer

from ..case.output_units import ENVIRONMENT_VARIABLE, SYSTEMS, output_units, use_units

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
    (``active_units()`` in tables, JSON, CSV and figures)."""
    signature = inspect.signature(command, eval_str=True)
    parameter = inspect.Parameter(
        "units", inspect.Parameter.KEYWORD_ONLY, default=None, annotation=UnitsOpt
    )
    parameters = list(signature.parameters.values())

    @functools.wraps(command)
    def wrapper(*args, units: str | None = None, **kwargs):
        from .main import fail

        try:
            system = output_units(units)
        except ValueError:
            fail(f"--units: {units!r} — expected one of {', '.join(SYSTEMS)}")
        with use_units(system):
            return command(*args, **kwargs)

    wrapper.__signature__ = signature.replace(parameters=[*parameters, parameter])
    wrapper.__annotations__ = {
        p.name: p.annotation for p in wrapper.__signature__.parameters.values()
    }
    return wrapper
