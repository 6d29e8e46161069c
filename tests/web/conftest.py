"""A served app for the API tests (FastAPI's test client: real app, real job processes)."""

from __future__ import annotations

import pytest
from webtools import make_client


@pytest.fixture(scope="module")
def client():
    with make_client(max_jobs=2, job_time_limit_s=120) as test_client:
        yield test_client
