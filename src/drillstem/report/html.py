"""The case report: one self-contained HTML file (plotly.js and the figures inlined, a static PNG
of each figure for printing), and its PDF through headless Chromium."""

from __future__ import annotations

import base64
import datetime as dt
import importlib.util
import json
import shutil
import subprocess
import tempfile
from pathlib import Path

from .._atomic import write_atomically, write_text_atomically
from ..case.loader import load_case
from .analyses import attempt, grid
from .sections import (
    campbell_section,
    critical_speeds_section,
    modes_section,
    statics_section,
    summary_section,
    survey_section,
)
from .sections_drilling import hydraulics_section, simulation_section, window_section
from .units import units as unit_system

TEMPLATES = Path(__file__).parent / "templates"
REPORT_CAMPBELL_RPM = (0.0, 300.0, 20.0)  # coarser than the CLI's default: a report runs all
CHROMIUM_NAMES = ("chromium", "chromium-browser", "google-chrome")


def plotly_js() -> str:
    """The plotly.js bundle shipped with the plotly package (inlined: no network needed)."""
    spec = importlib.util.find_spec("plotly")
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError("the report needs the plotly package (pip install plotly)")
    bundle = Path(spec.submodule_search_locations[0]) / "package_data" / "plotly.min.js"
    return bundle.read_text(encoding="utf-8")


def _static_image(result, folder: Path, name: str) -> str | None:
    """The result's matplotlib figure as a base64 PNG (the static fallback), or None."""
    path = folder / f"{name}.png"
    try:
        result.plot(path)
    except (ValueError, KeyError, RuntimeError):
        return None
    return base64.b64encode(path.read_bytes()).decode("ascii")


def report_sections(case, system: str = "field", campbell_rpm=None, images: bool = True):
    """Every section of the report of ``case`` in order, and all the warnings (section, line)."""
    u = unit_system(system)
    rpm = campbell_rpm if campbell_rpm is not None else grid(*REPORT_CAMPBELL_RPM)
    outcomes = {
        "statics": attempt("statics", case),
        "modes": attempt("modal", case),
        "campbell": attempt("campbell", case, {"rpm": [float(r) for r in rpm]}),
        "critical-speeds": attempt("critical-speeds", case),
        "hydraulics": attempt("hydraulics", case),
    }
    if case.window is not None:
        outcomes["window"] = attempt("window", case)
    if case.simulation is not None:
        outcomes["simulation"] = attempt("simulate", case)
    sections = [summary_section(case, u), survey_section(case, u)]
    sections += [
        statics_section(outcomes["statics"], case, u),
        modes_section(outcomes["modes"], case, u),
        campbell_section(outcomes["campbell"], case, u),
        critical_speeds_section(outcomes["critical-speeds"], case, u),
        hydraulics_section(outcomes["hydraulics"], case, u),
    ]
    if "window" in outcomes:
        sections.append(window_section(outcomes["window"], case, u))
    if "simulation" in outcomes:
        sections.append(simulation_section(outcomes["simulation"], case, u))
    sections = [s for s in sections if s is not None]
    if images:
        with tempfile.TemporaryDirectory() as folder:
            by_id = {s["id"]: s for s in sections}
            for key, outcome in outcomes.items():
                if outcome.ok and key in by_id:
                    by_id[key]["image"] = _static_image(outcome.result, Path(folder), key)
    titles = {s["id"]: s["title"] for s in sections}
    where: dict[str, list[str]] = {}  # one line per warning, with every section that gave it
    for key, outcome in outcomes.items():
        for line in outcome.warnings:
            where.setdefault(line, []).append(titles.get(key, key))
    return sections, [(", ".join(names), line) for line, names in where.items()]


def render_report(case_file: str | Path, system: str = "field", campbell_rpm=None) -> str:
    """The HTML text of the report of the case file ``case_file``."""
    import jinja2

    source = Path(case_file)
    case = load_case(source)
    sections, warnings = report_sections(case, system, campbell_rpm)
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES),
        autoescape=jinja2.select_autoescape(["html", "j2"]),
    )
    from .. import __version__

    return env.get_template("report.html.j2").render(
        case=case,
        sections=sections,
        warnings=warnings,
        units=unit_system(system),
        case_text=source.read_text(encoding="utf-8"),
        case_file=source.name,
        version=__version__,
        created=dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        plotly_js=plotly_js(),
        figures_json=json.dumps(
            {s["id"]: s["figure"] for s in sections if s["figure"]}, allow_nan=False
        ).replace("</", "<\\/"),
    )


def write_report(
    case_file: str | Path,
    out: str | Path,
    pdf: str | Path | None = None,
    system: str = "field",
    campbell_rpm=None,
) -> Path:
    """Write the HTML report of ``case_file`` to ``out`` (and its PDF to ``pdf``) atomically."""
    html = render_report(case_file, system, campbell_rpm)
    target = write_text_atomically(out, html)
    if pdf is not None:
        write_pdf(target, pdf)
    return target


def find_chromium() -> str:
    for name in CHROMIUM_NAMES:
        found = shutil.which(name)
        if found:
            return found
    raise RuntimeError(
        "--pdf: no Chromium found (install Debian's chromium: apt-get install chromium)"
    )


def write_pdf(html_file: str | Path, pdf: str | Path, timeout: float = 120.0) -> Path:
    """Print ``html_file`` to ``pdf`` with headless Chromium (print media: static figures)."""
    browser = find_chromium()
    source = Path(html_file).resolve()

    def printer(path: Path) -> None:
        with tempfile.TemporaryDirectory() as profile:
            command = [
                browser,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--no-pdf-header-footer",
                f"--user-data-dir={profile}",
                f"--print-to-pdf={path}",
                source.as_uri(),
            ]
            done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
            if done.returncode != 0 or path.stat().st_size == 0:
                raise RuntimeError(f"--pdf: Chromium failed ({done.stderr.strip()[-300:]})")

    return write_atomically(pdf, printer)
