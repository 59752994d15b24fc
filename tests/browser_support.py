"""Headless Chromium through Selenium for the tests of motorka's HTML reports (bench's and check's
index.html): opened from the file system, with no network, the console's messages kept."""
import shutil
import sys

try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
except ImportError:
    sys.exit("FAIL: python3-selenium is missing (tools/setup.sh installs it)")


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def browser(width, height):
    chromedriver = shutil.which("chromedriver")
    if not chromedriver:
        fail("chromedriver is missing (tools/setup.sh installs chromium-driver)")
    options = webdriver.ChromeOptions()
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", f"--window-size={width},{height}"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(chromedriver), options=options)


def console_errors(driver):
    return [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
