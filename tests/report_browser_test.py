#!/usr/bin/env python3
"""The benchmark's index.html in a real browser (headless Chromium through Selenium), opened from
the file system with no network: one plotted point per configuration, a hovered point's tooltip
naming its configuration, a clicked point's three images loaded, the table sorted by FLIP and
filtered by mode, and no console error.

  report_browser_test.py MOTORKA [SCREENSHOT.png]

With SCREENSHOT, the page (a point clicked) is also saved there (the README's picture).
"""
import json
import re
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from browser_support import browser, console_errors, fail
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select



def until(condition, seconds=20.0):
    """Polls `condition` until it holds or `seconds` pass (the checks after it then say what is wrong)."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        try:
            if condition():
                return
        except Exception:  # an element mid-update: try again
            pass
        time.sleep(0.1)

def main():
    motorka = sys.argv[1]
    screenshot = sys.argv[2] if len(sys.argv) > 2 else None
    work = Path(tempfile.mkdtemp(prefix="motorka_report_"))
    try:
        env = dict(os.environ, XDG_CACHE_HOME=str(work / "cache"))
        out = work / "bench"
        run = subprocess.run([motorka, "bench", "--quick", "--no-engine-costs", "--budgets", "0.01", "--out", str(out)], env=env,
                             capture_output=True, text=True, timeout=900)
        if run.returncode != 0:
            fail(f"bench --quick: exit {run.returncode}\n{run.stderr[-2000:]}")
        rows = json.loads((out / "results.json").read_text())
        driver = browser(1400, 1200)
        try:
            check_page(driver, out, rows, screenshot)
        finally:
            driver.quit()
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print("report in a browser: all checks passed")


def check_page(driver, out, rows, screenshot):
    driver.get((out / "index.html").as_uri())
    points = driver.find_elements(By.CSS_SELECTOR, "circle.point")
    plotted = sorted(set(int(p.get_attribute("data-row")) for p in points))  # a budget row: measured and predicted
    if plotted != list(range(len(rows))):
        fail(f"{len(points)} plotted points for {len(rows)} configurations (rows {plotted[:8]}...)")
    for img in driver.find_elements(By.CSS_SELECTOR, "figure.plot img"):
        if driver.execute_script("return arguments[0].naturalWidth", img) <= 0:
            fail(f"the plot {img.get_attribute('src')} did not load")

    # Hover a point of a known row: its tooltip names that row's configuration and measures.
    point = points[len(points) // 2]
    row = rows[int(point.get_attribute("data-row"))]
    ActionChains(driver).move_to_element(point).perform()
    tooltip = driver.find_element(By.ID, "tooltip")
    # A loaded machine draws late: each state is waited for (up to 20 s), not slept on.
    until(lambda: tooltip.is_displayed() and row["scene"] in tooltip.text)
    text = tooltip.text
    if not tooltip.is_displayed() or row["scene"] not in text or row["shading"] not in text:
        fail(f"the tooltip of {row['scene']} {row['shading']} reads {text!r}")
    # The tooltip rounds as JavaScript's toFixed(5) does, which may differ from Python's in the
    # last digit: its number is read back and compared within that digit.
    shown = re.search(r"mean FLIP ([0-9.]+)", text)
    if not shown or abs(float(shown.group(1)) - row["flip"]) > 0.6e-5 or f"{row['triangles']} triangles" not in text:
        fail(f"the tooltip does not give the row's FLIP {row['flip']:.5f} and triangles: {text!r}")

    # Click it: the frame, the reference and the error map, all loaded.
    ActionChains(driver).click(point).perform()
    until(lambda: all(driver.execute_script("return arguments[0].complete && arguments[0].naturalWidth", driver.find_element(By.ID, i))
                      for i in ("img-frame", "img-reference", "img-error")))
    for image_id in ("img-frame", "img-reference", "img-error"):
        img = driver.find_element(By.ID, image_id)
        width = driver.execute_script("return arguments[0].complete && arguments[0].naturalWidth", img)
        if not width:
            fail(f"{image_id} did not load after a click ({img.get_attribute('src')})")
        size = tuple(int(v) for v in row["size"].split("x"))
        if width != size[0]:
            fail(f"{image_id} is {width} pixels wide, the configuration's frame {size[0]}")
    # A budget row's point: its tooltip compares it with uniform rows, a click lists every object's choice.
    budget = [p for p in points if rows[int(p.get_attribute("data-row"))]["shading"] == "budget"]
    if not budget:
        fail("no point of a budget row")
    ActionChains(driver).move_to_element(budget[0]).click(budget[0]).perform()
    until(lambda: "against uniform" in driver.find_element(By.ID, "images-title").text)
    title = driver.find_element(By.ID, "images-title").text
    choice = rows[int(budget[0].get_attribute("data-row"))]["adaptive_choice"].split("; ")[0]
    if "against uniform" not in title or choice not in title:
        fail(f"a budget row's click shows {title!r}, not its comparison and choices ({choice})")
    ActionChains(driver).click(point).perform()
    time.sleep(0.3)
    if screenshot:
        driver.execute_script("arguments[0].scrollIntoView()", point.find_element(By.XPATH, "ancestor::*[local-name()='figure']"))
        time.sleep(0.2)
        driver.save_screenshot(screenshot)

    # Sort by FLIP (ascending, then descending) and check the order of the rows' values.
    headers = driver.find_elements(By.CSS_SELECTOR, "#results th")
    flip_column = [h.text for h in headers].index("FLIP")
    for order in ("ascending", "descending"):
        headers[flip_column].click()
        values = [float(td.get_attribute("data-value"))
                  for td in driver.find_elements(By.CSS_SELECTOR, f"#results tbody tr td:nth-child({flip_column + 1})")]
        expected = sorted(values, reverse=order == "descending")
        if values != expected or len(values) != len(rows):
            fail(f"sorted {order} by FLIP: {values[:6]}...")

    # Filter by mode: only Phong's rows stay visible.
    Select(driver.find_element(By.ID, "filter-mode")).select_by_visible_text("phong")
    visible = [tr for tr in driver.find_elements(By.CSS_SELECTOR, "#results tbody tr") if tr.is_displayed()]
    phong = sum(1 for r in rows if r["shading"] == "phong")
    if len(visible) != phong or any(tr.get_attribute("data-mode") != "phong" for tr in visible):
        fail(f"filtered by phong: {len(visible)} rows shown, {phong} expected")

    errors = console_errors(driver)
    if errors:
        fail(f"console errors: {errors}")


if __name__ == "__main__":
    main()
