"""Speed of the web page and the job API, against baselines in the same process.

1. First paint of the page (``drillstem serve`` warm, real uvicorn on 127.0.0.1, Debian's
   Chromium through Playwright): first-contentful-paint of ``/`` against that of a one-line
   page on the same server (the browser's own floor); target: the page under 1 s.
   (The floor is a one-line JSON answer of the same server, shown as text.)
2. A modal run of C2 through the API (job submitted, polled to completion) against the same
   call in Python (load the case, ``run_analysis("modal")``, its JSON); target: within 0.3 s.

Run: ``python benchmarks/web.py``. Prints the numbers; exits 1 if a target is missed.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import json  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
import urllib.request  # noqa: E402
from pathlib import Path  # noqa: E402

sys.path.insert(0, str(Path(__file__).parents[1] / "tests" / "web"))
sys.path.insert(0, str(Path(__file__).parents[1] / "tests"))

REPEATS = 7
FCP = """() => new Promise(done => {
  const found = performance.getEntriesByName('first-contentful-paint')[0];
  if (found) { done(found.startTime); return; }
  new PerformanceObserver(list => done(list.getEntries()[0].startTime))
    .observe({type: 'paint', buffered: true});
})"""


def first_paint(browser, url: str) -> float:
    """First-contentful-paint of a fresh page load, s (the browser's own measure)."""
    context = browser.new_context()
    page = context.new_page()
    page.goto(url)
    value = page.evaluate(FCP) / 1000.0
    context.close()
    return value


def api_modal(base: str, text: str) -> float:
    start = time.perf_counter()
    request = urllib.request.Request(
        base + "/api/jobs",
        data=json.dumps({"analysis": "modal", "case": text}).encode(),
        headers={"content-type": "application/json"},
    )
    job = json.load(urllib.request.urlopen(request))
    url = base + job["url"]
    while job["status"] not in ("done", "failed", "cancelled"):
        time.sleep(0.005)
        job = json.load(urllib.request.urlopen(url))
    assert job["status"] == "done", job
    return time.perf_counter() - start


def python_modal(path) -> float:
    from drillstem.case.loader import load_case
    from drillstem.report.analyses import analysis_json, run_analysis

    start = time.perf_counter()
    json.dumps(analysis_json("modal", run_analysis("modal", load_case(path))))
    return time.perf_counter() - start


def main() -> int:
    from playwright.sync_api import sync_playwright
    from webtools import LiveServer

    from browser import launch
    from drillstem.examples import example_path

    path = example_path("C2")
    text = path.read_text(encoding="utf-8")
    ok = True
    with LiveServer() as live:
        python_modal(path)  # warm both sides
        api_modal(live.url, text)
        api = statistics.median(api_modal(live.url, text) for _ in range(REPEATS))
        direct = statistics.median(python_modal(path) for _ in range(REPEATS))
        print(f"C2 modal: API {api:.3f} s, Python {direct:.3f} s, difference {api - direct:.3f} s")
        if api - direct > 0.3:
            ok = False
            print("  MISSED: the API run should be within 0.3 s of the Python call")
        with sync_playwright() as playwright:
            browser = launch(playwright)
            first_paint(browser, live.url + "/")  # warm the server and the browser
            page = statistics.median(first_paint(browser, live.url + "/") for _ in range(REPEATS))
            floor = statistics.median(
                first_paint(browser, live.url + "/api/component-kinds") for _ in range(REPEATS)
            )
            browser.close()
        print(
            f"first paint: page {page:.3f} s, one-line answer {floor:.3f} s, "
            f"difference {page - floor:.3f} s, ratio {page / floor:.2f}"
        )
        if page >= 1.0:
            ok = False
            print("  MISSED: the page's first paint should be under 1 s")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
