"""``drillstem case …``: case files from other sheets (``case from-tally``)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from .common import app, out, run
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
    from ..case.errors import shown
    from ..case.loader import MAX_FILE_BYTES, load_case, parse_text
    from ..case.tally import MAX_NAME_CHARS, tally_to_case
    from ..report.tables import string_table
    from .common import check_outputs, fail

    check_outputs(("--output", output, (".yaml", ".yml")))
    if name is not None and not 0 < len(name.strip()) <= MAX_NAME_CHARS:
        fail(f"--name: {shown(name)} — expected a case name of 1 to {MAX_NAME_CHARS} characters")
    case = run(lambda: tally_to_case(tally, name=name))
    text = case_yaml(case, tally)
    size = len(text.encode("utf-8"))
    if size > MAX_FILE_BYTES:
        fail(
            f"{tally}: the case would be {size / 1024:.0f} KiB, over the {MAX_FILE_BYTES // 1024} "
            "KiB a case file may be; give repeated joints as one row with their total length"
        )
    # checked before it is written: a tally that makes no valid case leaves no file
    checked = run(lambda: load_case(parse_text(text, ".yaml", str(output))))
    write_text_atomically(output, text)
    out.print(string_table(checked))
    out.print(f"case written to {output}")
