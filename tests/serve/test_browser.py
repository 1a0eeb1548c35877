"""The page in a real browser: headless Chromium, driven through its own chromedriver (selenium),
against `shaderdbg serve` started as a user starts it, on 127.0.0.1 with a port the system picks."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import pytest

from shaderdbg.report.trace import produced

from .conftest import LOOP

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")
if CHROMIUM is None or CHROMEDRIVER is None:
    pytest.skip("no headless browser: install Debian's chromium and chromium-driver "
                "(apt-get install chromium chromium-driver)", allow_module_level=True)
webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed (pip install -e '.[dev]')")
from selenium.webdriver.common.action_chains import ActionChains  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import Select, WebDriverWait  # noqa: E402

SCENE_TOML = """size = "16x16"
[set]
u_gain = 0.5
[vary]
v_uv = "0, 0.25 : 1, 0.25"
"""
WAIT = 60      # seconds: a slow, shared machine; each wait ends as soon as the page shows the result


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """`shaderdbg serve loop.frag --scene loop.toml --no-open --port 0`: (url, shader path, process)."""
    folder = tmp_path_factory.mktemp("browser-lab")
    (folder / "loop.frag").write_text(LOOP)
    (folder / "loop.toml").write_text(SCENE_TOML)
    proc = subprocess.Popen([sys.executable, "-m", "shaderdbg", "serve", str(folder / "loop.frag"),
                             "--scene", str(folder / "loop.toml"), "--no-open", "--port", "0"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    first = []
    reader = threading.Thread(target=lambda: first.append(proc.stdout.readline()), daemon=True)
    reader.start()
    reader.join(WAIT)
    if not first or not first[0].startswith("http://127.0.0.1:"):
        proc.kill()
        pytest.fail(f"serve did not print its URL first: {first!r} {proc.stderr.read() if proc.poll() is not None else ''}")
    yield first[0].strip(), folder / "loop.frag", proc
    proc.terminate()
    try:
        proc.wait(15)
    except subprocess.TimeoutExpired:
        proc.kill()


@pytest.fixture(scope="module")
def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1600,1100",
                 "--no-first-run", "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--disable-default-apps", "--disable-extensions", "--disable-dev-shm-usage"):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=webdriver.ChromeService(executable_path=CHROMEDRIVER), options=options)
    yield driver
    driver.quit()


def _screenshot(driver, tmp_path: Path, name: str) -> None:
    """Kept beside the test's files, and in $SHADERDBG_SCREENSHOTS when that is set (to look at them)."""
    driver.save_screenshot(str(tmp_path / name))
    if os.environ.get("SHADERDBG_SCREENSHOTS"):
        shutil.copy(tmp_path / name, Path(os.environ["SHADERDBG_SCREENSHOTS"]) / name)


def _click_pixel(driver, x: int, y: int, size: int = 16) -> None:
    """Click GL pixel (x, y) of the false-colour frame (drawn 256 CSS px wide; GL's row 0 at the bottom)."""
    img = driver.find_element(By.ID, "heatmap")
    side = img.size["width"]
    top = size - 1 - y
    ActionChains(driver).move_to_element_with_offset(
        img, int((x + 0.5) * side / size - side / 2), int((top + 0.5) * side / size - side / 2)).click().perform()


def _produced_column(driver) -> list[str]:
    # read in one script: the table is rebuilt whenever a render lands
    return driver.execute_script(
        "return [...document.querySelectorAll('#trace tbody td.produced')].map((td) => td.textContent)")


def _expected(gl, path, gain, x, y) -> list[str]:
    traced = gl.trace(str(path), at=[(x, y)], set={"u_gain": gain}, vary={"v_uv": "0, 0.25 : 1, 0.25"}, size="16x16")
    return [produced(s) for s in traced.steps(x, y)]


