"""End to end in a real headless browser: Debian's chromium driven by Playwright against `flightdyn serve`.

The server runs in a thread on a free loopback port. The tests open shared links (the view in the
query string), move a slider with the keyboard, type values, switch the language, and check that
the page shows the API's numbers (read from each number's ``data-value``, and from its text as the
page writes it in French or English), that a French page has no English label, that the URL follows
every input, that the pole table has one row per mode, and that the turn tab's aircraft limits are
``flightdyn turn --aircraft … --json``'s. Screenshots of the four tabs in French go to
``tests/artifacts/`` (not committed). Without /usr/bin/chromium the tests are skipped, unless the
environment variable CI is set: then they fail.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import re
import threading
import time
from pathlib import Path
from urllib.parse import parse_qs, urlencode, urlparse

import pytest

import flightdyn as fd
from flightdyn.cli import main as cli_main

pytestmark = pytest.mark.slow

CHROMIUM = Path("/usr/bin/chromium")
ARTIFACTS = Path(__file__).resolve().parent / "artifacts"
#: Flags for chromium headless as root on this machine (a fresh profile comes from Playwright).
#: ``--process-per-site``: the pages of one browsing context share one renderer process, so a page after the
#: first finds plotly.js compiled by the one before (a fresh renderer spends about 1.5 s compiling it on a
#: 2-core machine, most of a page load): the tests open their pages in a context kept per module.
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--process-per-site"]
TIMEOUT_MS = 30_000
#: English words that must not appear in a French page (whole words, any case). Words that are
#: also French ("mode", "gain", "altitude", "Mach", "case", "minimum") are left out.
ENGLISH = ["aircraft", "handling", "category", "static margin", "mass", "wind", "shear", "analysis",
           "feedback", "envelope", "turn", "trim", "trimmed", "angle of attack", "stabiliser", "throttle", "airspeed",
           "lift", "residual", "level", "short period", "phugoid", "eigenvalue", "eigenvalues", "period", "damping",
           "frequency", "open loop", "closed loop", "loop", "target", "rule", "rules", "exact", "error", "bank",
           "radius", "rate", "load factor", "half turn", "limited by", "thrust", "stall", "not assessed", "worse",
           "no equilibrium", "computing", "copy", "link", "language", "download", "zoom in", "zoom out", "reset",
           "autoscale", "time", "real part", "imaginary", "non-linear", "linear", "current point", "value", "unit",
           "meant for", "outside", "given", "the", "of", "with", "and", "at", "from", "steepest", "gravity", "speed",
           "first", "second", "band", "criterion", "states", "pole map", "response", "plot"]
#: Command lines quoted in the notes (identifiers, not English text).
COMMAND = re.compile(r"flightdyn [a-z]+( --[a-z-]+)*")


def _unavailable(reason: str):
    if os.environ.get("CI"):
        pytest.fail(f"{reason}; CI is set, so the browser test must run (install Debian's chromium package)")
    pytest.skip(reason)


@contextlib.contextmanager
def serving():
    """The explorer served in a thread on a free loopback port: its URL."""
    import uvicorn

    from flightdyn.cli.serve import bind
    from flightdyn.web import create_app

    sock = bind("127.0.0.1", 0)
    port = sock.getsockname()[1]
    config = uvicorn.Config(create_app(), log_level="warning", access_log=False)
    srv = uvicorn.Server(config)
    thread = threading.Thread(target=srv.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    deadline = time.monotonic() + 20
    while not srv.started:
        if time.monotonic() > deadline or not thread.is_alive():
            pytest.fail("the explorer did not start within 20 s")
        time.sleep(0.05)
    try:
        yield f"http://127.0.0.1:{port}"
    finally:
        srv.should_exit = True
        thread.join(timeout=10)
        sock.close()


@pytest.fixture(scope="module")
def server():
    with serving() as url:
        yield url


@pytest.fixture(scope="module")
def browser():
    if not CHROMIUM.exists():
        _unavailable(f"{CHROMIUM} is missing (apt-get install chromium)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        _unavailable("the playwright python package is not installed")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_FLAGS)
        yield b
        b.close()


def kept_context(browser, server, **options):
    """A browsing context whose pages share one renderer process (see :data:`CHROMIUM_FLAGS`): a page of the
    explorer stays open in it, so that the process, and plotly.js compiled in it, outlive each test's page.
    The explorer keeps nothing in the browser (no cookie, no storage): a test's page starts as a fresh one would."""
    ctx = browser.new_context(**options)
    keeper = ctx.new_page()
    keeper.goto(server + "/?tab=turn")
    keeper.wait_for_selector('body[data-ready="1"]', state="attached", timeout=TIMEOUT_MS)
    return ctx


@pytest.fixture(scope="module")
def context(browser, server):
    """An English-speaking browsing context, one per module (:func:`kept_context`)."""
    ctx = kept_context(browser, server, viewport={"width": 1500, "height": 1100}, locale="en-GB", accept_downloads=True)
    yield ctx
    ctx.close()


@pytest.fixture()
def page(context, server):
    """A page in an English-speaking browser that records errors and remote requests."""
    pg = context.new_page()
    pg.problems = []
    pg.on("pageerror", lambda exc: pg.problems.append(f"page error: {exc}"))
    pg.on("console", lambda msg: pg.problems.append(f"console {msg.type}: {msg.text}") if msg.type == "error" else None)
    pg.on("request", lambda req: pg.problems.append(f"remote request {req.url}")
          if not req.url.startswith((server, "data:", "blob:")) else None)
    yield pg
    problems = list(pg.problems)
    pg.close()
    assert not problems, problems


