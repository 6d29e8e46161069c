"""The ``drillstem`` command line (typer + rich)."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.console import Console
from rich.text import Text

from ..case.errors import CaseError, cut_long_values, plain_message, shown
from ..case.output_units import active_units
from .failures import STDOUT
from .units_option import with_units

if TYPE_CHECKING:
    import numpy as np

# numpy, pydantic, pint, scipy and the rest are imported inside the commands that use them,
# so that ``drillstem --help`` costs little more than Python, typer and rich

app = typer.Typer(
    help="Drill-string vibration analysis: statics, modes, critical speeds.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

out = Console(file=STDOUT, width=None if sys.stdout.isatty() else 160)
err = Console(stderr=True, width=None if sys.stderr.isatty() else 160)

CaseArg = Annotated[Path, typer.Argument(help="Case file (YAML, TOML or JSON).")]
JsonOpt = Annotated[bool, typer.Option("--json", help="Print one JSON object on stdout.")]
PlotOpt = Annotated[Path | None, typer.Option("--plot", help="Write a figure to this file.")]


def _message(label: str, style: str, message: str):
    from rich.text import Text

    return Text.assemble((label, style), " ", message)  # no markup: "[mass]" stays


def fail(message: str, code: int = 2) -> None:
    text = cut_long_values(plain_message(message))
    err.print(_message("error:", "red", text), highlight=False)
    raise typer.Exit(code)


def warn(lines: list[str]) -> None:
    for line in lines:
        err.print(_message("warning:", "yellow", cut_long_values(line)), highlight=False)


def _check_rpm(rpm: float | None) -> None:
    """``--rpm``: finite, from 0 to the case files' bound (NaN fails the comparison)."""
    from ..case.model import MAX_RPM

    if rpm is not None and not 0 <= rpm <= MAX_RPM:
        fail(f"--rpm: {rpm} — expected a rotary speed from 0 to {MAX_RPM:g} rpm")


def _check_outputs(*outputs: tuple[str, Path | None, tuple[str, ...]]) -> None:
    """Refuse unusable output paths (``(option, path, suffixes)``) before any computation."""
    from .outputs import output_problem

    for option, path, suffixes in outputs:
        if path is not None:
            problem = output_problem(path, option, suffixes)
            if problem is not None:
                fail(problem)


def _plot_out(plot: Path | None) -> tuple[str, Path | None, tuple[str, ...]]:
    from .outputs import PLOT_SUFFIXES

    return ("--plot", plot, PLOT_SUFFIXES)


def _csv_out(csv: Path | None) -> tuple[str, Path | None, tuple[str, ...]]:
    from .outputs import CSV_SUFFIXES

    return ("--csv", csv, CSV_SUFFIXES)


#: points in a START:STOP:STEP range
MAX_POINTS = 100_000


def parse_range(text: str, name: str, quantity: str = "rotary_speed") -> np.ndarray:
    """``START:STOP:STEP [UNIT]`` (stop included) → SI array; a single value → one value.
    A bare range is in the active units (``--units``); at most 100 000 points."""
    numbers = text.split()[0] if text.split() else text
    parts = numbers.split(":")
    if len(parts) == 3:
        try:
            start, stop, step = (float(p) for p in parts)
        except ValueError:
            start = stop = step = None
        if step is not None and step > 0 and (stop - start) / step > MAX_POINTS:
            fail(f"{name}: {shown(text)} — more than {MAX_POINTS} points; give a larger STEP")
    try:
        return active_units().parse(text, quantity, name)
    except ValueError as exc:
        fail(str(exc))


def _load(path: Path):
    from ..case.loader import load_case

    try:
        return load_case(path)
    except CaseError as exc:
        lines = "\n  ".join(exc.messages)
        fail(f"{path}:\n  {lines}")


