"""Tests of ``flightdyn turn``, run as a user runs it: ``python -m flightdyn turn ...`` in a subprocess.

Expected values are hand calculations written here and the seed's tables typed from seed 001.
"""

from __future__ import annotations

import csv
import io
import itertools
import json
import math
import subprocess
import sys

import pytest

import flightdyn as fd

G0 = 9.80665
KT = 1852.0 / 3600.0

CONTRACT_KEYS = {"speed_kt", "speed_mps", "bank_deg", "radius_nm", "radius_m", "rate_deg_per_min",
                 "rate_rad_per_s", "half_turn_s", "load_factor"}

# Seed 001, last page, typed from the seed text (g = 9.81): rows 120 ... 280 kt, columns 10 ... 30°.
SEED_RADIUS_NM = [
    [1.2, 0.8, 0.6, 0.4, 0.4, 0.4], [1.6, 1.1, 0.8, 0.6, 0.6, 0.5], [2.1, 1.4, 1.0, 0.8, 0.7, 0.6],
    [2.7, 1.8, 1.3, 1.0, 0.9, 0.8], [3.3, 2.2, 1.6, 1.2, 1.1, 1.0], [4.0, 2.6, 1.9, 1.5, 1.4, 1.2],
    [4.8, 3.1, 2.3, 1.8, 1.6, 1.5], [5.6, 3.7, 2.7, 2.1, 1.9, 1.7], [6.5, 4.3, 3.1, 2.4, 2.2, 2.0],
]
SEED_RATE = [
    [96, 146, 199, 255, 278, 315], [83, 125, 170, 218, 239, 270], [72, 110, 149, 191, 209, 237],
    [64, 98, 133, 170, 186, 210], [58, 88, 119, 153, 167, 189], [53, 80, 108, 139, 152, 172],
    [48, 73, 99, 127, 139, 158], [44, 68, 92, 118, 128, 146], [41, 63, 85, 109, 119, 135],
]
SEED_HALF_TURN = [
    [112, 74, 54, 42, 39, 34], [131, 86, 63, 49, 45, 40], [149, 98, 72, 57, 52, 46],
    [168, 111, 81, 64, 58, 51], [187, 123, 91, 71, 65, 57], [206, 135, 100, 78, 71, 63],
    [224, 148, 109, 85, 78, 68], [243, 160, 118, 92, 84, 74], [262, 172, 127, 99, 91, 80],
]


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "flightdyn", "turn", *args], capture_output=True, text=True,
                          timeout=120)


def run_json(*args: str) -> dict:
    proc = run(*args, "--json")
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def assert_bad_input(proc: subprocess.CompletedProcess, *fragments: str) -> None:
    assert proc.returncode == 2, (proc.stdout, proc.stderr)
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    for fragment in fragments:
        assert fragment in lines[0], lines[0]


def test_speed_and_bank_json_contract_and_hand_values():
    doc = run_json("--speed", "180kt", "--bank", "27deg")
    assert CONTRACT_KEYS <= set(doc)
    # V = 92.6 m/s; R = 92.6² / (9.80665 tan 27°) = 8574.76 / 4.996738 = 1716.07 m = 0.92660 NM
    assert doc["speed_kt"] == pytest.approx(180.0)
    assert doc["speed_mps"] == pytest.approx(92.6)
    assert doc["bank_deg"] == pytest.approx(27.0)
    assert doc["radius_m"] == pytest.approx(1716.07, abs=0.01)
    assert doc["radius_nm"] == pytest.approx(0.92660, abs=1e-5)
    # ω = V / R = 0.0539605 rad/s = 185.50 °/min; T180 = π / ω = 58.220 s; n = 1 / cos 27° = 1.12233
    assert doc["rate_rad_per_s"] == pytest.approx(0.0539605, abs=1e-7)
    assert doc["rate_deg_per_min"] == pytest.approx(185.50, abs=0.01)
    assert doc["half_turn_s"] == pytest.approx(58.220, abs=1e-3)
    assert doc["load_factor"] == pytest.approx(1.12233, abs=1e-5)
    assert doc["g_mps2"] == G0
    rules = {r["rule"]: r for r in doc["rules_of_thumb"]}
    # 27° rules apply: V/100 + V/1000 − 1 = 0.98 NM at 180 kt
    assert rules["radius_27_deg_mental"]["value"] == pytest.approx(0.98)


