"""``drillstem study``: frequencies and critical speeds over a grid of case fields, or a time
run per point with ``--simulate``."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..case.output_units import active_units
from . import study_simulate as sim
from .common import (
    CaseArg,
    JsonOpt,
    PlotOpt,
    app,
    check_outputs,
    check_rpm,
    csv_out,
    emit_json,
    load,
    out,
    plot_out,
    run,
    warn,
    write_csv,
)
from .units_option import vary_in_si, with_units


@app.command("study")
@with_units
def study_command(
    case_file: CaseArg,
    vary: Annotated[
        list[str],
        typer.Option(
            help="FIELD=START:STOP:STEP [UNIT] (repeatable), e.g. 'operation.wob=10:40:10 klbf'."
        ),
    ],
    all_lateral: Annotated[
        bool, typer.Option("--all-lateral", help="Add the full string's lateral modes.")
    ] = False,
    rpm: Annotated[
        float | None, typer.Option(help="Rotary speed, rpm (default: the case's).")
    ] = None,
    csv: Annotated[Path | None, typer.Option("--csv", help="Write the tidy table to CSV.")] = None,
    json_out: JsonOpt = False,
    plot: PlotOpt = None,
    simulate: sim.SimulateOpt = False,
    out_file: sim.OutOpt = None,
    workers: sim.WorkersOpt = None,
    scheduler: sim.SchedulerOpt = None,
    connect_timeout: sim.ConnectTimeoutOpt = 10.0,
    allow_long: sim.AllowLongOpt = False,
) -> None:
    """Parameter study: frequencies and critical speeds over a grid of case fields, or with
    --simulate a time run per point (stick-slip / lateral-shock map)."""
    from ..study.vary import parameter_study as study

    sim.refuse_mode_options(simulate, rpm, all_lateral, workers, scheduler)
    table = sim.table_path(csv, out_file)
    if simulate:
        return sim.simulation_study_command(
            case_file, vary, table, json_out, plot, workers, scheduler, connect_timeout,
            allow_long,
        )  # fmt: skip
    csv = table and table[1]
    check_outputs(csv_out(csv), plot_out(plot))
    check_rpm(rpm)
    case = load(case_file)
    vary = [run(lambda s=spec: vary_in_si(s)) for spec in vary]
    result = run(lambda: study(case, vary, all_lateral=all_lateral, rpm=rpm))
    warn([f"{p['values']}: {p['error']}" for p in result.points if p["error"]])
    frame = result.to_frame()
    if csv is not None:
        write_csv(csv, frame)
    if plot is not None:
        result.plot(plot)
    if json_out:
        emit_json(result.to_dict())
        return
    first = frame[frame["mode"] == 1] if "mode" in frame else frame
    out.print(active_units().convert_frame(first).to_string(index=False), markup=False)
