#!/usr/bin/python3
"""Opens a campaign's report (evtol_campaign; tools/plots/campaign_report.py) in headless
Chromium (Debian's chromium and chromium-driver, driven through WebDriver by
python3-selenium) and writes what the browser made of it to OUT.json: the title, the
headings, and for every <img> its src, whether it finished loading and its decoded
(natural) width and height. Chromium runs with a fresh profile and the flags that keep it
from any outside connection.
    campaign_report_check.py REPORT.html OUT.json [TIMEOUT_S]
Exit 0 when the page loaded and every image decoded with a non-zero size (at least one
image); 1 otherwise (what it saw is still written)."""
import json
import os
import sys
import tempfile
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

report, out_json = sys.argv[1:3]
timeout_s = float(sys.argv[3]) if len(sys.argv) > 3 else 30.0
IMAGES = """return [...document.images].map((i) => ({src: i.getAttribute('src'), complete: i.complete,
  width: i.naturalWidth, height: i.naturalHeight}));"""

with tempfile.TemporaryDirectory(prefix="evtol_chromium_") as profile:
    opts = webdriver.ChromeOptions()
    opts.binary_location = "/usr/bin/chromium"
    for a in ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
              "--disable-component-update", "--disable-sync", "--user-data-dir=" + profile, "--window-size=1300,900",
              "--allow-file-access-from-files"]:
        opts.add_argument(a)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
    try:
        driver.get("file://" + os.path.abspath(report))
        deadline = time.time() + timeout_s
        images = []
        while time.time() < deadline:
            ready = driver.execute_script("return document.readyState") == "complete"
            images = driver.execute_script(IMAGES)
            if ready and all(i["complete"] for i in images):
                break
            time.sleep(0.25)
        result = {"title": driver.title, "ready": driver.execute_script("return document.readyState"),
                  "headings": driver.execute_script("return [...document.querySelectorAll('h1,h2')].map((h) => h.textContent);"),
                  "images": images}
    finally:
        driver.quit()
ok = (result["ready"] == "complete" and len(result["images"]) > 0 and
      all(i["complete"] and i["width"] > 0 and i["height"] > 0 for i in result["images"]))
result["ok"] = ok
with open(out_json, "w") as f:
    json.dump(result, f, indent=1)
sys.exit(0 if ok else 1)
