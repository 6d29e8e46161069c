"""The short C4 run (1 s) of the time-run studies, as a mapping and as a case file."""

from __future__ import annotations

import json

import pytest
from short_runs import short_run


@pytest.fixture(scope="session")
def short_case() -> dict:
    return short_run()


@pytest.fixture(scope="session")
def short_case_file(tmp_path_factory, short_case):
    path = tmp_path_factory.mktemp("short") / "c4_short.json"
    path.write_text(json.dumps(short_case))
    return path
