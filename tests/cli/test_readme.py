"""The README's Python snippet runs as written after the main job's copy step."""

import re
from pathlib import Path

from drillstem.examples import copy_example

README = Path(__file__).resolve().parents[2] / "README.md"


def test_readme_python_snippet_runs_after_the_main_job(tmp_path, monkeypatch):
    text = README.read_text()
    assert "examples copy C5-A run" in text  # the main job's copy step
    (snippet,) = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    copy_example("C5-A", tmp_path / "run")
    monkeypatch.chdir(tmp_path)
    exec(compile(snippet, "README.md", "exec"), {})
    assert (tmp_path / "run" / "c5_well_a_field.png").stat().st_size > 10_000
