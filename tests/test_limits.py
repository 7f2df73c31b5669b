"""Real limits (OpenAP data, CS-25.337) and the inside_envelope flags."""

import warnings

import numpy as np
import openap
import pytest

import flightdyn as fd
from flightdyn.model.registry import list_aircraft
from flightdyn.model.limits import (calibrated_airspeed, cs25_limit_load_factor, inside_envelope, mach_at_cas,
                              max_operating_mach, real_limits)
from flightdyn.records import trim_record
from flightdyn.turns.performance import turn_limits

NAMES = [a.name for a in list_aircraft()]
KT = 1852.0 / 3600.0


@pytest.mark.parametrize("name", NAMES, ids=NAMES)
def test_limits_equal_openap_data(name):
    lim = real_limits(fd.get_aircraft(name))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        data = openap.prop.aircraft(lim.openap_type, use_synonym=bool(lim.note))
    assert data["aircraft"] == lim.openap_aircraft
    assert lim.mmo == data["mmo"]
    assert lim.vmo_kt == pytest.approx(data["vmo"], rel=1e-12)
    assert lim.ceiling == data["ceiling"]
    assert lim.mtow == data["mtow"] and lim.oew == data["oew"]
    assert all(lim.source[k] for k in ("mmo", "vmo_kt", "ceiling_m", "mtow_kg", "oew_kg", "load_factor_limit"))


def test_b733_uses_the_b737_400_synonym():
    lim = real_limits(fd.get_aircraft("B737-300"))
    assert lim.openap_type == "b733" and lim.openap_aircraft == "Boeing 737-400" and "synonym" in lim.note


def test_cs25_load_factor_by_hand():
    # CS-25.337(b): 2.1 + 24000/(W + 10000), W in lb, clipped to [2.5, 3.8]
    w_lb = 78000.0 / 0.45359237  # 171961 lb -> 2.1 + 24000/181961 = 2.232 -> 2.5
    assert 2.1 + 24000.0 / (w_lb + 10000.0) < 2.5
    assert float(cs25_limit_load_factor(78000.0)) == 2.5
    assert float(cs25_limit_load_factor(4000.0)) == pytest.approx(2.1 + 24000.0 / (4000.0 / 0.45359237 + 10000.0))
    assert all(real_limits(fd.get_aircraft(n)).load_factor_limit == 2.5 for n in NAMES)
    assert np.rad2deg(np.arccos(1 / 2.5)) == pytest.approx(66.4218, abs=1e-4)


def test_cas_against_openap():
    for mach, h in ((0.7, 3000.0), (0.78, 10000.0), (0.4, 500.0)):
        assert calibrated_airspeed(mach, h) == pytest.approx(openap.aero.mach2cas(mach, h), rel=2e-4)
        assert mach_at_cas(calibrated_airspeed(mach, h), h) == pytest.approx(mach, rel=1e-12)


def test_inside_envelope_reasons():
    lim = real_limits(fd.get_aircraft("A320"))
    m_vmo = float(mach_at_cas(lim.vmo, 3000.0))
    chk = inside_envelope(fd.get_aircraft("A320"), 3000.0, [m_vmo - 1e-3, m_vmo + 1e-3])
    assert chk.inside.tolist() == [True, False] and chk.reason.tolist() == ["", "above VMO"]
    assert inside_envelope(fd.get_aircraft("A320"), 10500.0, 0.85).reason == "above MMO"
    assert inside_envelope(fd.get_aircraft("A320"), 8000.0, 0.6, mass=80000.0).reason == "above MTOW"
    assert inside_envelope(fd.get_aircraft("A320"), 8000.0, 0.6, load_factor=2.6).reason == "above load factor limit"
    assert float(max_operating_mach(fd.get_aircraft("A320"), 10000.0)) == 0.82


def test_trim_record_and_grid_carry_the_flag():
    rec = trim_record(fd.trim("A320", altitude=3000, mach=0.8, static_margin=0.2, mass_coeff=0.5))
    assert rec["inside_envelope"] is False and rec["envelope_reason"] == "above VMO"
    rec = trim_record(fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5))
    assert rec["inside_envelope"] is True and rec["envelope_reason"] is None
    ds = fd.trim_grid("B737-800")
    hh, mm = np.meshgrid(ds.altitude.values, ds.mach.values, indexing="ij")
    expected = calibrated_airspeed(mm, hh) > 340.0 * KT  # the B737-800's V_MO; M_MO 0.82 > 0.8
    got = ~ds.inside_envelope.isel(aircraft=0, static_margin=0, mass_coeff=0).values
    assert np.array_equal(got, expected) and int(expected.sum()) == 8


def test_a320_steep_turn_is_load_factor_limited():
    lim = turn_limits(fd.get_aircraft("A320"), altitude=0, mach=0.54, static_margin=0.2, mass_coeff=0.5)
    assert lim.limited_by == "load-factor"
    assert np.rad2deg(lim.max_bank) == pytest.approx(np.rad2deg(np.arccos(1 / 2.5)), abs=1e-9)
    assert lim.max_load_factor == pytest.approx(2.5, rel=1e-12)
    assert np.rad2deg(lim.model_max_bank) > 75.0 and lim.model_limited_by == "thrust"
    tr = fd.trim("A320", altitude=0, mach=0.54, static_margin=0.2, mass_coeff=0.5, load_factor=2.5,
                 pitch_rate=float(9.80665 * np.tan(lim.max_bank) * np.sin(lim.max_bank) / lim.speed))
    assert tr.status == "ok" and tr.dth == pytest.approx(lim.dth, rel=1e-9)
    free = turn_limits(fd.get_aircraft("A320"), altitude=0, mach=0.54, static_margin=0.2, mass_coeff=0.5, load_factor_limit=None)
    assert free.max_bank == pytest.approx(lim.model_max_bank, abs=1e-12)
    with pytest.raises(fd.InputError):
        turn_limits(fd.get_aircraft("A320"), altitude=0, mach=0.54, static_margin=0.2, mass_coeff=0.5, load_factor_limit=0.5)
