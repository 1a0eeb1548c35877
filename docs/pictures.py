"""Make the site's pictures (docs/img/) with the tool itself: heatmaps, maps, and the page in headless Chromium.

Run from the repository's root after a change that shows in them:

    python docs/pictures.py            # every picture
    python docs/pictures.py --no-page  # without the browser (no Chromium and chromedriver here)

Each heatmap is written by the very command the tutorial shows (with ``--image docs/img/…``);
the page's screenshot is of ``shaderdbg serve examples/lab/lighting.frag`` with a pixel clicked.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
IMG = ROOT / "docs" / "img"

#: picture -> the shaderdbg arguments that write it (the tutorial's commands, --image added)
PICTURES = {
    "lab-ndotl.png": ["inspect", "NdotL", "examples/lab/lighting.frag"],
    "lab-color.png": ["inspect", "color", "examples/lab/lighting.frag"],
    "lab-where.png": ["where", "NdotL > 0.5", "examples/lab/lighting.frag", "--line", "10"],
    "diffuse.png": ["inspect", "diffuse"],
}


def heatmaps() -> None:
    for name, args in PICTURES.items():
        subprocess.run([sys.executable, "-m", "shaderdbg", *args, "--image", str(IMG / name), "--force"],
                       cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
        print(f"wrote docs/img/{name}")


def page(x: int = 40, y: int = 48, size: int = 64) -> None:
    """`shaderdbg serve examples/lab/lighting.frag`, NdotL chosen and pixel (x, y) clicked, in headless Chromium."""
    from selenium import webdriver
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select, WebDriverWait
    lab = Path(tempfile.mkdtemp()) / "lab4"      # the page shows the shader's path: a student's folder, not ours
    lab.mkdir()
    for name in ("lighting.frag", "lighting.toml"):
        shutil.copy(ROOT / "examples" / "lab" / name, lab / name)
    proc = subprocess.Popen([sys.executable, "-m", "shaderdbg", "serve", str(lab / "lighting.frag"), "--no-open"],
                            cwd=lab, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    stop = threading.Timer(120, proc.kill)
    stop.start()
    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium") or shutil.which("chromium-browser")
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1400,1000", "--hide-scrollbars",
                 "--no-first-run", "--disable-background-networking", "--disable-extensions", "--disable-dev-shm-usage"):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=webdriver.ChromeService(executable_path=shutil.which("chromedriver")),
                              options=options)
    try:
        driver.get(proc.stdout.readline().strip())
        wait = WebDriverWait(driver, 60)
        wait.until(lambda d: (d.find_element(By.ID, "heatmap").get_attribute("src") or "").startswith("data:image"))
        Select(driver.find_element(By.ID, "variable")).select_by_value("NdotL")
        wait.until(lambda d: d.find_element(By.ID, "heatmap-name").text.startswith("NdotL"))
        img = driver.find_element(By.ID, "heatmap")
        side = img.size["width"]
        ActionChains(driver).move_to_element_with_offset(
            img, int((x + 0.5) * side / size - side / 2), int((size - 1 - y + 0.5) * side / size - side / 2)).click().perform()
        wait.until(lambda d: d.find_element(By.ID, "pixel").text == f"at pixel ({x}, {y})"
                   and d.find_elements(By.CSS_SELECTOR, "#trace tbody td.produced"))
        time.sleep(0.5)          # the inlay values and the marker land with the trace
        driver.save_screenshot(str(IMG / "serve.png"))
        print("wrote docs/img/serve.png")
    finally:
        driver.quit()
        stop.cancel()
        proc.terminate()
        proc.wait(15)
        shutil.rmtree(lab.parent, ignore_errors=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-page", action="store_true", help="skip the page's screenshot (no browser)")
    IMG.mkdir(parents=True, exist_ok=True)
    heatmaps()
    if not parser.parse_args().no_page:
        page()


if __name__ == "__main__":
    main()
