"""Tests of flightdyn.turns (relations, rules, error map, tables, standard rates) against independent truth.

Truth used here, none of it taken from the code under test:
- hand calculations written out below (the numbers in comments were worked by hand / calculator);
- the worked examples of seed 001 (§2.1 b, §2.2 b and the summary page);
- the three tables of exact values of seed 001 (last page), typed in cell by cell from the seed;
- closed forms of each rule's error (the rules are small-angle forms, so their error is a known
  function of the bank only);
- property tests (hypothesis): round trips between any two quantities, V = R ω, tan φ = V²/(R g).
"""

from __future__ import annotations

import inspect
import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from flightdyn.core.constants import G0
from flightdyn.core.errors import InputError
from flightdyn.plotting import turns as PT
from flightdyn.turns import error_map as EM
from flightdyn.turns import relations as T
from flightdyn.turns import rules as R
from flightdyn.turns import standard_rates as SR
from flightdyn.turns import tables as TB

KT = 1852.0 / 3600.0  # m/s per knot, by definition (1 kt = 1 NM/h, 1 NM = 1852 m)

# --------------------------------------------------------------------------------------------
# The seed's three tables (seed 001, last page, "Valeurs théoriques"), typed from the seed text.
# Rows: V = 120, 140, ..., 280 kt. Columns: bank 10°, 15°, 20°, 25°, 27°, 30°. g = 9.81 m/s².
# --------------------------------------------------------------------------------------------
SEED_SPEEDS = [120, 140, 160, 180, 200, 220, 240, 260, 280]
SEED_BANKS = [10, 15, 20, 25, 27, 30]

SEED_RADIUS_NM = """
1,2 0,8 0,6 0,4 0,4 0,4
1,6 1,1 0,8 0,6 0,6 0,5
2,1 1,4 1,0 0,8 0,7 0,6
2,7 1,8 1,3 1,0 0,9 0,8
3,3 2,2 1,6 1,2 1,1 1,0
4,0 2,6 1,9 1,5 1,4 1,2
4,8 3,1 2,3 1,8 1,6 1,5
5,6 3,7 2,7 2,1 1,9 1,7
6,5 4,3 3,1 2,4 2,2 2,0
"""
SEED_RATE_DEG_PER_MIN = """
96 146 199 255 278 315
83 125 170 218 239 270
72 110 149 191 209 237
64 98 133 170 186 210
58 88 119 153 167 189
53 80 108 139 152 172
48 73 99 127 139 158
44 68 92 118 128 146
41 63 85 109 119 135
"""
SEED_HALF_TURN_S = """
112 74 54 42 39 34
131 86 63 49 45 40
149 98 72 57 52 46
168 111 81 64 58 51
187 123 91 71 65 57
206 135 100 78 71 63
224 148 109 85 78 68
243 160 118 92 84 74
262 172 127 99 91 80
"""


def _parse(text: str) -> np.ndarray:
    return np.array([[float(x.replace(",", ".")) for x in line.split()] for line in text.strip().splitlines()])


SEED_TABLES = {"radius": _parse(SEED_RADIUS_NM), "rate": _parse(SEED_RATE_DEG_PER_MIN),
               "half-turn": _parse(SEED_HALF_TURN_S)}

CELLS = [(kind, i, j) for kind in SEED_TABLES for i in range(len(SEED_SPEEDS)) for j in range(len(SEED_BANKS))]


def test_seed_table_axes_and_corner_cells_by_hand():
    # The library's axes are the seed's (last page: 120–280 kt every 20 kt; 10, 15, 20, 25, 27, 30°).
    assert list(TB.SEED_SPEEDS_KT) == SEED_SPEEDS and list(TB.SEED_BANKS_DEG) == SEED_BANKS
    for kind, values in SEED_TABLES.items():
        assert TB.turn_table(kind, g=9.81).values.shape == values.shape == (9, 6)
    # By hand, g = 9.81: 280 kt = 144.0444 m/s, tan 10° = 0.1763270:
    # R = 144.0444² / (9.81 × 0.1763270) = 20748.80 / 1.729768 = 11995.1 m = 6.477 NM -> 6.5;
    # 120 kt = 61.7333 m/s, tan 30° = 0.5773503: ω = 9.81 × 0.5773503 / 61.7333 = 0.0917460 rad/s
    # = 315.40 °/min -> 315, T180 = π / ω = 34.24 s -> 34.
    radius = TB.turn_table("radius", g=9.81)
    assert radius.exact[-1, 0] == pytest.approx(11995.1 / 1852, abs=1e-4) and radius.values[-1, 0] == 6.5
    assert TB.turn_table("rate", g=9.81).exact[0, -1] == pytest.approx(315.40, abs=0.01)
    assert TB.turn_table("half-turn", g=9.81).exact[0, -1] == pytest.approx(34.24, abs=0.01)


@pytest.mark.parametrize("kind,i,j", CELLS, ids=[f"{k}-{SEED_SPEEDS[i]}kt-{SEED_BANKS[j]}deg" for k, i, j in CELLS])
def test_every_seed_table_cell_with_g_981(kind, i, j):
    table = TB.turn_table(kind, g=9.81)
    assert table.values[i, j] == pytest.approx(SEED_TABLES[kind][i, j], abs=1e-9)
    # and the unrounded value is within half a printed unit of the seed's
    half_unit = 0.5 * 10.0 ** -table.decimals
    assert abs(table.exact[i, j] - SEED_TABLES[kind][i, j]) < half_unit