def api(base: str, path: str, **params):
    import httpx

    r = httpx.get(base + path, params=params, timeout=60)
    assert r.status_code == 200, r.text
    return r.json()


def value(page, selector: str) -> float:
    return float(page.get_attribute(selector, "data-value"))


def text(page, selector: str) -> str:
    return page.inner_text(selector).strip()


def shown(page, selector: str) -> float:
    """The number as the page writes it (French: 70 534,5; English: 70,534.5), read back."""
    s = text(page, selector).replace("\u202f", "").replace("\u00a0", "").replace(" ", "").replace("\u2212", "-")
    return float(s.replace(",", ".") if page.evaluate("I18N.lang") == "fr" else s.replace(",", ""))


def idle(page):
    page.wait_for_selector('body[data-busy="0"]', state="attached", timeout=TIMEOUT_MS)


def wait_value(page, selector: str, expected: float):
    """Wait until the element's data-value is the number ``expected`` (the page shows the new answer)."""
    deadline = time.monotonic() + TIMEOUT_MS / 1000
    while True:
        raw = page.get_attribute(selector, "data-value")
        if raw and float(raw) == expected:
            return
        if time.monotonic() > deadline:
            raise AssertionError(f"{selector} shows {raw!r}, not {expected!r}")
        page.wait_for_timeout(50)


def query(page) -> dict:
    return {k: v[0] for k, v in parse_qs(urlparse(page.url).query).items()}


def open_view(page, server, **params):
    page.goto(server + "/?" + urlencode(params))
    page.wait_for_selector('body[data-ready="1"][data-busy="0"]', state="attached", timeout=TIMEOUT_MS)


def check_trim_shown(page, rec: dict):
    """The trim card shows exactly the API's numbers (data-value), written to the digits shown."""
    for sel, key, digits in (("#trim-alpha", "alpha_deg", 4), ("#trim-dphr", "dphr_deg", 4), ("#trim-dth", "dth", 4),
                             ("#trim-va", "va_mps", 2), ("#trim-altitude", "altitude_m", 1), ("#trim-mach", "mach", 4),
                             ("#trim-cl", "cl", 4), ("#trim-mass", "mass_kg", 0)):
        assert value(page, sel) == rec[key], (sel, key)
        assert shown(page, sel) == pytest.approx(rec[key], abs=0.51 * 10 ** -digits), (sel, key)
    assert page.get_attribute("#trim-status", "data-value") == rec["status"]


def visible_words(page) -> str:
    """Every text a reader meets: the page's text, the charts' SVG text, tooltips and placeholders."""
    return page.evaluate("""() => {
        const parts = [document.body.innerText, document.title];
        for (const el of document.querySelectorAll('svg text')) parts.push(el.textContent);
        for (const el of document.querySelectorAll('[title], [data-title], [placeholder], [aria-label]')) {
            if (el.offsetParent === null && el.tagName !== 'OPTION') continue;
            parts.push(el.getAttribute('title') || '', el.getAttribute('data-title') || '',
                       el.getAttribute('placeholder') || '', el.getAttribute('aria-label') || '');
        }
        return parts.join('\\n');
    }""")


SHARED = {"aircraft": "B737-800", "altitude": "6000", "mach": "0.6", "static_margin": "1", "mass_coeff": "1",
          "category": "B", "w_h": "3", "sp_zeta": "0.8", "ph_zeta_min": "0.4"}
COND = {k: SHARED[k] for k in ("aircraft", "altitude", "mach", "static_margin", "mass_coeff")}


def test_french_session_has_no_english_label(page, server):
    ARTIFACTS.mkdir(exist_ok=True)
    for tab in ("analysis", "feedback", "envelope", "turn", "modes"):
        open_view(page, server, tab=tab, lang="fr")
        assert page.get_attribute("html", "lang") == "fr"
        assert page.is_visible(f"#panel-{tab}")
        if tab == "analysis":
            page.wait_for_selector("#resp-long .main-svg", timeout=TIMEOUT_MS)
        words = COMMAND.sub("", visible_words(page))
        found = sorted({w for w in ENGLISH if re.search(rf"(?<![\w-]){re.escape(w)}(?![\w-])", words, re.IGNORECASE)})
        assert not found, (tab, found)
        assert "Analyse" in words and "Virage" in words and "Domaine de vol" in words
        page.screenshot(path=str(ARTIFACTS / f"explorer_fr_{tab}.png"), full_page=True)
    # French numbers: decimal comma, typographic minus.
    open_view(page, server, tab="analysis", lang="fr", **COND)
    dphr = text(page, "#trim-dphr")
    assert "," in dphr and dphr.startswith("\u2212") and "." not in dphr
    # The same view in English has none of the French labels.
    page.select_option("#lang", "en")
    idle(page)
    assert page.get_attribute("html", "lang") == "en" and query(page)["lang"] == "en"
    assert "Trim" in page.inner_text("#trim-card") and "Équilibre" not in page.inner_text("body")


def test_language_defaults_to_the_browsers(browser, server):
    context = browser.new_context(locale="fr-FR")
    pg = context.new_page()
    try:
        pg.goto(server + "/?tab=turn")
        pg.wait_for_selector('body[data-ready="1"]', state="attached", timeout=TIMEOUT_MS)
        assert pg.get_attribute("html", "lang") == "fr" and query(pg)["lang"] == "fr"
        assert pg.inner_text("#tab-btn-turn") == "Virage"
    finally:
        context.close()


