"""The interactive figures share one style (``report.plotly_style``): no figure builder sets its
own colours or layout."""

from __future__ import annotations

import re
from pathlib import Path

import drillstem.report
from drillstem.report.figures import figure
from drillstem.report.plotly_style import CONFIG, layout

REPORT = Path(drillstem.report.__file__).parent
COLOUR = re.compile(r"#[0-9a-fA-F]{3}(?:[0-9a-fA-F]{3})?\b")


def test_no_colour_or_layout_outside_the_style_module():
    for path in sorted(REPORT.glob("*.py")):
        if path.name == "plotly_style.py":
            continue
        text = path.read_text(encoding="utf-8")
        assert not COLOUR.findall(text), f"{path.name}: a colour of its own"
        assert '"layout": {' not in text, f"{path.name}: a layout of its own"


def test_every_figure_has_the_shared_layout():
    from drillstem.analysis.api import campbell
    from drillstem.examples import example_path

    spec = figure("campbell", campbell(example_path("C3"), [0.0, 60.0]))
    shared = layout("", "", "")
    for key in ("margin", "legend", "height"):
        assert spec["layout"][key] == shared[key]


def test_the_report_draws_with_the_shared_options():
    template = (REPORT / "templates" / "report.html.j2").read_text(encoding="utf-8")
    assert "plotly_config" in template and CONFIG == {"responsive": True, "displaylogo": False}
