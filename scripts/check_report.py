#!/usr/bin/python3
"""Open a report of scripts/paper.sh in a real browser (Debian's headless Chromium through chromedriver and
python3-selenium) and check it: every image decodes (naturalWidth > 0), every video loads its metadata (readyState
>= 1, no error: the browser can play the H.264 MP4), every table link and anchor points at a file or an id that
exists, and the console has no error. Saves a screenshot of the whole page.

    /usr/bin/python3 scripts/check_report.py OUT/index.html [--screenshot PNG]   (default OUT/report_screenshot.png)

Exit 0 when all holds, 1 with the failures listed, 2 on bad usage or when the browser cannot be started.
"""
import os
import sys
import time

try:
    from selenium import webdriver
    from selenium.common.exceptions import WebDriverException
    from selenium.webdriver.chrome.service import Service
except ImportError:
    print("check_report.py: needs Debian's python3-selenium, chromium and chromium-driver: "
          "bash scripts/install-deps.sh all", file=sys.stderr)
    sys.exit(2)


def main():
    args = sys.argv[1:]
    if any(a in ("-h", "--help") for a in args):
        print(__doc__.strip())
        return 0
    shot = None
    if "--screenshot" in args:
        k = args.index("--screenshot")
        if k + 1 >= len(args):
            print("check_report.py: --screenshot needs a file", file=sys.stderr)
            return 2
        shot = args[k + 1]
        del args[k:k + 2]
    if len(args) != 1 or args[0].startswith("-"):
        print("usage: scripts/check_report.py OUT/index.html [--screenshot PNG]", file=sys.stderr)
        return 2
    if not os.path.isfile(args[0]):
        print("check_report.py: %s: no such file" % args[0], file=sys.stderr)
        return 2
    page = os.path.abspath(args[0])
    shot = shot or os.path.join(os.path.dirname(page), "report_screenshot.png")
    opts = webdriver.ChromeOptions()
    opts.binary_location = "/usr/bin/chromium"
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1200,900", "--allow-file-access-from-files",
              "--autoplay-policy=no-user-gesture-required"):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    try:
        d = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
    except WebDriverException as e:
        print("check_report.py: cannot start Chromium: %s" % str(e).splitlines()[0], file=sys.stderr)
        return 2
    bad = []
    try:
        d.get("file://" + page)
        # the page has no script of its own: wait (up to 30 s) until every image is complete and every video has
        # its metadata or an error
        js_ready = ("return [...document.images].every(i => i.complete) && "
                    "[...document.querySelectorAll('video')].every(v => v.readyState >= 1 || v.error)")
        t0 = time.time()
        while not d.execute_script(js_ready) and time.time() - t0 < 30:
            time.sleep(0.2)
        imgs = d.execute_script("return [...document.images].map(i => [i.getAttribute('src'), i.naturalWidth, i.naturalHeight])")
        vids = d.execute_script("return [...document.querySelectorAll('video')].map(v => [v.getAttribute('src'), "
                                "v.readyState, v.error ? v.error.code : 0, v.videoWidth, v.videoHeight, v.duration])")
        links = d.execute_script("return [...document.querySelectorAll('a')].map(a => a.getAttribute('href'))")
        ids = set(d.execute_script("return [...document.querySelectorAll('[id]')].map(e => e.id)"))
        for src, w, h in imgs:
            (bad if not (w > 0 and h > 0) else []).append("image %s did not load" % src)
        for src, rs, err, w, h, dur in vids:
            if err or rs < 1 or not (w and dur and w > 0 and dur > 0):
                bad.append("video %s did not load (readyState %s, error code %s)" % (src, rs, err))
        for href in links:
            if href.startswith("#"):
                if href[1:] not in ids:
                    bad.append("link %s: no such id" % href)
            elif not os.path.exists(os.path.join(os.path.dirname(page), href)):
                bad.append("link %s: no such file" % href)
        logs = [e for e in d.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
        bad += ["console: %s" % e["message"] for e in logs]
        # the whole page in one screenshot
        height = d.execute_script("return document.documentElement.scrollHeight")
        d.set_window_size(1200, min(max(height, 900), 16000))
        d.save_screenshot(shot)
        print("check_report.py: %d images, %d videos (%s), %d links, %d console errors -> %s" % (
            len(imgs), len(vids), ", ".join("%sx%s %s s" % (w, h, dur if dur is None else round(dur, 2)) for _, _, _, w, h, dur in vids), len(links),
            len(logs), shot))
    finally:
        d.quit()
    for b in bad:
        print("check_report.py: " + b, file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