def test_tables_are_the_seed_tables_whole():
    for kind, seed in SEED_TABLES.items():
        table = TB.turn_table(kind, g=T.SEED_G)
        np.testing.assert_array_equal(table.values, seed)
        assert table.speeds_kt.tolist() == SEED_SPEEDS
        assert table.banks_deg.tolist() == SEED_BANKS
    assert TB.radius_table(g=9.81).unit == "NM"
    np.testing.assert_array_equal(TB.rate_table(g=9.81).values, SEED_TABLES["rate"])
    np.testing.assert_array_equal(TB.half_turn_table(g=9.81).values, SEED_TABLES["half-turn"])
    np.testing.assert_array_equal(TB.radius_table(g=9.81).values, SEED_TABLES["radius"])


def test_cells_that_change_with_standard_gravity():
    # Worked by hand from the exact values (g = 9.81 -> 9.80665 raises R and T180 by 0.034 %):
    # rate 160 kt / 30°: 236.55 -> 236.47 °/min (237 -> 236); half turn 160 kt / 10°: 149.49 ->
    # 149.54 s (149 -> 150); 180 kt / 20°: 81.475 -> 81.503 s (81 -> 82); 240 kt / 30°: 68.484 ->
    # 68.508 s (68 -> 69). No radius cell changes.
    changes = TB.gravity_changes()
    got = [(c.table, c.speed_kt, c.bank_deg, c.reference_value, c.value) for c in changes]
    assert got == [
        ("rate", 160.0, 30.0, 237.0, 236.0),
        ("half-turn", 160.0, 10.0, 149.0, 150.0),
        ("half-turn", 180.0, 20.0, 81.0, 82.0),
        ("half-turn", 240.0, 30.0, 68.0, 69.0),
    ]
    # every other cell of the standard-gravity tables still equals the seed's
    for kind, seed in SEED_TABLES.items():
        differ = np.argwhere(TB.turn_table(kind).values != seed)
        assert len(differ) == sum(c.table == kind for c in changes)
    assert changes[0].reference_exact == pytest.approx(236.55, abs=0.01)
    assert TB.gravity_changes(g=9.81) == ()


def test_table_rounding_is_half_up_at_the_seed_precision():
    t = TB.turn_table("radius", g=9.81, speeds_kt=[180.0], banks_deg=[27.0])
    # R = 92.6² / (9.81 tan 27°) = 1715.49 m = 0.92629 NM -> 0.9
    assert t.exact[0, 0] == pytest.approx(1715.4856 / 1852, rel=1e-6)
    assert t.values[0, 0] == 0.9


def test_table_rejects_unknown_kind():
    with pytest.raises(InputError, match="radius, rate, half-turn"):
        TB.turn_table("diameter")


# --------------------------------------------------------------------------------------------
# Exact relations: hand values
# --------------------------------------------------------------------------------------------


def test_hand_value_round_numbers():
    # V = 100 m/s, φ = 45°, g = 10: tan φ = 1 so R = V²/g = 1000 m, ω = g/V = 0.1 rad/s,
    # n = √2, T180 = π/0.1 = 31.4159 s.
    t = T.level_turn(speed=100.0, bank=math.pi / 4, g=10.0)
    assert t.radius == pytest.approx(1000.0, rel=1e-13)
    assert t.rate == pytest.approx(0.1, rel=1e-13)
    assert t.load_factor == pytest.approx(math.sqrt(2.0), rel=1e-13)
    assert t.half_turn_time == pytest.approx(31.41592653589793, rel=1e-13)
    assert t.full_turn_time == pytest.approx(62.83185307179586, rel=1e-13)
    assert t.diameter == pytest.approx(2000.0, rel=1e-13)


def test_hand_value_180kt_27deg_seed_gravity():
    # V = 180 kt = 92.6 m/s; tan 27° = 0.50952545; g = 9.81:
    # R = 92.6² / (9.81 × 0.50952545) = 1715.4856 m; ω = 9.81 × 0.50952545 / 92.6 = 0.05397888 rad/s
    # = 185.57 °/min; T180 = π / ω = 58.2004 s; n = 1 / cos 27° = 1.1223262.
    t = T.level_turn_aviation(speed_kt=180, bank_deg=27, g=9.81)
    assert t.speed == pytest.approx(92.6, rel=1e-14)
    assert t.radius == pytest.approx(1715.4856, abs=1e-3)
    assert t.rate == pytest.approx(0.05397888, rel=1e-6)
    assert t.half_turn_time == pytest.approx(58.2004, abs=1e-3)
    assert t.load_factor == pytest.approx(1.1223262, rel=1e-7)
    rec = t.record()
    assert rec["radius_nm"] == pytest.approx(1715.4856 / 1852, rel=1e-6)
    assert rec["rate_deg_per_min"] == pytest.approx(185.57, abs=0.01)
    assert rec["radius_ft"] == pytest.approx(1715.4856 / 0.3048, rel=1e-6)
    assert rec["rate_deg_per_s"] == pytest.approx(185.57 / 60, abs=1e-3)


