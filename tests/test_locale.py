"""One Locale writes every number a person reads (issue 24, item 1).

The expected strings are written by hand from the French and English rules (Imprimerie nationale:
decimal comma, thousands by a narrow no-break space from 10 000 up, the minus sign U+2212, a
no-break space before a unit and before %; English, SPEC decision 19: a decimal point, thousands by
a comma from 10,000 up), not by the code under test.
"""

from __future__ import annotations

import ast
import math
import re
from pathlib import Path

import numpy as np
import pytest

from flightdyn.i18n import locale
from flightdyn.i18n.locales import MINUS, NBSP, NNBSP

FR, EN = locale("fr"), locale("en")


@pytest.mark.parametrize("value, decimals, fr, en", [
    (0.185, 3, "0,185", "0.185"),
    (-0.5, 1, f"{MINUS}0,5", f"{MINUS}0.5"),
    (-0.04, 1, "0,0", "0.0"),  # a rounded zero has no sign
    (9999.0, 0, "9999", "9999"),  # four digits are not grouped
    (10000.0, 0, f"10{NNBSP}000", "10,000"),
    (-1234567.891, 2, f"{MINUS}1{NNBSP}234{NNBSP}567,89", f"{MINUS}1,234,567.89"),
    (float("nan"), 2, "–", "–"),
])
def test_number(value, decimals, fr, en):
    assert (FR.number(value, decimals), EN.number(value, decimals)) == (fr, en)


@pytest.mark.parametrize("value, digits, fr, en", [
    (1.45e-05, 2, "1,45 × 10⁻⁵", "1.45 × 10⁻⁵"),
    (6.02e23, 2, "6,02 × 10²³", "6.02 × 10²³"),
    (-8.3e-15, 1, f"{MINUS}8,3 × 10⁻¹⁵", f"{MINUS}8.3 × 10⁻¹⁵"),
])
def test_scientific_notation_is_one(value, digits, fr, en):
    assert (FR.sci(value, digits), EN.sci(value, digits)) == (fr, en)


def test_significant_digits_switch_to_powers_of_ten_outside_the_range():
    assert FR.significant(0.0012345) == "0,001234"
    assert EN.significant(27.3249) == "27.32"
    assert EN.significant(10000.0) == "10,000"  # never 1e+04
    assert FR.significant(3.2e-7) == "3,2 × 10⁻⁷"
    assert EN.significant(0.0) == "0"


def test_units_percentages_angles():
    assert FR.unit(98.24, 1, "s") == f"98,2{NBSP}s" and EN.unit(98.24, 1, "s") == f"98.2{NBSP}s"
    assert FR.percent(0.125, 1) == f"12,5{NBSP}%" and EN.percent(0.125, 1) == "12.5%"
    assert FR.angle(-13.5) == f"{MINUS}13,5°"


@pytest.mark.parametrize("spec, value, fr, en", [
    (".2f", 0.825, "0,82", "0.82"),  # rounds half to even, as Python
    ("g", 0.2, "0,2", "0.2"),
    ("g", 1e-5, "1 × 10⁻⁵", "1 × 10⁻⁵"),
    (".3g", 123456.0, "1,23 × 10⁵", "1.23 × 10⁵"),
    ("+.3f", 0.105, "+0,105", "+0.105"),
    (",.0f", 12345.6, f"12{NNBSP}346", "12,346"),
    (".1%", 0.125, f"12,5{NBSP}%", "12.5%"),
    ("d", 160, "160", "160"),
    ("8.2f", 3.14159, "    3,14", "    3.14"),
])
def test_format_spec(spec, value, fr, en):
    assert (FR.format(value, spec), EN.format(value, spec)) == (fr, en)


def test_no_e_notation_ever():
    rng = np.random.default_rng(24)
    for value in 10.0 ** rng.uniform(-20, 20, 400) * rng.choice([-1, 1], 400):
        for spec in ("g", ".3g", ".2e", ".4f", ".0f"):
            for loc in (FR, EN):
                assert not re.search(r"\de", loc.format(value, spec)), (value, spec)