def test_shared_links_restore_every_input_and_show_the_api_numbers(page, server):
    # Feedback tab: every input back, the gains and the closed-loop levels of the API.
    open_view(page, server, tab="feedback", lang="en", **SHARED)
    page.wait_for_selector("#fb-k-0[data-value]", state="attached", timeout=TIMEOUT_MS)
    idle(page)
    assert page.is_visible("#panel-feedback") and not page.is_visible("#panel-analysis")
    for name in ("altitude", "mach", "static_margin", "mass_coeff", "w_h"):
        assert page.input_value(f"#{name}-text") == SHARED[name], name
    assert page.input_value("#aircraft") == "B737-800" and page.input_value("#category") == "B"
    assert page.input_value("#fb-sp-zeta") == "0.8" and page.input_value("#fb-ph-zeta-min") == "0.4"
    assert page.input_value("#fb-sp-wn") == ""
    fb = api(server, "/api/feedback", **SHARED, responses="false")
    assert [value(page, f"#fb-k-{i}") for i in range(4)] == fb["K"]
    table = api(server, "/api/handling_table", **COND, category="B", sp_zeta="0.8", ph_zeta_min="0.4", closed_loop="true")
    cell = page.locator('#fb-hq-table td[data-key="closed-A5"][data-level]').last
    assert int(cell.get_attribute("data-level")) == table["overall"]["closed_loop"]
    assert int(page.get_attribute("#fb-hq-overall", "data-value")) == table["overall"]["closed_loop"]
    level = table["overall"]["closed_loop"]
    colour = api(server, "/api/palette")["level"][str(level)].lstrip("#")
    rgb = "rgb({}, {}, {})".format(*(int(colour[i:i + 2], 16) for i in (0, 2, 4)))
    assert page.eval_on_selector("#fb-hq-overall", "e => getComputedStyle(e).backgroundColor") == rgb
    assert page.get_attribute("#fb-level", "data-value") == str(table["overall"]["closed_loop"])
    assert query(page) == {**SHARED, "tab": "feedback", "lang": "en", "story": "overview", "speed": "180", "bank": "27"}

    # Analysis tab: the trim, modes and handling table of the API.
    open_view(page, server, tab="analysis", lang="en", **SHARED)
    page.wait_for_selector('#trim-alpha[data-value]:not([data-value=""])', timeout=TIMEOUT_MS)
    idle(page)
    rec = api(server, "/api/modes", **COND)
    check_trim_shown(page, rec)
    tr = fd.trim("B737-800", altitude=6000, mach=0.6, static_margin=1, mass_coeff=1)
    assert rec["alpha_rad"] == tr.alpha
    hq = api(server, "/api/handling_table", **COND, category="B")
    assert int(page.get_attribute("#hq-overall", "data-value")) == hq["overall"]["open_loop"]
    cap = page.locator('#hq-table td[data-key="open-A4"][data-value]').nth(2)
    assert float(cap.get_attribute("data-value")) == hq["columns"][0]["values"]["cap"]
    rows = page.locator("#mode-table tbody tr")
    assert rows.count() == 3
    assert float(rows.nth(0).locator("td").nth(3).get_attribute("data-value")) == rec["short_period"]["wn_radps"]
    assert float(rows.nth(2).locator("td").nth(5).get_attribute("data-value")) == rec["phugoid_a5"]["period_s"]
    page.wait_for_selector("#resp-long .main-svg", timeout=TIMEOUT_MS)

    # Envelope tab: the counts of the API at the link's configuration.
    open_view(page, server, tab="envelope", lang="fr", **SHARED)
    page.wait_for_selector("#env-counts[data-value]", state="attached", timeout=TIMEOUT_MS)
    env = api(server, "/api/envelope", aircraft="B737-800", static_margin="1", mass_coeff="1", category="B")
    assert json.loads(page.get_attribute("#env-counts", "data-value")) == env["counts"]
    # The maps and badges take their colours from /api/palette (flightdyn.core.palette), nowhere else.
    pal = api(server, "/api/palette")
    scale = page.evaluate("() => document.getElementById('env-status').data[0].colorscale")
    assert [c for _, c in scale[::2]] == list(pal["status"].values())
    scale = page.evaluate("() => document.getElementById('env-level').data[0].colorscale")
    assert [c for _, c in scale[::2]] == [pal["level"][str(k)] for k in range(5)]

    # Turn tab: the two quantities of the link (in its order) and the exact values.
    open_view(page, server, tab="turn", lang="fr", **COND, radius="1.5", speed="220")
    page.wait_for_selector('#turn-bank[data-value]:not([data-value=""])', state="attached", timeout=TIMEOUT_MS)
    assert page.input_value("#turn-q1") == "radius" and page.input_value("#turn-v1") == "1,5"  # the French page's box
    assert page.input_value("#turn-q2") == "speed" and page.input_value("#turn-v2") == "220"
    turn = api(server, "/api/turn", radius="1.5", speed="220")
    assert value(page, "#turn-bank") == turn["bank_deg"]
    assert shown(page, "#turn-bank") == pytest.approx(turn["bank_deg"], abs=0.0051)
    exact = fd.level_turn_aviation(speed_kt=220, radius_nm=1.5)
    assert value(page, "#turn-radius-m") == pytest.approx(exact.radius, rel=1e-12)


