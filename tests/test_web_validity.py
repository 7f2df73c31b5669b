"""The explorer's real-envelope fields (issue 10): /api/envelope's real boundary and the trim flag.

Truth comes from :mod:`flightdyn.model.limits` called in the test (M_MO, V_MO and the Mach of V_MO by
the compressible CAS relation), and from the hand check of one point: at 3000 m, M 0.8 is above the
A320's V_MO = 350 kt CAS, at 8000 m M 0.7 is not.
"""

from __future__ import annotations


import numpy as np
import pytest

import flightdyn as fd

from flightdyn.model.limits import calibrated_airspeed, max_operating_mach, real_limits
from flightdyn.core.constants import KNOT


#: Heavy workers of the test client (tests/conftest.py): 0, the heavy routes in server threads.
WEB_HEAVY_WORKERS = 0


def get(client, path, **params):
    r = client.get(path, params=params)
    assert r.status_code == 200, r.text
    return r.json()


def test_envelope_carries_the_real_speed_boundary(client):
    doc = get(client, "/api/envelope", aircraft="A320", static_margin="0.2", mass_coeff="0.5",
              altitude="0:10000:2000", mach="0.3:0.9:0.1")
    altitude = np.asarray(doc["altitude_m"])
    assert doc["real_max_mach"] == pytest.approx(max_operating_mach(fd.get_aircraft("A320"), altitude).tolist(), rel=1e-12)
    lim = real_limits(fd.get_aircraft("A320"))
    assert doc["real_limits"]["mmo"] == lim.mmo == 0.82
    assert doc["real_limits"]["vmo_kt"] == pytest.approx(350.0)
    assert doc["real_limits"]["ceiling_m"] == lim.ceiling
    assert "OpenAP" in doc["real_limits"]["source"]["vmo_kt"]
    # the boundary is V_MO low down (its CAS is 350 kt there) and M_MO high up
    low = doc["real_max_mach"][0]
    assert low < lim.mmo and calibrated_airspeed(low, 0.0) / KNOT == pytest.approx(350.0, rel=1e-9)
    assert doc["real_max_mach"][-1] == lim.mmo
    # the existing fields are still there
    for key in ("status", "level_overall", "sp_zeta", "ph_zeta", "counts", "mach", "altitude_m"):
        assert key in doc


def test_envelope_of_a_custom_aircraft_has_no_real_boundary(client):
    record = get(client, "/api/aircraft")["aircraft"][0] | {"name": "Test", "full_name": "Test aircraft"}
    r = client.post("/api/envelope", json={"aircraft": {"aircraft": [record]}, "static_margin": 0.2, "mass_coeff": 0.5,
                                           "altitude": "3000:9000:3000", "mach": [0.5, 0.7]})
    assert r.status_code == 200, r.text
    assert r.json()["aircraft"] == "Test"
    assert r.json()["real_max_mach"] is None and r.json()["real_limits"] is None


@pytest.mark.parametrize("altitude, mach, inside, reason", [("8000", "0.7", True, None), ("3000", "0.8", False, "above VMO")])
def test_trim_flag_against_the_hand_check(client, altitude, mach, inside, reason):
    rec = get(client, "/api/trim", aircraft="A320", altitude=altitude, mach=mach, static_margin="0.2", mass_coeff="0.5")
    cas_kt = calibrated_airspeed(float(mach), float(altitude)) / KNOT
    assert bool(cas_kt <= real_limits(fd.get_aircraft("A320")).vmo_kt) is inside
    assert rec["inside_envelope"] is inside and rec["envelope_reason"] == reason