@pytest.mark.parametrize("identifier", ["CS-25.337", "2.6.2", "A320-200", "report_A320.nc", "§3.2.1", "B737-800",
                                        "DSC-27-10", "v1.2"])
def test_identifiers_are_never_touched(identifier):
    assert FR.numeral(identifier) == identifier
    assert FR.numerals_in(f"voir {identifier}, p. 3") == f"voir {identifier}, p. 3"


def test_numerals_in_a_drawn_text():
    assert FR.numerals_in("m_s 0.2, n = 2.5 (CS-25.337), −0.25, 1.5e-03 s") == \
        f"m_s 0,2, n = 2,5 (CS-25.337), {MINUS}0,25, 1,5 × 10⁻³ s"
    assert EN.numerals_in("m_s 0.2") == "m_s 0.2"


def test_tick_labels_as_matplotlib_writes_them():
    assert FR.numeral(f"{MINUS}0.5") == f"{MINUS}0,5"
    assert FR.numeral("1e−5") == "1 × 10⁻⁵"
    assert FR.numeral("15000") == f"15{NNBSP}000"
    assert FR.numeral("nombre") == "nombre"


def test_french_punctuation():
    """French sets a no-break space before « : », a narrow one before « ; ! ? », the locale's percent space and
    no-break spaces inside guillemets, whether the text had a plain space there or none (the catalogue's French
    is written with plain spaces); no language breaks a line between a number and its unit, after the M of a Mach
    number, or between = and its number."""
    assert FR.punctuate("ζ = 0,185: voir; oui! non?") == f"ζ ={NBSP}0,185{NBSP}: voir{NNBSP}; oui{NNBSP}! non{NNBSP}?"
    assert FR.punctuate("Q : pourquoi ? R : « oui » à 5 %") == f"Q{NBSP}: pourquoi{NNBSP}? R{NBSP}: «{NBSP}oui{NBSP}» à 5{NBSP}%"
    assert FR.punctuate("12:30, https://x.org") == "12:30, https://x.org"
    assert EN.punctuate("a: b") == "a: b"
    assert EN.punctuate("at 8000 m, M 0.7, 250 kt, δ_th > 1, −1.02 /rad, 3 sides") == \
        f"at 8000{NBSP}m, M{NBSP}0.7, 250{NBSP}kt, δ_th >{NBSP}1, −1.02{NBSP}/rad, 3 sides"


def test_the_explorer_gets_the_rules_as_json():
    rules = FR.to_json()
    assert rules["decimal"] == "," and rules["thousands"] == NNBSP and rules["minus"] == MINUS
    assert rules["group_from"] == 10000 and math.isclose(rules["sci_below"], 1e-4)


SRC = Path(__file__).resolve().parent.parent / "src" / "flightdyn"
#: Number formatting for people: the decimal mark swapped, or a thousands grouping written by hand.
FORMATTING = re.compile(r"""\.replace\(\s*["']\.["']\s*,\s*["'],|\.replace\(\s*["']-["']\s*,\s*["']−["']""")


def test_only_i18n_formats_numbers_for_people():
    """No decimal-comma or minus-sign logic outside ``i18n`` (issue 24's check): the seven other
    mechanisms are gone and do not come back."""
    found = []
    for path in SRC.rglob("*.py"):
        if path.parent.name == "i18n":
            continue
        text = path.read_text(encoding="utf-8")
        found += [f"{path.relative_to(SRC)}:{text[:m.start()].count(chr(10)) + 1}" for m in FORMATTING.finditer(text)]
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, ast.ClassDef) and node.name in ("DecimalComma", "Comma"):
                found.append(f"{path.relative_to(SRC)}: class {node.name}")
    assert not found, found


def test_the_formatting_check_catches_a_decimal_comma():
    assert FORMATTING.search('f"{x:.2f}".replace(".", ",")')
    assert FORMATTING.search("s.replace('-', '−')")
    assert FORMATTING.search('f"{ms:g}".replace(".", "," if lang == "fr" else ".")')