def test_changing_inputs_updates_the_url_without_reloading(page, server):
    open_view(page, server, lang="en")
    page.wait_for_selector('#trim-alpha[data-value]:not([data-value=""])', timeout=TIMEOUT_MS)
    page.evaluate("window.__same_page = true")
    page.focus("#altitude-range")
    for _ in range(20):
        page.keyboard.press("ArrowRight")
    wait_value(page, "#trim-altitude", 9000.0)
    idle(page)
    assert query(page)["altitude"] == "9000"
    check_trim_shown(page, api(server, "/api/modes", aircraft="A320", altitude="9000", mach="0.7", static_margin="0.2",
                                mass_coeff="0.5"))
    page.fill("#mach-text", "M0.75")
    page.press("#mach-text", "Enter")
    wait_value(page, "#trim-mach", 0.75)
    assert query(page)["mach"] == "M0.75"
    page.select_option("#aircraft", "A321")
    page.select_option("#category", "C")
    page.click("#tab-btn-feedback")
    page.fill("#fb-sp-wn", "1.4")
    page.click("#tab-btn-turn")
    page.select_option("#turn-q2", "rate")
    page.fill("#turn-v2", "180")
    page.select_option("#slides-story", "fleet")
    assert query(page)["story"] == "fleet"
    page.select_option("#lang", "fr")
    q = query(page)
    assert q == {"tab": "turn", "aircraft": "A321", "altitude": "9000", "mach": "M0.75", "static_margin": "0.2",
                 "mass_coeff": "0.5", "w_h": "2", "category": "C", "sp_zeta": "0.7", "sp_wn": "1.4", "ph_zeta_min": "0.5",
                 "speed": "180", "rate": "180", "story": "fleet", "lang": "fr"}
    assert page.evaluate("window.__same_page") is True
    # The copied link is this URL; opened afresh it restores the same inputs.
    page.click("#copy-link")
    page.wait_for_selector("#copy-done[data-url]", state="attached", timeout=TIMEOUT_MS)
    link = page.get_attribute("#copy-done", "data-url")
    assert link == page.url
    page.goto(link)
    page.wait_for_selector('body[data-ready="1"][data-busy="0"]', state="attached", timeout=TIMEOUT_MS)
    assert page.input_value("#fb-sp-wn") == "1,4" and page.input_value("#turn-q2") == "rate"  # French boxes, French numbers
    assert page.input_value("#aircraft") == "A321" and page.input_value("#mach-text") == "M0.75"
    assert page.evaluate("window.__same_page") is None


def test_a_french_page_reads_decimal_commas_and_writes_them_in_its_boxes(page, server):
    """Typed on a French page, « 0,78 » is Mach 0.78 (issue 27, item 3): the API's number, the URL's dot; the boxes
    show the page's numbers (« 0,7 », « 9,80665 »), and switching to English writes them with a point."""
    open_view(page, server, tab="analysis", lang="fr")
    assert page.input_value("#mach-text") == "0,7" and page.input_value("#fb-sp-zeta") == "0,7"
    page.fill("#mach-text", "0,78")
    page.press("#mach-text", "Enter")
    wait_value(page, "#trim-mach", 0.78)
    assert query(page)["mach"] == "0.78" and not page.is_visible("#mach-text.bad")
    page.fill("#static_margin-text", "\u22120,05")  # the typographic minus of the French page
    page.press("#static_margin-text", "Enter")
    idle(page)
    assert query(page)["static_margin"] == "-0.05"
    rec = api(server, "/api/modes", aircraft="A320", altitude="8000", mach="0.78", static_margin="-0.05", mass_coeff="0.5")
    wait_value(page, "#trim-alpha", rec["alpha_deg"])
    page.click("#tab-btn-turn")
    assert page.input_value("#turn-g") == "9,80665"
    page.fill("#turn-v1", "180,5")
    idle(page)
    assert query(page)["speed"] == "180.5"
    page.select_option("#lang", "en")
    assert page.input_value("#mach-text") == "0.78" and page.input_value("#turn-v1") == "180.5"


#: Values each form refuses, the box, the element that says why, and words of the French message (its label,
#: the value as typed, what is allowed, written by the page from the error's code and parameters).
REFUSED_IN_FRENCH = [
    ("turn", "#turn-v2", "95", "#turn-error", ["inclinaison (°)", "« 95 »", "entre 0 et 90° (exclus)"]),
    ("turn", "#turn-v1", "\u22123", "#turn-error", ["vitesse vraie (kt)", "« -3 »", "0,5 et de moins de 1000 kt"]),
    ("turn", "#turn-g", "0", "#turn-error", ["pesanteur g (m/s²)", "« 0 »", "moins de 100 m/s²"]),
    ("feedback", "#fb-sp-zeta", "5", "#fb-error", ["ζ_sp visé", "« 5 »", "catégorie B", "0,3 à 2, sauf 1"]),
    ("feedback", "#fb-ph-zeta-min", "2", "#fb-error", ["« 2 »", "0,04 à 0,9"]),
    ("feedback", "#fb-sp-wn", "\u22121", "#fb-error", ["« -1 »", "plus de 0 rad/s"]),
]


def _said(page, where: str, *, empty: bool = False) -> str:
    """The text of ``where`` once it has one (or, ``empty=True``, once it has none): the page's policy runs no
    evaluated string, so it is polled from here."""
    deadline = time.monotonic() + TIMEOUT_MS / 1000
    while bool(page.inner_text(where).strip()) == empty and time.monotonic() < deadline:
        page.wait_for_timeout(100)
    return page.inner_text(where).replace("\u202f", " ").replace("\u00a0", " ")


