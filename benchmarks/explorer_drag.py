"""Benchmark: the explorer while a slider is dragged (issue 27, item 2), in headless Chromium.

Starts ``flightdyn serve --port 0`` (127.0.0.1 only, its worker processes as a user gets them) and opens the
Analysis tab. Each repetition drags the altitude slider with the mouse across 8 steps of about 100 ms (a slow,
deliberate drag, as in front of a class), releases it, and measures, from the release:

- **table**: until the trim table shows the released altitude;
- **responses**: until both wind-shear response plots are drawn for the released condition and the page is idle.

Interleaved with each drag, the same wait after a single keyboard step of the slider (one new condition, no drag
before it): the ratio of the two says what a drag costs beyond one change (1 when superseded requests cost
nothing). It also counts the requests the page sent during the drag, by route, and the error states shown (a
handling or trim card saying « error » while nothing failed). The drags alternate between two stretches of the
slider so that no condition repeats within one run (the page's cache would answer it). Best of N and the median are
printed. Figures are reported in BENCHMARKS.md; no time is asserted anywhere.

Usage: ``python benchmarks/explorer_drag.py [--smoke] [--repeat N]``
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from web_load import start_server, stop_server  # noqa: E402

CHROMIUM = "/usr/bin/chromium"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run"]
STEPS = 8
STEP_MS = 100


def wait_shown(page, released: float) -> tuple[float, float]:
    """Seconds from ``released`` until the trim table, then both response charts, show the slider's condition."""
    target = float(page.input_value("#altitude-range"))
    page.wait_for_function("h => Number(document.getElementById('trim-altitude').dataset.value) === h", arg=target,
                           timeout=60_000)
    table = time.perf_counter() - released
    page.wait_for_function("""h => document.body.dataset.busy === '0'
        && ['resp-long', 'resp-short'].every((id) => { const d = document.getElementById(id);
             return d.data && d.data.length && (d.dataset.shows === undefined || Number(JSON.parse(d.dataset.shows).altitude) === h); })""",
                           arg=target, timeout=60_000)
    return table, time.perf_counter() - released


def step_once(page) -> float:
    """One keyboard step of the altitude slider: seconds until its responses are shown."""
    page.focus("#altitude-range")
    page.keyboard.press("ArrowLeft")
    return wait_shown(page, time.perf_counter())[1]


def drag_once(page, start_frac: float, end_frac: float) -> dict:
    """One 8-step drag of the altitude slider from ``start_frac`` to ``end_frac`` of its width; timings from release."""
    box = page.locator("#altitude-range").bounding_box()
    y = box["y"] + box["height"] / 2
    x0, x1 = box["x"] + start_frac * box["width"], box["x"] + end_frac * box["width"]
    page.evaluate("window.__requests = []")
    page.mouse.move(x0, y)
    page.mouse.down()
    for k in range(1, STEPS + 1):
        page.mouse.move(x0 + (x1 - x0) * k / STEPS, y)
        page.wait_for_timeout(STEP_MS)
    during = page.evaluate("window.__requests.slice()")
    page.mouse.up()
    released = time.perf_counter()
    target = float(page.input_value("#altitude-range"))
    table, responses = wait_shown(page, released)
    errors = page.evaluate("""() => ['hq-overall', 'trim-status'].filter((id) =>
        document.getElementById(id).dataset.value === 'error').length""")
    routes = {}
    for url in during:
        route = url.split("?")[0]
        routes[route] = routes.get(route, 0) + 1
    return {"table_s": table, "responses_s": responses, "errors": errors, "during": routes, "altitude": target}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true", help="one drag")
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    from playwright.sync_api import sync_playwright

    proc, port = start_server()
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
            page = browser.new_page(viewport={"width": 1440, "height": 1000})
            page.add_init_script("""(() => { const f = window.fetch; window.__requests = [];
                window.fetch = (url, opts) => { window.__requests.push(String(url)); return f(url, opts); }; })()""")
            page.goto(f"http://127.0.0.1:{port}/?tab=analysis&lang=fr")
            page.wait_for_selector('body[data-ready="1"][data-busy="0"]', state="attached", timeout=120_000)
            page.wait_for_selector("#resp-long .main-svg", timeout=120_000)
            runs = []
            n = 1 if args.smoke else args.repeat
            stretches = [(0.30 + 0.02 * k, 0.55 + 0.02 * k) if k % 2 == 0 else (0.75 - 0.02 * k, 0.50 - 0.02 * k)
                         for k in range(n)]
            steps = []
            for a, b in stretches:  # interleaved: a drag, then one step
                runs.append(drag_once(page, a, b))
                page.wait_for_timeout(300)
                steps.append(step_once(page))
                page.wait_for_timeout(300)
            browser.close()
    finally:
        stop_server(proc)
    print(f"machine: {os.cpu_count()} CPUs; {STEPS}-step drag of the altitude slider, {STEP_MS} ms a step; {len(runs)} drags")
    for r in runs:
        print(f"  to {r['altitude']:7.0f} m: table {r['table_s']:.3f} s, responses {r['responses_s']:.3f} s after release; "
              f"errors shown {r['errors']}; requests during the drag {r['during']}")
    table = [r["table_s"] for r in runs]
    resp = [r["responses_s"] for r in runs]
    print(f"table after release: best {min(table):.3f} s, median {statistics.median(table):.3f} s")
    print(f"responses after release: best {min(resp):.3f} s, median {statistics.median(resp):.3f} s")
    print(f"responses after one step: best {min(steps):.3f} s, median {statistics.median(steps):.3f} s")
    print(f"ratio drag/step (median): {statistics.median(resp) / statistics.median(steps):.2f}")
    print(f"error states shown: {sum(r['errors'] for r in runs)}")


if __name__ == "__main__":
    main()
