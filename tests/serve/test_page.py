"""`avdtc serve` in a real browser (Debian's chromium driven by playwright): the page draws the
stage, an edit typed in the editor shows its new object, clicking an object selects its line,
dragging an object writes its pin into the file, turning it with the gizmo ring its yaw; a
screenshot is kept in the test's tmp folder."""

import contextlib
import shutil
import time
from pathlib import Path

import pytest

from serve_helpers import LIVING, Server, wait_for

CHROMIUM = Path("/usr/bin/chromium")
ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


@pytest.fixture(scope="module")
def browser():
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed")
    if not CHROMIUM.exists():
        pytest.skip("Debian's chromium is not installed (apt-get install chromium)")
    with sync_api.sync_playwright() as p:
        try:
            b = p.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        except Exception as exc:  # noqa: BLE001 - a browser that cannot start is a skip, with the reason
            pytest.skip(f"chromium cannot be started: {exc}")
        yield b
        b.close()


def drawn(png: bytes) -> float:
    """The share of canvas pixels that differ from its most common colour (the background)."""
    import io

    from PIL import Image

    img = Image.open(io.BytesIO(png)).convert("RGB").resize((200, 120))
    colours = img.getcolors(200 * 120)
    top = max(colours)[0]
    return 1 - top / (200 * 120)


@contextlib.contextmanager
def served_page(browser, tmp_path):
    """A server on a copy of the living room and the page loaded in Chromium, its stage drawn;
    yields (server, page, path, page errors) and closes both."""
    path = tmp_path / "living_room.scene"
    shutil.copy(LIVING, path)
    server = Server(path)
    page = browser.new_page(viewport={"width": 1400, "height": 820})
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    try:
        page.goto(f"http://127.0.0.1:{server.port}/")
        page.wait_for_function("document.body.dataset.stage", timeout=60000)
        yield server, page, path, errors
    finally:
        page.close()
        server.stop()


def test_the_page_shows_edits_picks_lines_and_writes_pins(browser, tmp_path):
    with served_page(browser, tmp_path) as (server, page, path, errors):
        box = page.locator("#stage").bounding_box()
        clip = {"x": box["x"], "y": box["y"], "width": box["width"], "height": box["height"]}
        assert wait_for(lambda: drawn(page.screenshot(clip=clip)) > 0.2, timeout=30), "the canvas stays blank"

        # type a new object at the end of the text: it appears in the view after the pause
        page.locator(".cm-content").click()
        page.keyboard.press("Control+End")
        page.keyboard.type("vase  color blue  on table\n")
        page.wait_for_function("window.avdtc.view.keys().includes('vase#1')", timeout=60000)
        assert "vase  color blue  on table" in path.read_text()

        # clicking an object selects its line
        xy = page.evaluate("window.avdtc.view.screenOf('tv#1')")
        page.mouse.click(xy["x"], xy["y"])
        page.wait_for_function("document.querySelector('.cm-picked')", timeout=10000)
        assert page.locator(".cm-picked").inner_text().startswith("tv ")

        # dragging the sofa over the floor pins it where it was dropped
        version = page.evaluate("window.avdtc.state.version")
        xy = page.evaluate("window.avdtc.view.screenOf('sofa#1')")
        page.mouse.move(xy["x"], xy["y"])
        page.mouse.down()
        for i in range(1, 11):
            page.mouse.move(xy["x"] - 6 * i, xy["y"] + 3 * i)
            time.sleep(0.02)
        page.mouse.up()
        page.wait_for_function(f"window.avdtc.state.version > {version}", timeout=60000)
        sofa = next(l for l in path.read_text().splitlines() if l.startswith("sofa "))
        assert (
            " at " in sofa and "left_of carpet" in sofa and sofa.endswith("# On the left side of the carpet is a sofa.")
        )
        page.wait_for_timeout(800)
        shot = tmp_path / "page.png"
        page.screenshot(path=str(shot))
        assert shot.stat().st_size > 10000
        assert not errors, errors


def test_turning_an_object_with_the_gizmo_ring_writes_its_yaw(browser, tmp_path):
    """Select the table, find the gizmo's turning ring under the pointer as a user would (moving
    out from the table's middle until the gizmo says the ring is under it), drag along the ring:
    the drop writes the table's `yaw` pin (and `at`) into its line, the rest of the line kept."""
    import math
    import re

    with served_page(browser, tmp_path) as (server, page, path, errors):
        assert page.locator("#mode").inner_text() == "Gizmo: turn"
        centre = page.evaluate("window.avdtc.view.screenOf('table#1')")
        page.mouse.click(centre["x"], centre["y"])
        page.wait_for_function("document.querySelector('.cm-picked')", timeout=10000)
        assert page.locator(".cm-picked").inner_text().startswith("table ")
        assert page.locator("#picked").inner_text() == "table#1 — table"
        version = page.evaluate("window.avdtc.state.version")

        on_ring = None
        for r in range(20, 400, 4):  # straight down the screen from the table: the ring's near side
            x, y = centre["x"], centre["y"] + r
            page.mouse.move(x, y)
            if page.evaluate("window.avdtc.view.gizmoAxis()") == "Y":
                on_ring = (x, y, r)
                break
        assert on_ring is not None, "no turning ring under the pointer below the selected table"
        x, y, r = on_ring
        page.mouse.down()
        for i in range(1, 13):  # a quarter of the way round the ring's screen ellipse, to the right
            a = math.radians(90 - 7 * i)
            page.mouse.move(centre["x"] + r * math.cos(a) * 1.6, centre["y"] + r * math.sin(a))
            time.sleep(0.02)
        page.mouse.up()
        page.wait_for_function(f"window.avdtc.state.version > {version}", timeout=60000)
        table = next(l for l in path.read_text().splitlines() if l.startswith("table "))
        yaw = re.search(r"\byaw (-?[0-9.]+)", table)
        assert yaw is not None and " at " in table, table
        assert abs(float(yaw.group(1))) > 5, table  # turned, not just touched
        assert "on carpet" in table and table.endswith("# A table is standing on the carpet.")
        obj = next(o for o in page.evaluate("window.avdtc.state.objects") if o["key"] == "table#1")
        assert obj["pinned"] and abs((obj["yaw"] - float(yaw.group(1)) + 180) % 360 - 180) < 1  # the stage turned
        # the cursor on a line without an object unselects, and the header says so
        page.locator(".cm-content").click()
        page.keyboard.press("Control+End")
        page.wait_for_function("document.getElementById('picked').textContent === ''", timeout=10000)
        assert not errors, errors
