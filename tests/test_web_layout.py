"""The explorer on any screen (issue 27, item 1) in headless Chromium: a phone (390 × 844), a laptop (1280 × 720),
a desktop (1440 × 1000), a classroom screen (1920 × 1080) and the projector mode (``?view=projector`` at 1920 × 1080), in French, each tab.

Checked on every view: the page never scrolls sideways, no element leaves its card, no legend box lies on a chart's
plot area; from 1280 px on, no table is cut (none scrolls inside its card); on the phone the side panel is a closed
drawer whose button says the flight condition and opens it; in projector mode every text of the page is of 20 px
or more (the charts' included). Screenshots go to ``tests/artifacts/`` (not committed).
"""

from __future__ import annotations

import pytest

import test_web_browser as wb
from test_web_browser import ARTIFACTS, TIMEOUT_MS, open_view

pytestmark = pytest.mark.slow
server, browser = wb.server, wb.browser

TABS = ("analysis", "feedback", "envelope", "turn", "modes")
SCREENS = {"phone": (390, 844, {}), "laptop": (1280, 720, {}), "desktop": (1440, 1000, {}), "wide": (1920, 1080, {}),
           "projector": (1920, 1080, {"view": "projector"})}

#: What is wrong with the layout of the shown tab (an empty list when nothing is).
PROBLEMS = r"""() => {
  const out = [];
  const vw = document.documentElement.clientWidth;
  if (document.documentElement.scrollWidth > vw + 1) out.push(`page scrolls sideways: ${document.documentElement.scrollWidth} > ${vw}`);
  for (const card of document.querySelectorAll('.panel:not([hidden]) .card, .controls')) {
    if (!card.getClientRects().length) continue;
    const c = card.getBoundingClientRect();
    for (const el of card.querySelectorAll('*')) {
      if (!el.getClientRects().length || el.closest('.scroll') && el.closest('.scroll') !== el) continue;
      if (el.closest('svg') && el.tagName !== 'svg') continue;
      const r = el.getBoundingClientRect();
      if (r.width === 0) continue;
      if (r.right > c.right + 1 || r.left < c.left - 1) { out.push(`overflows its card: ${el.tagName}#${el.id}.${el.className.baseVal ?? el.className} (${Math.round(r.left)}–${Math.round(r.right)} vs ${Math.round(c.left)}–${Math.round(c.right)}) in ${card.querySelector('h2')?.textContent.trim().slice(0,40)}`); break; }
    }
  }
  for (const box of document.querySelectorAll('.panel:not([hidden]) .scroll')) {
    if (box.scrollWidth > box.clientWidth + 1) out.push(`table clipped (scrolls): ${box.querySelector('table')?.id} ${box.scrollWidth} > ${box.clientWidth}`);
  }
  for (const plot of document.querySelectorAll('.panel:not([hidden]) .js-plotly-plot')) {
    const legend = plot.querySelector('g.legend');
    if (!legend) continue;
    const l = legend.getBoundingClientRect();
    for (const area of plot.querySelectorAll('.nsewdrag')) {
      const a = area.getBoundingClientRect();
      const ix = Math.min(l.right, a.right) - Math.max(l.left, a.left), iy = Math.min(l.bottom, a.bottom) - Math.max(l.top, a.top);
      if (ix > 2 && iy > 2) { out.push(`legend on the plot area: #${plot.id} (${Math.round(ix)}×${Math.round(iy)} px)`); break; }
    }
  }
  const c = document.querySelector('.controls').getBoundingClientRect();
  if (c.height > 0.6 * innerHeight && getComputedStyle(document.querySelector('.controls')).position !== 'static' && vw < 900) out.push(`side panel pinned: ${Math.round(c.height)} px of ${innerHeight}`);
  return out;
}"""

#: Texts of the page under 20 px (projector mode): (tag, size, text); a chart's subscripts are Plotly's own.
SMALL_TEXTS = r"""() => {
  const small = [];
  const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let n = walk.nextNode(); n; n = walk.nextNode()) {
    const el = n.parentElement;
    if (!n.data.trim() || !el.getClientRects().length || el.closest('.sr-only, .controls')) continue;
    if (el.tagName === 'tspan' && el.closest('.js-plotly-plot') && /baseline-shift|dy/.test(el.outerHTML)) continue;
    const svg = el.closest('svg');  // a drawing's own units: its font size times its scale on the screen
    const box = svg && svg.viewBox && svg.viewBox.baseVal && svg.viewBox.baseVal.width ? svg.viewBox.baseVal : null;
    const scale = box ? svg.getBoundingClientRect().width / box.width : 1;
    const px = parseFloat(getComputedStyle(el).fontSize) * scale;
    if (px < 19.9) small.push([el.tagName, Math.round(px * 10) / 10, n.data.trim().slice(0, 40)]);
  }
  return small;
}"""


@pytest.fixture(scope="module")
def context(browser, server):
    """A French-speaking browsing context, one per module (test_web_browser.kept_context); each page sets its
    own screen size."""
    ctx = wb.kept_context(browser, server, locale="fr-FR")
    yield ctx
    ctx.close()


@pytest.fixture()
def screen_page(context, request):
    width, height, _ = SCREENS[request.param]
    page = context.new_page()
    page.set_viewport_size({"width": width, "height": height})
    page.screen = request.param
    yield page
    page.close()


@pytest.mark.parametrize("screen_page", list(SCREENS), indirect=True)
def test_every_tab_fits_its_screen(screen_page, server):
    page = screen_page
    width, _, extra = SCREENS[page.screen]
    ARTIFACTS.mkdir(exist_ok=True)
    problems = []
    open_view(page, server, tab=TABS[0], lang="fr", **extra)
    for tab in TABS:  # one page load, each tab opened as a user opens it
        page.click(f"#tab-btn-{tab}")
        page.wait_for_selector(f"#panel-{tab}:not([hidden])", timeout=TIMEOUT_MS)
        page.wait_for_timeout(300)  # its requests start, then the charts' own layout after the answers
        page.wait_for_selector('body[data-busy="0"]', state="attached", timeout=TIMEOUT_MS)
        found = page.evaluate(PROBLEMS)
        if width < 1280:  # a phone's tables scroll inside their card, which holds them
            found = [p for p in found if not p.startswith("table clipped")]
        problems += [f"{tab}: {p}" for p in found]
        if page.screen == "projector":
            problems += [f"{tab}: text under 20 px: {s}" for s in page.evaluate(SMALL_TEXTS)]
        page.screenshot(path=str(ARTIFACTS / f"explorer_fr_{tab}_{page.screen}.png"), full_page=True)
    assert not problems, problems


@pytest.mark.parametrize("screen_page", ["phone"], indirect=True)
def test_the_side_panel_is_a_drawer_on_a_phone(screen_page, server):
    page = screen_page
    open_view(page, server, tab="analysis", lang="fr", altitude="6000", mach="0.65")
    assert not page.is_visible("#controls") and page.is_visible("#drawer-toggle")
    said = page.inner_text("#drawer-toggle")
    assert "6000 m" in said and "0,65" in said and "A320" in said, said
    page.click("#drawer-toggle")
    assert page.is_visible("#altitude-range") and page.get_attribute("#drawer-toggle", "aria-expanded") == "true"
    page.fill("#altitude-text", "7000")
    page.press("#altitude-text", "Enter")
    wb.wait_value(page, "#trim-altitude", 7000.0)
    assert "7000 m" in page.inner_text("#drawer-toggle")
    page.click("#drawer-toggle")
    assert not page.is_visible("#controls")