def test_speed_and_bank_human_output():
    proc = run("--speed", "180kt", "--bank", "27deg")
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout
    for text in ("180.0 kt", "27.00°", "1.122 g", "0.927 NM", "1716 m", "5630 ft", "185.5°/min", "3.09°/s",
                 "58.2 s", "116.4 s"):
        assert text in out, text
    # the rules of thumb beside the exact values
    assert "Rules of thumb" in out
    assert "R ≈ V/100 + V/1000 − 1" in out and "0.98 NM" in out
    assert "T180 ≈ V / 3" in out and "60 s" in out


PAIR_FLAGS = {"speed": ("--speed", "180kt"), "bank": ("--bank", "27"), "radius": ("--radius", "0.9266045632799018"),
              "rate": ("--rate", "185.50236568101656"), "half_turn": ("--half-turn", "58.22028177565836")}


@pytest.mark.parametrize("a,b", [p for p in itertools.combinations(PAIR_FLAGS, 2) if p != ("rate", "half_turn")],
                         ids=lambda x: str(x))
def test_any_two_quantities_give_the_same_turn(a, b):
    doc = run_json(*PAIR_FLAGS[a], *PAIR_FLAGS[b])
    assert doc["speed_kt"] == pytest.approx(180.0, rel=1e-9)
    assert doc["bank_deg"] == pytest.approx(27.0, rel=1e-9)
    assert doc["radius_m"] == pytest.approx(doc["speed_mps"] / doc["rate_rad_per_s"], rel=1e-12)


def test_units_on_the_command_line():
    # 3 °/s = 180 °/min; 1768.57 m = 0.95493 NM; 1 min = 60 s
    a = run_json("--speed", "92.6m/s", "--rate", "3deg/s", "--g", "9.81")
    assert a["rate_deg_per_min"] == pytest.approx(180.0)
    assert a["radius_m"] == pytest.approx(92.6 / (math.pi / 60), rel=1e-12)
    assert a["bank_deg"] == pytest.approx(26.3006, abs=1e-4)
    b = run_json("--speed", "180", "--half-turn", "1min", "--g", "9.81")
    assert b["rate_deg_per_min"] == pytest.approx(180.0)
    c = run_json("--bank", "0.4712389rad", "--radius", "1716.0717m")
    assert c["bank_deg"] == pytest.approx(27.0, abs=1e-5)
    assert c["speed_kt"] == pytest.approx(180.0, abs=1e-3)


def test_mach_speed_needs_altitude():
    # a(10000 m) = 299.4617 m/s -> M0.7 = 209.6232 m/s
    doc = run_json("--speed", "M0.7", "--altitude", "10000", "--bank", "25")
    assert doc["speed_mps"] == pytest.approx(209.6232, abs=1e-3)
    assert_bad_input(run("--speed", "M0.7", "--bank", "25"), "M0.7", "Mach", "--altitude")


def test_rate_one_rules_appear_for_a_rate_one_turn():
    doc = run_json("--speed", "180kt", "--rate", "180", "--g", "9.81")
    rules = {r["rule"]: r for r in doc["rules_of_thumb"]}
    assert rules["rate_one_bank_15_percent"]["value"] == pytest.approx(27.0)
    assert rules["rate_one_radius_5_per_mille"]["value"] == pytest.approx(0.9)
    assert rules["rate_one_bank_15_percent"]["exact"] == pytest.approx(26.3006, abs=1e-4)


@pytest.mark.parametrize("kind,seed", [("radius", SEED_RADIUS_NM), ("rate", SEED_RATE), ("half-turn", SEED_HALF_TURN)])
def test_tables_json_match_the_seed_with_g_981(kind, seed):
    doc = run_json("--table", kind, "--g", "9.81")
    assert doc["speeds_kt"] == [120, 140, 160, 180, 200, 220, 240, 260, 280]
    assert doc["banks_deg"] == [10, 15, 20, 25, 27, 30]
    assert doc["values"] == seed
    assert doc["differs_from_seed"] == []


