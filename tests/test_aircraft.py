"""Aircraft data (tables 1-3), lookup, user files and the derived coefficients of section 7."""

import json
import math

import pytest

import flightdyn as fd
from flightdyn.model.aircraft import configure, lift_gradient
from flightdyn.core.errors import AircraftDataError, InputError

# Tables 1-3 of the seed, typed from the text: F0 per engine, lambda, lambda_t, S, S_t, c, L_fus, MTOW, OWE.
SEED_TABLES = {
    "A320": (111205, 9.39, 5, 122.44, 31, 4.19, 37.57, 73500, 39733),
    "B737-800": (106757, 9.45, 6.28, 124.6, 32.8, 4.17, 38.02, 70534, 41413),
    "A319": (97860, 9.39, 5, 122.44, 31, 4.19, 33.84, 64000, 39358),
    "A321": (133446, 9.13, 5, 126, 31, 4.34, 44.51, 89000, 47000),
    "B737-700": (91633, 9.44, 6.28, 124.6, 32.8, 4.17, 32.18, 60326, 37648),
    "B737-300": (88694, 9.16, 5.15, 91.04, 31.31, 3.73, 32.18, 56473, 31480),
}


@pytest.mark.parametrize("name", list(SEED_TABLES), ids=list(SEED_TABLES))
def test_data_match_seed_tables(name):
    ac = fd.get_aircraft(name)
    f0, lam, lam_t, s, st, c, lfus, mtow, owe = SEED_TABLES[name]
    assert ac.max_thrust == 2 * f0  # SPEC decision 2: total of both engines
    assert (ac.aspect_ratio, ac.tail_aspect_ratio, ac.wing_area, ac.tail_area) == (lam, lam_t, s, st)
    assert (ac.mean_chord, ac.fuselage_length, ac.mtow, ac.owe) == (c, lfus, mtow, owe)


def test_order_and_teams():
    assert [a.name for a in fd.list_aircraft()] == list(SEED_TABLES)
    assert [a.team for a in fd.list_aircraft()] == ["Alpha", "Bravo", "Charlie", "Delta", "Echo", "Foxtrot"]


@pytest.mark.parametrize("spelling", ["A320", "a320", "A-320", "Airbus A-320", "airbus a320", "alpha"])
def test_spellings(spelling):
    assert fd.get_aircraft(spelling).name == "A320"


def test_unknown_lists_known_names():
    with pytest.raises(InputError) as err:
        fd.get_aircraft("A330")
    for name in SEED_TABLES:
        assert name in str(err.value)


def _write(tmp_path, record, suffix=".toml"):
    path = tmp_path / f"plane{suffix}"
    if suffix == ".json":
        path.write_text(json.dumps({"aircraft": [record]}))
    else:
        lines = ["[[aircraft]]"] + [f"{k} = {json.dumps(v)}" for k, v in record.items()]
        path.write_text("\n".join(lines))
    return path


GOOD = {
    "name": "X1", "full_name": "Test X-1", "f0_total_n": 200000.0, "aspect_ratio": 9.0, "tail_aspect_ratio": 5.0,
    "wing_area_m2": 120.0, "tail_area_m2": 30.0, "mean_chord_m": 4.0, "fuselage_length_m": 37.0,
    "mtow_kg": 70000.0, "owe_kg": 40000.0,
}


@pytest.mark.parametrize("suffix", [".toml", ".json"])
def test_user_file_loads_and_trims(tmp_path, suffix):
    ac = fd.get_aircraft(str(_write(tmp_path, GOOD, suffix)))
    assert ac.name == "X1" and ac.wing_area == 120.0
    tr = fd.trim(ac, altitude=5000, mach=0.6, static_margin=0.2, mass_coeff=0.5)
    assert tr.status == "ok"


@pytest.mark.parametrize(
    "change, field",
    [({"wing_area_m2": None}, "wing_area_m2"), ({"mean_chord_m": "four"}, "mean_chord_m"),
     ({"tail_area_m2": -3.0}, "tail_area_m2"), ({"owe_kg": 0}, "owe_kg"), ({"owe_kg": 80000.0}, "owe_kg"),
     ({"wingspan": 34.0}, "wingspan")],
)
def test_user_file_bad_field_named(tmp_path, change, field):
    record = dict(GOOD)
    for key, value in change.items():
        if value is None:
            record.pop(key)
        else:
            record[key] = value
    with pytest.raises(AircraftDataError, match=field):
        fd.load_aircraft_file(_write(tmp_path, record))


def test_user_file_missing_or_malformed(tmp_path):
    with pytest.raises(AircraftDataError, match="cannot read"):
        fd.load_aircraft_file(tmp_path / "nope.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[[aircraft]\nname = ")
    with pytest.raises(AircraftDataError, match="not valid"):
        fd.load_aircraft_file(bad)


def test_derived_coefficients_by_hand():
    """A320 at m_s = 0.2, k_m = 0.5: eqs. (8), (15), (60)-(67), (77)-(80) computed here by hand."""
    cfg = configure(fd.get_aircraft("A320"), static_margin=0.2, mass_coeff=0.5)
    clw = math.pi * 9.39 / (1 + math.sqrt(1 + (9.39 / 2) ** 2))
    clt = math.pi * 5.0 / (1 + math.sqrt(1 + 2.5**2))
    ratio = 31 / 122.44
    lt = 0.5 * 37.57
    vt = lt * 31 / (4.19 * 122.44)
    alpha0 = math.radians(-2)
    m = 0.5 * 39733 + 0.5 * 73500
    expected = {
        "mass": m, "inertia": 0.5 * m * 37.57**2 / 12, "cl_w_alpha": clw, "cl_t_alpha": clt,
        "cl0": -(clw - clt * ratio * 0.25) * alpha0, "cl_alpha": clw + ratio * clt * 0.75, "cl_dphr": ratio * clt,
        "cl_q": lt * ratio * clt * 1.3, "tail_arm": lt, "tail_volume": vt, "cm_alpha": -0.2 * clw,
        "cm_dphr": -vt * clt, "cm_q": -vt * clt * 1.3,
    }
    for key, value in expected.items():
        assert float(getattr(cfg, key)) == pytest.approx(value, rel=1e-14), key
    assert clw == pytest.approx(5.0859, abs=1e-4)  # order of magnitude check of (61)


def test_tail_volume_scale_only_changes_eq_80():
    ac = fd.get_aircraft("A320")
    base = configure(ac, static_margin=0.2, mass_coeff=0.5)
    half = configure(ac, static_margin=0.2, mass_coeff=0.5, tail_volume_scale=0.5)
    assert float(half.cm_dphr) == pytest.approx(0.5 * float(base.cm_dphr))
    assert float(half.cm_q) == pytest.approx(0.5 * float(base.cm_q))
    assert float(half.cl_alpha) == float(base.cl_alpha)


@pytest.mark.parametrize("km", [0.05, 1.01, float("nan")])
def test_mass_coeff_range(km):
    with pytest.raises(InputError, match="k_m"):
        configure(fd.get_aircraft("A320"), static_margin=0.2, mass_coeff=km)


def test_lift_gradient_broadcasts():
    assert lift_gradient([[5.0], [9.39]]).shape == (2, 1)
