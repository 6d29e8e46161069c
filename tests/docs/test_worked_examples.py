"""The worked examples of the documentation run.

A page marks a worked example by an HTML comment on the line before a fenced ``bash`` block::

    <!-- runs-as-test -->
    ```bash
    drillstem examples copy C5-A run
    drillstem statics run/c5_well_a.yaml
    ```

Each page's marked commands run in order in one fresh folder (so an `examples copy` early on
the page serves the commands after it), as `python -m drillstem.cli ...` with this checkout's
sources. A command passes when it exits 0 and prints no traceback; the output snippets on the
pages are illustrations, trimmed by hand, and are not compared.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
MARK = "<!-- runs-as-test -->"
BLOCK = re.compile(re.escape(MARK) + r"\s*\n```bash\n(.*?)\n```", re.S)


def worked_examples(text: str) -> list[str]:
    """The command lines of the marked ``bash`` blocks of a page, in order."""
    lines = []
    for block in BLOCK.findall(text):
        lines += [ln.strip() for ln in block.splitlines() if ln.strip() and not ln.startswith("#")]
    return lines


def _pages() -> list[Path]:
    return sorted(p for p in DOCS.rglob("*.md") if MARK in p.read_text(encoding="utf-8"))


def test_marker_parser_reads_blocks_in_order():
    text = f"a\n{MARK}\n```bash\ndrillstem a\n# note\ndrillstem b\n```\n\n```bash\nnot me\n```\n"
    text += f"{MARK}\n```bash\ndrillstem c --x 'y z'\n```\n"
    assert worked_examples(text) == ["drillstem a", "drillstem b", "drillstem c --x 'y z'"]


def test_every_analysis_page_has_a_worked_example():
    pages = {p.name for p in _pages()}
    analyses = {p.name for p in (DOCS / "analyses").glob("*.md")} - {"index.md"}
    assert analyses and analyses <= pages, f"without a worked example: {sorted(analyses - pages)}"


def test_every_marked_block_holds_only_drillstem_commands():
    for page in _pages():
        bad = [
            ln
            for ln in worked_examples(page.read_text(encoding="utf-8"))
            if not ln.startswith("drillstem ")
        ]
        assert not bad, f"{page.relative_to(ROOT)}: not a drillstem command: {bad}"
        assert MARK not in BLOCK.sub("", page.read_text(encoding="utf-8")), (
            f"{page.relative_to(ROOT)}: a marker not followed by a ```bash block"
        )


@pytest.mark.slow
@pytest.mark.parametrize("page", _pages(), ids=lambda p: str(p.relative_to(DOCS)))
def test_worked_examples_run(page, tmp_path):
    env = dict(
        os.environ,
        PYTHONPATH=os.pathsep.join([str(ROOT / "src"), os.environ.get("PYTHONPATH", "")]),
        COLUMNS="200",
        NO_COLOR="1",
        MPLBACKEND="Agg",
    )
    env.pop("DRILLSTEM_UNITS", None)  # the pages show SI output
    for line in worked_examples(page.read_text(encoding="utf-8")):
        argv = shlex.split(line)[1:]
        done = subprocess.run(
            [sys.executable, "-m", "drillstem.cli", *argv],
            cwd=tmp_path,
            env=env,
            capture_output=True,
            text=True,
            timeout=600,
        )
        where = f"{page.relative_to(ROOT)}: `{line}`"
        assert done.returncode == 0, f"{where} exited {done.returncode}:\n{done.stderr[-3000:]}"
        assert "Traceback" not in done.stderr, f"{where}:\n{done.stderr[-3000:]}"