def test_hand_value_standard_gravity_default():
    # Same turn, g = 9.80665: R = 92.6² / (9.80665 × 0.50952545) = 1716.0717 m
    t = T.level_turn_aviation(speed_kt=180, bank_deg=27)
    assert t.g == G0 == 9.80665
    assert t.radius == pytest.approx(1716.0717, abs=1e-3)


def test_rate_one_at_180kt_is_the_seeds_example():
    # Seed 001 §2.1 b: at 180 kt, a 180 °/min turn needs about 27° and has a radius of about 0.9 NM.
    # Exact: tan φ = (π/60) × 92.6 / 9.81 = 0.49432 -> φ = 26.30°; R = V/ω = 92.6 / (π/60) = 1768.57 m
    # = 0.95493 NM.
    t = T.level_turn_aviation(speed_kt=180, rate_deg_per_min=180, g=9.81)
    assert math.degrees(t.bank) == pytest.approx(26.3006, abs=1e-3)
    assert t.radius / 1852 == pytest.approx(0.95493, abs=1e-5)
    assert t.half_turn_time == pytest.approx(60.0, rel=1e-12)
    bank_rule = R.rate_one_bank_15_percent(180, g=9.81)
    radius_rule = R.rate_one_radius_5_per_mille(180, g=9.81)
    assert bank_rule.value == pytest.approx(27.0)  # 18° + 9°, the seed's mental arithmetic
    assert radius_rule.value == pytest.approx(0.9)  # 1.8 NM halved
    assert abs(bank_rule.exact - 27.0) < 1.0  # "about 27°"
    assert abs(radius_rule.exact - 0.9) < 0.06  # "about 0.9 NM"


@pytest.mark.parametrize("speed_kt,radius_seed_nm,half_turn_seed_s", [(200, 1.2, 65), (220, 1.4, 70), (250, 1.8, 80)])
def test_27deg_worked_examples(speed_kt, radius_seed_nm, half_turn_seed_s):
    # Seed 001 §2.2 b: 2 + 0.2 − 1 = 1.2 NM, 2.2 + 0.2 − 1 = 1.4 NM, 2.5 + 0.3 − 1 = 1.8 NM (the seed
    # rounds V/1000 to 0.1 NM), and half turns of "about" 65, 70, 80 s.
    rule = R.radius_27_deg_mental(speed_kt, g=9.81)
    assert rule.value == pytest.approx(speed_kt / 100 + speed_kt / 1000 - 1)
    assert math.floor(rule.value * 10 + 0.5) / 10 == pytest.approx(radius_seed_nm)
    # exact radius at 27°: 1.1436, 1.3837, 1.7868 NM — within 0.06 NM of the seed's figures
    assert abs(rule.exact - radius_seed_nm) < 0.06
    # exact half turn: π V / (g tan 27°) = 64.67, 71.13, 80.83 s -> 65, 70, 80 to the nearest 5 s
    t = T.level_turn_aviation(speed_kt=speed_kt, bank_deg=27, g=9.81)
    assert 5 * round(t.half_turn_time / 5) == half_turn_seed_s
    third = R.half_turn_27_deg_third(speed_kt, g=9.81)
    assert third.value == pytest.approx(speed_kt / 3)
    assert third.exact == pytest.approx(t.half_turn_time, rel=1e-12)
    assert abs(third.relative_error) < 0.05


def test_27deg_exact_values_by_hand():
    # R(200 kt, 27°) = 102.8889² / (9.81 × 0.5095254) = 2117.88 m = 1.14357 NM
    assert R.radius_27_deg_mental(200, g=9.81).exact == pytest.approx(1.14357, abs=1e-5)
    # T180(250 kt, 27°) = π × 128.6111 / (9.81 × 0.5095254) = 80.834 s
    assert R.half_turn_27_deg_035(250, g=9.81).exact == pytest.approx(80.834, abs=1e-3)
    assert R.half_turn_27_deg_035(250).value == pytest.approx(87.5)
    assert R.radius_27_deg_squared(180).value == pytest.approx(1.0)


def test_seed_approximate_rate_one_table():
    # Seed 001 §2.1 b, "Table des valeurs approximatives ... pour ω = 180°/mn"
    rows = [(100, 15, 0.5), (120, 18, 0.6), (140, 21, 0.7), (160, 24, 0.8), (180, 27, 0.9), (200, 30, 1.0),
            (220, 33, 1.1), (240, 36, 1.2)]
    for v, bank, radius in rows:
        assert R.rate_one_bank_15_percent(v).value == pytest.approx(bank)
        assert R.rate_one_radius_5_per_mille(v).value == pytest.approx(radius)


def test_aviation_gravity_constant_of_the_seed():
    # Seed 001 §2: "g (9,81 m/s²) est égale à 68649 Nm/h²"
    assert 9.81 * 3600.0**2 / 1852.0 == pytest.approx(68649, abs=0.5)
    # and the rules' constants follow from it: ω V / g in °, °/min, kt -> 1144; 60 g / kt -> 11.44
    assert 3600 * 60 * 9.81 / 1852 == pytest.approx(1144.15, abs=0.01)


# --------------------------------------------------------------------------------------------
# Rules of thumb: hand values and closed-form errors
# --------------------------------------------------------------------------------------------

G_NM_PER_H2 = 9.81 * 3600.0**2 / 1852.0  # 68648.8


