"""Public entry points of the report package: the checked case and the HTML report."""

from __future__ import annotations

from pathlib import Path

from ..case.loader import load_case
from ..case.model import Case


def check(case: Case | dict | str | Path) -> dict:
    """The validated case's string (``drillstem check --json``): components with their
    lengths (m) and weights (N), total length (m), the BHA's top and length (m), the
    stabilizers' depths (m) and each file the case names (``files``: field, value, resolved
    path, whether it exists). ``CaseError`` lists every problem of a case that is not valid.

    Examples:
        The BHA's length is the total length less the depth of its top:

        >>> from drillstem import check
        >>> from drillstem.examples import example_path
        >>> summary = check(example_path("C3"))
        >>> summary["bha_length_m"] == summary["total_length_m"] - summary["bha_top_depth_m"]
        True
        >>> summary["valid"]
        True
    """
    from ..case.file_reference import report as file_report
    from .tables import check_summary

    loaded = load_case(case)
    return {**check_summary(loaded), "files": file_report(loaded)}


def write_report(
    case_file: str | Path,
    output: str | Path,
    *,
    pdf: str | Path | None = None,
    units: str = "field",
    campbell_rpm=None,
    depths=None,
    include_pipe_modes: bool = False,
) -> Path:
    """Write the self-contained HTML report of the case file ``case_file`` to ``output`` (and
    its PDF to ``pdf``: needs chromium) as ``drillstem report``: every analysis, warnings
    first, the case file in an appendix; ``units`` of the report ``field`` or ``si``;
    ``campbell_rpm`` (rev/min) and ``depths`` (m) the grids of the Campbell diagram and the
    critical-speed sweep. A path, not a mapping: the report quotes the file as written.
    Returns the path written.

    Examples:
        The report of the parametric case, in SI:

        >>> import tempfile
        >>> from pathlib import Path
        >>> from drillstem import write_report
        >>> from drillstem.examples import example_path
        >>> with tempfile.TemporaryDirectory() as folder:
        ...     written = write_report(example_path("C3"), Path(folder) / "c3.html", units="si")
        ...     written.name, written.read_text(encoding="utf-8").startswith("<!DOCTYPE html>")
        ('c3.html', True)
    """
    from .html import write_report as write

    if units not in ("field", "si"):
        raise ValueError(f"units: {units!r} — expected field or si")
    load_case(case_file)  # a case that does not load: the loader's CaseError
    return write(case_file, output, pdf, units, campbell_rpm, depths, include_pipe_modes)