def _run(action, option: str | None = None):
    """Run ``action`` with one BLAS thread (small dense solves: threads only contend, and the
    last bits would depend on them) and turn input errors into a message and exit code 2;
    with ``option`` (the value of one option is at fault) the message starts with its name."""
    from .._blas import single_threaded_blas

    try:
        with single_threaded_blas():
            return action()
    except CaseError as exc:
        message = "; ".join(exc.messages)
    except KeyError as exc:  # str() of a KeyError quotes its message
        message = str(exc.args[0]) if exc.args else "missing key"
    except ValueError as exc:
        message = str(exc)
    if option is not None and not message.startswith(option):
        message = f"{option}: {message}"
    fail(message)


def _emit_json(obj) -> None:
    """The result on stdout, converted to the active units (keys renamed to their unit)."""
    record = active_units().convert_record(obj)
    try:
        text = json.dumps(record, allow_nan=False)
    except ValueError:  # a result should never hold one: refuse to print it rather than lie
        fail(f"the result holds a value that is not finite at {_non_finite(record)}; not printed",
             code=1)  # fmt: skip
    STDOUT.write(text + "\n")


def _non_finite(value, path: str = "") -> str:
    """The key path of the first NaN or infinity in a JSON-like tree."""
    import math

    if isinstance(value, float) and not math.isfinite(value):
        return path or "the top"
    items = value.items() if isinstance(value, dict) else enumerate(value) if isinstance(
        value, list | tuple) else ()  # fmt: skip
    for key, item in items:
        found = _non_finite(item, f"{path}.{key}" if isinstance(key, str) else f"{path}[{key}]")
        if found:
            return found.lstrip(".")
    return ""


def _write_csv(path: Path, frame) -> None:
    from .._atomic import write_atomically

    frame = active_units().convert_frame(frame)
    write_atomically(path, lambda p: frame.to_csv(p, index=False))


def _deliver(result, notes, plot, json_out: bool, payload=None, draw=None) -> bool:
    """Warnings to stderr, the figure to ``plot`` (``draw(path)`` or the result's ``plot``), the
    JSON to stdout (``payload`` or the result's ``to_dict()``); True when the JSON was printed
    (the caller prints no table)."""
    warn(notes)
    if plot is not None:
        _run(lambda: (draw or result.plot)(plot))
    if json_out:
        _emit_json(result.to_dict() if payload is None else payload)
        return True
    return False


@app.command()
@with_units
def check(case_file: CaseArg, json_out: JsonOpt = False) -> None:
    """Validate a case and print its string: components, weights, BHA, stabilizers."""
    from ..case.file_reference import report as file_report
    from ..report.tables import check_summary, stabilizer_table, string_table

    case = _load(case_file)
    files = file_report(case)
    if json_out:
        _emit_json({**check_summary(case), "files": files})
        return
    units = active_units()
    out.print(string_table(case))
    bha = case.total_length - case.bha_top_depth
    out.print(
        f"BHA length: {units.format(bha, 'length', 2)} "
        f"(top of BHA at {units.format(case.bha_top_depth, 'length', 2)})"
    )
    if case.stabilizers:
        out.print(stabilizer_table(case))
    for row in files:  # where each file the case names is read from (relative to the case)
        found = "" if row["exists"] else " (missing: no such regular file)"
        line = Text(f"{row['field']}: {row['value']} → {row['path']}{found}")
        line.stylize("yellow" if found else "")
        out.print(line)
    out.print(Text(f"{case_file}: valid", style="green"))


@app.command("statics")
@with_units
def statics_command(case_file: CaseArg, json_out: JsonOpt = False, plot: PlotOpt = None) -> None:
    """Static state: effective axial force, neutral point, hook load, buckling."""
    from ..analysis.statics import statics
    from ..report.analyses import analysis_json
    from ..report.tables import statics_table

    _check_outputs(_plot_out(plot))
    case = _load(case_file)
    result = _run(lambda: statics(case))
    if not _deliver(result, result.warnings, plot, json_out, analysis_json("statics", result)):
        out.print(statics_table(result))