def test_rules_hand_values():
    assert R.bank_from_rate_1140(120, 90).value == pytest.approx(120 * 90 / 1140)  # 9.4737°
    assert R.bank_from_rate_1000(120, 90).value == pytest.approx(10.8)
    assert R.radius_from_rate_0955(180, 180).value == pytest.approx(0.955)
    assert R.radius_from_rate_simple(180, 180).value == pytest.approx(1.0)
    assert R.radius_from_bank_84(200, 20).value == pytest.approx(8.4 * 4 / 20)  # 1.68 NM
    assert R.radius_from_bank_10(200, 20).value == pytest.approx(2.0)
    assert R.rate_from_bank_114(200, 20).value == pytest.approx(114.0)
    assert R.rate_from_bank_10(200, 20).value == pytest.approx(100.0)
    assert R.half_turn_from_bank_944(200, 20).value == pytest.approx(94.4)
    assert R.half_turn_from_bank_10(200, 20).value == pytest.approx(100.0)
    assert R.half_turn_from_bank_0157_min(200, 20).value == pytest.approx(1.57)
    assert R.rate_one_bank_0157(100).value == pytest.approx(15.7)
    assert R.rate_one_radius_0053(100).value == pytest.approx(0.53)
    # exact radius at 200 kt, 20°: 102.8889² / (9.81 × 0.3639702) = 10586.12 / 3.570548 = 2964.85 m = 1.60089 NM
    assert R.radius_from_bank_84(200, 20, g=9.81).exact == pytest.approx(1.60089, abs=1e-5)
    # exact bank at 120 kt, 90 °/min: atan(0.0261799 × 61.7333 / 9.81) = atan(0.164747) = 9.3553°
    assert R.bank_from_rate_1140(120, 90, g=9.81).exact == pytest.approx(9.3553, abs=1e-4)


def test_rule_relative_error_definition():
    r = R.radius_from_bank_84(200, 20, g=9.81)
    assert r.relative_error == pytest.approx((1.68 - 1.60089) / 1.60089, abs=1e-5)
    assert r.unit == "NM" and r.rule == "radius_from_bank_84" and "8.4" in r.label


@pytest.mark.parametrize("bank_deg", [5.0, 12.5, 27.0, 45.0])
@pytest.mark.parametrize("speed_kt", [100.0, 183.0, 300.0])
def test_general_rules_closed_form_errors(speed_kt, bank_deg):
    # With V in kt and G = g in NM/h², the exact relations are R = V²/(G tan φ), ω(°/min) =
    # (180/π)(G tan φ / V)/60, φ = atan(ω V / G). Each rule replaces tan φ by φ (rad) and rounds a
    # constant, so its relative error is a function of φ alone:
    g = 9.81
    G = G_NM_PER_H2
    phi = math.radians(bank_deg)
    tan = math.tan(phi)
    rate = math.degrees(G * tan / speed_kt) / 60.0  # exact °/min of the turn (V, φ)
    expected = {
        "radius_from_bank_84": 8.4e-4 * G * tan / bank_deg - 1,
        "radius_from_bank_10": 10e-4 * G * tan / bank_deg - 1,
        "rate_from_bank_114": 11.4 * bank_deg / (speed_kt / 100) / rate - 1,
        "rate_from_bank_10": 10.0 * bank_deg / (speed_kt / 100) / rate - 1,
        "half_turn_from_bank_944": 9.44 * speed_kt / bank_deg / (180.0 / rate * 60.0) - 1,
        "half_turn_from_bank_10": 10.0 * speed_kt / bank_deg / (180.0 / rate * 60.0) - 1,
        "half_turn_from_bank_0157_min": 0.157 * speed_kt / bank_deg / (180.0 / rate) - 1,
        "bank_from_rate_1140": rate * speed_kt / 1140 / bank_deg - 1,
        "bank_from_rate_1000": rate * speed_kt / 1000 / bank_deg - 1,
        "radius_from_rate_0955": 0.955 / (180 / math.pi / 60) - 1,  # V/ω is exact: only 0.955 vs 0.95493
        "radius_from_rate_simple": 1.0 / (180 / math.pi / 60) - 1,
    }
    for key, err in expected.items():
        rule = R.RULES[key]
        second = rate if rule.second is R.RATE else bank_deg
        got = R.apply_rule(key, speed_kt, second, g=g)
        assert got.relative_error == pytest.approx(err, abs=1e-9), key


def test_small_angle_limit_of_the_1140_rule():
    # As φ -> 0, tan φ -> φ and the rule's error tends to 1144.147 / 1140 − 1 = 0.0036 (g = 9.81)
    r = R.bank_from_rate_1140(200, 0.01, g=9.81)
    assert r.relative_error == pytest.approx(1144.147 / 1140 - 1, abs=1e-5)


