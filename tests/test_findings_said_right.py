"""Findings that say the cause and the threshold the numbers show (a jury's review, session 10): the band of
MIL-F-8785C a damping falls in, the best rule of thumb, the separation of the modes' time scales."""

from __future__ import annotations

import math

import pytest

import flightdyn as fd
from flightdyn.studies.session3_feedback import damping_band


@pytest.mark.parametrize("zeta, category, level, band", [
    (0.185, "B", 3, "0.15 ≤ ζ_sp < 0.2"),  # MIL-F-8785C §3.2.2.1.2, category B: Level 2 from 0.20, Level 3 from 0.15
    (0.5, "B", 1, "0.3 ≤ ζ_sp ≤ 2"),
    (0.22, "B", 2, "0.2 ≤ ζ_sp < 0.3"),
    (0.30, "A", 2, "0.25 ≤ ζ_sp < 0.35"),  # categories A and C: Level 1 0.35-1.30, Level 2 0.25-2.00
    (1.5, "C", 2, "ζ_sp > 1.3"),
    (2.5, "B", 3, "ζ_sp > 2"),
    (0.1, "B", 4, "ζ_sp < 0.15"),
])
def test_a_damping_is_said_with_the_band_it_falls_in(zeta, category, level, band):
    found, said = damping_band(zeta, category)
    assert (found, said["en"]) == (level, band)
    assert said["fr"] == band.replace(".", ",")


def test_the_best_rule_of_thumb_is_the_most_accurate_of_the_widest_valid():
    """Several rules hold within 5 % on the whole map; the best of them is R ≈ 0.955 V / ω, the exact relation
    R = V / ω written in kt, °/min and NM: 180 / (60 π) = 0.95493."""
    from flightdyn.studies.turns import rules_of_thumb

    study = rules_of_thumb()
    assert abs(180 / (60 * math.pi) - 0.955) < 1e-4
    assert "« R ≈ 0,955 V / ω », à 5 % près sur 100 %" in study.finding("fr").replace("\u00a0", " ")
    assert "V in kt, φ in °, ω in °/min, R in NM" in study.finding("en")
    shown = study.table
    assert list(shown.columns)[1:] == ["share within 5 % (%)", "share within 10 % (%)", "max |error| where meant (%)",
                                       "max |error| (%)"]
    assert shown["share within 5 % (%)"].between(0, 100).all() and shown["share within 5 % (%)"].max() == 100


def test_the_modes_separate_because_their_time_scales_do():
    from flightdyn.studies.session3 import q4_mode_shapes

    import numpy as np

    from flightdyn.studies.points import PREFERRED_POINT

    study = q4_mode_shapes(fd.get_aircraft("A320"))
    lam = np.linalg.eigvals(fd.linearize(fd.trim(fd.get_aircraft("A320"), **PREFERRED_POINT)).A4)
    omegas = sorted(abs(lam.imag[lam.imag > 0]))  # the two oscillatory modes of A4: phugoid, short period
    ratio = omegas[1] / omegas[0]  # periods 2π/ω: their ratio is that of the frequencies
    assert 10 < ratio < 40
    assert f"Their periods are {ratio:.0f} times apart" in study.finding("en")
    assert "which is why A4 splits" not in study.finding("en")
