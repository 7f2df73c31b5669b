"""The classroom routes of the explorer (issue 16): palette, handling table, turn limits, rule domains.

Truth comes from elsewhere: the command line run in-process (``flightdyn turn --aircraft``), the
feedback design's own closed-loop eigenvalues (``/api/feedback`` and the library), the modes of
A5 (``/api/modes``) and the library's palette and rules.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.cli import main as cli_main


COND = {"aircraft": "A320", "altitude": "8000", "mach": "0.7", "static_margin": "0.2", "mass_coeff": "0.5"}


#: Heavy workers of the test client (tests/conftest.py): 0, the heavy routes in server threads.
WEB_HEAVY_WORKERS = 0


def get(client, path, **params):
    r = client.get(path, params=params)
    assert r.status_code == 200, r.text
    return r.json()


def sorted_eigs(pairs):
    return sorted((round(re, 9), round(abs(im), 9), np.sign(im)) for re, im in pairs)


def test_palette_is_the_library_palette(client):
    from flightdyn.core.palette import palette_record

    assert get(client, "/api/palette") == palette_record()


@pytest.mark.parametrize("aircraft, altitude, mach", [("A320", "8000", "0.7"), ("B737-300", "FL300", "0.75")])
def test_turn_limits_equal_the_command_line(client, capsys, aircraft, altitude, mach):
    doc = get(client, "/api/turn_limits", aircraft=aircraft, altitude=altitude, mach=mach, static_margin="0.2",
              mass_coeff="0.5")
    capsys.readouterr()
    assert cli_main(["turn", "--aircraft", aircraft, "--altitude", altitude, "--mach", mach, "--static-margin", "0.2",
                     "--mass-coeff", "0.5", "--json"]) == 0
    cli = json.loads(capsys.readouterr().out)
    assert doc == cli
    assert doc["limited_by"] in ("thrust", "stall") and 0 < doc["max_bank_deg"] < 90


def test_turn_limits_by_speed_and_refusals(client):
    no_mach = {k: v for k, v in COND.items() if k != "mach"}
    by_tas = get(client, "/api/turn_limits", **no_mach, speed="420kt")
    lim = fd.turn_limits(fd.get_aircraft("A320"), altitude=8000, va=420 * 1852 / 3600, static_margin=0.2, mass_coeff=0.5)
    assert by_tas["max_bank_deg"] == float(np.rad2deg(lim.max_bank))
    r = client.get("/api/turn_limits", params=COND | {"speed": "250kt"})
    assert r.status_code == 422 and "exactly one of mach" in r.json()["error"]
    r = client.get("/api/turn_limits", params=COND | {"mach": "1.3"})
    assert r.status_code == 422 and "1.3" in r.json()["error"]


def test_handling_table_open_and_closed_loop(client):
    design = {"category": "B", "ph_zeta_min": "0.5"}
    doc = get(client, "/api/handling_table", **COND, **design, closed_loop="true")
    cols = {(c["loop"], c["model"]): c for c in doc["columns"]}
    assert set(cols) == {("open", "A4"), ("open", "A5"), ("closed", "A4"), ("closed", "A5")}
    # Open loop on A4: the levels of /api/handling (which grades A4).
    hq = get(client, "/api/handling", **COND, category="B")
    for key in ("overall", "phugoid", "sp_damping", "sp_frequency"):
        assert cols["open", "A4"]["levels"][key] == hq["levels"][key]
    assert cols["open", "A4"]["values"]["cap"] == hq["levels"]["cap"]
    # The 5-state phugoid is the one of /api/modes (phugoid_a5); the short period nearly A4's.
    modes = get(client, "/api/modes", **COND)
    assert cols["open", "A5"]["values"]["ph_zeta"] == pytest.approx(modes["phugoid_a5"]["zeta"], rel=1e-12)
    assert cols["open", "A5"]["values"]["sp_zeta"] == pytest.approx(modes["short_period"]["zeta"], rel=1e-3)
    # Closed loop on A4: the eigenvalues the design itself reports, and the gains of /api/feedback.
    fb = get(client, "/api/feedback", **COND, **design, responses="false")
    assert doc["K"] == fb["K"]
    assert sorted_eigs(cols["closed", "A4"]["eigenvalues"]) == sorted_eigs(fb["closed_loop_eigenvalues"])
    assert cols["closed", "A4"]["levels"]["overall"] == fb["levels_after"]["overall"] == 1
    # The aircraft's level is the 5-state model's (SPEC decision 14).
    assert doc["overall"] == {"model": "A5", "open_loop": cols["open", "A5"]["levels"]["overall"],
                              "closed_loop": cols["closed", "A5"]["levels"]["overall"]}
    # The bands are MIL-F-8785C's (SPEC decision 10), Category B.
    bands = {c["criterion"]: c["bands"] for c in doc["criteria"]}
    assert bands["phugoid"][0]["zeta_min"] == 0.04 and bands["phugoid"][2]["t_double_min_s"] == 55.0
    assert (bands["sp_damping"][0]["low"], bands["sp_damping"][0]["high"]) == (0.30, 2.00)
    assert (bands["sp_frequency"][1]["cap_low"], bands["sp_frequency"][1]["cap_high"]) == (0.038, 10.0)


def test_handling_table_closed_loop_on_a5_by_hand(client):
    """A5 − b5 [0, K] computed here from the library's linear model."""
    from flightdyn.qualities.control_design import design_phr_feedback
    from flightdyn.qualities.handling import handling_from_eigenvalues, n_per_alpha_from_trim
    from flightdyn.analysis.modes import drop_altitude_root

    doc = get(client, "/api/handling_table", **COND, closed_loop="true")
    tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    lin = fd.linearize(tr)
    k = design_phr_feedback(tr).K
    closed5 = lin.A5 - np.outer(lin.B5[:, 0], np.concatenate([[0.0], k]))
    eigs = drop_altitude_root(np.linalg.eigvals(closed5))
    hl = handling_from_eigenvalues(eigs, n_alpha=n_per_alpha_from_trim(tr))
    col = next(c for c in doc["columns"] if c["loop"] == "closed" and c["model"] == "A5")
    assert col["values"]["ph_zeta"] == pytest.approx(float(hl.ph_zeta), rel=1e-9)
    assert col["levels"]["overall"] == int(hl.overall)


