"""The explorer's accessibility (issue 27, item 5) in headless Chromium, checked by axe-core.

axe-core is the npm registry's package (installed here with npm into the user's cache the first time; without
npm the tests are skipped, unless CI is set: then they fail). Every tab — in French at the default point, at the
points that used to break the page (an unstable one, one without equilibrium, a thrust-limited one) and comparing
two conditions, and in English at the default point — has no violation of impact serious or critical, the contrast
of every text included. The tabs follow the ARIA tabs pattern (arrow keys, Home, End), each chart is followed by a
text summary of its key numbers, and the progress is announced in a live region.
"""

from __future__ import annotations

import fcntl
import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

import test_web_browser as wb
from test_web_browser import TIMEOUT_MS, open_view

pytestmark = pytest.mark.slow
server, browser = wb.server, wb.browser

AXE_VERSION = "4.14.1"
TABS = ("analysis", "feedback", "envelope", "turn", "modes")
#: Points that once showed broken states: unstable (m_s < 0) at sea level, no equilibrium, thrust-limited.
STATES = {"default": {}, "unstable": {"static_margin": "-0.15", "altitude": "0", "mach": "0.3"},
          "no-equilibrium": {"altitude": "11000", "mach": "0.3", "mass_coeff": "1"},
          "thrust-limited": {"altitude": "2000", "mach": "0.9"},
          "compare": {"static_margin": "1", "a_aircraft": "A320", "a_altitude": "8000", "a_mach": "0.7",
                      "a_static_margin": "0.2", "a_mass_coeff": "0.5"}}


@pytest.fixture(scope="module")
def axe_source() -> str:
    """axe.min.js of the npm package axe-core, installed once into the user's cache folder."""
    folder = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "flightdyn-tests" / f"axe-core-{AXE_VERSION}"
    script = folder / "node_modules" / "axe-core" / "axe.min.js"
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder.parent / f"axe-core-{AXE_VERSION}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # one install at a time (the test workers start together)
        if not script.exists():
            if shutil.which("npm") is None:
                wb._unavailable("npm is missing: axe-core comes from the npm registry (apt-get install npm)")
            done = subprocess.run(["npm", "install", "--no-save", "--no-audit", "--no-fund", "--prefix", str(folder),
                                   f"axe-core@{AXE_VERSION}"], capture_output=True, text=True, timeout=300)
            if done.returncode != 0 or not script.exists():
                wb._unavailable(f"npm could not install axe-core@{AXE_VERSION}: {done.stderr.strip()[-300:]}")
    return script.read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def context(browser, server):
    # the page's Content-Security-Policy refuses inline scripts: the test's own axe script is let in
    ctx = wb.kept_context(browser, server, viewport={"width": 1440, "height": 1000}, locale="en-GB", bypass_csp=True)
    yield ctx
    ctx.close()


@pytest.fixture()
def page(context):
    """A page of the module's context (its pages share a renderer process: test_web_browser.kept_context)."""
    pg = context.new_page()
    yield pg
    pg.close()


def violations(page, axe_source: str) -> list[str]:
    if not page.evaluate("typeof window.axe !== 'undefined'"):  # once a page load
        page.add_script_tag(content=axe_source)
    found = page.evaluate("""async () => (await axe.run(document, {resultTypes: ['violations']})).violations
        .filter((v) => v.impact === 'serious' || v.impact === 'critical')
        .map((v) => `${v.impact} ${v.id}: ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(', ')}`)""")
    return found


#: The views checked: every state in French (the longer words), the default one in English too.
VIEWS = [("fr", state) for state in STATES] + [("en", "default")]


@pytest.mark.parametrize("lang, state", VIEWS)
def test_no_serious_violation_on_any_tab(page, server, axe_source, lang, state):
    problems = []
    open_view(page, server, tab=TABS[0], lang=lang, **STATES[state])
    for tab in TABS:  # one page load, each tab opened as a user opens it
        page.click(f"#tab-btn-{tab}")
        page.wait_for_selector(f"#panel-{tab}:not([hidden])", timeout=TIMEOUT_MS)
        page.wait_for_timeout(300)  # its requests start, then the charts' own drawing after the answers
        page.wait_for_selector('body[data-busy="0"]', state="attached", timeout=TIMEOUT_MS)
        problems += [f"{tab}: {v}" for v in violations(page, axe_source)]
    assert not problems, problems


def test_tabs_follow_the_aria_pattern(page, server):
    open_view(page, server, tab="analysis", lang="fr")
    tabs = page.query_selector_all("[role=tab]")
    assert [t.get_attribute("tabindex") for t in tabs] == ["0"] + ["-1"] * (len(TABS) - 1)
    for tab in tabs:
        panel = page.query_selector("#" + tab.get_attribute("aria-controls"))
        assert panel.get_attribute("role") == "tabpanel" and panel.get_attribute("aria-labelledby") == tab.get_attribute("id")
    page.focus("#tab-btn-analysis")
    page.keyboard.press("ArrowRight")
    page.wait_for_selector("#panel-feedback:not([hidden])", timeout=TIMEOUT_MS)
    assert page.evaluate("document.activeElement.id") == "tab-btn-feedback"
    assert page.get_attribute("#tab-btn-feedback", "aria-selected") == "true"
    assert page.get_attribute("#tab-btn-analysis", "aria-selected") == "false"
    page.keyboard.press("End")
    page.wait_for_selector("#panel-modes:not([hidden])", timeout=TIMEOUT_MS)
    page.keyboard.press("ArrowRight")  # wraps round to the first
    page.wait_for_selector("#panel-analysis:not([hidden])", timeout=TIMEOUT_MS)
    assert page.evaluate("document.activeElement.id") == "tab-btn-analysis"


def test_each_chart_has_a_summary_of_its_numbers(page, server):
    rec = wb.api(server, "/api/modes", **wb.COND)
    open_view(page, server, tab="analysis", lang="fr", **wb.COND)
    page.wait_for_selector("#resp-long-summary", state="attached", timeout=TIMEOUT_MS)
    poles = page.text_content("#pole-map-summary")
    wn = f"{rec['short_period']['wn_radps']:.3g}".replace(".", ",")
    assert "oscillation d'incidence" in poles and wn in poles, poles
    response = page.text_content("#resp-long-summary")
    assert "écart maximal" in response and "t =" in response, response
    open_view(page, server, tab="envelope", lang="fr", **wb.COND)
    page.wait_for_selector("#env-status-summary", state="attached", timeout=TIMEOUT_MS)
    counts = json.loads(page.get_attribute("#env-counts", "data-value"))
    assert all(str(n) in page.text_content("#env-status-summary") for n in counts.values())
    assert page.get_attribute("#busy-live", "aria-live") == "polite"