#: Each rule of thumb as seed 001 §2 states it (V in kt, φ in °, ω in °/min), typed from the seed
#: text, independently of the library's table: (formula, quantity, unit, second input, the turn).
SEED_RULES = {
    "rate_one_bank_15_percent": (lambda v: 0.15 * v, "bank", "°", None, "rate one"),
    "rate_one_bank_0157": (lambda v: 0.157 * v, "bank", "°", None, "rate one"),
    "rate_one_radius_5_per_mille": (lambda v: v / 100 / 2, "radius", "NM", None, "rate one"),
    "rate_one_radius_0053": (lambda v: 0.0053 * v, "radius", "NM", None, "rate one"),
    "bank_from_rate_1140": (lambda v, w: w * v / 1140, "bank", "°", "rate", "general"),
    "bank_from_rate_1000": (lambda v, w: w * v / 1000, "bank", "°", "rate", "general"),
    "radius_from_rate_0955": (lambda v, w: 0.955 * v / w, "radius", "NM", "rate", "general"),
    "radius_from_rate_simple": (lambda v, w: v / w, "radius", "NM", "rate", "general"),
    "radius_from_bank_84": (lambda v, p: 8.4 * (v / 100) ** 2 / p, "radius", "NM", "bank", "general"),
    "radius_from_bank_10": (lambda v, p: 10 * (v / 100) ** 2 / p, "radius", "NM", "bank", "general"),
    "rate_from_bank_114": (lambda v, p: 11.4 * p / (v / 100), "rate", "°/min", "bank", "general"),
    "rate_from_bank_10": (lambda v, p: 10 * p / (v / 100), "rate", "°/min", "bank", "general"),
    "half_turn_from_bank_0157_min": (lambda v, p: 0.157 * v / p, "half_turn_time", "min", "bank", "general"),
    "half_turn_from_bank_944": (lambda v, p: 9.44 * v / p, "half_turn_time", "s", "bank", "general"),
    "half_turn_from_bank_10": (lambda v, p: 10 * v / p, "half_turn_time", "s", "bank", "general"),
    "radius_27_deg_squared": (lambda v: (v / 180) ** 2, "radius", "NM", None, "27° bank"),
    "radius_27_deg_mental": (lambda v: v / 100 + v / 1000 - 1, "radius", "NM", None, "27° bank"),
    "half_turn_27_deg_035": (lambda v: 0.35 * v, "half_turn_time", "s", None, "27° bank"),
    "half_turn_27_deg_third": (lambda v: v / 3, "half_turn_time", "s", None, "27° bank"),
}


def _exact_by_hand(quantity, unit, speed_kt, turn, second, g):
    """The exact value of a quantity in the rule's unit, from tan φ = ω V / g and V = R ω (SI)."""
    v = speed_kt * KT
    if turn == "rate one" or second[0] == "rate":
        omega = math.pi / 60 if turn == "rate one" else math.radians(second[1]) / 60
        phi = math.atan(omega * v / g)
    else:
        phi = math.radians(27.0 if turn == "27° bank" else second[1])
        omega = g * math.tan(phi) / v
    return {"bank": math.degrees(phi), "radius": v / omega / 1852.0, "rate": math.degrees(omega) * 60,
            "half_turn_time": math.pi / omega / (60.0 if unit == "min" else 1.0)}[quantity]


@pytest.mark.parametrize("key", sorted(SEED_RULES))
def test_every_rule_of_the_table_is_reachable_and_gives_its_formula(key):
    formula, quantity, unit, second, turn = SEED_RULES[key]
    assert set(R.RULES) == set(SEED_RULES)  # no rule missing, none added
    rule = R.RULES[key]
    assert isinstance(rule.condition, R.Condition) and str(rule.condition) == turn
    assert rule.unit == unit and rule.section.startswith("§2") and rule.reference == f"seed 001 {rule.section}"
    assert rule.domain is R.RULE_DOMAINS[rule.condition]
    speed_kt, g = 183.0, 9.81
    inputs = (speed_kt,) if second is None else (speed_kt, 150.0 if second == "rate" else 22.0)
    fn = getattr(R, key)  # the generated public function, its signature as the seed's inputs
    names = list(inspect.signature(fn).parameters)
    assert names == ["speed_kt"] + ([] if second is None else [{"rate": "rate_deg_per_min", "bank": "bank_deg"}[second]]) + ["g"]
    expected = formula(*inputs)
    exact = _exact_by_hand(quantity, unit, speed_kt, turn, (second, inputs[-1]), g)
    for res in (fn(*inputs, g=g), R.apply_rule(key, *inputs, g=g), rule(*inputs, g=g),
                fn(speed_kt, **({} if second is None else {names[1]: inputs[1]}), g=g)):
        assert isinstance(res, R.RuleResult) and res.rule == key and res.unit == unit
        assert res.value == pytest.approx(expected, rel=1e-12)
        assert res.exact == pytest.approx(exact, rel=1e-9)
        assert res.relative_error == pytest.approx(expected / exact - 1, rel=1e-9, abs=1e-12)
    with pytest.raises(TypeError):
        fn(*inputs, 1.0)  # one positional input too many


def test_rules_accept_arrays():
    v = np.array([100.0, 200.0, 300.0])
    r = R.radius_from_bank_84(v[:, None], np.array([10.0, 20.0]))
    assert np.shape(r.value) == (3, 2) and np.shape(r.relative_error) == (3, 2)
    assert r.value[1, 1] == pytest.approx(1.68)


def test_apply_rule_argument_checks():
    with pytest.raises(InputError, match="unknown rule"):
        R.apply_rule("radius_from_nothing", 100)
    with pytest.raises(InputError, match="needs the speed"):
        R.apply_rule("radius_from_bank_84", 100)
    with pytest.raises(InputError, match="takes only the speed"):
        R.apply_rule("radius_27_deg_mental", 100, 27)
    with pytest.raises(InputError, match="speed = -100 kt"):
        R.radius_27_deg_mental(-100)


