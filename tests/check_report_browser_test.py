#!/usr/bin/env python3
"""check's index.html in a real browser (headless Chromium through Selenium), opened from the file
system with no network, on the example suite with one case made to fail: the failing case comes
first, its three pictures load, the toggle flips the first picture between golden and new in place
(and back), "failures only" hides the passing cases, and the console has no error.

  check_report_browser_test.py MOTORKA SOURCE_DIR [SCREENSHOT.png]
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from browser_support import browser, console_errors, fail
from selenium.webdriver.common.by import By


def main():
    motorka, source = sys.argv[1], Path(sys.argv[2])
    screenshot = sys.argv[3] if len(sys.argv) > 3 else None
    work = Path(tempfile.mkdtemp(prefix="motorka_check_report_"))
    try:
        suite_dir = work / "suite"
        shutil.copytree(source / "examples" / "frame_tests", suite_dir)
        suite = json.loads((suite_dir / "suite.json").read_text())
        failing = suite["cases"][-2]["name"]  # not the first: the page must move it up
        suite["cases"][-2]["tess"] = 10
        (suite_dir / "suite.json").write_text(json.dumps(suite))
        out = work / "report"
        # motorka on the PATH and relative paths, as a CI job gives them (the page shows them).
        (work / "bin").mkdir()
        (work / "bin" / "motorka").symlink_to(os.path.abspath(motorka))
        env = dict(os.environ, XDG_CACHE_HOME=str(work / "cache"), PATH=f"{work / 'bin'}:{os.environ.get('PATH', '')}")
        run = subprocess.run(["motorka", "check", "suite/suite.json", "--out", "report"], env=env, capture_output=True,
                             text=True, timeout=600, cwd=work)
        if run.returncode != 1:
            fail(f"check with a failing case: exit {run.returncode}\n{run.stderr[-2000:]}")
        driver = browser(1200, 900)
        try:
            check_page(driver, out, failing, len(suite["cases"]), screenshot)
        finally:
            driver.quit()
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print("check report in a browser: all checks passed")


def check_page(driver, out, failing, count, screenshot):
    driver.get((out / "index.html").as_uri())
    sections = driver.find_elements(By.CSS_SELECTOR, "section.case")
    if len(sections) != count:
        fail(f"{len(sections)} cases on the page, the suite has {count}")
    first = sections[0]
    if first.get_attribute("data-name") != failing or "failed" not in first.get_attribute("class"):
        fail(f"the first case is {first.get_attribute('data-name')} ({first.get_attribute('class')}), not the failing {failing}")
    if any("failed" in s.get_attribute("class") for s in sections[1:]):
        fail("a second failing case")
    if "1 failing" not in driver.find_element(By.ID, "summary").text:
        fail(f"the summary says: {driver.find_element(By.ID, 'summary').text}")
    for img in first.find_elements(By.TAG_NAME, "img"):
        if driver.execute_script("return arguments[0].complete && arguments[0].naturalWidth", img) != 320:
            fail(f"the picture {img.get_attribute('src')} did not load at 320 pixels")
    if len(first.find_elements(By.TAG_NAME, "img")) != 3:
        fail("the failing case has not golden | new | map")
    if "mean FLIP" not in first.find_element(By.CSS_SELECTOR, "p.why").text:
        fail("the failing case does not say why")
    if not first.find_elements(By.CSS_SELECTOR, "td.over"):
        fail("the exceeded figure is not marked")
    if "motorka render --scene" not in first.find_element(By.CSS_SELECTOR, "pre.command").text:
        fail("the failing case has no command")

    toggle = first.find_element(By.CSS_SELECTOR, "figure.toggle")
    img = toggle.find_element(By.TAG_NAME, "img")
    golden_src, new_src = img.get_attribute("src"), first.find_element(By.CSS_SELECTOR, "figure.new img").get_attribute("src")
    if not golden_src.endswith(".golden.png") or not new_src.endswith(".new.png"):
        fail(f"pictures {golden_src}, {new_src}")
    toggle.find_element(By.TAG_NAME, "button").click()
    if img.get_attribute("src") != new_src or toggle.find_element(By.CSS_SELECTOR, ".shown").text != "new":
        fail(f"the toggle did not show the new frame: {img.get_attribute('src')}")
    pixels = driver.execute_script("""
        const img = arguments[0]; const c = document.createElement('canvas'); c.width = img.naturalWidth; c.height = img.naturalHeight;
        return img.complete && img.naturalWidth""", img)
    if pixels != 320:
        fail("the new frame did not load in place")
    img.click()  # the picture itself flips back
    if img.get_attribute("src") != golden_src or toggle.find_element(By.CSS_SELECTOR, ".shown").text != "golden":
        fail("a click on the picture did not flip back to the golden")

    if screenshot:
        toggle.find_element(By.TAG_NAME, "button").click()
        driver.execute_script("window.scrollTo(0, 0)")
        driver.save_screenshot(screenshot)
    driver.find_element(By.ID, "failures-only").click()
    visible = [s for s in driver.find_elements(By.CSS_SELECTOR, "section.case") if s.is_displayed()]
    if [s.get_attribute("data-name") for s in visible] != [failing]:
        fail(f"failures only shows {[s.get_attribute('data-name') for s in visible]}")
    errors = console_errors(driver)
    if errors:
        fail(f"console errors: {errors}")


main()