def test_tables_with_standard_gravity_say_which_cells_change():
    doc = run_json("--table", "half-turn")
    assert doc["g_mps2"] == G0
    changed = [(c["speed_kt"], c["bank_deg"], c["seed_value"], c["value"]) for c in doc["differs_from_seed"]]
    assert changed == [(160, 10, 149, 150), (180, 20, 81, 82), (240, 30, 68, 69)]
    proc = run("--table", "rate")
    assert proc.returncode == 0
    assert "160 kt, 30°: seed 237, here 236" in proc.stdout
    assert run_json("--table", "radius")["differs_from_seed"] == []


def test_table_human_output_is_aligned():
    proc = run("--table", "radius", "--g", "9.81")
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    rows = [ln for ln in lines if ln.strip().endswith(("0.4", "0.5", "0.6", "0.8", "1.0", "1.2", "1.5", "1.7", "2.0"))
            and " kt " in ln]
    assert len(rows) == 9
    assert len({len(r) for r in rows}) == 1  # aligned columns
    assert rows[0].split()[2:] == ["1.2", "0.8", "0.6", "0.4", "0.4", "0.4"]
    assert "cell for cell" in proc.stdout


def test_table_csv():
    proc = run("--table", "rate", "--g", "9.81", "--csv")
    assert proc.returncode == 0, proc.stderr
    rows = list(csv.reader(io.StringIO(proc.stdout)))
    assert rows[0] == ["speed_kt/bank_deg", "10", "15", "20", "25", "27", "30"]
    assert [int(x) for x in rows[1][1:]] == SEED_RATE[0]
    assert [[int(x) for x in r[1:]] for r in rows[1:]] == SEED_RATE


def test_table_custom_axes():
    # 100 kt, 45°: R = 51.444² / (9.81 × 1) = 269.78 m = 0.1457 NM -> 0.1
    doc = run_json("--table", "radius", "--g", "9.81", "--speeds", "100kt", "--banks", "45")
    assert doc["values"] == [[0.1]]
    assert doc["exact"][0][0] == pytest.approx(269.78 / 1852, abs=1e-5)


def test_standard_rates_and_holding():
    doc = run_json("--speed", "180kt", "--standard-rates", "--g", "9.81")
    names = [s["name"] for s in doc["standard_rates"]]
    assert names == ["rate 1/2", "rate 1", "rate 2"]
    one = doc["standard_rates"][1]
    assert CONTRACT_KEYS <= set(one)
    assert one["rate_deg_per_s"] == pytest.approx(3.0)
    assert one["bank_deg"] == pytest.approx(26.3006, abs=1e-4)
    assert one["rule_bank_deg"] == pytest.approx(27.0)
    assert one["half_turn_s"] == pytest.approx(60.0) and one["full_turn_s"] == pytest.approx(120.0)
    assert doc["holding"]["bank_deg"] == pytest.approx(25.0) and doc["holding"]["limited_by"] == "bank limit"
    doc30 = run_json("--speed", "180kt", "--standard-rates", "--holding-max-bank", "30", "--g", "9.81")
    assert doc30["holding"]["limited_by"] == "rate one"
    assert doc30["holding"]["bank_deg"] == pytest.approx(26.3006, abs=1e-4)
    proc = run("--speed", "180kt", "--standard-rates")
    assert proc.returncode == 0 and "Holding-pattern turn" in proc.stdout and "15 % rule" in proc.stdout


