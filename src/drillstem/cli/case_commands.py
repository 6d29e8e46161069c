"""``drillstem case …``: case files from other sheets (``case from-tally``)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from .main import _run, app, out
from .units_option import with_units

case_app = typer.Typer(help="Build case files.", no_args_is_help=True)
app.add_typer(case_app, name="case")


def case_yaml(case: dict, source: Path) -> str:
    """The case as YAML text with a header naming its tally."""
    import io

    from ruamel.yaml import YAML

    yaml = YAML()
    yaml.default_flow_style = None
    yaml.width = 4096  # one component per line
    buffer = io.StringIO()
    yaml.dump(case, buffer)
    head = (
        f"# built by `drillstem case from-tally {source.name}`: the string top to bit, numbers in\n"
        "# the tally's units; add fluid, operation and the rest (docs/casefile.md)\n"
    )
    return head + buffer.getvalue()


@case_app.command("from-tally")
@with_units
def from_tally(
    tally: Annotated[Path, typer.Argument(help="BHA tally, CSV or .xlsx, with a units row.")],
    output: Annotated[Path, typer.Option("-o", "--output", help="Case file to write (.yaml).")],
    name: Annotated[str | None, typer.Option(help="Case name (default: the tally's).")] = None,
) -> None:
    """Build a case's string from a BHA tally: description, OD, ID, length, weight per foot."""
    from .._atomic import write_text_atomically
    from ..case.loader import load_case
    from ..case.tally import tally_to_case
    from ..report.tables import string_table

    case = _run(lambda: tally_to_case(tally, name=name))
    text = case_yaml(case, tally)
    write_text_atomically(output, text)
    checked = _run(lambda: load_case(output))
    out.print(string_table(checked))
    out.print(f"case written to {output}")