def test_a_refused_form_value_is_said_in_french(page, server):
    """Issue 27, item 3: a value the model refuses in the turn or the feedback form is named by its box's label
    and explained in the page's language (the server sends a code and parameters, never only English). Each
    box of :data:`REFUSED_IN_FRENCH` in turn, on one page of its tab, given its value back after."""
    problems = []
    for tab in dict.fromkeys(case[0] for case in REFUSED_IN_FRENCH):
        open_view(page, server, tab=tab, lang="fr")
        for _tab, box, typed, where, words in (case for case in REFUSED_IN_FRENCH if case[0] == tab):
            before = page.input_value(box)
            page.fill(box, typed)
            said = _said(page, where)
            problems += [(box, word, said) for word in words if word not in said]
            if re.search(r"\b(allowed|outside|must|give)\b", said):
                problems.append((box, "English", said))
            page.fill(box, before)
            assert not _said(page, where, empty=True).strip(), (box, "the message stays once the value is valid")
    assert not problems, problems
    refused = "console error: Failed to load resource: the server responded with a status of 422"  # Chromium's own log
    page.problems[:] = [p for p in page.problems if not p.startswith(refused)]


def test_a_refused_custom_aircraft_is_said_in_french(page, server):
    """Issue 27, item 3: a custom aircraft whose field the model refuses is explained in the page's language."""
    open_view(page, server, tab="analysis", lang="fr")
    page.select_option("#aircraft", "__custom__")
    record = json.loads(page.input_value("#custom-aircraft")) | {"wing_area_m2": -1.0}
    page.fill("#custom-aircraft", json.dumps(record))
    page.click("#custom-apply")
    deadline = time.monotonic() + TIMEOUT_MS / 1000
    while "wing_area_m2" not in page.inner_text("#trim-note") and time.monotonic() < deadline:
        page.wait_for_timeout(100)
    said = page.inner_text("#trim-note").replace("\u202f", " ").replace("\u00a0", " ")
    assert "Le champ « wing_area_m2 » = -1 de l'avion personnalisé est hors de l'intervalle plausible [5 ; 1000]" in said
    idle(page)  # every request of the condition answered (each refused the same way)
    refused = "console error: Failed to load resource: the server responded with a status of 422"  # Chromium's own log
    page.problems[:] = [p for p in page.problems if not p.startswith(refused)]


def test_pole_table_has_one_row_per_mode(page, server):
    open_view(page, server, tab="feedback", lang="en", **COND)
    page.wait_for_selector("#fb-poles tbody tr", timeout=TIMEOUT_MS)
    idle(page)
    fb = api(server, "/api/feedback", **COND, category="B", sp_zeta="0.7", ph_zeta_min="0.5", responses="false")
    rows = page.locator("#fb-poles tbody tr")
    # target, open loop (A4, 5 states), closed loop (A4, 5 states): two modes each.
    assert rows.count() == 10
    pairs = {}
    for i in range(rows.count()):
        cells = rows.nth(i).locator("td")
        loop, mode = cells.nth(0).get_attribute("data-key"), cells.nth(1).get_attribute("data-key")
        pairs.setdefault(loop, []).append(mode)
        eig = cells.nth(2).inner_text()
        assert eig.count("±") == 1 and "−" not in eig.split("±")[1], eig
        re_, im = json.loads(cells.nth(2).get_attribute("data-value"))
        wn = float(cells.nth(3).get_attribute("data-value"))
        assert wn == pytest.approx(math.hypot(re_, im), rel=1e-12)
        assert float(cells.nth(5).get_attribute("data-value")) == pytest.approx(2 * math.pi / im, rel=1e-12)
    assert all(sorted(v) == ["phugoid", "short_period"] for v in pairs.values()) and len(pairs) == 5
    for loop, key in (("target-A4", "target_poles"), ("open-A4", "open_loop_eigenvalues"),
                      ("closed-A4", "closed_loop_eigenvalues")):
        upper = sorted((re_, im) for re_, im in fb[key] if im > 0)
        got = sorted(tuple(json.loads(rows.nth(i).locator("td").nth(2).get_attribute("data-value")))
                     for i in range(rows.count()) if rows.nth(i).locator("td").nth(0).get_attribute("data-key") == loop)
        assert len(got) == len(upper) == 2, loop
        assert [x for pair in got for x in pair] == pytest.approx([x for pair in upper for x in pair], rel=1e-9), loop
    text_gain = text(page, "#fb-k-0")
    assert "× 10" in text_gain and page.inner_text("#fb-gains").count("rad·s/m") == 1


