"""The explorer's mode animation (issue 28, item 4) in headless Chromium.

What the page draws — the aircraft's rotation (θ), the velocity arrow's (γ = θ − α) and the spacing of the trail's
dots (the speed) — read back from the SVG at three instants, against Re(ε v e^{λt}) computed here by
``flightdyn.mode_shapes`` at the side panel's point: within 1 % of the mode's amplitude. Also: every tab's point is
sent to the animation, the view is in the URL, the French page says the mode's numbers, and a point without
equilibrium explains itself instead of animating nothing.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import flightdyn as fd
import test_web_browser as wb
from test_web_browser import ARTIFACTS, TIMEOUT_MS, open_view, query

pytestmark = pytest.mark.slow
#: The browser tests' fixtures: the explorer served on a loopback port, one Chromium and its context, a page that
#: records errors.
server, browser, context, page = wb.server, wb.browser, wb.context, wb.page

POINT = {"aircraft": "A320", "altitude": "8000", "mach": "0.7", "static_margin": "0.2", "mass_coeff": "0.5"}
#: The trail's dot spacing at the trim speed (px): modeview.js's TRAIL_STEP.
TRAIL_STEP_PX = 20.0


@pytest.fixture(scope="module")
def shapes():
    tr = fd.trim(fd.get_aircraft("A320"), altitude=8000.0, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    return tr, fd.mode_shapes(fd.linearize(tr))


def drawn(page, time_s: float) -> dict:
    """Move the time slider to ``time_s`` and read the drawing back: θ and γ from the rotations (deg), the speed
    from the trail's spacing (a multiple of V_e)."""
    page.eval_on_selector("#anim-time", "(el, t) => { el.value = String(t); el.dispatchEvent(new Event('input')); }",
                          time_s)
    return page.evaluate("""() => {
        const rot = (id) => Number(/rotate\\(([-+0-9.e]+)\\)/.exec(document.getElementById(id).getAttribute('transform'))[1]);
        const cx = [...document.querySelectorAll('#anim-trail circle')].map((c) => Number(c.getAttribute('cx')));
        return {time: Number(document.getElementById('anim-time').value), theta_deg: -rot('anim-aircraft'),
                gamma_deg: -rot('anim-velocity'), spacing_px: (cx[0] - cx[cx.length - 1]) / (cx.length - 1)};
    }""")


@pytest.mark.parametrize("mode, model, amplitude_deg, instants", [
    ("phugoid", "A5", 5.0, (7.0, 31.5, 80.25)),
    ("short_period", "A4", 4.0, (0.3, 1.1, 2.7)),
])
def test_the_frames_follow_the_mode(page, server, shapes, mode, model, amplitude_deg, instants):
    tr, sh = shapes
    open_view(page, server, tab="modes", anim_mode=mode, anim_model=model, anim_amplitude=amplitude_deg, **POINT)
    page.wait_for_selector("#anim-aircraft", state="attached", timeout=TIMEOUT_MS)
    page.click("#anim-play")  # pause: the slider alone sets the time
    assert page.get_attribute("#anim-play", "aria-pressed") == "false"
    shape = sh.shape(mode, model)
    states = list(shape.states)
    v, lam = np.asarray(shape.vector), complex(shape.eigenvalue)
    eps = math.radians(amplitude_deg)
    seen = []
    for t in instants:
        got = drawn(page, t)
        assert got["time"] == pytest.approx(t)
        dx = np.real(eps * v * np.exp(lam * t))
        d = dict(zip(states, dx))
        theta = math.degrees(tr.alpha + tr.gamma + d["theta"])
        gamma = math.degrees(tr.gamma + d["theta"] - d["alpha"])
        speed = tr.va + d["V_a"]
        # within 1 % of the mode's amplitude in each quantity (θ's is ε; γ's and V's their own)
        assert abs(got["theta_deg"] - theta) <= 0.01 * amplitude_deg, (t, got, theta)
        gamma_amp = math.degrees(eps * abs(v[states.index("theta")] - v[states.index("alpha")]))
        assert abs(got["gamma_deg"] - gamma) <= 0.01 * gamma_amp, (t, got, gamma)
        speed_amp = eps * abs(v[states.index("V_a")])
        assert abs(got["spacing_px"] / TRAIL_STEP_PX * tr.va - speed) <= 0.01 * speed_amp, (t, got, speed)
        seen.append(got["theta_deg"])
    assert np.ptp(seen) > 0.1 * amplitude_deg  # the three frames differ: the drawing moves with time


def test_every_tab_sends_its_point_and_the_view_is_in_the_url(page, server):
    for tab in ("analysis", "feedback", "envelope", "turn"):
        open_view(page, server, tab=tab, lang="fr", **POINT)
        page.click(f"#panel-{tab} .send-modes")
        page.wait_for_selector("#panel-modes:not([hidden])", timeout=TIMEOUT_MS)
        page.wait_for_selector('body[data-busy="0"]', state="attached", timeout=TIMEOUT_MS)
        assert query(page)["tab"] == "modes" and query(page)["altitude"] == "8000"
        assert page.get_attribute("#anim-status", "data-value") == "ok"
    page.select_option("#anim-mode", "short_period")
    page.select_option("#anim-model", "A4")
    q = query(page)
    assert (q["anim_mode"], q["anim_model"]) == ("short_period", "A4") and "anim_rate" not in q  # its own time scale
    assert page.input_value("#anim-rate") == "1"
    text = page.inner_text("#anim-card")
    assert "oscillation d'incidence" in text and "amortissement ζ" in text and "période" in text
    period = page.inner_text("#anim-numbers")
    sh = fd.mode_shapes(fd.linearize(fd.trim(fd.get_aircraft("A320"), altitude=8000.0, mach=0.7, static_margin=0.2,
                                             mass_coeff=0.5))).shape("short_period", "A4")
    written = f"{2 * math.pi / abs(complex(sh.eigenvalue).imag):.1f}".replace(".", ",")
    assert f"{written} s" in period, period
    ARTIFACTS.mkdir(exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "explorer_fr_modes.png"), full_page=True)


def test_a_point_without_equilibrium_explains_itself(page, server):
    open_view(page, server, tab="modes", lang="fr", **{**POINT, "altitude": "11000", "mach": "0.3", "mass_coeff": "1"})
    assert page.get_attribute("#anim-status", "data-value") == "no-equilibrium"
    assert page.is_hidden("#anim-body") and "pas d'équilibre" in page.inner_text("#anim-none")
