"""The files a case names: one rule for every such field. On the command line a path relative
to the case file (reported by ``check``); on the server (``load_case(..., files_in=folder)``)
only the plain name of a file in the job folder, refused otherwise with the field named."""

from __future__ import annotations

import json
import os
import typing
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import BaseModel
from typer.testing import CliRunner

from drillstem.case.errors import CaseError
from drillstem.case.file_reference import case_file, names_a_file, references, report
from drillstem.case.loader import load_case
from drillstem.case.model import Case
from drillstem.cli.main import app as cli_app
from file_fields import FIELDS, STRING

HOSTILE = [
    "/etc/passwd",
    "/proc/self/environ",
    "/dev/zero",
    "../../../etc/passwd",
    "..",
    ".",
    "../secret.csv",
    "logs/../../x.las",
    "a/b.csv",
    "..\\x.las",
    "C:/x.las",
    "C:x.las",
    "~/x.las",
    "//server/share/x.csv",
    "\\\\server\\share\\x.csv",
    ".hidden.csv",
    "x.csv\x00.txt",
    "\x00",
    "",
    "   ",
    "a\nb.csv",
    "x" * 300,
    "x" * 5000,
    "../" * 200 + "etc/passwd",
]
FIELD_SETTINGS = settings(max_examples=60, deadline=None, derandomize=True, database=None)
hostile_names = st.one_of(
    st.sampled_from(HOSTILE),
    st.lists(st.sampled_from(["..", ".", "", "etc", "proc", "self", "x.las", "~"]), max_size=8).map(
        "/".join
    ),
    st.text(max_size=300),
)


def write_case(folder: Path, field: str, name: str) -> Path:
    file = folder / "case.json"
    file.write_text(json.dumps({"string": STRING, **FIELDS[field](name)}), encoding="utf-8")
    return file


def _str_fields(model: type[BaseModel], prefix: str, seen: set) -> list[tuple[str, bool]]:
    """Every str field of the schema (path template, names a file?), walking nested models."""
    out = []
    for name, info in model.model_fields.items():
        where = f"{prefix}.{name}" if prefix else name
        stack = [info.annotation]
        models, is_str = [], False
        while stack:
            tp = stack.pop()
            if isinstance(tp, type) and issubclass(tp, BaseModel):
                models.append(tp)
            elif tp is str:
                is_str = True
            stack.extend(typing.get_args(tp))
        if is_str:
            out.append((where, names_a_file(model, name)))
        for sub in models:
            if (sub, where) not in seen:
                seen.add((sub, where))
                out += _str_fields(sub, where, seen)
    return out


def test_the_schema_marks_every_field_that_names_a_file():
    """Every str field called like a file (``log``, ``file``, ``*_file``) is typed FileName,
    and the marked ones are exactly the six fields the readers open."""
    fields = _str_fields(Case, "", set())
    marked = {where for where, is_file in fields if is_file}
    assert marked == set(FIELDS)
    for where, is_file in fields:
        last = where.rsplit(".", 1)[-1]
        if last in ("log", "file") or last.endswith(("_file", "_log", "path")):
            assert is_file, where


@pytest.mark.parametrize("field", FIELDS)
def test_references_lists_each_field(tmp_path, field):
    case = load_case(write_case(tmp_path, field, "data.csv"))
    assert references(case) == [(field, "data.csv")]


@pytest.mark.parametrize("field", FIELDS)
def test_cli_paths_resolve_relative_to_the_case_file(tmp_path, field, monkeypatch):
    """The case lives in a sub-folder and the command runs elsewhere: the name is read beside
    the case, and ``check --json`` reports where (absolute path, found or not)."""
    (tmp_path / "job").mkdir()
    (tmp_path / "elsewhere").mkdir()
    file = write_case(tmp_path / "job", field, "data.csv")
    (tmp_path / "job" / "data.csv").write_text("md,inclination,azimuth\n0,0,0\n")
    monkeypatch.chdir(tmp_path / "elsewhere")
    case = load_case(file)
    assert case_file(case, field, "data.csv") == tmp_path / "job" / "data.csv"
    result = CliRunner().invoke(cli_app, ["check", str(file), "--json"])
    assert result.exit_code == 0, result.output
    (row,) = json.loads(result.stdout)["files"]
    assert row == {
        "field": field,
        "value": "data.csv",
        "path": str((tmp_path / "job" / "data.csv").resolve()),
        "exists": True,
    }


@pytest.mark.parametrize("field", FIELDS)
def test_cli_allows_absolute_paths_and_folders_above(tmp_path, field):
    (tmp_path / "job").mkdir()
    data = tmp_path / "data.csv"
    data.write_text("x\n")
    for name in (str(data), "../data.csv"):
        case = load_case(write_case(tmp_path / "job", field, name))
        assert Path(os.path.abspath(case_file(case, field, name))) == data
        text = CliRunner().invoke(cli_app, ["check", str(tmp_path / "job" / "case.json")])
        assert text.exit_code == 0 and f"{field}: {name} → " in text.stdout


@pytest.mark.parametrize("field", FIELDS)
def test_cli_refuses_a_missing_file_a_folder_and_a_device_naming_the_field(tmp_path, field):
    (tmp_path / "folder").mkdir()
    os.mkfifo(tmp_path / "pipe")  # opening a pipe would block: it is refused before
    for name, words in (
        ("missing.csv", "does not exist"),
        ("folder", "not a regular file"),
        ("pipe", "not a regular file"),
        ("/dev/zero", "not a regular file"),
    ):
        case = load_case(write_case(tmp_path, field, name))
        with pytest.raises(CaseError, match=f"^{field}: .*{words}"):
            case_file(case, field, name)