def test_a_lab_session_in_the_browser(server, browser, gl, tmp_path):
    url, path, _ = server
    wait = WebDriverWait(browser, WAIT)
    browser.get(url)
    wait.until(lambda d: (d.find_element(By.ID, "heatmap").get_attribute("src") or "").startswith("data:image/png"))
    Select(browser.find_element(By.ID, "variable")).select_by_value("acc")
    wait.until(lambda d: d.find_element(By.ID, "heatmap-name").text.startswith("acc (float)"))
    wait.until(lambda d: d.find_element(By.ID, "colour-name").text == "frag_color"
               and (d.find_element(By.ID, "colour").get_attribute("src") or "").startswith("data:image/png"))

    # click a pixel: its trace, step by step, as the library traces it
    _click_pixel(browser, 5, 3)
    wait.until(lambda d: d.find_element(By.ID, "pixel").text == "at pixel (5, 3)" and _produced_column(d))
    assert _produced_column(browser) == _expected(gl, path, "0.5", 5, 3)
    locals_ = {r.find_elements(By.TAG_NAME, "td")[0].text: r.find_elements(By.TAG_NAME, "td")[3].text
               for r in browser.find_elements(By.CSS_SELECTOR, "#locals tbody tr")}
    acc = gl.inspect(str(path), "acc", set={"u_gain": "0.5"}, vary={"v_uv": "0, 0.25 : 1, 0.25"}, size="16x16")
    assert float(locals_["acc"]) == pytest.approx(float(acc.at(5, 3).value[0]), rel=1e-6)
    inlay = browser.find_element(By.CSS_SELECTOR, '.src-line[data-line="8"] .inlay').text
    assert inlay.startswith("// acc = ") and inlay.count("acc = ") == 3     # three iterations of line 8
    browser.find_element(By.ID, "next").click()
    assert "current" in browser.find_element(By.CSS_SELECTOR, "#trace tbody tr").get_attribute("class")
    # the loop's later iterations are folded behind one row, and open on a click
    fold = browser.find_element(By.CSS_SELECTOR, "#trace tbody tr.fold")
    assert fold.text.startswith("▸ iterations 2–3 (7 steps)")
    later = browser.find_elements(By.CSS_SELECTOR, '#trace tbody tr[data-index="5"]')[0]    # step 6: iteration 2
    assert not later.is_displayed()
    fold.click()
    assert later.is_displayed() and fold.text.startswith("▾")
    fold.click()
    _screenshot(browser, tmp_path, "serve-trace.png")

    # change a held uniform: the pinned pixel's trace follows
    gain = browser.find_element(By.CSS_SELECTOR, 'tr[data-name="u_gain"] input.value')
    gain.clear()
    gain.send_keys("2\n")
    want = _expected(gl, path, "2", 5, 3)
    wait.until(lambda d: _produced_column(d) == want)
    assert "--set u_gain=2" in browser.find_element(By.ID, "command").text

    # save a broken shader: the error at its line; save it fixed: the frame again
    path.write_text(LOOP.replace("acc += v_uv.x * u_gain;", "acc += v_uv.x * u_gian;"))
    wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, '.src-line.error[data-line="8"]'))
    assert "u_gian" in browser.find_element(By.ID, "error").text
    assert "u_gian" in browser.find_element(By.CSS_SELECTOR, '.src-line[data-line="8"]').text   # the new source
    assert not _produced_column(browser)         # no values left over from the shader before
    _screenshot(browser, tmp_path, "serve-error.png")
    path.write_text(LOOP.replace("acc += v_uv.x * u_gain;", "acc += 2.0 * v_uv.x * u_gain;"))
    wait.until(lambda d: not d.find_element(By.ID, "error").is_displayed())
    wait.until(lambda d: _produced_column(d) == _expected(gl, path, "2", 5, 3))
    assert "changed" in browser.find_element(By.ID, "banner").text

    # save the scene file: its values fill the inputs again, and the trace follows them
    (path.parent / "loop.toml").write_text(SCENE_TOML.replace("u_gain = 0.5", "u_gain = 3"))
    want = _expected(gl, path, "3", 5, 3)
    gain_now = "return document.querySelector('tr[data-name=\"u_gain\"] input.value').value"
    wait.until(lambda d: d.execute_script(gain_now) == "3" and _produced_column(d) == want)


def test_the_page_without_its_token_is_refused(server, browser):
    url, _, _ = server
    browser.get(url.split("?")[0])
    assert "forbidden" in browser.find_element(By.TAG_NAME, "body").text