def test_rules_for_turn_selects_the_special_cases():
    keys = {r.rule for r in R.rules_for_turn(T.level_turn_aviation(speed_kt=180, bank_deg=27))}
    assert "radius_27_deg_mental" in keys and "rate_one_bank_15_percent" not in keys
    keys = {r.rule for r in R.rules_for_turn(T.level_turn_aviation(speed_kt=180, rate_deg_per_min=180))}
    assert "rate_one_bank_15_percent" in keys and "radius_27_deg_mental" not in keys
    rules = R.rules_for_turn(T.level_turn_aviation(speed_kt=200, bank_deg=20, g=9.81))
    r84 = next(r for r in rules if r.rule == "radius_from_bank_84")
    assert r84.exact == pytest.approx(1.60089, abs=1e-5)


# --------------------------------------------------------------------------------------------
# Error map
# --------------------------------------------------------------------------------------------


def test_error_map_axes_and_closed_form():
    ds = EM.rule_error_map(g=9.81)
    assert ds["speed_kt"].values[0] == 100 and ds["speed_kt"].values[-1] == 300
    assert ds["bank_deg"].values[0] == 5 and ds["bank_deg"].values[-1] == 45
    assert set(R.RULES) <= set(ds.data_vars)
    assert ds["radius_from_bank_84"].dims == ("speed_kt", "bank_deg")
    assert ds["rate_one_bank_15_percent"].dims == ("speed_kt",)
    phi = np.deg2rad(ds["bank_deg"].values)
    closed = 8.4e-4 * G_NM_PER_H2 * np.tan(phi) / ds["bank_deg"].values - 1
    np.testing.assert_allclose(ds["radius_from_bank_84"].values, np.broadcast_to(closed, (101, 161)), atol=1e-9)
    # rate-one bank curve: atan((π/60) V / g)
    v = ds["speed_kt"].values * KT
    np.testing.assert_allclose(ds["rate_one_bank_deg"].values, np.degrees(np.arctan(math.pi / 60 * v / 9.81)), atol=1e-10)
    # the 27° rule V/3 against π V / (g tan 27°) in seconds (V in m/s)
    exact = math.pi * v / (9.81 * math.tan(math.radians(27)))
    np.testing.assert_allclose(ds["half_turn_27_deg_third"].values, ds["speed_kt"].values / 3 / exact - 1, atol=1e-12)


def test_error_map_where_rules_hold():
    summary = {s.rule: s for s in EM.rule_error_summary(EM.rule_error_map(g=9.81))}
    # 0.955 V/ω is V = R ω itself: everywhere within 5 %
    assert summary["radius_from_rate_0955"].within_5_percent == 1.0
    # V/3 for the 27° half turn: within 5 % from 100 to 300 kt (error +3.1 %)
    assert summary["half_turn_27_deg_third"].within_5_percent == 1.0
    # The 8.4 rule: tan φ / φ × 8.4/8.346 − 1 <= 5 % up to about 20° of bank (worked: 20° -> 4.9 %,
    # 21° -> 5.5 %)
    lo, hi = summary["radius_from_bank_84"].bank_range_5_percent_deg
    assert lo == 5.0 and 20.0 <= hi < 21.0
    # The very simplified 10× radius rule is never within 5 % (it is 20 % high even at small bank)
    assert summary["radius_from_bank_10"].within_5_percent == 0.0
    # V/100 + V/1000 − 1 is poor at 100 kt: 0.1 NM against 0.2859 NM exact
    assert summary["radius_27_deg_mental"].max_abs_error == pytest.approx(1 - 0.1 / 0.28589, abs=2e-3)


def test_error_map_plot():
    fig = PT.plot_rule_error_map(EM.rule_error_map(speeds_kt=[100, 200, 300], banks_deg=[5, 25, 45]))
    panels = [ax for ax in fig.axes if ax.get_xlabel()]
    assert len(panels) == len(R.RULES)
    assert all("kt" in ax.get_xlabel() and "°" in ax.get_ylabel() for ax in panels)
    import matplotlib.figure

    assert isinstance(fig, matplotlib.figure.Figure)
    with pytest.raises(InputError, match="unknown rule"):
        PT.plot_rule_error_map(rules=["nope"])


# --------------------------------------------------------------------------------------------
# Input checks
# --------------------------------------------------------------------------------------------


def test_bank_outside_range_message():
    with pytest.raises(InputError) as exc:
        T.level_turn_aviation(speed_kt=180, bank_deg=95)
    assert str(exc.value) == "bank angle = 95 deg is outside the allowed range (0, 90) deg"
    with pytest.raises(InputError, match=r"bank angle = 95 deg is outside the allowed range \(0, 90\) deg"):
        T.level_turn(speed=90.0, bank=math.radians(95))
    for bad in (0.0, 90.0, -10.0):
        with pytest.raises(InputError, match="bank angle"):
            T.level_turn_aviation(speed_kt=180, bank_deg=bad)


@pytest.mark.parametrize("kw,match", [
    (dict(speed=-1.0, bank=0.3), "speed = -1 m/s"),
    (dict(speed=100.0, radius=0.0), "turn radius = 0 m"),
    (dict(speed=100.0, rate=-0.1), "rate of turn"),
    (dict(speed=100.0, half_turn_time=0.0), "half-turn time"),
    (dict(speed=float("nan"), bank=0.3), "speed = nan"),
    (dict(speed="fast", bank=0.3), "speed must be a number"),
    (dict(speed=100.0, bank=0.3, g=0.0), "gravity g = 0"),
])
def test_bad_values(kw, match):
    with pytest.raises(InputError, match=match):
        T.level_turn(**kw)