@pytest.mark.parametrize("field", FIELDS)
@FIELD_SETTINGS
@given(name=hostile_names)
def test_cli_hostile_names_are_resolved_or_refused_naming_the_field(tmp_path_factory, field, name):
    """Any name: refused at load with the field named (empty, control characters, too long),
    or resolved beside the case and, when read, a regular file or a CaseError naming the
    field (never an OSError or ValueError, never a blocked read)."""
    folder = tmp_path_factory.mktemp("cli")
    try:
        case = load_case(write_case(folder, field, name))
    except CaseError as exc:
        assert all(m.startswith(f"{field}: ") for m in exc.messages), exc.messages
        control = any(ord(c) < 32 or ord(c) == 127 for c in name)
        assert not name.strip() or len(name) > 1024 or control
        return
    (row,) = report(case)
    expected = name if os.path.isabs(name) else os.path.join(folder.resolve(), name)
    assert row["path"] == os.path.abspath(expected)
    try:
        path = case_file(case, field, name)
    except CaseError as exc:
        assert exc.messages[0].startswith(f"{field}: ")
    else:
        assert path.is_file()


@pytest.mark.parametrize("field", FIELDS)
@FIELD_SETTINGS
@given(name=hostile_names)
def test_server_refuses_every_name_but_a_plain_one_inside(tmp_path_factory, field, name):
    """On the server any name that is not a plain file name inside the job folder is refused
    at load, each message naming the field; an accepted one resolves inside the folder."""
    folder = tmp_path_factory.mktemp("job")
    file = write_case(folder, field, name)
    try:
        case = load_case(file, files_in=folder)
    except CaseError as exc:
        assert all(m.startswith(f"{field}: ") for m in exc.messages), exc.messages
        return
    assert "/" not in name and "\\" not in name and ":" not in name
    assert name not in (".", "..") and not name.startswith((".", "~"))
    assert all(ord(c) >= 32 for c in name) and len(name.encode("utf-8", "surrogatepass")) <= 255
    assert (folder / name).resolve().is_relative_to(folder.resolve())
    if (folder / name).is_file():
        assert case_file(case, field, name) == folder.resolve() / name


@pytest.mark.parametrize("field", FIELDS)
@pytest.mark.parametrize("name", HOSTILE)
def test_server_refuses_each_hostile_name(tmp_path, field, name):
    with pytest.raises(CaseError) as caught:
        load_case(write_case(tmp_path, field, name), files_in=tmp_path)
    assert all(m.startswith(f"{field}: ") for m in caught.value.messages)


@pytest.mark.parametrize("field", FIELDS)
def test_server_refuses_a_link_out_of_the_job_folder(tmp_path, field):
    outside = tmp_path / "outside.csv"
    outside.write_text("secret\n")
    job = tmp_path / "job"
    job.mkdir()
    (job / "link.csv").symlink_to(outside)
    (job / "inner.csv").write_text("md\n")
    (job / "alias.csv").symlink_to(job / "inner.csv")  # a link that stays inside is a file
    with pytest.raises(CaseError, match=f"^{field}: 'link.csv' — .*link that points out"):
        load_case(write_case(job, field, "link.csv"), files_in=job)
    case = load_case(write_case(job, field, "alias.csv"), files_in=job)
    assert case_file(case, field, "alias.csv") == job.resolve() / "alias.csv"


@pytest.mark.parametrize("field", FIELDS)
def test_server_checks_again_when_the_file_is_read(tmp_path, field):
    """A name that was fine at load but became a link out before the read is refused then."""
    job = tmp_path / "job"
    job.mkdir()
    (job / "data.csv").write_text("x\n")
    case = load_case(write_case(job, field, "data.csv"), files_in=job)
    (job / "data.csv").unlink()
    (job / "data.csv").symlink_to("/etc/passwd")
    with pytest.raises(CaseError, match=f"^{field}: .*link that points out"):
        case_file(case, field, "data.csv")
    (job / "data.csv").unlink()
    with pytest.raises(CaseError, match=f"^{field}: 'data.csv' is not among the files"):
        case_file(case, field, "data.csv")


def test_rebuilt_cases_read_the_same_files(tmp_path):
    """Sweeps and varied runs rebuild the case from a mapping: every file it names becomes the
    absolute path it resolved to (it was relative to the case file before)."""
    from drillstem.well.survey_io import portable_mapping

    (tmp_path / "job").mkdir()
    text = {
        "string": STRING,
        "wellbore": {"caliper": {"log": "cal.csv", "curve": "cal"}},
        "simulation": {"torque_on_bit": {"model": "series", "file": "tob.csv"}},
        "window": {"log": "field.las"},
    }
    (tmp_path / "job" / "case.json").write_text(json.dumps(text))
    data = portable_mapping(load_case(tmp_path / "job" / "case.json"))
    job = (tmp_path / "job").resolve()
    assert data["wellbore"]["caliper"]["log"] == str(job / "cal.csv")
    assert data["simulation"]["torque_on_bit"]["file"] == str(job / "tob.csv")
    assert data["window"]["log"] == str(job / "field.las")