def test_turn_tab_limits_are_the_command_lines(page, server, capsys):
    open_view(page, server, tab="turn", lang="fr", **COND)
    page.wait_for_selector('#limits-table [data-key="max_bank_deg"]', state="attached", timeout=TIMEOUT_MS)
    capsys.readouterr()
    assert cli_main(["turn", "--aircraft", "B737-800", "--altitude", "6000", "--mach", "0.6", "--static-margin", "1",
                     "--mass-coeff", "1", "--json"]) == 0
    cli = json.loads(capsys.readouterr().out)
    keys = page.eval_on_selector_all("#limits-table [data-key]", "els => els.map(e => [e.dataset.key, e.dataset.value])")
    assert len(keys) >= 12
    for key, raw in keys:
        expected = cli[key]
        if isinstance(expected, float):
            assert float(raw) == expected, key
        else:
            assert raw == str(expected), key
    assert {"max_bank_deg", "limited_by", "min_radius_nm", "max_rate_deg_per_s", "max_load_factor"} <= {k for k, _ in keys}
    assert page.get_attribute("#limits-by", "data-value") == cli["limited_by"]
    if cli["limited_by"] == "thrust":  # the badge writes δ_th with its subscript, as the table does
        assert "<sub>th</sub>" in page.inner_html("#limits-by") and "_" not in page.inner_text("#limits-by")
    # The rules of thumb: the error only inside each rule's domain (180 kt, 27°: all inside; 300 kt: none).
    rows = page.locator("#turn-rules tbody tr")
    assert rows.count() > 0 and page.locator("#turn-rules tbody tr.outside").count() == 0
    page.fill("#turn-v1", "300")
    page.wait_for_selector("#turn-rules tbody tr.outside", timeout=TIMEOUT_MS)
    idle(page)
    assert page.locator("#turn-rules tbody tr.inside").count() == 0
    assert "hors de son domaine" in page.inner_text("#turn-rules")


def test_exports(page, server):
    open_view(page, server, tab="analysis", lang="en", **COND)
    page.wait_for_selector("#pole-map .main-svg", timeout=TIMEOUT_MS)
    idle(page)
    with page.expect_download() as dl:
        page.click('[data-export-table="mode-table"] button')
    rows = Path(dl.value.path()).read_text(encoding="utf-8-sig").strip().splitlines()
    rec = api(server, "/api/modes", **COND)
    assert len(rows) == 4 and rows[0].startswith("mode,model,eigenvalue")
    assert str(rec["short_period"]["wn_radps"]) in rows[1]
    with page.expect_download() as dl:
        page.click('[data-export-plot="pole-map"] button[data-kind="png"]')
    assert Path(dl.value.path()).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    page.wait_for_selector("#resp-long .main-svg", timeout=TIMEOUT_MS)
    idle(page)
    with page.expect_download() as dl:
        page.click('[data-export-plot="resp-long"] button[data-kind="csv"]')
    lines = Path(dl.value.path()).read_text(encoding="utf-8-sig").strip().splitlines()
    sim = api(server, "/api/simulate", **COND, w_h="2", duration="240")
    assert lines[0] == "series,panel,x,y"
    assert len(lines) - 1 == sum(len(r["time_s"]) for r in sim["runs"]) * 4


def test_trim_card_shows_the_real_envelope_flag(page, server):
    """Inside the real envelope at 8000 m, M 0.7; outside at 3000 m, M 0.8 (450 kt CAS, above V_MO = 350 kt):
    the trim card says which, with the API's numbers (the second condition typed into the first page)."""
    for altitude, mach in (("8000", "0.7"), ("3000", "0.8")):
        cond = {"aircraft": "A320", "altitude": altitude, "mach": mach, "static_margin": "0.2", "mass_coeff": "0.5"}
        rec = api(server, "/api/modes", **cond)
        assert rec["inside_envelope"] is (altitude == "8000")
        if altitude == "8000":
            open_view(page, server, tab="analysis", lang="fr", **cond)
        else:
            for name in ("altitude", "mach"):
                page.fill(f"#{name}-text", cond[name])
                page.press(f"#{name}-text", "Enter")
            wait_value(page, "#trim-mach", rec["mach"])
            idle(page)
        check_trim_shown(page, rec)
        assert page.get_attribute("#trim-real", "data-value") == json.dumps(rec["inside_envelope"])
        assert page.get_attribute("#trim-real", "data-reason") == (rec["envelope_reason"] or "")
        expected = "dans le domaine de vol réel" if rec["inside_envelope"] else "hors du domaine de vol réel\u00a0: au-delà de V_MO"
        assert text(page, "#trim-real").replace("\n", "") == expected.replace("V_MO", "VMO")


def test_envelope_maps_draw_the_real_boundary(page, server):
    from flightdyn.model.limits import max_operating_mach, real_limits

    open_view(page, server, tab="envelope", lang="en", aircraft="A320")
    page.wait_for_selector("#env-status .main-svg", timeout=TIMEOUT_MS)
    idle(page)
    traces = page.evaluate("""() => ['env-status', 'env-level', 'env-sp-zeta', 'env-ph-zeta'].map((id) =>
        document.getElementById(id).data.filter((tr) => tr.meta === 'real-envelope').map((tr) => ({x: tr.x, y: tr.y, name: tr.name})))""")
    assert all(len(t) == 1 for t in traces)
    line = traces[0][0]
    keep = [h for h in line["y"] if h <= real_limits(fd.get_aircraft("A320")).ceiling]
    assert line["y"] == keep and len(keep) > 5
    assert line["x"] == pytest.approx(max_operating_mach(fd.get_aircraft("A320"), keep).tolist(), rel=1e-12)
    assert "real envelope" in line["name"]
    legend = "() => [...document.querySelectorAll('#env-status .legend text')].map((e) => e.textContent).join(' ')"
    assert "real envelope" in page.evaluate(legend)
    page.select_option("#lang", "fr")
    page.wait_for_function(legend.replace("=>", "=> (", 1) + ").includes('domaine réel')", timeout=TIMEOUT_MS)


