"""What the package's docstrings and comments cite ships with it.

A citation in ``src/drillstem`` (code, docstrings, comments, the bundled example files) names a
page of the documentation site, ``docs/<page>.md`` optionally followed by ``, <section>`` (the
start of one of its headings, or a heading and more), or a published source (author, year;
"diss." for the dissertation the package started from). The specification files the package was
built from do not ship, so they are not cited (on the site's pages either), and no text names a
tracker entry: it says what was decided.
"""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src" / "drillstem"
DOCS = ROOT / "docs"
SUFFIXES = {".py", ".yaml", ".las", ".csv", ".j2", ".js", ".html", ".css"}

SPEC = re.compile(r"\b(?:MODEL|WELLBORE|HYDRAULICS|PERFORMANCE|CASEFILE|CASES)\.md\b")
ISSUE = re.compile(r"\bissues?\s*#?\d+", re.I)
PAGE = re.compile(r"\bdocs/([\w/.-]+?\.md)(?:, ([^;:().\n]+))?")


def _source_texts():
    for path in sorted(SRC.rglob("*")):
        if path.is_file() and path.suffix in SUFFIXES:
            yield path, path.read_text(encoding="utf-8", errors="replace")


def _headings(page: Path) -> list[str]:
    return [
        line.lstrip("#").strip()
        for line in page.read_text(encoding="utf-8").splitlines()
        if line.startswith("#")
    ]


def test_no_specification_files_or_tracker_numbers_are_cited():
    offenders = []
    for path, text in _source_texts():
        for number, line in enumerate(text.splitlines(), 1):
            if SPEC.search(line) or ISSUE.search(line):
                offenders.append(f"{path.relative_to(ROOT)}:{number}: {line.strip()}")
    assert not offenders, "\n".join(offenders)


def test_cited_pages_ship_and_cited_sections_exist():
    cited = 0
    problems = []
    for path, text in _source_texts():
        joined = re.sub(r"\s*\n\s*(?:#\s*)?", " ", text)  # a citation may wrap a line
        for page_name, section in PAGE.findall(joined):
            cited += 1
            page = DOCS / page_name
            where = f"{path.relative_to(ROOT)}: docs/{page_name}"
            if not page.is_file() or page.is_relative_to(DOCS / "scripts"):
                problems.append(f"{where}: no such page on the site")
                continue
            section = section.strip().strip("\"'`").lower()
            headings = [h.lower() for h in _headings(page)]
            found = any(h.startswith(section) or section.startswith(h) for h in headings)
            if section and not found:
                problems.append(f"{where}: no section {section!r}")
    assert cited >= 50  # the package cites its pages throughout
    assert not problems, "\n".join(problems)


def test_the_pages_cite_no_specification_file_or_tracker_number():
    offenders = []
    for page in sorted(DOCS.rglob("*.md")):
        for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
            if SPEC.search(line) or ISSUE.search(line) or "specification §" in line:
                offenders.append(f"{page.relative_to(ROOT)}:{number}: {line.strip()}")
    assert not offenders, "\n".join(offenders)
