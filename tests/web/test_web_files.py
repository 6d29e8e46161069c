"""On the server a case names only files uploaded with it, by plain name: every field that names
a file is refused otherwise, with 422 naming the field (jobs) or an error on the field
(validation); the job's own process checks again when it opens the file."""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from webtools import example_text, wait

from drillstem.case.errors import CaseError
from drillstem.web.worker import execute
from file_fields import FIELDS, STRING

HOSTILE = [
    "/etc/passwd",
    "/proc/self/environ",
    "../../../etc/passwd",
    "..",
    "sub/x.csv",
    "..\\x.las",
    "C:x.las",
    "~/x.las",
    ".hidden.csv",
    "x.csv\x00.txt",
    "a\nb.csv",
    "x" * 300,
    "x" * 5000,
]


def case_json(field: str, name: str) -> str:
    return json.dumps({"string": STRING, **FIELDS[field](name)})


@pytest.mark.parametrize("field", FIELDS)
@pytest.mark.parametrize("name", HOSTILE)
def test_a_job_naming_a_server_file_gets_422_naming_the_field(client, field, name):
    body = {"analysis": "statics", "case": case_json(field, name), "format": "json"}
    response = client.post("/api/jobs", json=body)
    assert response.status_code == 422, response.text
    errors = response.json()["errors"]
    assert errors and all(e["field"] == field for e in errors), errors


@pytest.mark.parametrize("field", FIELDS)
def test_validation_names_the_field(client, field):
    answer = client.post(
        "/api/cases/validate?format=json", content=case_json(field, "/proc/self/environ")
    ).json()
    assert not answer["valid"]
    assert [e["field"] for e in answer["errors"]] == [field]
    assert "uploaded with it" in answer["errors"][0]["message"]


@settings(
    max_examples=25,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(
    field=st.sampled_from(sorted(FIELDS)),
    name=st.one_of(
        st.sampled_from(HOSTILE),
        st.lists(st.sampled_from(["..", "etc", "passwd", "", "."]), min_size=2, max_size=6).map(
            "/".join
        ),
    ),
)
def test_hostile_names_never_reach_a_job(client, field, name):
    """Property: a name with a folder part, ``..``, an absolute path or a control character is
    refused before any job starts, with the field named."""
    body = {"analysis": "statics", "case": case_json(field, name), "format": "json"}
    response = client.post("/api/jobs", json=body)
    assert response.status_code == 422
    assert {e["field"] for e in response.json()["errors"]} == {field}


def test_a_plain_name_of_an_uploaded_file_is_accepted(client):
    text = example_text("C7")
    assert "log: c7_zone1.las" in text
    body = {"analysis": "window", "case": text, "example": "C7"}
    response = client.post("/api/jobs", json=body)
    assert response.status_code == 202, response.text
    assert wait(client, response.json()["id"])["status"] == "done"


@pytest.mark.parametrize("field", FIELDS)
def test_the_job_process_refuses_a_link_out_of_its_folder(tmp_path, field):
    """Defence in depth: a job folder holding a link that points out (never made by the server
    itself) is refused by the job's own load, naming the field."""
    secret = tmp_path / "secret.csv"
    secret.write_text("md,inclination,azimuth\n0,0,0\n100,0,0\n")
    folder = tmp_path / "job"
    folder.mkdir()
    (folder / "data.csv").symlink_to(secret)
    (folder / "case.json").write_text(case_json(field, "data.csv"))
    with pytest.raises(CaseError, match=f"^{field}: 'data.csv' — .*points out of the job"):
        execute(folder, "case.json", "statics", {}, "si", lambda kind, value: None)
