"""The screenshot of the page in the README (docs/figures/web_page.png): ``drillstem serve``
warm, Well A (C5-A) opened, modal and critical speeds run, in Debian's Chromium.

Run: ``python docs/scripts/web_screenshot.py`` (needs chromium and the dev extras).
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).parents[2]
sys.path.insert(0, str(ROOT / "tests" / "web"))
sys.path.insert(0, str(ROOT / "tests"))


def main() -> None:
    from playwright.sync_api import sync_playwright
    from webtools import LiveServer

    from browser import launch

    with LiveServer() as live, sync_playwright() as playwright:
        browser = launch(playwright)
        page = browser.new_page(viewport={"width": 1500, "height": 1050})
        page.goto(live.url + "/")
        page.wait_for_selector("body[data-ready=yes]")
        page.select_option("#example-select", "C5-A")
        page.click("#open-example")
        page.wait_for_selector("#case-status.valid")
        for analysis in ("modal", "critical-speeds"):
            page.click(f"button[data-run={analysis}]")
            page.wait_for_selector(f".job[data-analysis={analysis}][data-status=done] .main-svg")
        target = ROOT / "docs" / "figures" / "web_page.png"
        page.screenshot(path=str(target))
        browser.close()
    print(f"written {target}")


if __name__ == "__main__":
    main()