def test_aircraft_limits():
    doc = run_json("--aircraft", "A320", "--altitude", "10000", "--mach", "0.7", "--mass-coeff", "0.5",
                   "--static-margin", "0.2")
    assert doc["aircraft"] == "A320" and doc["limited_by"] == "thrust" and doc["level_status"] == "ok"
    assert doc["max_bank_deg"] == pytest.approx(58.29, abs=0.01)
    from flightdyn.turns.performance import turn_limits

    api = turn_limits(fd.get_aircraft("A320"), altitude=10000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    assert doc["stall_bank_deg"] == pytest.approx(math.degrees(api.stall_bank), abs=1e-9)  # the CLI prints the API's
    phi = math.radians(doc["max_bank_deg"])
    v = doc["va_mps"]
    assert v == pytest.approx(209.6232, abs=1e-3)
    assert doc["min_radius_m"] == pytest.approx(v * v / (G0 * math.tan(phi)), rel=1e-9)
    assert doc["max_rate_deg_per_s"] == pytest.approx(math.degrees(G0 * math.tan(phi) / v), rel=1e-9)
    assert doc["max_load_factor"] == pytest.approx(1 / math.cos(phi), rel=1e-9)
    # the defaults are k_m = 0.5, m_s = 0.2
    assert run_json("--aircraft", "a-320", "--altitude", "10000", "--mach", "M0.7")["max_bank_deg"] == doc["max_bank_deg"]
    proc = run("--aircraft", "A320", "--altitude", "10000", "--mach", "0.7")
    assert proc.returncode == 0 and "limited by thrust" in proc.stdout and "58.29°" in proc.stdout


def test_aircraft_all_and_no_level_flight():
    doc = run_json("--aircraft", "all", "--altitude", "FL330", "--mach", "0.78")
    assert [p["aircraft"] for p in doc["points"]] == ["A320", "B737-800", "A319", "A321", "B737-700", "B737-300"]
    doc = run_json("--aircraft", "A320", "--altitude", "10000", "--mach", "0.3")
    assert doc["level_status"] == "no-equilibrium" and doc["max_bank_deg"] is None
    proc = run("--aircraft", "A320", "--altitude", "10000", "--mach", "0.3")
    assert proc.returncode == 0 and "no level turn is possible" in proc.stdout


@pytest.mark.slow
def test_figures(tmp_path):
    chart = tmp_path / "turns.png"
    proc = run("--aircraft", "A320", "--chart", str(chart))
    assert proc.returncode == 0, proc.stderr
    assert chart.stat().st_size > 10000
    emap = tmp_path / "rules.png"
    doc = run_json("--error-map", str(emap))
    assert emap.stat().st_size > 10000
    assert len(doc["rules"]) == 19


def test_help_has_examples():
    proc = run("--help")
    assert proc.returncode == 0
    assert "examples:" in proc.stdout and "flightdyn turn --speed 180kt --bank 27deg" in proc.stdout


@pytest.mark.parametrize("args,fragments", [
    (("--speed", "180kt", "--bank", "95deg"), ["bank angle = 95 deg is outside the allowed range (0, 90) deg"]),
    (("--speed", "180kt", "--bank", "0"), ["bank angle = 0 deg", "(0, 90)"]),
    (("--speed", "180kt",), ["exactly two of --speed, --bank, --radius, --rate, --half-turn", "got --speed"]),
    ((), ["exactly two", "got none"]),
    (("--speed", "180kt", "--bank", "27", "--radius", "1"), ["over-determined"]),
    (("--rate", "180", "--half-turn", "60"), ["--rate and --half-turn are the same quantity"]),
    (("--speed=-180kt", "--bank", "20"), ["speed = -180 kt is outside the allowed range (0.5, 1000) kt"]),
    (("--speed", "180kt", "--radius", "0"), ["turn radius = 0 NM"]),
    (("--speed", "180kt", "--bank", "abc"), ["--bank", "'abc'", "27deg"]),
    (("--speed", "180kt", "--bank", "20kg"), ["angle", "20kg"]),
    (("--speed", "180kt", "--bank", "20", "--g", "0"), ["gravity g = 0"]),
    (("--table", "diameter"), ["--table", "'diameter'", "radius"]),
    (("--table", "radius", "--speed", "100"), ["--speed does not apply to --table"]),
    (("--table", "radius", "--json", "--csv"), ["--json and --csv"]),
    (("--aircraft", "A380", "--altitude", "1000", "--mach", "0.5"), ["A380", "A320"]),
    (("--aircraft", "A320", "--altitude", "20000", "--mach", "0.5"), ["20000", "[0, 11000]"]),
    (("--aircraft", "A320", "--altitude", "8000", "--mach", "0.5", "--mass-coeff", "2"), ["k_m = 2", "[0.1, 1]"]),
    (("--aircraft", "A320", "--altitude", "8000", "--mach", "1.5"), ["Mach number = 1.5", "[0.05, 1)"]),
    (("--aircraft", "A320", "--altitude", "8000"), ["--mach"]),
    (("--aircraft", "A320", "--altitude", "8000", "--mach", "0.7", "--bank", "30"), ["--bank does not apply"]),
    (("--speed", "180kt", "--standard-rates", "--bank", "20"), ["--standard-rates takes --speed only"]),
])
def test_bad_input_exits_2_with_one_line(args, fragments):
    assert_bad_input(run(*args), *fragments)
