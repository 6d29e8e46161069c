"""Helpers of the web tests: example texts, polling a job, a client with given limits."""

from __future__ import annotations

import time

from fastapi.testclient import TestClient

from drillstem.examples import example_path
from drillstem.web.app import create_app
from drillstem.web.settings import Settings

FINISHED = ("done", "failed", "cancelled")


def example_text(name: str) -> str:
    return example_path(name).read_text(encoding="utf-8")


def wait(client: TestClient, job_id: str, timeout: float = 120.0) -> dict:
    """Poll a job until it finishes (bounded)."""
    end = time.monotonic() + timeout
    while True:
        job = client.get(f"/api/jobs/{job_id}").json()
        if job["status"] in FINISHED or time.monotonic() > end:
            return job
        time.sleep(0.02)


def wait_running(client: TestClient, job_id: str, timeout: float = 30.0) -> dict:
    end = time.monotonic() + timeout
    while True:
        job = client.get(f"/api/jobs/{job_id}").json()
        if job["status"] != "queued" or time.monotonic() > end:
            return job
        time.sleep(0.01)


def make_client(**settings) -> TestClient:
    return TestClient(create_app(Settings(**settings)))


class LiveServer:
    """The app served by uvicorn in a thread on a free port of 127.0.0.1 (a real server)."""

    def __init__(self, **settings):
        import socket
        import threading

        import uvicorn

        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            self.port = probe.getsockname()[1]
        self.app = create_app(Settings(**settings))
        config = uvicorn.Config(self.app, host="127.0.0.1", port=self.port, log_level="warning")
        self.server = uvicorn.Server(config)
        self.thread = threading.Thread(target=self.server.run, daemon=True)
        self.url = f"http://127.0.0.1:{self.port}"

    def __enter__(self):
        self.thread.start()
        end = time.monotonic() + 20
        while not self.server.started:
            if time.monotonic() > end:
                raise RuntimeError("the test server did not start")
            time.sleep(0.02)
        return self

    def __exit__(self, *exc):
        self.server.should_exit = True
        self.thread.join(20)
