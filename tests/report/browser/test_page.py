#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The HTML page of a run (run --html), checked in a real browser: headless Chromium
through Selenium, from file://.

    test_page.py QUARTIC_REPORT_BIN FIGURES_DIR

It runs quartic-report on a few experiments (one of them failing its tolerance, one with
an MP4 and a GIF, some with names that mean something in a URL: a scheme, a space, '_',
'#', '?', '%') into a temporary directory, then checks that the page loads with no
console error, that every image decodes, that every video is playable at its size and
length, that every link leads to a file, that the ids are distinct, that the failed
comparison is at the top, that screenshots at 1280 x 800 and 390 x 844 have ink where the
figures are, and that clicking the link of `javascript:alert(1)+.5.yaml`'s JSON opens
that file and runs no script. Exit 77 (skipped) when no browser or Selenium is installed."""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from urllib.parse import unquote, urlparse

SKIP = 77


def skip(why):
    print(f"skipped: {why}")
    sys.exit(SKIP)


try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
except ImportError:
    skip("python3-selenium is not installed")
try:
    from PIL import Image
except ImportError:
    skip("python3-pil is not installed")

CHROMIUM = shutil.which("chromium")
DRIVER = shutil.which("chromedriver")
if not CHROMIUM or not DRIVER:
    skip("chromium and chromium-driver are not installed")

failures = []
# Experiment names that a bare link would read as a scheme, a query, a fragment or an escape.
URL_NAMES = ["javascript:alert(1)+.5", "a b", "a_b", "a#b", "a?b", "a%b"]


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def make_run(binary, figures, out):
    clip = os.path.join(out, "clip.yaml")
    with open(clip, "w") as f:
        f.write("kind: attitude\ntitle: \"A clip <b>& 'quotes'\"\n"
                "caption: A small animation of a tumbling box.\n"
                "bodies:\n  - {moments: [3, 2, 1], omega: [1, 0.5, -0.7]}\n"
                "frames: 3\nanimation: [mp4, gif]\nanimation_frames: 24\n"
                "animation_fps: 12\nanimation_width: 320\nanimation_height: 180\n")
    strict = os.path.join(out, "strict.yaml")
    with open(os.path.join(figures, "validation-oscillatory.yaml")) as f:
        text = f.read()
    with open(strict, "w") as f:
        lines = [l for l in text.splitlines() if not l.startswith("tolerance:")]
        f.write("\n".join(lines + ["tolerance: 1e-30", ""]))
    named = []
    for name in URL_NAMES:
        named.append(os.path.join(out, name + ".yaml"))
        with open(named[-1], "w") as f:
            f.write("kind: archetypes\nsize: [4, 3]\ndpi: 40\n")
    files = [os.path.join(figures, "fig1-archetypes.yaml"), strict, *named, clip]
    page = os.path.join(out, "site", "index.html")
    r = subprocess.run([binary, "run", *files, "-o", os.path.join(out, "site"),
                        "--html", page, "--quiet"], capture_output=True, text=True)
    check(r.returncode == 3, f"run exits 3 for the failed comparison (got {r.returncode}: "
                             f"{r.stderr.strip()[:300]})")
    check(os.path.exists(page), "the page is written although a comparison failed")
    return page


def browser(width, height):
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--autoplay-policy=no-user-gesture-required", f"--window-size={width},{height}"):
        options.add_argument(a)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    d = webdriver.Chrome(service=Service(DRIVER), options=options)
    d.set_window_size(width, height)
    return d


def ink_fraction(png_bytes, box):
    """The fraction of pixels in box (x0, y0, x1, y1, CSS pixels = device pixels here)
    that are not near white."""
    import io
    img = Image.open(io.BytesIO(png_bytes)).convert("RGB")
    x0, y0, x1, y1 = (max(0, int(v)) for v in box)
    x1, y1 = min(x1, img.width), min(y1, img.height)
    if x1 <= x0 or y1 <= y0:
        return 0.0
    crop = img.crop((x0, y0, x1, y1))
    pixels = list(crop.getdata())
    dark = sum(1 for p in pixels if min(p) < 200)
    return dark / len(pixels)


def check_page(page, width, height):
    d = browser(width, height)
    try:
        d.get("file://" + page)
        errors = [e for e in d.get_log("browser") if e.get("level") == "SEVERE"]
        check(not errors, f"{width}x{height}: no console errors ({errors[:2]})")
        # Images outside <video> (the GIF inside is the fallback of browsers without video).
        images = d.execute_script(
            "return Array.from(document.images).filter(i => !i.closest('video'))"
            ".map(i => [i.getAttribute('src'), i.complete, i.naturalWidth, i.alt]);")
        check(len(images) >= 3, f"{width}x{height}: the figures' images are there ({len(images)})")
        for src, complete, natural, alt in images:
            check(complete and natural > 0, f"{width}x{height}: {src} decodes (naturalWidth "
                                            f"{natural})")
            check(bool(alt), f"{width}x{height}: {src} has alt text")
        # The GIF fallbacks, loaded on their own.
        gifs = d.execute_script(
            "return Array.from(document.querySelectorAll('video img')).map(i => i.src);")
        for src in gifs:
            w = d.execute_async_script(
                "const done = arguments[arguments.length - 1]; const i = new Image();"
                "i.onload = () => done(i.naturalWidth); i.onerror = () => done(-1);"
                "i.src = arguments[0];", src)
            check(w == 320, f"{width}x{height}: the GIF fallback {src} decodes at 320 ({w})")
        # Videos: playable (readyState >= 2) at their size and length.
        videos = d.execute_script("return document.querySelectorAll('video').length;")
        check(videos == 1, f"{width}x{height}: one video ({videos})")
        state = None
        for _ in range(100):
            state = d.execute_script(
                "const v = document.querySelector('video');"
                "return [v.readyState, v.videoWidth, v.videoHeight, v.duration];")
            if state[0] >= 2:
                break
            time.sleep(0.1)
        check(state[0] >= 2, f"{width}x{height}: the video reaches readyState >= 2 ({state})")
        check(state[1] == 320 and state[2] == 180, f"{width}x{height}: the video is 320 x 180")
        check(abs(state[3] - 2.0) < 0.1, f"{width}x{height}: the video lasts 24/12 s ({state[3]})")
        # Every link to a file leads to one.
        links = d.execute_script(
            "return Array.from(document.querySelectorAll('a[href]')).map(a => a.href);")
        for href in links:
            u = urlparse(href)
            if u.scheme == "file" and not u.fragment:
                check(os.path.isfile(unquote(u.path)), f"link {unquote(u.path)} exists")
            elif u.fragment:
                target = u.fragment
                found = d.execute_script("return document.getElementById(arguments[0]) != null;",
                                         target)
                check(found, f"anchor #{target} exists")
        ids = d.execute_script("return Array.from(document.querySelectorAll('[id]'))"
                               ".map(e => e.id);")
        check(len(ids) == len(set(ids)), f"{width}x{height}: the ids are distinct ({len(ids)})")
        # The failed comparison is first, said in words.
        first = d.execute_script(
            "const r = document.querySelector('tbody tr');"
            "return [r.className, r.querySelector('.verdict').textContent];")
        check(first[0] == "failed" and "FAILED" in first[1],
              f"{width}x{height}: the first row is the failure ({first})")
        title = d.execute_script("return document.querySelector('article:last-of-type h3')"
                                 ".textContent;")
        check(title == "A clip <b>& 'quotes'", f"the title shows as typed ({title!r})")
        # Screenshots: ink where the first figure is.
        box = d.execute_script(
            "const i = document.querySelector('article img'); i.scrollIntoView();"
            "const r = i.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom];")
        shot = d.get_screenshot_as_png()
        ratio = d.execute_script("return window.devicePixelRatio;")
        frac = ink_fraction(shot, [v * ratio for v in box])
        check(frac > 0.02, f"{width}x{height}: the screenshot has ink in the figure ({frac:.3f})")
        with open(os.path.join(os.path.dirname(page), f"screenshot-{width}x{height}.png"),
                  "wb") as f:
            f.write(shot)
    finally:
        d.quit()


def check_script_link(page):
    """The JSON link of the figure named like a javascript: URL opens its file."""
    from selenium.common.exceptions import NoAlertPresentException
    d = browser(1280, 800)
    try:
        d.get("file://" + page)
        link = d.execute_script(
            "const a = Array.from(document.querySelectorAll('article .files a'))"
            ".filter(a => a.textContent == 'JSON' &&"
            " a.closest('article').querySelector('h3').textContent == arguments[0]);"
            "return a.length == 1 ? a[0] : null;", URL_NAMES[0])
        check(link is not None, "the JSON link of javascript:alert(1)+.5 is there")
        if link is None:
            return
        link.click()
        time.sleep(0.5)
        try:
            alert = d.switch_to.alert
            check(False, f"clicking it runs no script (an alert says {alert.text!r})")
            alert.accept()
            return
        except NoAlertPresentException:
            check(True, "clicking it runs no script")
        opened = unquote(urlparse(d.current_url).path)
        want = os.path.join(os.path.dirname(page), URL_NAMES[0] + ".json")
        check(opened == want, f"clicking it opens {want} ({opened})")
    finally:
        d.quit()


def main():
    binary, figures = sys.argv[1], sys.argv[2]
    keep = os.environ.get("QUARTIC_KEEP_PAGE")
    out = keep or tempfile.mkdtemp(prefix="quartic-page-")
    try:
        page = make_run(binary, figures, out)
        if os.path.exists(page):
            for w, h in ((1280, 800), (390, 844)):
                check_page(page, w, h)
            check_script_link(page)
    finally:
        if not keep:
            shutil.rmtree(out, ignore_errors=True)
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