def test_handling_table_refusals_and_no_equilibrium(client):
    r = client.get("/api/handling_table", params=COND | {"sp_zeta": "0.6"})
    assert r.status_code == 422 and r.json()["error"] == "sp_zeta applies to closed_loop=true only"
    r = client.get("/api/handling_table", params=COND | {"category": "D"})
    assert r.status_code == 422 and "'D'" in r.json()["error"]
    doc = get(client, "/api/handling_table", **(COND | {"altitude": "11000", "mach": "0.3", "mass_coeff": "1"}))
    assert doc["status"] == "no-equilibrium" and doc["assessed"] is False and doc["columns"] == []


def test_rule_domains_cover_every_rule(client):
    from flightdyn.turns.relations import level_turn_aviation
    from flightdyn.turns.rules import RULES

    doc = get(client, "/api/rule_domains")
    assert set(doc["rules"]) == set(RULES)
    # The seed's own examples lie inside their rules' domains: rate one at 180 kt (27°), 27° at 200 kt.
    bank = float(np.rad2deg(level_turn_aviation(speed_kt=180, rate_deg_per_min=180).bank))
    dom = doc["rules"]["rate_one_bank_15_percent"]
    assert dom["speed_kt"][0] <= 180 <= dom["speed_kt"][1] and dom["bank_deg"][0] <= bank <= dom["bank_deg"][1]
    # The rate-one bank at the top of the seed's rate-one table (240 kt) is inside the bank range.
    top = float(np.rad2deg(level_turn_aviation(speed_kt=240, rate_deg_per_min=180).bank))
    assert top <= dom["bank_deg"][1] + doc["bank_slack_deg"]
    assert doc["rules"]["radius_27_deg_mental"]["bank_deg"] == [27.0, 27.0]