def test_wrong_number_of_quantities():
    with pytest.raises(InputError, match="got only speed"):
        T.level_turn(speed=100.0)
    with pytest.raises(InputError, match="got none"):
        T.level_turn()
    with pytest.raises(InputError, match="over-determines"):
        T.level_turn(speed=100.0, bank=0.3, radius=1000.0)
    with pytest.raises(InputError, match="same quantity"):
        T.level_turn(rate=0.05, half_turn_time=60.0)
    with pytest.raises(TypeError):
        T.level_turn(100.0, 0.3)  # keyword-only
    with pytest.raises(TypeError):
        T.level_turn(speed=100.0, bank=0.3, altitude=1000.0)  # unknown keyword


def test_rule_inputs_in_aviation_units_are_checked():
    with pytest.raises(InputError, match=r"rate of turn = 0 °/min is outside the allowed range \(0, 343775\) °/min"):
        R.bank_from_rate_1140(200, 0)
    with pytest.raises(InputError, match="turn radius = -1 NM"):
        T.level_turn_aviation(speed_kt=100, radius_nm=-1)


# --------------------------------------------------------------------------------------------
# Properties (hypothesis)
# --------------------------------------------------------------------------------------------

speeds = st.floats(min_value=10.0, max_value=400.0)
banks = st.floats(min_value=math.radians(0.5), max_value=math.radians(85.0))
gravities = st.floats(min_value=1.0, max_value=30.0)
PAIRS = [p for p in itertools.combinations(("speed", "bank", "radius", "rate", "half_turn_time"), 2)
         if p != ("rate", "half_turn_time")]


@settings(max_examples=60, deadline=None)
@given(v=speeds, phi=banks, g=gravities)
def test_round_trip_between_any_two_quantities(v, phi, g):
    ref = T.level_turn(speed=v, bank=phi, g=g)
    # the defining relations hold
    assert ref.speed == pytest.approx(ref.radius * ref.rate, rel=1e-12)
    assert math.tan(ref.bank) == pytest.approx(ref.speed**2 / (ref.radius * g), rel=1e-12)
    assert math.tan(ref.bank) == pytest.approx(ref.rate * ref.speed / g, rel=1e-12)
    assert math.tan(ref.bank) == pytest.approx(ref.radius * ref.rate**2 / g, rel=1e-12)
    assert ref.load_factor == pytest.approx(1 / math.cos(phi), rel=1e-12)
    assert ref.half_turn_time == pytest.approx(math.pi / ref.rate, rel=1e-12)
    for a, b in PAIRS:
        back = T.level_turn(g=g, **{a: getattr(ref, a), b: getattr(ref, b)})
        for name in ("speed", "bank", "radius", "rate", "half_turn_time", "load_factor"):
            assert getattr(back, name) == pytest.approx(getattr(ref, name), rel=1e-9), (a, b, name)


@settings(max_examples=40, deadline=None)
@given(v=st.floats(min_value=50.0, max_value=400.0), phi=st.floats(min_value=1.0, max_value=85.0))
def test_round_trip_in_aviation_units(v, phi):
    rec = T.level_turn_aviation(speed_kt=v, bank_deg=phi).record()
    back = T.level_turn_aviation(radius_nm=rec["radius_nm"], half_turn_s=rec["half_turn_s"]).record()
    assert back["speed_kt"] == pytest.approx(v, rel=1e-9)
    assert back["bank_deg"] == pytest.approx(phi, rel=1e-9)
    assert rec["speed_mps"] == pytest.approx(rec["radius_m"] * rec["rate_rad_per_s"], rel=1e-12)
    assert rec["radius_m"] == pytest.approx(rec["radius_nm"] * 1852.0, rel=1e-14)


@settings(max_examples=30, deadline=None)
@given(v=st.floats(min_value=60.0, max_value=300.0), phi=st.floats(min_value=1.0, max_value=60.0),
       k=st.floats(min_value=1.1, max_value=3.0))
def test_scaling_laws(v, phi, k):
    # at fixed bank, R ∝ V² and ω ∝ 1/V; at fixed V, R tan φ is constant
    a = T.level_turn_aviation(speed_kt=v, bank_deg=phi)
    b = T.level_turn_aviation(speed_kt=k * v, bank_deg=phi)
    assert b.radius / a.radius == pytest.approx(k * k, rel=1e-10)
    assert b.rate / a.rate == pytest.approx(1 / k, rel=1e-10)


def test_broadcasting_equals_loop():
    v = np.array([60.0, 120.0, 240.0])[:, None]
    r = np.array([500.0, 2000.0, 8000.0, 20000.0])
    batch = T.level_turn(speed=v, radius=r)
    assert np.shape(batch.bank) == (3, 4)
    for i in range(3):
        for j in range(4):
            one = T.level_turn(speed=float(v[i, 0]), radius=float(r[j]))
            assert batch.bank[i, j] == pytest.approx(one.bank, rel=1e-14)
            assert batch.half_turn_time[i, j] == pytest.approx(one.half_turn_time, rel=1e-14)