def test_slides_download_opens_with_python_pptx(page, server):
    from pptx import Presentation

    from flightdyn.slides import build_deck

    open_view(page, server, tab="analysis", lang="en", aircraft="B737-800", story="static-margin")
    assert page.input_value("#slides-story") == "static-margin"
    assert query(page)["story"] == "static-margin"
    page.select_option("#slides-format", "pptx")
    with page.expect_download(timeout=180_000) as dl:
        page.click("#slides-download")
        assert page.get_attribute("#slides-state", "data-state") in ("building", "done")
    path = Path(dl.value.path())
    assert dl.value.suggested_filename == "B737-800-static-margin.pptx"
    prs = Presentation(str(path))
    assert len(prs.slides) == len(build_deck(fd.get_aircraft("B737-800"), story="static-margin", lang="en").slides)
    page.wait_for_selector('#slides-state[data-state="done"]', state="attached", timeout=TIMEOUT_MS)


def test_slides_refusal_shows_the_apis_one_line_error(page, server):
    import httpx

    open_view(page, server, tab="analysis", lang="en", aircraft="A320")
    page.evaluate("""() => { const o = document.createElement('option'); o.value = 'bogus'; o.textContent = 'bogus';
                             document.getElementById('slides-story').append(o); }""")
    page.select_option("#slides-story", "bogus")
    r = httpx.get(server + "/api/slides", params={"aircraft": "A320", "story": "bogus", "lang": "en", "format": "pptx"}, timeout=60)
    assert 400 <= r.status_code < 500
    page.click("#slides-download")
    page.wait_for_selector('#slides-state[data-state="error"]', state="attached", timeout=TIMEOUT_MS)
    assert text(page, "#slides-state") == f"slides not built: {r.json()['error']}"
    assert page.is_enabled("#slides-download")
    # chromium logs the refused request itself; that one is expected
    expected = f"console error: Failed to load resource: the server responded with a status of {r.status_code}"
    page.problems[:] = [p for p in page.problems if not p.startswith(expected)]


def test_broken_states_are_explained(page, server):
    """Issue 27, item 4. An unstable point (m_s −0.15 at sea level): both real roots of the short period listed, the
    divergence said with its time to double, no « CAP = 0 », the 240 s plot's axes at the non-linear run's range
    (the linear models grow to 10¹⁷) with a note, and the non-linear response below sea level completed at 0 m.
    A point without equilibrium: one explanation card, no chart, no envelope badge, no request that fails."""
    unstable = {"aircraft": "A320", "altitude": "0", "mach": "0.3", "static_margin": "-0.15", "mass_coeff": "0.5"}
    rec = api(server, "/api/modes", **unstable)
    roots = sorted(e[0] for e in rec["eigenvalues"] if abs(e[1]) < 1e-12)
    assert len(roots) == 2 and roots[0] < 0 < roots[1]
    open_view(page, server, tab="analysis", lang="en", **unstable)
    page.wait_for_selector("#resp-long .main-svg", timeout=TIMEOUT_MS)
    idle(page)
    row = page.inner_text("#mode-table tbody tr:first-child")
    for r in roots:
        assert f"{r:.3g}".replace("-", "\u2212") in row, (row, roots)
    alert = page.inner_text("#modes-alert")
    assert "Unstable" in alert and f"{math.log(2) / roots[1]:.3g}" in alert, alert
    assert "CAP = 0" not in page.inner_text("#hq-table") and "two real roots" in page.inner_text("#hq-table")
    sim = api(server, "/api/simulate", **unstable, w_h="2", duration="240")
    nonlinear = next(r for r in sim["runs"] if r["model"] == "non-linear")
    linear = next(r for r in sim["runs"] if r["model"] == "linear-4")
    top = page.evaluate("() => document.getElementById('resp-long').layout.yaxis.range[1]")
    assert abs(linear["V_a"][-1] - sim["trim"]["state"][2]) > 1e6 * abs(top)  # the linear run is far off the axes
    assert top < 2 * max(abs(v - sim["trim"]["state"][2]) for v in nonlinear["V_a"] if v is not None)
    assert "beyond the plotted range" in page.inner_text("#resp-long-note")
    sea = api(server, "/api/simulate", aircraft="A320", altitude="0", mach="0.7", static_margin="0.2", mass_coeff="0.5",
              w_h="2", duration="240")
    run = next(r for r in sea["runs"] if r["model"] == "non-linear")
    assert run["success"] and run["time_s"][-1] == pytest.approx(240.0) and min(run["h_G"]) < 0.0  # dips below 0 m

    noeq = {"aircraft": "A320", "altitude": "11000", "mach": "0.3", "static_margin": "0.2", "mass_coeff": "1"}
    for tab in ("analysis", "feedback"):
        open_view(page, server, tab=tab, lang="fr", **noeq)
        card = "#noeq-card" if tab == "analysis" else "#fb-noeq"
        assert page.is_visible(card) and "Pas d'équilibre" in page.inner_text(card)
        assert page.locator(f"#panel-{tab} .plot:visible").count() == 0
        assert page.locator(f"#panel-{tab} .tool:visible").count() <= 1  # the trim's CSV alone: it has numbers
    assert not page.is_visible("#trim-real")


