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
def browser(server):
    if CHROMIUM is None:
        pytest.skip("no Chromium installed (Debian: apt-get install chromium)")
    sync_api = pytest.importorskip("playwright.sync_api")
    with sync_api.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        yield browser
        browser.close()


def _open(browser, url: str):
    """A new page on the viewer, loaded, recording from the first request on its uncaught
    errors (``errors``), console errors (``console_errors``) and every response that
    answered 400 or more, or failed (``failed``)."""
    page = browser.new_page(viewport={"width": 1400, "height": 900})
    page.errors, page.console_errors, page.failed = [], [], []
    page.on("pageerror", lambda exc: page.errors.append(str(exc)))
    page.on("console", lambda msg: page.console_errors.append(msg.text)
            if msg.type == "error" else None)
    page.on("response", lambda resp: page.failed.append(f"{resp.status} {resp.url}")
            if resp.status >= 400 else None)
    page.on("requestfailed", lambda req: page.failed.append(f"failed {req.url}"))
    page.goto(url + "/")
    page.wait_for_selector("body[data-ready='1']")
    return page


@pytest.fixture(scope="module")
def page(browser, server):
    page = _open(browser, server.url)
    yield page
    page.close()


@pytest.fixture
def fresh(browser, server):
    """A page of its own, with nothing arranged or pinned yet."""
    page = _open(browser, server.url)
    yield page
    page.close()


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


GRANDPA = "Dinner for three; grandpa likes the end chair by the radiator."  # the end not read
THREE = ("serving_plate_1,serving_plate_2,serving_plate_3,fork_1,fork_2,fork_3,knife_1,knife_2,"
         "knife_3,glass_1,glass_2,glass_3")


def _ask(page, instruction: str, objects: str) -> dict:
    """Arrange ``instruction`` for ``objects`` (dining_table) from the form; the layout."""
    page.select_option("#family", "dining_table")
    page.wait_for_function("document.querySelector('#objects').value.includes('fork_1')")
    page.fill("#instruction", instruction)
    page.fill("#objects", objects)
    _arrange(page)
    return page.evaluate("window.setitup.doc")


def _arrange_sent(page) -> dict:
    """Arrange again; the body the page POSTed to /arrange."""
    with page.expect_request(lambda r: r.url.endswith("/arrange") and r.method == "POST") as sent:
        _arrange(page)
    return sent.value.post_data_json


def test_the_page_loads_with_no_console_error_and_no_failed_resource(browser, server):
    page = _open(browser, server.url)
    try:
        page.wait_for_load_state("networkidle")
        assert page.console_errors == []
        assert page.failed == []
        assert page.errors == []
    finally:
        page.close()


def test_a_misread_request_corrected_in_the_panel_is_arranged_as_corrected(fresh):
    doc = _ask(fresh, GRANDPA, THREE)
    assert not any(s["edge"] == "right" for s in doc["report"]["understanding"]["seats"])
    names = [p["name"] for p in doc["request"]["people"]]
    assert "guest 3" in names
    assert fresh.evaluate("window.setitup.corrected") is False
    seat = f"select[data-person='{names.index('guest 3')}'][data-field='seat']"
    assert fresh.input_value(seat) != "right"
    fresh.select_option(seat, "right")
    assert fresh.evaluate("window.setitup.corrected") is True
    assert "corrected: Arrange sends this reading, not the prose" in \
        fresh.inner_text("#understanding")

    body = _arrange_sent(fresh)
    assert "instruction" not in body and body["request"]
    assert next(p for p in body["request"]["people"] if p["name"] == "guest 3")["seat"] == "right"
    assert body["family"] == "dining_table" and body["objects"] == THREE.split(",")

    doc = fresh.evaluate("window.setitup.doc")
    planned = {p["name"]: p for p in doc["request"]["people"]}
    assert planned["guest 3"]["seat"] == "right"
    assert any(s["edge"] == "right" for s in doc["report"]["understanding"]["seats"])
    wish = next(w for w in doc["report"]["wishes"] if w["text"] == "guest 3 at the right")
    assert wish["kind"] == "seat" and wish["held"] is True
    assert "held: “guest 3 at the right”" in fresh.inner_text("#understanding")
    assert fresh.input_value(seat) == "right"  # the panel shows the request planned
    assert fresh.errors == []


def _glass_wishes(doc: dict) -> list[dict]:
    return [w for w in doc["request"]["wishes"] if "glass_1" in w["objects"]]


def test_a_wish_removed_in_the_panel_is_dropped_when_arranging_again(fresh):
    doc = _ask(fresh, "dinner for two, put glass_1 on the left",
               "serving_plate_1,serving_plate_2,fork_1,fork_2,knife_1,knife_2,glass_1,glass_2")
    wishes = _glass_wishes(doc)
    assert wishes
    index = doc["request"]["wishes"].index(wishes[0])
    fresh.click(f"button[data-wish='{index}'][data-action='remove']")
    assert fresh.evaluate("window.setitup.corrected") is True
    body = _arrange_sent(fresh)
    assert "instruction" not in body
    assert not [w for w in body["request"]["wishes"] if "glass_1" in w["objects"]]
    doc = fresh.evaluate("window.setitup.doc")
    assert _glass_wishes(doc) == []
    assert not any("glass 1" in w["text"] for w in doc["report"]["wishes"])
    assert fresh.errors == []


def test_a_wishs_region_changed_in_the_panel_is_arranged_and_the_prose_undoes_it(fresh):
    doc = _ask(fresh, "dinner for two, put glass_1 on the left",
               "serving_plate_1,serving_plate_2,fork_1,fork_2,knife_1,knife_2,glass_1,glass_2")
    index = doc["request"]["wishes"].index(_glass_wishes(doc)[0])
    fresh.select_option(f"select[data-wish='{index}'][data-field='half']", "right")
    body = _arrange_sent(fresh)
    assert "instruction" not in body
    doc = fresh.evaluate("window.setitup.doc")
    assert [w["parameters"]["half"] for w in _glass_wishes(doc)] == ["right"]
    # Editing the prose drops the correction: Arrange sends the prose again.
    fresh.fill("#instruction", "dinner for two, put glass_1 on the left")
    assert fresh.evaluate("window.setitup.corrected") is False
    body = _arrange_sent(fresh)
    assert body["instruction"] == "dinner for two, put glass_1 on the left"
    assert "request" not in body
    doc = fresh.evaluate("window.setitup.doc")
    assert [w["parameters"]["half"] for w in _glass_wishes(doc)] == ["left"]
    assert fresh.errors == []
