"""The ``examples`` commands: list the bundled example cases, copy one into a folder."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from .common import JsonOpt, app, emit_json, fail, out, run
from .units_option import with_units

examples_app = typer.Typer(help="The bundled example cases.", no_args_is_help=True)
app.add_typer(examples_app, name="examples")


@examples_app.command("list")
@with_units
def examples_list(json_out: JsonOpt = False) -> None:
    """List the bundled example cases."""
    from rich.table import Table

    from ..case.loader import load_case
    from ..examples import EXAMPLES, example_path

    rows = [
        {"name": name, "file": file, "case": load_case(example_path(name)).name}
        for name, file in EXAMPLES.items()
    ]
    if json_out:
        emit_json({"examples": rows})
        return
    table = Table(title="bundled examples")
    table.add_column("name")
    table.add_column("file")
    table.add_column("case")
    for row in rows:
        table.add_row(row["name"], row["file"], row["case"])
    out.print(table)


@examples_app.command("copy")
@with_units
def examples_copy(
    name: Annotated[str, typer.Argument(help="Example name, e.g. C2.")],
    folder: Annotated[Path, typer.Argument(help="Folder to copy it into.")],
) -> None:
    """Copy a bundled example case into a folder."""
    from ..examples import copy_example
    from .outputs import folder_problem

    problem = folder_problem(folder, "FOLDER")
    if problem is not None:
        fail(problem)
    target = run(lambda: copy_example(name, folder))
    out.print(f"copied {name} to {target}")