def test_a_drag_updates_the_light_results_and_the_responses_on_release(page, server):
    """Issue 27, item 2: while the altitude slider is dragged the trim follows and the response charts are marked
    out of date, no simulation is asked for; on release both charts are of the released condition, unmarked, and
    no card ever said « error » (a superseded request is not a failure)."""
    open_view(page, server, tab="analysis", lang="fr")
    page.wait_for_selector("#resp-long .main-svg", timeout=TIMEOUT_MS)
    sent = []
    page.on("request", lambda req: sent.append(req.url))
    errors = []
    page.expose_function("__error_seen", lambda id_: errors.append(id_))
    page.evaluate("""() => new MutationObserver(() => ['hq-overall', 'trim-status'].forEach((id) => {
        if (document.getElementById(id).dataset.value === 'error') window.__error_seen(id); }))
        .observe(document.body, {subtree: true, attributes: true, attributeFilter: ['data-value']})""")
    box = page.locator("#altitude-range").bounding_box()
    y = box["y"] + box["height"] / 2
    page.mouse.move(box["x"] + 0.3 * box["width"], y)
    page.mouse.down()
    for k in range(1, 9):
        page.mouse.move(box["x"] + (0.3 + 0.03 * k) * box["width"], y)
        page.wait_for_timeout(150)
    target = float(page.input_value("#altitude-range"))
    wait_value(page, "#trim-altitude", target)  # the light results follow the drag
    assert page.get_attribute("#resp-long", "aria-busy") == "true"
    assert page.locator(".card.stale").count() == 2 and page.inner_text(".card.stale .stale-note").startswith("mise à jour")
    assert not any("/api/simulate" in u for u in sent), sent
    page.mouse.up()
    page.wait_for_function("h => ['resp-long', 'resp-short'].every((id) => document.getElementById(id).dataset.shows"
                           " && Number(JSON.parse(document.getElementById(id).dataset.shows).altitude) === h)",
                           arg=target, timeout=TIMEOUT_MS)
    idle(page)
    assert page.locator(".card.stale").count() == 0
    assert sum("/api/simulate" in u for u in sent) == 2  # the 240 s and the 10 s responses, once each
    assert not errors


def test_a_french_pages_files_are_named_and_headed_in_french(page, server):
    """Issue 27, item 3: a French page's CSV headers and file names are French (the JSON API keeps its identifiers)."""
    open_view(page, server, tab="analysis", lang="fr", **COND)
    page.wait_for_selector("#resp-long .main-svg", timeout=TIMEOUT_MS)
    idle(page)
    with page.expect_download() as dl:
        page.click('[data-export-plot="resp-long"] button[data-kind="csv"]')
    assert dl.value.suggested_filename == "B737-800_cisaillement_240s.csv"
    assert Path(dl.value.path()).read_text(encoding="utf-8-sig").splitlines()[0] == "série,graphique,x,y"
    with page.expect_download() as dl:
        page.click('[data-export-table="trim-table"] button')
    assert dl.value.suggested_filename == "B737-800_equilibre.csv"
    # the charts' toolbar: only what acts on these charts, in French (no « share », no point selection)
    titles = page.evaluate("() => [...new Set([...document.querySelectorAll('#pole-map .modebar-btn')]"
                           ".map((b) => b.getAttribute('data-title')))]")
    assert titles == ["Zoom", "Translation", "Zoom avant", "Zoom arrière", "Échelle automatique", "Réinitialiser les axes"]


def test_compare_mode_sets_a_beside_b(page, server):
    """Issue 27, item 6: a shared link with A (a_* parameters) and B; A's poles and non-linear response drawn beside
    B's; the card's numbers are the API's at each condition and their difference; « release » and « freeze » keep
    the link in step."""
    a = {"aircraft": "A320", "altitude": "8000", "mach": "0.7", "static_margin": "0.2", "mass_coeff": "0.5"}
    b = {**a, "static_margin": "1"}
    open_view(page, server, tab="analysis", lang="en", **b, **{f"a_{k}": v for k, v in a.items()})
    page.wait_for_selector("#compare-card:not([hidden])", timeout=TIMEOUT_MS)
    page.wait_for_selector("#resp-long .main-svg", timeout=TIMEOUT_MS)
    idle(page)
    rec_a, rec_b = api(server, "/api/modes", **a), api(server, "/api/modes", **b)
    for key, digits in (("alpha-a", 3), ("alpha-b", 3), ("alpha-diff", 3)):
        shown = float(page.inner_text(f'#compare-table td[data-key="{key}"]').replace("\u2212", "-").replace("+", ""))
        expected = {"alpha-a": rec_a["alpha_deg"], "alpha-b": rec_b["alpha_deg"], "alpha-diff": rec_b["alpha_deg"] - rec_a["alpha_deg"]}[key]
        assert shown == pytest.approx(expected, abs=0.51 * 10 ** -digits), key
    limits_a = api(server, "/api/turn_limits", **a)
    page.wait_for_function("() => document.querySelector('#compare-table td[data-key=\"bank-b\"]').textContent !== '–'",
                           timeout=TIMEOUT_MS)
    assert float(page.inner_text('#compare-table td[data-key="bank-a"]')) == pytest.approx(limits_a["max_bank_deg"], abs=0.051)
    names = page.evaluate("() => document.getElementById('pole-map').data.map((tr) => tr.name)")
    assert "poles of A" in names
    poles = page.evaluate("() => document.getElementById('pole-map').data.find((tr) => tr.name === 'poles of A').x")
    assert sorted(poles) == pytest.approx(sorted(e[0] for e in rec_a["eigenvalues"]))
    assert "A, non-linear" in page.evaluate("() => document.getElementById('resp-long').data.map((tr) => tr.name)")
    assert query(page)["a_static_margin"] == "0.2" and query(page)["static_margin"] == "1"
    page.click("#compare-release")
    assert page.is_hidden("#compare-card") and "a_aircraft" not in query(page)
    page.click("#compare-freeze")
    page.wait_for_selector("#compare-card:not([hidden])", timeout=TIMEOUT_MS)
    assert query(page)["a_static_margin"] == "1"
