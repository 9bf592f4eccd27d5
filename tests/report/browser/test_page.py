#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The HTML page of a run (run --html), checked in a real browser: headless Chromium
through Selenium, from file://.

    test_page.py QUARTIC_REPORT_BIN FIGURES_DIR [SCREENSHOT_DIR]

It runs quartic-report on a few experiments (one of them failing its tolerance, one with
an MP4 and a GIF and a caption full of scripts, some with names that mean something in a
URL: a scheme, a space, '_', '#', '?', '%') into a temporary directory and copies the
page's directory alone to a fresh one, then checks there that the page loads with no
console error, that every link, image, poster and video resolves to a file of that
directory, that every image decodes, that every video is playable at its size and length,
that no request leaves the directory's file:// URLs and none asks for a GIF while the MP4
plays (Chromium's performance log and the Resource Timing API), that no raw `_{`, `^{` or
bare `_` shows in the visible text, that the ids are distinct, that the failed comparison
is at the top and the passes are folded, that at 390 px the filmstrip scrolls sideways at
a readable height and the page does not, that screenshots at 1280 x 800 and 390 x 844
have ink where the figures are (saved in SCREENSHOT_DIR, default the page's directory),
and that clicking the link of `javascript:alert(1)+.5.yaml`'s JSON opens that file and
runs no script. Exit 77 (skipped) when no browser or Selenium is installed."""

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
                "caption: \"A tumbling box, τ* = κ/Ω_L and e^{Ω0 τ}/2, |c_n| at ω_s/Ω0, "
                "x_{n+1}, eq. (spectral_sep).\"\n"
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


def moved(page, fresh):
    """The page's directory copied alone to `fresh`: the page there."""
    site = os.path.join(fresh, "moved")
    shutil.copytree(os.path.dirname(page), site)
    return os.path.join(site, os.path.basename(page))


def browser(width, height):
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--autoplay-policy=no-user-gesture-required", f"--window-size={width},{height}"):
        options.add_argument(a)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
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


def inside(url, site):
    """The file a file:// URL names, when it is in the directory `site`; None otherwise."""
    u = urlparse(url)
    path = os.path.realpath(unquote(u.path))
    if u.scheme != "file" or not path.startswith(os.path.realpath(site) + os.sep):
        return None
    return path


def requested(d):
    """Every URL the page asked for so far: Chromium's performance log (the network
    domain's requests) and the Resource Timing API."""
    urls = []
    for entry in d.get_log("performance"):
        message = json.loads(entry["message"])["message"]
        if message.get("method") == "Network.requestWillBeSent":
            urls.append(message["params"]["request"]["url"])
    urls += d.execute_script(
        "return performance.getEntriesByType('resource').map(e => e.name);")
    return urls


def check_resources(d, site, tag):
    """Every image, poster, video source and link resolves to a file of `site`."""
    srcs = d.execute_script(
        "return [...Array.from(document.images).map(i => i.src),"
        " ...Array.from(document.querySelectorAll('video')).map(v => v.poster),"
        " ...Array.from(document.querySelectorAll('video source')).map(s => s.src)];")
    links = d.execute_script(
        "return Array.from(document.querySelectorAll('a[href]')).map(a => a.href);")
    check(len(srcs) >= 5 and len(links) > 20, f"{tag}: sources and links ({len(srcs)}, "
                                              f"{len(links)})")
    for url in srcs + links:
        u = urlparse(url)
        if u.scheme == "file" and u.fragment:
            found = d.execute_script("return document.getElementById(arguments[0]) != null;",
                                     unquote(u.fragment))
            check(found, f"{tag}: anchor #{u.fragment} exists")
            continue
        path = inside(url, site)
        check(path is not None and os.path.isfile(path),
              f"{tag}: {url} is a file of the copied directory")


def check_media(d, tag):
    """Images decode, the video plays at its size and length with its poster, and while it
    plays nothing but the directory's files is fetched, no GIF among them."""
    images = d.execute_script(
        "return Array.from(document.images)"
        ".map(i => [i.getAttribute('src'), i.complete, i.naturalWidth, i.alt]);")
    check(len(images) >= 3, f"{tag}: the figures' images are there ({len(images)})")
    for src, complete, natural, alt in images:
        check(complete and natural > 0, f"{tag}: {src} decodes (naturalWidth {natural})")
        check(bool(alt), f"{tag}: {src} has alt text")
    videos = d.execute_script("return document.querySelectorAll('video').length;")
    check(videos == 1, f"{tag}: one video ({videos})")
    check(d.execute_script("return document.querySelector('video').canPlayType('video/mp4');")
          != "", f"{tag}: the browser plays MP4")
    state = None
    for _ in range(100):
        state = d.execute_script(
            "const v = document.querySelector('video');"
            "return [v.readyState, v.videoWidth, v.videoHeight, v.duration];")
        if state[0] >= 2:
            break
        time.sleep(0.1)
    check(state[0] >= 2, f"{tag}: the video reaches readyState >= 2 ({state})")
    check(state[1] == 320 and state[2] == 180, f"{tag}: the video is 320 x 180")
    check(abs(state[3] - 2.0) < 0.1, f"{tag}: the video lasts 24/12 s ({state[3]})")
    played = d.execute_async_script(
        "const done = arguments[arguments.length - 1]; const v = document.querySelector('video');"
        "v.muted = true; v.play().then(() => setTimeout(() => done(v.currentTime), 600),"
        " e => done(String(e)));")
    check(isinstance(played, (int, float)) and played > 0, f"{tag}: the video plays ({played})")
    urls = requested(d)
    check(any(u.endswith(".mp4") for u in urls), f"{tag}: the MP4 is fetched ({len(urls)} URLs)")
    gifs = [u for u in urls if u.lower().endswith(".gif")]
    check(not gifs, f"{tag}: no GIF is fetched while the MP4 plays ({gifs})")
    # data: URLs are the browser's own (its video controls' icons), fetched from nowhere.
    away = [u for u in urls if urlparse(u).scheme not in ("file", "data")]
    check(not away, f"{tag}: no request leaves file:// ({away[:3]})")
    # The poster and the GIF link, loaded on their own (after the log is read).
    for what, url in d.execute_script(
            "return [['poster', document.querySelector('video').poster],"
            " ...Array.from(document.querySelectorAll('a[href$=\".gif\"]'))"
            ".map(a => ['GIF', a.href])];"):
        w = d.execute_async_script(
            "const done = arguments[arguments.length - 1]; const i = new Image();"
            "i.onload = () => done(i.naturalWidth); i.onerror = () => done(-1);"
            "i.src = arguments[0];", url)
        check(w == 320, f"{tag}: the {what} {url} decodes at 320 ({w})")


def check_text(d, tag):
    """The scripts are rendered: no TeX left in what a reader sees (the figures' names,
    file names, aside), the equation named as the paper names it."""
    body = d.execute_script("return document.body.innerText;")
    check("_{" not in body and "^{" not in body, f"{tag}: no raw _{{ or ^{{ in the page")
    shown = d.execute_script(
        "return Array.from(document.querySelectorAll('figcaption, td.case, summary,"
        " p.summary, article h3')).filter(e => !arguments[0].includes(e.textContent))"
        ".map(e => e.innerText);", URL_NAMES)
    bare = [t for t in shown if "_" in t or "^" in t]
    check(len(shown) > 10 and not bare, f"{tag}: no bare _ or ^ in captions, titles and cases "
                                        f"({len(shown)} texts; {bare[:2]})")
    caption = d.execute_script(
        "return document.querySelector('article:last-of-type figcaption').innerHTML;")
    check("Ω<sub>L</sub>" in caption and "e<sup>Ω0 τ</sup>/2" in caption and
          "c<sub>n</sub>" in caption and "ω<sub>s</sub>/Ω0" in caption and
          "x<sub>n+1</sub>" in caption and "Eq. (7)" in caption,
          f"{tag}: the caption's scripts and equation rendered ({caption!r})")


def check_layout(d, width, tag):
    """The failure open at the top, the passes folded; at a phone's width the strip
    scrolls at a readable height and the page itself does not scroll sideways."""
    first = d.execute_script(
        "const r = document.querySelector('tbody tr');"
        "return [r.className, r.querySelector('.verdict').textContent, r.closest('details')];")
    check(first[0] == "failed" and "FAILED" in first[1] and first[2] is None,
          f"{tag}: the first row is the failure, not folded ({first[:2]})")
    folded = d.execute_script(
        "const s = document.querySelector('details'); return s && !s.open &&"
        " s.querySelector('tr.failed') == null && s.querySelectorAll('tbody tr').length;")
    check(bool(folded), f"{tag}: the passes are folded under their summary ({folded})")
    page_w = d.execute_script("return [document.documentElement.scrollWidth, window.innerWidth];")
    check(page_w[0] <= page_w[1], f"{tag}: the page does not scroll sideways ({page_w})")
    strip = d.execute_script(
        "const s = document.querySelector('.strip'); const i = s.querySelector('img');"
        "return [s.scrollWidth, s.clientWidth, i.getBoundingClientRect().height,"
        " i.naturalHeight];")
    if width < 500:
        check(strip[0] > strip[1] and strip[2] >= 0.5 * strip[3] - 1,
              f"{tag}: the filmstrip scrolls sideways at half its height or more ({strip})")
    else:
        check(strip[0] <= strip[1], f"{tag}: the filmstrip fits ({strip})")
    tables = d.execute_script(
        "return Array.from(document.querySelectorAll('table')).map(t => { const s ="
        " t.closest('.table-scroll'); return s != null &&"
        " (s.scrollWidth <= s.clientWidth || getComputedStyle(s).overflowX == 'auto'); });")
    check(all(tables), f"{tag}: every table fits or scrolls ({tables})")


def screenshot(d, shots, width, height, what, selector):
    """A screenshot with `selector` scrolled into view, saved as
    screenshot-WxH-WHAT.png in `shots`; its ink inside the element."""
    box = d.execute_script(
        "const e = document.querySelector(arguments[0]); e.scrollIntoView();"
        "const r = e.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom];",
        selector)
    shot = d.get_screenshot_as_png()
    ratio = d.execute_script("return window.devicePixelRatio;")
    name = os.path.join(shots, f"screenshot-{width}x{height}-{what}.png")
    with open(name, "wb") as f:
        f.write(shot)
    print(f"     saved {name}")
    return ink_fraction(shot, [v * ratio for v in box])


def check_page(page, width, height, shots):
    tag = f"{width}x{height}"
    site = os.path.dirname(page)
    d = browser(width, height)
    try:
        d.get("file://" + page)
        errors = [e for e in d.get_log("browser") if e.get("level") == "SEVERE"]
        check(not errors, f"{tag}: no console errors ({errors[:2]})")
        check_media(d, tag)
        check_resources(d, site, tag)
        check_text(d, tag)
        check_layout(d, width, tag)
        ids = d.execute_script("return Array.from(document.querySelectorAll('[id]'))"
                               ".map(e => e.id);")
        check(len(ids) == len(set(ids)), f"{tag}: the ids are distinct ({len(ids)})")
        title = d.execute_script("return document.querySelector('article:last-of-type h3')"
                                 ".textContent;")
        check(title == "A clip <b>& 'quotes'", f"the title shows as typed ({title!r})")
        screenshot(d, shots, width, height, "top", "h1")
        frac = screenshot(d, shots, width, height, "figure", "article img")
        check(frac > 0.02, f"{tag}: the screenshot has ink in the figure ({frac:.3f})")
        frac = screenshot(d, shots, width, height, "strip", ".strip img")
        check(frac > 0.02, f"{tag}: the screenshot has ink in the filmstrip ({frac:.3f})")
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
    fresh = tempfile.mkdtemp(prefix="quartic-page-moved-")
    try:
        page = make_run(binary, figures, out)
        if os.path.exists(page):
            page = moved(page, fresh)
            shots = sys.argv[3] if len(sys.argv) > 3 else os.path.dirname(page)
            os.makedirs(shots, exist_ok=True)
            for w, h in ((1280, 800), (390, 844)):
                check_page(page, w, h, shots)
            check_script_link(page)
    finally:
        shutil.rmtree(fresh, ignore_errors=True)
        if not keep:
            shutil.rmtree(out, ignore_errors=True)
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
