"""``drillstem study --simulate``: a time run at every grid point, serial or on Dask; the
table, CSV, JSON and the stick-slip / lateral-shock map (``study_command`` hands over here)."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer

SimulateOpt = Annotated[
    bool,
    typer.Option(
        "--simulate",
        help="A time run (the case's simulation section) at each point instead of modes; "
        "the bit's stick-slip, lateral shocks (and whirl) per point.",
    ),
]
OutOpt = Annotated[
    Path | None, typer.Option("--out", help="Write the table to a CSV file (as --csv).")
]
WorkersOpt = Annotated[
    int | None, typer.Option(help="--simulate: run on a local Dask cluster of N workers.")
]
SchedulerOpt = Annotated[str | None, typer.Option(help="--simulate: address of a Dask scheduler.")]
AllowLongOpt = Annotated[
    bool,
    typer.Option(
        "--allow-long",
        help="Run time runs above 1e7 steps or 4 GiB of series (refused by default, with the "
        "estimate).",
    ),
]
ConnectTimeoutOpt = Annotated[
    float, typer.Option(help="Seconds to wait for the --scheduler (or a local cluster).")
]

#: the columns of the printed table (those present; CSV and JSON have every column); a coupled
#: run's whole-string columns (severity_…, run_whirl_…) stand in for the bit probe's, since the
#: bit itself is centred
TABLE_COLUMNS = (
    "verdict_torsional_kind",
    "verdict_torsional_stall_fraction",
    "stick_slip",
    "stick_slip_class",
    "rpm_min",
    "rpm_max",
    "lateral_rms_g",
    "lateral_peak_g",
    "lateral_peak_class",
    "whirl_direction",
    "whirl_ratio",
    "verdict_lateral_kind",
    "bit_bounce_share",
    "error",
)
COUPLED_COLUMNS = {
    "lateral_rms_g": "severity_lateral_rms_g",
    "lateral_peak_g": "severity_lateral_peak_g",
    "lateral_peak_class": "severity_lateral_peak_class",
    "whirl_direction": "run_whirl_direction",
    "whirl_ratio": "run_whirl_ratio",
}


def table_columns(frame_columns) -> list[str]:
    """The printed table's columns present in a study's frame."""
    present = set(frame_columns)
    out = []
    for column in TABLE_COLUMNS:
        column = (
            COUPLED_COLUMNS.get(column, column)
            if COUPLED_COLUMNS.get(column) in present
            else column
        )
        if column in present:
            out.append(column)
    return out


def table_path(csv: Path | None, out_file: Path | None) -> tuple[str, Path] | None:
    """The option and path of the CSV table (``--csv`` or ``--out``, not both)."""
    from .common import fail

    if csv is not None and out_file is not None:
        fail("--csv and --out: give one of them (both write the table)")
    if out_file is not None:
        return "--out", out_file
    return None if csv is None else ("--csv", csv)


def refuse_mode_options(simulate: bool, rpm, all_lateral: bool, workers, scheduler) -> None:
    """Options of one kind of study given to the other: a clear error, exit 2."""
    from .common import fail

    if simulate and rpm is not None:
        fail("--rpm: not with --simulate (vary operation.rpm or set it in the case)")
    if simulate and all_lateral:
        fail("--all-lateral: not with --simulate (a time run has no mode list)")
    if not simulate and (workers is not None or scheduler is not None):
        option = "--workers" if workers is not None else "--scheduler"
        fail(f"{option}: only with --simulate (the study of modes runs serially)")


def simulation_study_command(
    case_file: Path,
    vary: list[str],
    table: tuple[str, Path] | None,
    json_out: bool,
    plot: Path | None,
    workers: int | None,
    scheduler: str | None,
    connect_timeout: float,
    allow_long: bool = False,
) -> None:
    """The body of ``drillstem study --simulate`` (options already parsed by typer)."""
    from rich.progress import Progress

    from ..case.output_units import active_units
    from ..study.vary_simulate import simulation_study
    from .common import (
        check_outputs,
        emit_json,
        err,
        fail,
        load,
        out,
        plot_out,
        run,
        warn,
        write_csv,
    )
    from .outputs import CSV_SUFFIXES
    from .units_option import vary_in_si

    if workers is not None and scheduler is not None:
        fail("--workers and --scheduler: give one of them")
    if workers is not None and workers < 1:
        fail(f"--workers: {workers} — expected at least 1")
    if plot is not None and len(vary) > 2:
        fail(f"--plot: the map takes one or two --vary fields, not {len(vary)}")
    check_outputs(*([(table[0], table[1], CSV_SUFFIXES)] if table else []), plot_out(plot))
    case = load(case_file)
    vary = [run(lambda s=spec: vary_in_si(s)) for spec in vary]
    with Progress(console=err, transient=True, disable=not sys.stderr.isatty()) as bar:
        task = bar.add_task("time runs", total=1.0)
        study = run(
            lambda: simulation_study(
                case,
                vary,
                workers=workers,
                scheduler=scheduler,
                progress=lambda f: bar.update(task, completed=f),
                connect_timeout=connect_timeout,
                allow_long=allow_long,
            )
        )
    warn(study.warnings)
    warn(
        [
            _point_error(r, study.fields)
            for r in study.rows
            if r["error"] not in (None, "interrupted")
        ]
    )
    frame = study.to_frame()
    if table is not None:
        write_csv(table[1], frame)
    if plot is not None:
        run(lambda: study.plot(plot))
    if json_out:
        emit_json(study.to_dict())
    else:
        shown = [*study.fields, *table_columns(frame.columns)]
        shown_frame = active_units().convert_frame(frame[shown])
        shown_frame["error"] = [_short(e) for e in shown_frame["error"]]  # in full above
        text = shown_frame.astype(object).where(shown_frame.notna(), "—").to_string(index=False)
        out.print(text, markup=False, highlight=False)
        for target, label in ((table and table[1], "table"), (plot, "map")):
            if target is not None:
                out.print(f"{label} written to {target}")
    if study.interrupted:
        raise typer.Exit(130)  # the shell's code for Ctrl-C, after the rows done are written


def _point_error(row: dict, fields: list[str]) -> str:
    values = ", ".join(f"{f}={row[f]:g}" for f in fields)
    return f"{values}: {row['error']}"


def _short(error, width: int = 40):
    if not isinstance(error, str) or len(error) <= width:
        return error
    return error[: width - 1] + "…"
