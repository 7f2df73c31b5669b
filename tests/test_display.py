"""Rich display of the result objects: the numbers shown (text, HTML, one-line repr) are the
objects' own fields, converted with units computed here independently (π, 1852 m, 1852/3600 m/s)."""

import html
import math
import re

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.core import display, palette

DEG = 180.0 / math.pi
KT = 1852.0 / 3600.0
REL = 10.0 ** (1 - display.DIGITS)  # six significant digits shown


def html_rows(obj) -> dict:
    """{label: (value, unit)} parsed from the object's _repr_html_."""
    out = obj._repr_html_()
    rows = re.findall(r'<tr><th style="text-align:left">(.*?)</th><td style="text-align:right">(.*?)</td>'
                      r"<td>(.*?)</td></tr>", out)
    parsed = {}
    for label, value, unit in rows:
        parsed.setdefault(html.unescape(label), []).append((html.unescape(value), html.unescape(unit)))
    return parsed


def text_value(obj, label) -> list[str]:
    """The value strings on the lines of str(obj) that start with ``label``."""
    return [line.strip()[len(label):].strip() for line in str(obj).splitlines() if line.strip().startswith(label + " ")]


def close(shown: str, expected: float) -> bool:
    return math.isclose(float(shown), expected, rel_tol=REL, abs_tol=1e-300)


@pytest.fixture(scope="module")
def point():
    return fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)


def test_trim_point_shows_its_fields(point):
    rows = html_rows(point)
    expected = {"altitude h": (point.altitude, "m"), "Mach": (point.mach, ""), "V_a": (point.va, "m/s"),
                "α_e": (point.alpha * DEG, "deg"), "δ_PHR,e": (point.dphr * DEG, "deg"), "δ_th,e": (point.dth, ""),
                "C_Le": (point.cl, ""), "mass m": (point.mass, "kg"), "residual": (point.residual, "SI")}
    for label, (value, unit) in expected.items():
        (shown, shown_unit), = rows[label]
        assert close(shown, value), label
        assert shown_unit == unit, label
        text = text_value(point, label)[0]
        assert close(text.split()[0], value), label
    assert palette.STATUS_COLOURS["ok"] in point._repr_html_() and ">ok<" in point._repr_html_()  # the charts' blue
    line = repr(point)
    assert "\n" not in line and len(line) < 200 and "[ok]" in line
    assert f"α_e={display.fmt(point.alpha * DEG)} deg" in line


def test_trim_batch_shows_shape_and_status_counts():
    alt = np.array([3000.0, 8000.0, 11000.0])[:, None]
    batch = fd.trim("A320", altitude=alt, mach=np.array([0.3, 0.5, 0.8]), static_margin=0.2, mass_coeff=1.0)
    statuses, counts = np.unique(batch.status, return_counts=True)
    assert len(statuses) > 1  # the batch mixes statuses, as the seed's grid does
    line = repr(batch)
    for s, n in zip(statuses, counts):
        assert f"{s} {n}" in line
    assert "(3, 3) (9 points)" in line
    (shown, _), = html_rows(batch)["α_e"]
    lo, hi = (float(v) for v in shown.split(" – "))
    finite = batch.alpha[np.isfinite(batch.alpha)] * DEG
    assert close(lo, finite.min()) and close(hi, finite.max())
    assert palette.STATUS_COLOURS["no-equilibrium"] in batch._repr_html_()  # the charts' colour


def test_modes_show_wn_zeta_period(point):
    md = fd.modes(fd.linearize(point))
    out = md._repr_html_()
    for mode, label in ((md.short_period, "short period"), (md.phugoid, "phugoid")):
        cells = re.search(rf"<th style=\"text-align:left\">{label}</th>(.*?)</tr>", out).group(1)
        values = re.findall(r'<td style="text-align:right">(.*?)</td>', cells)
        assert close(values[1], mode.wn) and close(values[2], mode.zeta) and close(values[3], mode.period)
        assert close(values[4], mode.t_half)
        # the period is the damped one, 2π / Im λ, recomputed here from the eigenvalue
        assert close(values[3], 2 * math.pi / abs(complex(mode.eigenvalue).imag))
    assert "ω_n (rad/s)" in out and "period (s)" in out
    assert f"ω_n={display.fmt(md.phugoid.wn)} rad/s" in repr(md)


def test_linear_model_shows_a4_and_b4(point):
    lin = fd.linearize(point)
    text = str(lin).splitlines()
    rows = [line.split() for line in text[2:6]]
    for i, row in enumerate(rows):
        numbers = [float(v) for v in row[1:]]
        np.testing.assert_allclose(numbers[:4], lin.A4[i], rtol=REL, atol=1e-300)
        np.testing.assert_allclose(numbers[4:], lin.B4[i], rtol=REL, atol=1e-300)
    assert "[ok]" in repr(lin) and "\n" not in repr(lin)


def test_level_turn_shows_pilot_units():
    turn = fd.level_turn(speed=92.6, bank=math.radians(27.0))
    rows = html_rows(turn)
    speeds = dict((unit, value) for value, unit in rows["speed V"])
    assert close(speeds["kt"], 92.6 / KT) and close(speeds["m/s"], 92.6)
    radii = dict((unit, value) for value, unit in rows["radius R"])
    assert close(radii["NM"], turn.radius / 1852.0) and close(radii["m"], turn.radius)
    assert close(rows["bank φ"][0][0], 27.0)
    assert close(rows["rate ω"][0][0], turn.rate * DEG)
    assert close(rows["load factor n"][0][0], 1.0 / math.cos(math.radians(27.0)))
    batch = fd.level_turn(speed=np.array([60.0, 90.0]), bank=math.radians(30.0))
    assert "(2,) (2 points)" in repr(batch)


def test_turn_limits_show_the_limit():
    lim = fd.turn_limits(fd.get_aircraft("A320"), altitude=10000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    rows = html_rows(lim)
    assert close(rows["max bank φ"][0][0], lim.max_bank * DEG)
    assert close(rows["max load factor n"][0][0], 1.0 / math.cos(lim.max_bank))
    assert close(rows["min radius R"][0][0], lim.min_radius)
    assert rows["limited by"][0][0] == lim.limited_by


def test_aircraft_and_configuration_show_their_data():
    ac = fd.get_aircraft("A320")
    rows = html_rows(ac)
    assert close(rows["wing_area"][0][0], ac.wing_area) and rows["wing_area"][0][1] == "m²"
    assert close(rows["max_thrust"][0][0], ac.max_thrust) and rows["full name"][0][0] == ac.full_name
    cfg = fd.configure(ac, static_margin=0.2, mass_coeff=0.5)
    rows = html_rows(cfg)
    assert close(rows["mass"][0][0], 0.5 * ac.owe + 0.5 * ac.mtow)  # eq. (8) by hand
    assert close(rows["cm_alpha"][0][0], -0.2 * float(cfg.cl_w_alpha))  # eq. (77)
    batch = fd.configure(ac, static_margin=np.array([0.1, 0.2, 0.3]), mass_coeff=0.5)
    assert "(3,) (3 points)" in repr(batch) and "0.1 – 0.3" in repr(batch)


def test_nan_and_complex_formatting():
    assert display.fmt(float("nan")) == "nan"
    assert display.fmt(complex(-1.5, -2.0)) == "-1.5 - 2j"
    assert display.status_counts(np.array(["no-equilibrium", "ok", "ok"])) == (("ok", 2), ("no-equilibrium", 1))