# --------------------------------------------------------------------------------------------
# Pilot questions
# --------------------------------------------------------------------------------------------


def test_standard_rate_turns_hand_values():
    v = 180 * KT  # 92.6 m/s
    half, one, two = SR.standard_rate_turns(v, g=9.81)
    assert (half.name, one.name, two.name) == ("rate 1/2", "rate 1", "rate 2")
    # φ = atan(ω V / g): rate ½ ω = π/120 -> atan(0.247161) = 13.881°; rate 1 -> 26.301°;
    # rate 2 ω = π/30 -> atan(0.988645) = 44.668°
    assert math.degrees(half.turn.bank) == pytest.approx(13.881, abs=1e-3)
    assert math.degrees(one.turn.bank) == pytest.approx(26.301, abs=1e-3)
    assert math.degrees(two.turn.bank) == pytest.approx(44.668, abs=1e-3)
    assert one.turn.half_turn_time == pytest.approx(60.0) and one.turn.full_turn_time == pytest.approx(120.0)
    assert half.turn.half_turn_time == pytest.approx(120.0) and two.turn.half_turn_time == pytest.approx(30.0)
    # the 15 % rule beside it: 27° for rate one, 13.5° for rate ½, 54° for rate 2
    assert (half.rule.value, one.rule.value, two.rule.value) == pytest.approx((13.5, 27.0, 54.0))
    assert one.rule.exact == pytest.approx(math.degrees(one.turn.bank))
    # load factor 1/cos 26.301° = 1.1154
    assert one.turn.load_factor == pytest.approx(1.1154, abs=1e-4)


def test_holding_turn_bank():
    # 180 kt: rate-one bank 26.3° > 25° -> the 25° limit; with the 30° variant, rate one
    h = SR.holding_turn(180 * KT, g=9.81)
    assert h.limited_by == "bank limit" and math.degrees(h.bank) == pytest.approx(25.0)
    assert math.degrees(h.rate_one_bank) == pytest.approx(26.301, abs=1e-3)
    # radius at 25°: 92.6² / (9.81 × tan 25°) = 8574.76 / 4.574521 = 1874.48 m
    assert h.turn.radius == pytest.approx(1874.48, abs=0.05)
    h30 = SR.holding_turn(180 * KT, max_bank=math.radians(30), g=9.81)
    assert h30.limited_by == "rate one" and math.degrees(h30.bank) == pytest.approx(26.301, abs=1e-3)
    assert h30.turn.rate == pytest.approx(T.RATE_ONE)
    # 120 kt: rate-one bank atan((π/60) 61.733 / 9.81) = atan(0.329504) = 18.237° < 25°
    slow = SR.holding_turn(120 * KT, g=9.81)
    assert slow.limited_by == "rate one" and math.degrees(slow.bank) == pytest.approx(18.237, abs=1e-3)
    both = SR.holding_turn(np.array([120.0, 180.0]) * KT)
    assert both.limited_by.tolist() == ["rate one", "bank limit"]
    with pytest.raises(InputError, match="holding bank limit = 95 deg"):
        SR.holding_turn(100.0, max_bank=math.radians(95))


def test_standard_rate_rejects_bad_multiple():
    with pytest.raises(InputError, match=r"rate multiple \(of rate one\) = 0 is outside the allowed range \(0, inf\)"):
        SR.standard_rate_turn(100.0, rate_multiple=0.0)


def test_the_27_degree_rules_are_judged_above_180_kt_where_the_seed_means_them():
    """Issue 25, item 4: seed 001 §2.2 b gives the 27° rules for holding patterns above 180 kt. By hand,
    R = V² / (g tan 27°): at 100 kt the mental rule V/100 + V/1000 − 1 gives 0.1 NM for 0.286 NM (−65 %);
    from 180 kt up, its worst is at the top of the map."""
    from flightdyn.core.constants import NAUTICAL_MILE
    from flightdyn.studies.turns import rules_of_thumb
    from flightdyn.turns.error_map import rule_error_map, rule_error_summary, rule_points

    ds = rule_error_map(g=G0)
    summary = {s.rule: s for s in rule_error_summary(ds)}
    mental = summary["radius_27_deg_mental"]
    speeds, _ = rule_points(ds, "radius_27_deg_mental")
    v_kt = np.unique(speeds)
    exact_nm = (v_kt * 1852.0 / 3600.0) ** 2 / (G0 * math.tan(math.radians(27.0))) / NAUTICAL_MILE
    error = np.abs((v_kt / 100 + v_kt / 1000 - 1) - exact_nm) / exact_nm
    assert mental.intended_speed_kt == (180.0, math.inf)
    assert mental.max_abs_error_intended == pytest.approx(error[v_kt >= 180].max(), rel=1e-9)
    assert mental.max_abs_error == pytest.approx(error.max(), rel=1e-9) and error.max() > 0.6
    assert 0.10 < mental.max_abs_error_intended < 0.11
    assert summary["bank_from_rate_1000"].max_abs_error_intended == summary["bank_from_rate_1000"].max_abs_error
    en, fr = (rules_of_thumb().finding(lang).replace("\u00a0", " ").replace("\u202f", " ") for lang in ("en", "fr"))
    assert "above 180 kt: there the worst of them is off by 10.6%, against 65% down to 100 kt" in en
    assert "au-dessus de 180 kt" in fr and "10,6" in fr
