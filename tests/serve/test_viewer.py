"""The viewer in a real headless Chromium (Debian's, driven by Playwright): it loads, arranges
and draws every object, shows relations on hover, and a dragged, pinned object stays exactly
where it was put when the rest is arranged again."""

from __future__ import annotations

import shutil

import httpx
import pytest

pytestmark = [pytest.mark.integration, pytest.mark.slow]

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
# The machine's network is closed: Chromium's background connections are switched off.
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]


@pytest.fixture(scope="module")
def page(server):
    if CHROMIUM is None:
        pytest.skip("no Chromium installed (Debian: apt-get install chromium)")
    sync_api = pytest.importorskip("playwright.sync_api")
    with sync_api.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        page = browser.new_page(viewport={"width": 1400, "height": 900})
        errors: list[str] = []
        page.on("pageerror", lambda exc: errors.append(str(exc)))
        page.goto(server.url + "/")
        page.wait_for_selector("body[data-ready='1']")
        page.errors = errors
        yield page
        browser.close()


def _arrange(page) -> str:
    before = page.evaluate("window.setitup.id")
    page.click("#arrange")
    page.wait_for_function("(id) => window.setitup.id && window.setitup.id !== id", arg=before,
                           timeout=120_000)
    return page.evaluate("window.setitup.id")


def test_the_page_arranges_a_request_and_draws_every_object(page, server):
    page.select_option("#family", "dining_table")
    page.wait_for_function("document.querySelector('#objects').value.includes('fork_1')")
    page.fill("#instruction", "dinner for two, I am left-handed")
    names = [n for n in page.input_value("#objects").split("\n") if n]
    layout_id = _arrange(page)
    drawn = page.eval_on_selector_all("g.object", "gs => gs.map(g => g.dataset.name)")
    assert sorted(drawn) == sorted(names)
    assert page.locator(".seat").count() == 2
    doc = httpx.get(f"{server.url}/layouts/{layout_id}").json()
    assert page.inner_text("#status").startswith(doc["report"]["status"])
    assert "left-handed" in page.inner_text("#understanding")
    for wish in doc["report"]["wishes"]:  # each wish checked on the layout is shown
        assert ("held" if wish["held"] else "not held") + f": “{wish['text']}”" in \
            page.inner_text("#understanding")
    assert doc["report"]["wishes"]
    assert page.locator("#relations li").count() == doc["report"]["total"]
    assert page.errors == []


def test_hovering_shows_an_objects_relations_and_a_relations_objects(page):
    page.hover("#object-list li:first-child")  # away from the drawing
    name = page.evaluate("window.setitup.doc.objects[0].name")
    page.locator(f"g.object[data-name='{name}'] rect").hover(force=True)
    info = page.inner_text("#info")
    assert info.startswith(name) and ("✓" in info or "✗" in info)
    page.hover("#relations li:first-child")
    first = page.evaluate("window.setitup.doc.report.relations[0].relation")
    lit = page.eval_on_selector_all("g.object.highlight", "gs => gs.map(g => g.dataset.name)")
    assert sorted(lit) == sorted(set(first[1:]))
    assert page.inner_text("#info").startswith(f"{first[0]}(")


def test_a_dragged_pinned_object_stays_exactly_there_when_arranging_again(page, server):
    name = "glass_1"
    box = page.locator(f"g.object[data-name='{name}'] rect").bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x - 40, y - 25, steps=5)
    page.mouse.up()
    page.wait_for_selector(f"g.object.pinned[data-name='{name}']")
    moved = page.evaluate(f"window.setitup.doc.objects.find(o => o.name === '{name}').pose")
    layout_id = _arrange(page)
    doc = httpx.get(f"{server.url}/layouts/{layout_id}").json()
    glass = next(o for o in doc["objects"] if o["name"] == name)
    assert glass["fixed"] is True and glass["pose"] == moved
    others = [o for o in doc["objects"] if o["name"] != name]
    assert not any(o["fixed"] for o in others)
    assert page.locator(f"g.object.pinned[data-name='{name}']").count() == 1
    assert page.errors == []
