"""Jobs on a real Dask cluster (``drillstem serve --scheduler ADDRESS``): same JSON as the local
process pool, progress, files come back from the worker, cancel."""

from __future__ import annotations

import pytest
from webtools import example_text, make_client, wait, wait_running

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def dask_client():
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        with make_client(scheduler=cluster.scheduler_address, job_time_limit_s=120) as client:
            yield client


def test_jobs_on_dask_match_the_local_pool(dask_client):
    with make_client() as local:
        for analysis, example in (("modal", "C2"), ("critical-speeds", "C5-A")):
            body = {"analysis": analysis, "case": example_text(example)}
            on_dask = wait(dask_client, dask_client.post("/api/jobs", json=body).json()["id"])
            here = wait(local, local.post("/api/jobs", json=body).json()["id"])
            assert on_dask["status"] == here["status"] == "done", on_dask
            assert on_dask["result"] == here["result"]
            assert on_dask["files"] == here["files"]
            figure = dask_client.get(f"/api/jobs/{on_dask['id']}/figure")
            assert figure.status_code == 200 and figure.json()["data"]


def test_bad_case_on_dask_fails_with_the_reason(dask_client):
    body = {"analysis": "hydraulics", "case": example_text("C2")}
    done = wait(dask_client, dask_client.post("/api/jobs", json=body).json()["id"])
    assert done["status"] == "failed" and "fluid.flow_rate" in done["error"]


def test_cancel_on_dask(dask_client):
    body = {
        "analysis": "campbell",
        "case": example_text("C5-A"),
        "options": {"rpm": {"start": 0, "stop": 300, "step": 0.5}},
    }
    job = dask_client.post("/api/jobs", json=body).json()
    assert wait_running(dask_client, job["id"])["status"] == "running"
    dask_client.delete(f"/api/jobs/{job['id']}")
    assert wait(dask_client, job["id"], 20)["status"] == "cancelled"
