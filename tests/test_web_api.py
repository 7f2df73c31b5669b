"""The web explorer's JSON API (FastAPI TestClient): the library's and the command line's answers, exactly.

Truth is obtained independently of the API: the library functions called directly
(``fd.trim``, ``wind_shear``, ``design_phr_feedback``, ``trim_grid``, ``level_turn_aviation``) and
the command line run in-process (``flightdyn.cli.main``) for the same condition.
"""

from __future__ import annotations

import json
import math
import warnings
from pathlib import Path

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.cli import main as cli_main

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient

from flightdyn.web import create_app
from flightdyn.web import app as webapp

AIRCRAFT = ["A320", "B737-800", "A319", "A321", "B737-700", "B737-300"]
COND = {"aircraft": "A320", "altitude": "8000", "mach": "0.7", "static_margin": "0.2", "mass_coeff": "0.5"}
CLI_COND = ["--aircraft", "A320", "--altitude", "8000", "--mach", "0.7", "--static-margin", "0.2", "--mass-coeff", "0.5"]


def cli_json(capsys, *argv):
    """The command line's JSON document, run in-process."""
    capsys.readouterr()
    assert cli_main(list(argv)) == 0
    return json.loads(capsys.readouterr().out)


def cli_error(capsys, *argv):
    """The command line's one-line error for bad input (exit status 2)."""
    capsys.readouterr()
    assert cli_main(list(argv)) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err
    return err


def ok(client, path, params=None):
    params = None if params is None else {k: v for k, v in params.items() if v is not None}
    r = client.get(path, params=params)
    assert r.status_code == 200, r.text
    return r.json()


# --- the answers equal the command line's and the library's ------------------------------------


def test_aircraft_equals_cli(client, capsys):
    assert ok(client, "/api/aircraft") == cli_json(capsys, "aircraft", "--json")


