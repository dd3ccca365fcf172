"""Regenerate docs/images/viewer.png: ``python scripts/viewer_screenshot.py``.

Starts ``setitup serve`` on a free loopback port, arranges the default dining request for a
left-handed diner in Debian's headless Chromium (Playwright), hovers a plate and saves the
page.
"""

from __future__ import annotations

import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import httpx
from playwright.sync_api import sync_playwright

from setitup.serve import free_port

OUT = Path(__file__).resolve().parents[1] / "docs" / "images" / "viewer.png"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def main() -> None:
    port = free_port()
    url = f"http://127.0.0.1:{port}"
    server = subprocess.Popen([sys.executable, "-c", "from setitup_cli.app import main; main()",
                               "serve", "--port", str(port)])
    try:
        while True:
            try:
                if httpx.get(url + "/health").status_code == 200:
                    break
            except httpx.TransportError:
                pass
            time.sleep(0.3)
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=shutil.which("chromium"), args=FLAGS)
            page = browser.new_page(viewport={"width": 1400, "height": 860})
            page.goto(url + "/?family=dining_table")
            page.wait_for_selector("body[data-ready='1']")
            page.fill("#instruction", "Dinner for two please; I am left-handed.")
            page.click("#arrange")
            page.wait_for_function("window.setitup.id !== null", timeout=120_000)
            page.locator("g.object[data-name='serving_plate_1'] rect").hover(force=True)
            page.screenshot(path=str(OUT))
            browser.close()
    finally:
        server.send_signal(signal.SIGTERM)
        server.wait(60)
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