@app.command("modal")
@with_units
def modal_command(
    case_file: CaseArg,
    json_out: JsonOpt = False,
    theory: Annotated[str | None, typer.Option(help="euler-bernoulli or timoshenko.")] = None,
    rpm: Annotated[
        float | None, typer.Option(help="Rotary speed, rpm (default: the case's).")
    ] = None,
    all_lateral: Annotated[
        bool, typer.Option("--all-lateral", help="Add the full string's lateral modes.")
    ] = False,
    plot: PlotOpt = None,
) -> None:
    """Modes: axial, torsional (full string) and lateral (BHA sub-model) with critical speeds."""
    from ..analysis.modal import modal
    from ..report.tables import modes_table, statics_table

    if theory is not None and theory not in ("euler-bernoulli", "timoshenko"):
        fail(f"--theory: {shown(theory)} — expected euler-bernoulli or timoshenko")
    _check_outputs(_plot_out(plot))
    _check_rpm(rpm)
    case = _load(case_file)
    result = _run(lambda: modal(case, rpm=rpm, all_lateral=all_lateral, theory=theory))
    from ..analysis.plots import plot_mode_shapes

    draw = lambda path: plot_mode_shapes(result, path, case=case)  # noqa: E731
    if _deliver(result, result.warnings, plot, json_out, draw=draw):
        return
    out.print(statics_table(result.statics))
    out.print(modes_table(result))
    if plot is not None:
        out.print(f"mode shapes written to {plot}")


@app.command("campbell")
@with_units
def campbell_command(
    case_file: CaseArg,
    rpm: Annotated[str, typer.Option(help="Rotary speeds START:STOP:STEP, rpm.")] = "0:300:10",
    json_out: JsonOpt = False,
    plot: PlotOpt = None,
) -> None:
    """Campbell diagram over a rotary-speed range, with order lines and crossings."""
    from ..analysis.campbell import campbell
    from ..report.tables import crossings_table

    _check_outputs(_plot_out(plot))
    speeds = parse_range(rpm, "--rpm")
    case = _load(case_file)
    diagram = _run(lambda: campbell(case, speeds))
    from ..analysis.campbell_plots import plot_campbell

    draw = lambda path: plot_campbell(diagram, path, case=case)  # noqa: E731
    if _deliver(diagram, diagram.warnings, plot, json_out, draw=draw):
        return
    out.print(crossings_table(diagram))
    if plot is not None:
        out.print(f"Campbell diagram written to {plot}")


@app.command("hydraulics")
@with_units
def hydraulics_command(case_file: CaseArg, json_out: JsonOpt = False, plot: PlotOpt = None) -> None:
    """Hydraulics: losses per section, bit, pump pressure, ECD; pressures against depth."""
    from ..hydraulics.profile import hydraulics
    from ..report.tables import hydraulics_tables

    _check_outputs(_plot_out(plot))
    case = _load(case_file)
    result = _run(lambda: hydraulics(case))
    if _deliver(result, result.warnings, plot, json_out):
        return
    for table in hydraulics_tables(result):
        out.print(table)
    if plot is not None:
        out.print(f"pressure profiles written to {plot}")