@pytest.mark.parametrize("name", AIRCRAFT, ids=AIRCRAFT)
def test_trim_equals_library(client, name):
    doc = ok(client, "/api/trim", COND | {"aircraft": name})
    tr = fd.trim(name, altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    assert doc["status"] == tr.status and doc["aircraft"] == name
    assert doc["alpha_rad"] == tr.alpha and doc["dphr_rad"] == tr.dphr and doc["dth"] == tr.dth
    assert doc["state"] == list(tr.state) and doc["control"] == list(tr.control)
    assert doc["residual"] < 1e-9


def test_trim_and_modes_equal_cli_with_units(client, capsys):
    params = {"aircraft": "airbus a-320", "altitude": "FL260", "speed": "M0.72", "static_margin": "0.2",
              "mass_coeff": "0.6", "gamma": "1deg"}
    flags = ["--aircraft", "airbus a-320", "--altitude", "FL260", "--speed", "M0.72", "--static-margin", "0.2",
             "--mass-coeff", "0.6", "--gamma", "1deg"]
    assert ok(client, "/api/trim", params) == cli_json(capsys, "trim", *flags, "--json")
    assert ok(client, "/api/modes", params) == cli_json(capsys, "modes", *flags, "--json")
    doc = ok(client, "/api/trim", COND | {"altitude": "5000", "mach": None, "speed": "250kt"})
    assert doc["va_mps"] == pytest.approx(250 * 1852 / 3600, rel=1e-12)


def test_modes_equal_library(client):
    doc = ok(client, "/api/modes", COND)
    tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    lin = fd.linearize(tr)
    assert np.array_equal(np.array(doc["A"]), lin.A) and np.array_equal(np.array(doc["B"]), lin.B)
    eig = np.linalg.eigvals(lin.A4)  # independent of flightdyn.analysis.modes (its own quartic solver)
    got = np.array([complex(re, im) for re, im in doc["eigenvalues"]])
    assert np.allclose(np.sort_complex(got), np.sort_complex(eig), rtol=1e-9, atol=1e-12)
    sp = doc["short_period"]
    big = eig[np.argmax(np.abs(eig))]
    assert sp["wn_radps"] == pytest.approx(abs(big), rel=1e-9)
    assert sp["zeta"] == pytest.approx(-big.real / abs(big), rel=1e-9)
    assert doc["phugoid_a5"]["period_s"] < doc["phugoid"]["period_s"]  # SPEC decision 8


def test_no_equilibrium_point(client):
    params = COND | {"altitude": "10000", "mach": "0.4", "mass_coeff": "1"}
    doc = ok(client, "/api/modes", params)
    assert doc["status"] == "no-equilibrium"
    assert all(doc[k] is None for k in ("alpha_rad", "dphr_rad", "dth", "state", "control", "A", "B", "short_period"))
    hq = ok(client, "/api/handling", params)
    assert hq["assessed"] is False and hq["levels"] is None and "no equilibrium" in hq["verdict"]
    r = client.get("/api/simulate", params=params)
    assert r.status_code == 422 and r.json()["error"].startswith("trim status is 'no-equilibrium'")


def test_post_body_equals_get(client):
    body = {"aircraft": "A320", "altitude": 8000, "mach": 0.7, "static_margin": 0.2, "mass_coeff": 0.5}
    r = client.post("/api/modes", json=body)
    assert r.status_code == 200
    assert r.json() == ok(client, "/api/modes", COND)


def test_custom_aircraft_is_data(client):
    record = {k: v for k, v in ok(client, "/api/aircraft")["aircraft"][0].items()}
    record |= {"name": "Test", "full_name": "Test aircraft", "mtow_kg": 80000.0}
    doc = client.post("/api/trim", json=COND | {"aircraft": record}).json()
    from flightdyn.model.registry import aircraft_from_record

    ac = aircraft_from_record(record, source="test")
    tr = fd.trim(ac, altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    assert doc["aircraft"] == "Test" and doc["alpha_rad"] == tr.alpha and doc["mass_kg"] == tr.mass
    env = client.post("/api/envelope", json={"aircraft": {"aircraft": [record]}, "static_margin": 0.2, "mass_coeff": 0.5,
                                             "altitude": "3000:9000:3000", "mach": [0.5, 0.7]})
    assert env.status_code == 200 and env.json()["aircraft"] == "Test"


@pytest.mark.parametrize("change, fragment, code, params", [
    ({"wing_area_m2": -1.0}, "field 'wing_area_m2' = -1.0 is outside the plausible range [5, 1000]",
     "aircraft_field_range", {"field": "wing_area_m2", "value": "-1.0", "low": 5.0, "high": 1000.0}),
    ({"owe_kg": 8e4}, "must exceed owe_kg", "aircraft_mass_order", {"mtow": 73500.0, "owe": 80000.0}),
    ({"__class__": "os.system"}, "unknown field '__class__'", "aircraft_unknown_fields", {"fields": "'__class__'"}),
    ({"mtow_kg": "1e5"}, "must be a number", "aircraft_field_number", {"field": "mtow_kg", "value": "'1e5'"}),
    ({"engine_count": 0}, "engine_count", "aircraft_engine_count", {"value": "0"}),
    ({"name": " "}, "has no 'name'", "aircraft_name_missing", {}),
    ({"name": "../x"}, "is not allowed", "aircraft_name_refused", {"value": "'../x'"}),
    ({"full_name": 3}, "must be text", "aircraft_text_field", {"field": "full_name", "value": "3", "most": 100}),
    ({"openap_type": "A320"}, "OpenAP type code", "aircraft_openap_type", {"value": "'A320'"}),
    ({"jsbsim_model": "747"}, "JSBSim models", "aircraft_jsbsim_model", {"value": "'747'", "choices": "A320, 737"}),
    ({"limits": 5}, "must be a table", "aircraft_limits_table", {"value": "5"}),
    ({"limits": {"vne_kt": 300}}, "unknown limit 'vne_kt'", "aircraft_unknown_limits", {"limits": "'vne_kt'"}),
    ({"limits": {"vmo_kt": {"value": 350, "source": "\x07"}}}, "the source of limit 'vmo_kt'", "aircraft_limit_source",
     {"limit": "vmo_kt", "most": 200}),
], ids=["negative", "owe", "unknown-field", "text-number", "engines", "no-name", "bad-name", "text-field", "openap",
        "jsbsim", "limits-table", "unknown-limit", "limit-source"])
def test_custom_aircraft_validated(client, change, fragment, code, params):
    """A custom aircraft's refused field: the English line, and the code and values the page says it with in its
    language (issue 27, item 3)."""
    record = ok(client, "/api/aircraft")["aircraft"][0] | change
    r = client.post("/api/trim", json=COND | {"aircraft": record})
    assert r.status_code == 422 and fragment in r.json()["error"]
    assert r.json()["code"] == code and params.items() <= r.json()["params"].items(), r.json()["params"]


def test_a_custom_aircraft_without_a_field_is_said_by_its_code(client):
    record = {k: v for k, v in ok(client, "/api/aircraft")["aircraft"][0].items() if k != "wing_area_m2"}
    r = client.post("/api/trim", json=COND | {"aircraft": record})
    assert (r.status_code, r.json()["code"], r.json()["params"]) == (422, "aircraft_field_missing", {"field": "wing_area_m2"})


def test_no_request_reads_a_file(client, monkeypatch, tmp_path):
    (tmp_path / "plane.toml").write_text("not read")
    called = []
    from flightdyn.model import registry

    monkeypatch.setattr(registry, "load_aircraft_file", lambda path: called.append(path))
    monkeypatch.setattr(Path, "read_text", lambda *a, **k: called.append(a))
    for name in (str(tmp_path / "plane.toml"), "plane.json", "../../etc/passwd", "C:\\x.toml"):
        r = client.get("/api/trim", params=COND | {"aircraft": name})
        assert r.status_code == 422 and "reads no files" in r.json()["error"]
        r = client.post("/api/trim", json=COND | {"aircraft": name})
        assert r.status_code == 422
    assert called == [], called


# --- bad input: 4xx with the command line's message -------------------------------------------


@pytest.mark.parametrize("param, value, flag", [
    ("altitude", "20000", "--altitude"),
    ("altitude", "abc", "--altitude"),
    ("altitude", "8000kg", "--altitude"),
    ("mach", "1.2", "--mach"),
    ("mach", "fast", "--mach"),
    ("mass_coeff", "2", "--mass-coeff"),
    ("static_margin", "nan", "--static-margin"),
    ("aircraft", "A999", "--aircraft"),
    ("gamma", "60deg", "--gamma"),
], ids=lambda v: str(v))
def test_errors_carry_the_cli_message(client, capsys, param, value, flag):
    r = client.get("/api/trim", params=COND | {param: value})
    assert r.status_code == 422
    message = r.json()["error"]
    flags = list(CLI_COND)
    if flag in flags:
        flags[flags.index(flag) + 1] = value
    else:
        flags += [flag, value]
    cli = cli_error(capsys, "trim", *flags, "--json")
    assert message and message in cli


@pytest.mark.parametrize("params, status, fragment", [
    ({"foo": "1"}, 422, "unknown parameter 'foo' for /api/trim"),
    ({"altitude": None}, 422, "missing parameter 'altitude'"),
    ({"mach": None}, 422, "missing parameter 'mach'"),
    ({"speed": "250kt"}, 422, "mach and speed are exclusive"),
    ({"aircraft": None}, 422, "missing parameter 'aircraft'"),
], ids=["unknown", "missing-altitude", "missing-mach", "both-speeds", "missing-aircraft"])
def test_structure_errors(client, params, status, fragment):
    r = client.get("/api/trim", params={k: v for k, v in (COND | params).items() if v is not None})
    assert r.status_code == status and fragment in r.json()["error"]


def test_repeated_parameter_refused(client):
    r = client.get("/api/trim?" + "&".join(f"{k}={v}" for k, v in COND.items()) + "&altitude=9000")
    assert r.status_code == 422 and "given twice" in r.json()["error"]


@pytest.mark.parametrize("path, params, fragment", [
    ("/api/simulate", COND | {"duration": "1000"}, "duration (s) = 1000 is outside the allowed range (0, 600]"),
    ("/api/simulate", COND | {"duration": "0"}, "duration (s) = 0 is outside"),
    ("/api/simulate", COND | {"dt": "0.001"}, "at most 6000 are allowed here"),
    ("/api/simulate", COND | {"models": "quantum"}, "models = 'quantum' is not allowed"),
    ("/api/simulate", COND | {"feedback": "1,2"}, "four gains"),
    ("/api/simulate", COND | {"category": "A"}, "apply to feedback=design only"),
    ("/api/simulate", COND | {"w_h": "1e6"}, "initial angle of attack alpha (deg)"),
    ("/api/feedback", COND | {"poles": "-1+j,x"}, "malformed pole 'x'"),
    ("/api/feedback", COND | {"poles": "-1,-2,-3,-3"}, "repeated pole"),
    ("/api/feedback", COND | {"ph_wn": "0.05"}, "give ph_wn and ph_zeta together"),
    ("/api/feedback", COND | {"category": "D"}, "category = 'D' is not allowed"),
    ("/api/envelope", {"aircraft": "A320", "static_margin": "0.2", "mass_coeff": "0.5", "altitude": "0:11000:10"},
     "at most 4000 are allowed"),
    ("/api/envelope", {"aircraft": "A320", "static_margin": "0.2", "mass_coeff": "0.5", "mach": "0.5,0.5"},
     "repeated values"),
    ("/api/envelope", {"aircraft": "A320", "static_margin": "0.2", "mass_coeff": "0.5", "altitude": "0:1e9:1"},
     "the envelope has 23000000023 points (1000000001 altitudes x 23 Mach numbers); at most 4000"),
    ("/api/turn", {"speed": "180kt"}, "exactly two of speed, bank, radius, rate, half_turn; got speed"),
    ("/api/turn", {"speed": "180kt", "bank": "95"}, "bank angle"),
    ("/api/turn", {"rate": "3deg/s", "half_turn": "60"}, "same quantity"),
    ("/api/turn", {"speed": "M0.7", "bank": "25"}, "is a Mach number"),
    ("/api/turn", {"table": "radius", "speed": "180"}, "speed does not apply to table"),
    ("/api/handling", COND | {"category": "Z"}, "category = 'Z' is not allowed"),
], ids=lambda v: v if isinstance(v, str) and v.startswith("/") else None)
def test_limits_and_bad_values(client, path, params, fragment):
    r = client.get(path, params=params)
    assert r.status_code == 422, r.text
    assert fragment in r.json()["error"]


def test_design_failure_is_4xx(client):
    r = client.get("/api/feedback", params=COND | {"sp_wn": "0.01"})
    assert r.status_code == 422 and "phugoid target omega_n" in r.json()["error"]


def test_request_size_limits(client):
    r = client.get("/api/trim?aircraft=" + "A" * (webapp.MAX_QUERY_BYTES + 10))
    assert r.status_code == 414 and "query string" in r.json()["error"]
    r = client.post("/api/trim", content=b"{" + b" " * (webapp.MAX_BODY_BYTES + 10) + b"}",
                    headers={"content-type": "application/json"})
    assert r.status_code == 413
    r = client.post("/api/trim", content=b"{not json", headers={"content-type": "application/json"})
    assert r.status_code == 400 and "not valid JSON" in r.json()["error"]
    r = client.post("/api/trim", json=[1, 2])
    assert r.status_code == 400 and "JSON object" in r.json()["error"]
    r = client.post("/api/trim", json=COND | {"altitude": [1, 2]})
    assert r.status_code == 422 and "must be a number or a text" in r.json()["error"]
    r = client.get("/api/trim", params={f"p{i}": "1" for i in range(webapp.MAX_PARAMETERS + 1)})
    assert r.status_code == 422 and "at most" in r.json()["error"]


def test_http_errors_are_json(client):
    r = client.get("/api/nothing")
    assert r.status_code == 404 and r.json()["error"].startswith("no such page")
    r = client.delete("/api/trim")
    assert r.status_code == 405 and "not allowed" in r.json()["error"]
    r = client.post("/api/turn", json={})
    assert r.status_code == 405


def test_host_guard_and_headers(client):
    r = client.get("/api/aircraft", headers={"host": "attacker.example:8050"})
    assert r.status_code == 400 and "not served here" in r.json()["error"]
    for host in ("127.0.0.1:8050", "localhost", "[::1]:8050"):
        assert client.get("/api/aircraft", headers={"host": host}).status_code == 200
    r = client.get("/")
    assert r.headers["x-content-type-options"] == "nosniff"
    assert "script-src 'self'" in r.headers["content-security-policy"]
    open_app = TestClient(create_app(allowed_hosts=None))
    assert open_app.get("/api/aircraft", headers={"host": "192.0.2.1"}).status_code == 200


# --- values of the analysis routes ---------------------------------------------------------------


def test_handling_equals_library(client):
    from flightdyn.qualities.handling import handling_from_trim

    for cat in "ABC":
        doc = ok(client, "/api/handling", COND | {"category": cat})
        hl = handling_from_trim(fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5), category=cat)
        assert doc["assessed"] and doc["category"] == cat
        lv = doc["levels"]
        assert (lv["overall"], lv["phugoid"], lv["sp_damping"], lv["sp_frequency"]) == (
            hl.overall, hl.phugoid, hl.sp_damping, hl.sp_frequency)
        assert lv["cap"] == hl.cap and doc["verdict"].startswith(f"Level {hl.overall} in category {cat}")
        # the region boundaries: omega = sqrt(CAP n/alpha) on the CAP limits of MIL-F-8785C
        sp1 = doc["regions"]["short_period"][0]
        assert sp1["wn_high"] == pytest.approx(math.sqrt(3.6 * hl.n_alpha))
        assert doc["regions"]["phugoid"][2]["re_max"] == pytest.approx(math.log(2) / 55)


def test_simulate_equals_library(client):
    from flightdyn.simulation.trajectory import wind_shear

    tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    doc = ok(client, "/api/simulate", COND | {"w_h": "3", "duration": "60", "dt": "0.5"})
    runs = {r["model"]: r for r in doc["runs"]}
    assert list(runs) == ["non-linear", "linear-4", "linear-5"] and doc["w_h_mps"] == 3.0
    ref_nl = wind_shear(tr, w_h=3.0, duration=60.0, dt=0.5)  # library defaults: rtol 1e-9
    ref_l4 = wind_shear(tr, w_h=3.0, duration=60.0, dt=0.5, linear=True)
    assert runs["non-linear"]["time_s"] == ref_nl.time.tolist()
    assert np.array_equal(runs["linear-4"]["alpha"], ref_l4["alpha"].values)
    for name, tol in (("alpha", 1e-6), ("theta", 1e-6), ("q", 1e-6), ("V_a", 1e-4)):
        assert np.max(np.abs(np.array(runs["non-linear"][name]) - ref_nl[name].values)) < tol
    assert runs["non-linear"]["alpha"][0] == pytest.approx(tr.alpha + math.atan(3.0 / tr.va), rel=1e-15)
    default = ok(client, "/api/simulate", COND)
    assert default["duration_s"] == 240.0 and len(default["runs"][0]["time_s"]) == webapp.DEFAULT_SAMPLES + 1


def test_simulate_closed_loop_with_gains(client):
    from flightdyn.qualities.control_design import design_phr_feedback
    from flightdyn.simulation.trajectory import wind_shear

    tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    k = design_phr_feedback(tr).K
    doc = ok(client, "/api/simulate", COND | {"feedback": ",".join(repr(float(v)) for v in k), "models": "linear-4",
                                              "duration": "30", "dt": "0.1"})
    ref = wind_shear(tr, duration=30.0, dt=0.1, linear=True, feedback=k)
    assert np.array_equal(doc["runs"][0]["dphr"], ref["dphr"].values)
    designed = ok(client, "/api/simulate", COND | {"feedback": "design", "duration": "10", "models": "linear-4"})
    assert designed["feedback"]["K"] == list(k)


def test_feedback_places_the_poles(client):
    from flightdyn.qualities.control_design import design_phr_feedback

    doc = ok(client, "/api/feedback", COND | {"ph_zeta_min": "0.5"})
    tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    design = design_phr_feedback(tr, ph_zeta_min=0.5)
    assert doc["K"] == list(design.K) and doc["level1"] is True
    lin = fd.linearize(tr)
    closed = np.linalg.eigvals(lin.A4 - lin.B4[:, :1] @ np.array(doc["K"])[None, :])  # independent check
    targets = np.array([complex(*p) for p in doc["target_poles"]])
    assert np.allclose(np.sort_complex(closed), np.sort_complex(targets), atol=1e-8)
    resp = doc["responses"]
    closed_nl = resp["closed_loop"][0]
    dv = np.abs(np.array(closed_nl["V_a"]) - tr.va)
    assert dv[-1] < 0.2 * dv.max()  # the closed loop brings V_a back within 240 s
    pairs = ok(client, "/api/feedback", COND | {"sp_wn": "2", "sp_zeta": "0.6", "ph_wn": "0.05", "ph_zeta": "0.3",
                                               "responses": "false"})
    assert "responses" not in pairs
    assert pairs["targets"]["sp_wn_radps"] == 2.0 and pairs["targets"]["ph_zeta"] == 0.3
    poles = "-1.2+1.5j,-1.2-1.5j,-0.02+0.05j,-0.02-0.05j"
    by_poles = ok(client, "/api/feedback", COND | {"poles": poles, "responses": "0"})
    assert by_poles["targets"]["source"] == "poles"


def test_envelope_equals_trim_grid(client):
    from flightdyn.qualities.handling import handling_from_grid

    params = {"aircraft": "A320", "altitude": "3000:10000:1000", "mach": "0.4,0.5,0.6,0.7,0.8", "static_margin": "0.2",
              "mass_coeff": "1", "category": "C"}
    doc = ok(client, "/api/envelope", params)
    ds = fd.trim_grid("A320", altitude=np.arange(3000, 10001, 1000), mach=[0.4, 0.5, 0.6, 0.7, 0.8],
                      static_margin=[0.2], mass_coeff=[1.0])
    assert doc["altitude_m"] == ds["altitude"].values.tolist() and doc["mach"] == ds["mach"].values.tolist()
    assert doc["status"] == ds["status"].values[0, :, :, 0, 0].tolist()
    assert sum(doc["counts"].values()) == 40 and doc["counts"]["no-equilibrium"] > 0  # the seed's grid has some
    hl = handling_from_grid(ds, category="C", aircraft=fd.get_aircraft("A320"))
    assert doc["level_overall"] == hl.overall[0, :, :, 0, 0].tolist()
    assert doc["level_sp_frequency"] == hl.sp_frequency[0, :, :, 0, 0].tolist()
    assert np.allclose(np.array(doc["cap"], dtype=float), hl.cap[0, :, :, 0, 0], equal_nan=True, rtol=1e-12, atol=0)
    zeta = np.array(doc["sp_zeta"], dtype=float)
    assert np.array_equal(np.isnan(zeta), ds["status"].values[0, :, :, 0, 0] == "no-equilibrium")
    default = ok(client, "/api/envelope", {"aircraft": "A320", "static_margin": "0.2", "mass_coeff": "0.5"})
    assert len(default["altitude_m"]) == 23 and default["altitude_m"][-1] == 11000.0


def test_turn_equals_cli(client, capsys):
    doc = ok(client, "/api/turn", {"speed": "180kt", "bank": "27"})
    cli = cli_json(capsys, "turn", "--speed", "180kt", "--bank", "27", "--json")
    assert {k: v for k, v in doc.items() if k not in ("given", "rules_of_thumb")} == {
        k: v for k, v in cli.items() if k not in ("given", "rules_of_thumb")}
    assert [{k: r[k] for k in cli["rules_of_thumb"][0]} for r in doc["rules_of_thumb"]] == cli["rules_of_thumb"]
    t = fd.level_turn_aviation(speed_kt=180, bank_deg=27)
    assert doc["radius_m"] == t.radius and doc["rate_rad_per_s"] == t.rate
    for params, flags in (({"bank": "25", "radius": "2NM"}, ["--bank", "25", "--radius", "2NM"]),
                          ({"speed": "250kt", "half_turn": "60s"}, ["--speed", "250kt", "--half-turn", "60s"]),
                          ({"speed": "M0.7", "altitude": "FL330", "rate": "3deg/s"},
                           ["--speed", "M0.7", "--altitude", "FL330", "--rate", "3deg/s"])):
        doc = ok(client, "/api/turn", params)
        cli = cli_json(capsys, "turn", *flags, "--json")
        assert doc["radius_m"] == cli["radius_m"] and doc["bank_deg"] == cli["bank_deg"]
    table = ok(client, "/api/turn", {"table": "radius", "g": "9.81"})
    assert table == cli_json(capsys, "turn", "--table", "radius", "--g", "9.81", "--json")


# --- the server never fails on input ----------------------------------------------------------


def test_fuzzed_parameters_never_500(client):
    hypothesis = pytest.importorskip("hypothesis")
    from hypothesis import strategies as st

    texts = st.one_of(st.sampled_from(["", "nan", "inf", "-1e308", "1e400", "FL999", "M2", "0x10", "1/0", "٣", "8000 m",
                                       "1,2", "0:1:0", "__import__('os')", "${jndi}", "\x00", "A320", "0.5", "8000"]),
                      st.text(max_size=12))
    paths = st.sampled_from(["/api/trim", "/api/modes", "/api/handling", "/api/turn", "/api/envelope", "/api/simulate"])

    @hypothesis.settings(max_examples=120, deadline=None, derandomize=True)
    @hypothesis.given(path=paths, key=st.sampled_from(["aircraft", "altitude", "mach", "speed", "static_margin",
                                                      "mass_coeff", "gamma", "bank", "duration", "dt", "w_h"]),
                      value=texts)
    def check(path, key, value):
        params = dict(COND) if path != "/api/turn" else {"speed": "180", "bank": "20"}
        if path == "/api/simulate":
            params["duration"] = "5"
        params[key] = value
        r = client.get(path, params=params)
        assert r.status_code in (200, 422), (path, key, value, r.status_code, r.text)
        if r.status_code == 422:
            assert r.json()["error"] and "\n" not in r.json()["error"]

    check()
    assert client.get("/api/trim", params=COND).status_code == 200  # still up


# --- page, assets, documentation ---------------------------------------------------------------


def test_page_and_assets_are_local(client):
    page = client.get("/")
    assert page.status_code == 200 and "/vendor/plotly.min.js" in page.text
    for path in ("/", "/static/app.js", "/static/style.css", "/docs"):
        text = client.get(path).text
        assert "http://" not in text and "https://" not in text and "cdn" not in text.lower(), path
    js = client.get("/vendor/plotly.min.js")
    assert js.status_code == 200 and js.content == webapp.plotly_js_path().read_bytes()
    assert js.headers["content-type"].startswith("text/javascript")


def test_openapi_lists_routes_and_parameters(client):
    spec = ok(client, "/openapi.json")
    for path in ("/api/aircraft", "/api/trim", "/api/modes", "/api/turn", "/api/simulate", "/api/envelope",
                 "/api/feedback", "/api/handling"):
        assert "get" in spec["paths"][path]
    names = [p["name"] for p in spec["paths"]["/api/trim"]["get"]["parameters"]]
    assert names == ["aircraft", "altitude", "mach", "speed", "static_margin", "mass_coeff", "gamma"]
    assert "post" in spec["paths"]["/api/modes"]
    docs = client.get("/docs").text
    assert "/api/simulate" in docs and "static_margin" in docs


def test_info_limits(client):
    info = ok(client, "/api/info")
    assert info["limits"]["duration_max_s"] == webapp.DURATION_MAX and "/api/modes" in info["routes"]


# --- flightdyn serve --------------------------------------------------------------------------


def test_serve_command(monkeypatch, capsys):
    import uvicorn

    from flightdyn.cli import serve

    started = []

    class FakeSocket:
        def __init__(self, host):
            self.host = host

        def getsockname(self):  # the address bound decides the guard (issue 22, item 2)
            return (self.host, 8050)

        def close(self):
            pass

    monkeypatch.setattr(serve, "bind", lambda host, port: FakeSocket(host))
    monkeypatch.setattr(uvicorn.Server, "run", lambda self, sockets=None: started.append(self.config.app))
    assert cli_main(["serve", "--host", "0.0.0.0"]) == 0
    err = capsys.readouterr().err
    assert "warning" in err and "not a loopback address" in err and started
    assert cli_main(["serve"]) == 0
    captured = capsys.readouterr()
    assert "warning" not in captured.err and "http://127.0.0.1:8050/" in captured.out
    assert cli_error(capsys, "serve", "--port", "70000").endswith("(see 'flightdyn serve --help')")
    assert "outside the allowed range [0, 65535]" in cli_error(capsys, "serve", "--port", "70000")


def test_serve_binds_loopback_and_refuses_busy_port():
    from flightdyn.cli.serve import bind
    from flightdyn.core.errors import FlightdynError

    sock = bind("127.0.0.1", 0)
    try:
        port = sock.getsockname()[1]
        assert sock.getsockname()[0] == "127.0.0.1"
        with pytest.raises(FlightdynError, match=f"cannot listen on 127.0.0.1:{port}"):
            bind("127.0.0.1", port)
    finally:
        sock.close()
    assert webapp.is_loopback("::1") and webapp.is_loopback("127.3.4.5") and not webapp.is_loopback("192.168.1.2")


# --- heavy routes in worker processes ---------------------------------------------------------


def test_heavy_routes_same_in_threads_and_workers(client):
    params = COND | {"duration": "10", "dt": "0.1"}
    with TestClient(create_app(heavy_workers=0)) as threads:
        assert threads.app.state.heavy.count == 0
        assert threads.get("/api/simulate", params=params).json() == ok(client, "/api/simulate", params)
        bad = threads.get("/api/simulate", params=COND | {"duration": "1000"})
        assert bad.status_code == 422 and bad.json() == client.get("/api/simulate", params=COND | {"duration": "1000"}).json()
    assert client.app.state.heavy.count >= 1


def test_a_dead_worker_is_replaced():
    with TestClient(create_app(heavy_workers=1)) as c:
        params = COND | {"duration": "2"}
        assert c.get("/api/simulate", params=params).status_code == 200
        import os
        import signal

        for pid in c.app.state.heavy.pids:  # the worker this test's app started
            os.kill(pid, signal.SIGKILL)
        first = c.get("/api/simulate", params=params)
        assert first.status_code in (200, 503), first.text
        assert c.get("/api/simulate", params=params).status_code == 200
        assert c.get("/api/modes", params=COND).status_code == 200


# --- a failure is {"error", "code", "params"} (SPEC, errors) --------------------------------------


@pytest.mark.parametrize("change, code, params", [
    ({"mach": "0,78"}, "parameter", {"name": "mach", "given": "0,78"}),
    ({"altitude": "FL400"}, "range", {"name": "altitude", "given": "FL400", "low": 0, "high": 11000,
                                      "value": pytest.approx(12192)}),
    ({"mass_coeff": "5"}, "range", {"name": "mass_coeff", "given": "5", "low": 0.1, "high": 1, "value": 5}),
    ({"static_margin": None}, "parameter_missing", {"name": "static_margin"}),
], ids=["malformed", "altitude-range", "mass-range", "missing"])
def test_a_failure_names_its_code_and_parameter(client, change, code, params):
    """The page writes a failure in its language from ``code`` and ``params``; ``error`` stays the command
    line's English sentence."""
    query = {k: v for k, v in (COND | change).items() if v is not None}
    r = client.get("/api/modes", params=query)
    doc = r.json()
    assert r.status_code == 422 and set(doc) == {"error", "code", "params"}, doc
    assert doc["code"] == code and doc["params"] == params, doc
    assert doc["error"] and "\n" not in doc["error"]


def test_no_equilibrium_and_a_worker_failure_have_their_codes(client):
    r = client.get("/api/simulate", params=COND | {"altitude": "10000", "mach": "0.4", "mass_coeff": "1"})
    assert r.status_code == 422 and r.json()["code"] == "no_equilibrium"
    assert client.get("/api/nothing").json() == {"error": "no such page or route: /api/nothing", "code": "not_found",
                                                 "params": {}}


def test_every_code_the_server_answers_has_a_message_in_every_language():
    """The codes given in the code (``code = "…"`` on an error class, ``code="…"`` at a raise site or an
    answer) are each a message ``explorer.error.<code>`` of every catalogue, or a code the page never shows."""
    import ast

    from flightdyn.i18n import languages
    from flightdyn.i18n.catalogue import messages

    src = Path(__file__).resolve().parents[1] / "src" / "flightdyn"
    codes = set()
    for file in src.rglob("*.py"):
        for node in ast.walk(ast.parse(file.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Assign) and [getattr(t, "id", getattr(t, "attr", None)) for t in node.targets] == ["code"] \
                    and isinstance(node.value, ast.Constant) and isinstance(node.value.value, str):
                codes.add(node.value.value)
            if isinstance(node, ast.Call):
                for arg in [k.value for k in node.keywords if k.arg == "code"] + (
                        node.args[2:3] if getattr(node.func, "id", None) in ("error_response", "error_record") else []):
                    if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                        codes.add(arg.value)
    never_shown = {"error", "media_type", "bad_request", "not_found", "method"}  # not a request the page makes
    assert {"input", "parameter", "range", "no_equilibrium", "design", "deadline"} <= codes
    for lang in languages():
        missing = sorted(c for c in codes - never_shown if f"explorer.error.{c}" not in messages(lang))
        assert not missing, (lang, missing)


@pytest.mark.parametrize("name, value", [("static_margin", "5"), ("mass_coeff", "3")])
def test_an_envelope_value_out_of_range_names_its_box(client, name, value):
    """The envelope's loading out of its range names the side panel's box (the page marks it and says it with its
    own label); it once came without a name, and the page's message kept its « {label} » placeholder."""
    query = {"aircraft": "A320", "static_margin": "0.2", "mass_coeff": "0.5"} | {name: value}
    r = client.get("/api/envelope", params=query)
    assert r.status_code == 422 and r.json()["code"] == "range"
    assert {"name": name, "given": value}.items() <= r.json()["params"].items()
