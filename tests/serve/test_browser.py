"""The page in a real browser: headless Chromium, driven through its own chromedriver (selenium),
against `shaderdbg serve` started as a user starts it, on 127.0.0.1 with a port the system picks."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

from shaderdbg.report.trace import produced

from ..conftest import run_cli
from ..debug.test_dap import CALL_LINE, NORMALIZE_LINE, R_LINE, SHADER, SQ_LINE, _line_of
from .conftest import LOOP

STUDENT = Path(__file__).parent.parent / "shaders" / "students" / "diffuse_no_normalize.frag"

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")
if CHROMIUM is None or CHROMEDRIVER is None:
    pytest.skip("no headless browser: install Debian's chromium and chromium-driver "
                "(apt-get install chromium chromium-driver)", allow_module_level=True)
webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed (pip install -e '.[dev]')")
from selenium.webdriver.common.action_chains import ActionChains  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402
from selenium.webdriver.support.ui import Select, WebDriverWait  # noqa: E402

SCENE_TOML = """size = "16x16"
[set]
u_gain = 0.5
[vary]
v_uv = "0, 0.25 : 1, 0.25"
"""
WAIT = 60      # seconds: a slow, shared machine; each wait ends as soon as the page shows the result


def _serve(*args: str):
    """`shaderdbg serve ARGS --no-open --port 0`, as a user starts it: (url, process)."""
    proc = subprocess.Popen([sys.executable, "-m", "shaderdbg", "serve", *args, "--no-open", "--port", "0"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    first = []
    reader = threading.Thread(target=lambda: first.append(proc.stdout.readline()), daemon=True)
    reader.start()
    reader.join(WAIT)
    if not first or not first[0].startswith("http://127.0.0.1:"):
        proc.kill()
        pytest.fail(f"serve did not print its URL first: {first!r} {proc.stderr.read() if proc.poll() is not None else ''}")
    return first[0].strip(), proc


def _stop(proc) -> None:
    proc.terminate()
    try:
        proc.wait(15)
    except subprocess.TimeoutExpired:
        proc.kill()


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """`shaderdbg serve loop.frag --scene loop.toml --no-open --port 0`: (url, shader path, process)."""
    folder = tmp_path_factory.mktemp("browser-lab")
    (folder / "loop.frag").write_text(LOOP)
    (folder / "loop.toml").write_text(SCENE_TOML)
    url, proc = _serve(str(folder / "loop.frag"), "--scene", str(folder / "loop.toml"))
    yield url, folder / "loop.frag", proc
    _stop(proc)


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


def _click_pixel(driver, x: int, y: int, size: int = 16, image: str = "heatmap") -> None:
    """Click GL pixel (x, y) of a frame (the false-colour one by default; GL's row 0 at the bottom)."""
    img = driver.find_element(By.ID, image)
    driver.execute_script("arguments[0].scrollIntoView({block: 'center'})", img)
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
    assert fold.text.startswith("▸ iterations 2–3 (9 steps)")
    later = browser.find_elements(By.CSS_SELECTOR, '#trace tbody tr[data-index="6"]')[0]    # step 7: iteration 2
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
    # a failure, said once: the banner does not call it rendered, the error's text is on the page once,
    # and the frames left from before are marked stale
    wait.until(lambda d: "does not render" in d.find_element(By.ID, "banner").text)
    error = browser.find_element(By.ID, "error").text.splitlines()[0]
    assert browser.find_element(By.TAG_NAME, "body").text.count(error) == 1
    assert browser.find_element(By.ID, "stale").is_displayed()
    assert "stale" in browser.find_element(By.ID, "heatmap").get_attribute("class").split()
    _screenshot(browser, tmp_path, "serve-error.png")
    path.write_text(LOOP.replace("acc += v_uv.x * u_gain;", "acc += 2.0 * v_uv.x * u_gain;"))
    wait.until(lambda d: not d.find_element(By.ID, "error").is_displayed())
    wait.until(lambda d: _produced_column(d) == _expected(gl, path, "2", 5, 3))
    wait.until(lambda d: "changed: rendered again" in d.find_element(By.ID, "banner").text)
    assert not browser.find_element(By.ID, "stale").is_displayed()
    assert "stale" not in browser.find_element(By.ID, "heatmap").get_attribute("class").split()
    # the page names its own icon: the browser asks for no /favicon.ico (a 403 without the token)
    assert browser.find_element(By.CSS_SELECTOR, 'link[rel="icon"]').get_attribute("href").startswith("data:")

    # save the scene file: its values fill the inputs again, and the trace follows them
    (path.parent / "loop.toml").write_text(SCENE_TOML.replace("u_gain = 0.5", "u_gain = 3"))
    want = _expected(gl, path, "3", 5, 3)
    # (null-safe: the inputs are rebuilt when the scene is saved, and a look may fall between)
    gain_now = "const i = document.querySelector('tr[data-name=\"u_gain\"] input.value'); return i && i.value"
    wait.until(lambda d: d.execute_script(gain_now) == "3" and _produced_column(d) == want)


def test_the_page_without_its_token_is_refused(server, browser):
    url, _, _ = server
    browser.get(url.split("?")[0])
    assert "forbidden" in browser.find_element(By.TAG_NAME, "body").text


# ---- the debugger panels, on tests/debug's shader (a loop calling a helper with an out parameter) ----


def _stack(driver) -> list[str]:
    # read in one script: the panels are rebuilt at every stop
    return driver.execute_script("return [...document.querySelectorAll('#dbg-stack li')].map((li) => li.textContent)")


def _current_line(driver) -> int | None:
    line = driver.execute_script("const r = document.querySelector('.src-line.current'); return r && r.dataset.line")
    return int(line) if line else None


def _texts(driver, selector: str) -> list[str]:
    return driver.execute_script(f"return [...document.querySelectorAll('{selector}')].map((e) => e.textContent)")


def test_the_debugger_panels(server, browser, gl, tmp_path):
    """The page's debugger (the stepping engine in the worker): a breakpoint in the gutter stops once per
    iteration with the call stack, F5 and Shift+F10 move, a watch is captured as `inspect --line --hit`
    gives it, a conditional breakpoint (Shift+click), a stop where a NaN is made."""
    url, path, _ = server
    wait = WebDriverWait(browser, WAIT, poll_frequency=0.05)
    browser.get(url)
    wait.until(lambda d: (d.find_element(By.ID, "heatmap").get_attribute("src") or "").startswith("data:image/png"))
    # saved while the page is open: it shows the new shader and scene (u_dir left unset: 0, a NaN to find)
    path.write_text(Path(SHADER).read_text())
    (path.parent / "loop.toml").write_text('size = "16x16"\n[set]\nu_gain = 2\nv_uv = "0.25, 0.5"\n')
    gain = "const i = document.querySelector('tr[data-name=\"u_gain\"] input.value'); return i && i.value"
    wait.until(lambda d: "changed" in d.find_element(By.ID, "banner").text and d.execute_script(gain) == "2"
               and "shade" in "".join(_texts(d, f'.src-line[data-line="{SQ_LINE - 1}"]'))
               and not d.find_element(By.ID, "error").is_displayed())
    _click_pixel(browser, 1, 2)
    wait.until(lambda d: d.find_element(By.ID, "dbg-status").text.startswith("F5: run to a breakpoint"))
    browser.find_element(By.ID, "dbg-next").click()             # F10 from the start: main's first line
    wait.until(lambda d: d.find_element(By.ID, "dbg-status").text.startswith("entry"))
    assert _current_line(browser) == _line_of("Light light =")

    # a breakpoint in the gutter; F5 stops in the helper once per iteration, the stack shows the caller
    number = browser.find_element(By.CSS_SELECTOR, f'.src-line[data-line="{SQ_LINE}"] .no')
    number.click()
    wait.until(lambda d: "bp" in d.find_element(By.CSS_SELECTOR, f'.src-line[data-line="{SQ_LINE}"]')
               .get_attribute("class"))
    browser.find_element(By.TAG_NAME, "header").click()          # the keys go to the page, not an input
    for iteration in (1, 2):
        ActionChains(browser).send_keys(Keys.F5).perform()
        want = [f"shade — line {SQ_LINE}", f"main (iteration {iteration}) — line {CALL_LINE}"]
        wait.until(lambda d: _stack(d) == want)
    assert browser.find_element(By.ID, "dbg-status").text.startswith("breakpoint")
    assert _current_line(browser) == SQ_LINE
    cells = _texts(browser, "#locals tbody td")
    assert dict(zip(cells[0::4], cells[3::4])) == {"x": "1.25", "sq": "1.5625"}      # the helper's own frame

    # a watch: not recorded, so captured at this line and run, as inspect --line --hit does
    box = browser.find_element(By.ID, "dbg-watch-add")
    box.send_keys("sq * 3.0 + x\n")
    captured = gl.inspect(str(path), "sq * 3.0 + x", line=SQ_LINE, hit=2, at=[(1, 2)], size="16x16",
                          set={"u_gain": "2", "v_uv": "0.25, 0.5"}).at(1, 2)
    want = f"sq * 3.0 + x = {np.float32(captured.value[0])}×"
    wait.until(lambda d: _texts(d, "#dbg-watches li") == [want])

    # Shift+F10 steps back to the helper's entry
    browser.find_element(By.TAG_NAME, "header").click()
    ActionChains(browser).key_down(Keys.SHIFT).send_keys(Keys.F10).key_up(Keys.SHIFT).perform()
    wait.until(lambda d: _current_line(d) == _line_of("float shade("))
    _screenshot(browser, tmp_path, "debugger-stepped-back.png")

    # a conditional breakpoint (Shift+click asks for the condition), from the start of the run
    number.click()                                              # the plain one off
    browser.execute_script("window.prompt = () => 'r > 10.0'")
    ActionChains(browser).key_down(Keys.SHIFT).click(
        browser.find_element(By.CSS_SELECTOR, f'.src-line[data-line="{R_LINE}"] .no')).key_up(Keys.SHIFT).perform()
    wait.until(lambda d: "r > 10.0" in d.find_element(By.ID, "dbg-breakpoints").text)
    browser.find_element(By.ID, "dbg-entry").click()
    wait.until(lambda d: d.find_element(By.ID, "dbg-status").text.startswith("entry"))
    browser.find_element(By.ID, "dbg-continue").click()
    wait.until(lambda d: _stack(d) == [f"shade — line {R_LINE}", f"main (iteration 3) — line {CALL_LINE}"])

    # where the NaN is made: the normalize of the zero u_dir
    browser.find_element(By.ID, "dbg-nan").click()
    browser.find_element(By.ID, "dbg-continue").click()
    wait.until(lambda d: d.find_element(By.ID, "dbg-status").text.startswith("exception"))
    assert _current_line(browser) == NORMALIZE_LINE and "NaN or Inf" in browser.find_element(By.ID, "dbg-status").text
    _screenshot(browser, tmp_path, "debugger-nan.png")


@pytest.fixture(scope="module")
def student(tmp_path_factory):
    """`shaderdbg serve diffuse_no_normalize.frag --against diffuse`: (url, shader path, process)."""
    path = tmp_path_factory.mktemp("browser-against") / STUDENT.name
    shutil.copy(STUDENT, path)
    url, proc = _serve(str(path), "--against", "diffuse")
    yield url, path, proc
    _stop(proc)


def _worker_pid(server_pid: int) -> int:
    """The render worker: the server's child that multiprocessing spawned (not its resource tracker)."""
    children = [pid for task in Path(f"/proc/{server_pid}/task").iterdir()      # started from any thread
                for pid in (task / "children").read_text().split()]
    for pid in children:
        cmdline = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")
        if b"spawn_main" in cmdline:
            return int(pid)
    raise AssertionError(f"no render worker among {children}")


def _marker_pixel(driver, image: str, size: int = 16) -> list[int]:
    """The GL pixel under the marker drawn over an image, from their places on the page."""
    return driver.execute_script("""
        const img = document.getElementById(arguments[0]), m = img.parentElement.querySelector('.marker');
        if (m.hidden) return null;
        const a = img.getBoundingClientRect(), b = m.getBoundingClientRect(), n = arguments[1];
        const cx = b.left - a.left + 1, cy = b.top - a.top + 1;     // the marker's corner: the pixel's
        return [Math.floor(cx / a.width * n), n - 1 - Math.floor(cy / a.height * n)];""", image, size)


def test_the_paper_beside_the_gpu_sliders_hazards_and_a_lost_worker(student, browser, gl, tmp_path):
    url, path, proc = student
    wait = WebDriverWait(browser, WAIT)
    cli = json.loads(run_cli("check", str(path), "--against", "diffuse", "--json", code=1).stdout)["shaders"][0]
    browser.get(url)
    wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, "#steps tbody tr"))

    # the check's mapping, its failing step with its line marked in the source
    rows = [[td.text for td in r.find_elements(By.TAG_NAME, "td")]
            for r in browser.find_elements(By.CSS_SELECTOR, "#mapping tbody tr")]
    assert [(r[0], r[2]) for r in rows] == [(m["paper"], m["student"] or "—") for m in cli["mapping"]]
    assert ["u_light_direction", "input", "lightDir", "5", "name"] in rows
    failure = browser.find_element(By.ID, "against-failure").text
    assert failure.startswith("first failing step: normal (yours: N) at line 13") and "normalize()" in failure
    marked = browser.find_element(By.CSS_SELECTOR, ".src-line.check-failure")
    assert marked.get_attribute("data-line") == "13" and "first failing step: normal" in marked.text

    # clicking the failing step chooses it: GPU | paper | error; a clicked pixel's numbers are the check's
    browser.find_element(By.CSS_SELECTOR, '#steps tbody tr[data-step="normal"]').click()
    wait.until(lambda d: Select(d.find_element(By.ID, "variable")).first_selected_option.get_attribute("value")
               == "N" and d.find_element(By.ID, "against-caption").text.startswith("normal (yours: N)"))
    worst = next(s for s in cli["steps"] if s["step"] == "normal")["worst"][0]
    Select(browser.find_element(By.ID, "against-probe")).select_by_value(worst["probe"])
    wait.until(lambda d: f"probe '{worst['probe']}'" in d.find_element(By.ID, "against-caption").text)
    _click_pixel(browser, worst["x"], worst["y"], image="against-gpu")
    pinned = json.loads(browser.find_element(By.ID, "against-pixel").get_attribute("data-pixel"))
    assert (pinned["x"], pinned["y"]) == (worst["x"], worst["y"]) and pinned["failing"]
    assert pinned["gpu"] == worst["gpu"] and pinned["paper"] == worst["paper"]
    assert _marker_pixel(browser, "against-paper") == [worst["x"], worst["y"]]
    _screenshot(browser, tmp_path, "serve-against.png")

    # a slider moved: the value field follows, and the frame is inspect's with that --set
    slider = browser.find_element(By.CSS_SELECTOR, 'tr[data-name="vNormal"] input.slider[data-k="0"]')
    slider.send_keys(Keys.END)            # the slider's greatest value
    field = 'return document.querySelector(\'tr[data-name="vNormal"] input.value\').value'
    top = float(slider.get_attribute("max"))
    wait.until(lambda d: d.execute_script(field) == f"{top:g}, 0, 0")
    value = browser.execute_script(field)
    _click_pixel(browser, 3, 2)      # the page starts from the paper's default scene, in the copy's names: 16x16
    want = gl.inspect(str(path), "N", set={"vNormal": value}, size="16x16").at(3, 2).value
    locals_ = ("return Object.fromEntries([...document.querySelectorAll('#locals tbody tr')]"
               ".map((r) => [r.cells[0].textContent, r.cells[3].textContent]))")
    try:
        wait.until(lambda d: "N" in d.execute_script(locals_) and d.find_element(By.ID, "pixel").text == "at pixel (3, 2)")
    except Exception:
        pytest.fail(f"{browser.find_element(By.ID, 'pixel').text!r} {browser.execute_script(locals_)!r} "
                    f"{browser.find_element(By.ID, 'error').text!r}")
    assert [float(c) for c in browser.execute_script(locals_)["N"].strip("()").split(",")] == [float(c) for c in want]
    assert f"--set 'vNormal={value}'" in browser.find_element(By.ID, "command").text
    # the pinned pixel's marker, on both frames, and still there after the next render
    rects = browser.execute_script("""const img = document.getElementById('heatmap');
        return [img.getBoundingClientRect().toJSON(), img.parentElement.getBoundingClientRect().toJSON(),
                img.parentElement.querySelector('.marker').getBoundingClientRect().toJSON()]""")
    assert _marker_pixel(browser, "heatmap") == [3, 2] == _marker_pixel(browser, "colour"), rects
    slider.send_keys(Keys.HOME)
    wait.until(lambda d: d.execute_script(field) == f"{float(slider.get_attribute('min')):g}, 0, 0")
    assert _marker_pixel(browser, "heatmap") == [3, 2]
    _screenshot(browser, tmp_path, "serve-slider.png")

    # the hazard map: L = normalize(-lightDir) with lightDir held at 0
    Select(browser.find_element(By.CSS_SELECTOR, 'tr[data-name="lightDir"] select.mode')).select_by_value("hold")
    light = browser.find_element(By.CSS_SELECTOR, 'tr[data-name="lightDir"] input.value')
    light.send_keys("0, 0, 0\n")
    browser.find_element(By.ID, "hazards-toggle").click()
    wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, "#hazard-legend li"))
    shown = {li.get_attribute("data-kind") for li in browser.find_elements(By.CSS_SELECTOR, "#hazard-legend li")}
    hmap = gl.hazard_map(str(path), set={"vNormal": browser.execute_script(field), "lightDir": "0, 0, 0",
                                         "Ld": "1, 1, 1", "Md": "0.8, 0.3, 0.2"}, size="16x16").hazards
    assert shown == {s.kind for s in hmap.sites if hmap.count(s)} and "zero length" in shown
    assert browser.find_element(By.ID, "hazard-overlay").is_displayed()
    _screenshot(browser, tmp_path, "serve-hazards.png")

    # the worker killed between requests: the next request is sent again, to the new worker, and succeeds
    os.kill(_worker_pid(proc.pid), signal.SIGKILL)
    Select(browser.find_element(By.ID, "variable")).select_by_value("L")
    wait.until(lambda d: d.find_element(By.ID, "heatmap-name").text.startswith("L (vec3)"))
    assert "sent again to the new worker" in browser.find_element(By.ID, "banner").text
    assert not browser.find_element(By.ID, "error").is_displayed()