@app.command("critical-speeds")
@with_units
def critical_speeds_command(
    case_file: CaseArg,
    depths: Annotated[
        str | None,
        typer.Option(help="Bit depths START:STOP:STEP [UNIT], e.g. '5000:9000:100 ft'."),
    ] = None,
    workers: Annotated[int | None, typer.Option(help="Run on a local Dask cluster.")] = None,
    scheduler: Annotated[str | None, typer.Option(help="Address of a Dask scheduler.")] = None,
    connect_timeout: Annotated[
        float, typer.Option(help="Seconds to wait for the --scheduler (or a local cluster).")
    ] = 10.0,
    csv: Annotated[
        Path | None, typer.Option("--csv", help="Write the table to a CSV file.")
    ] = None,
    include_pipe_modes: Annotated[
        bool,
        typer.Option(
            "--include-pipe-modes",
            help="Count the drill pipe's lateral modes (in the trough, pipe spans) as unsafe too.",
        ),
    ] = False,
    serial_fallback: Annotated[
        bool,
        typer.Option(
            "--serial-fallback/--no-serial-fallback",
            help="With --workers or --scheduler: run serially where one point's time says a "
            "cluster cannot win (default), or always on the cluster.",
        ),
    ] = True,
    json_out: JsonOpt = False,
    plot: PlotOpt = None,
) -> None:
    """Critical speeds against bit depth, and where the applied rpm is unsafe."""
    from rich.progress import Progress

    from ..report.tables import critical_speeds_table
    from ..study.sweep import critical_speeds

    if workers is not None and scheduler is not None:
        fail("--workers and --scheduler: give one of them")
    if workers is not None and workers < 1:
        fail(f"--workers: {workers} — expected at least 1")
    _check_outputs(_csv_out(csv), _plot_out(plot))
    grid = parse_range(depths, "--depths", "length") if depths is not None else None
    case = _load(case_file)
    with Progress(console=err, transient=True, disable=not sys.stderr.isatty()) as bar:
        task = bar.add_task("critical speeds", total=1.0)
        table = _run(
            lambda: critical_speeds(
                case,
                depths=grid,
                workers=workers,
                scheduler=scheduler,
                progress=lambda f: bar.update(task, completed=f),
                connect_timeout=connect_timeout,
                include_pipe_modes=include_pipe_modes,
                serial_fallback=serial_fallback,
            )
        )
    for note in table.notes:  # serial or on the cluster, and why
        err.print(_message("note:", "cyan", note), highlight=False)
    warn(table.warnings)
    failed = [r for r in table.rows if r["error"]]
    units = active_units()
    warn([f"{units.format(r['depth_m'], 'length', 0)}: {r['error']}" for r in failed])
    if csv is not None:
        _write_csv(csv, table.to_frame())
    if plot is not None:
        table.plot(plot)
    if json_out:
        _emit_json(table.to_dict())
        if table.interrupted:
            raise typer.Exit(130)
        return
    out.print(critical_speeds_table(table))
    for kind, where in table.unsafe_depths().items():
        shown = ", ".join(f"{units.to(d, 'length'):.0f}" for d in where) or "none"
        out.print(
            f"unsafe depths, {units.label('length')} ({kind}, ±{100 * table.margin:.0f} %): {shown}"
        )
    for target, label in ((csv, "table"), (plot, "plot")):
        if target is not None:
            out.print(f"{label} written to {target}")
    if table.interrupted:
        raise typer.Exit(130)  # the shell's code for Ctrl-C, after the rows done are written


@app.command()
@with_units
def verify() -> None:
    """Run the verification suite: FE against exact solutions; exit 1 if any is off."""
    from ..report.tables import verification_table
    from ..study.verification import run_verification

    rows = run_verification()
    out.print(verification_table(rows))
    bad = [r for r in rows if not r.ok]
    if bad:
        err.print(f"[red]{len(bad)} of {len(rows)} checks outside their tolerance[/]")
        raise typer.Exit(1)
    out.print(f"[green]all {len(rows)} checks within their tolerances[/]")


def main() -> None:  # pragma: no cover - entry point
    app()


from . import assess_commands as _assess_commands  # noqa: E402,F401  (registers assess)
from . import case_commands as _case_commands  # noqa: E402,F401  (registers case from-tally)
from . import dynamics_commands as _dynamics_commands  # noqa: E402,F401  (response, simulate)
from . import example_commands as _example_commands  # noqa: E402,F401  (examples list, copy)
from . import field_commands as _field_commands  # noqa: E402,F401  (registers field, window)
from . import serve_report  # noqa: E402,F401  (registers report and serve on the app)
from . import study_commands as _study_commands  # noqa: E402,F401  (registers study)
from . import well_commands as _well_commands  # noqa: E402,F401  (registers survey, torque-drag)
