"""Tests of flightdyn.turns.performance: the turn limits agree with the core trim's statuses.

The truth here is the core trim itself, called directly with the load factor and pitch rate of
the turn written out by hand (n = 1/cos φ, q = g tan φ sin φ / V): just below each limit bank the
status is the one allowed, just above it is not; and an independent fine scan of the bank (no
bisection) finds the same first failing bank.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import flightdyn as fd

from flightdyn.model.registry import aircraft_names
from flightdyn.core.errors import InputError
from flightdyn.analysis.trim import trim
from flightdyn.plotting.turns import plot_turn_performance
from flightdyn.turns.performance import (
    BANK_TOLERANCE,
    turn_condition,
    turn_limits,
    turn_limits_grid,
)

G = 9.80665
#: Step either side of a limit, rad: 100 x the bisection tolerance.
DELTA = 100 * BANK_TOLERANCE


def _status(aircraft, altitude, speed, bank, *, static_margin=0.2, mass_coeff=0.5):
    """Core trim of a coordinated level turn, n and q written out by hand."""
    n = 1.0 / np.cos(bank)
    q = G * np.tan(bank) * np.sin(bank) / speed
    tr = trim(aircraft, altitude=altitude, va=speed, static_margin=static_margin, mass_coeff=mass_coeff,
              load_factor=n, pitch_rate=q)
    return np.asarray(tr.status), tr


def test_turn_condition_hand_values():
    # φ = 60°, V = 100 m/s, g = 10: n = 2, q = 10 × √3 × (√3/2) / 100 = 0.15 rad/s
    n, q = turn_condition(math.radians(60), 100.0, g=10.0)
    assert n == pytest.approx(2.0, rel=1e-14)
    assert q == pytest.approx(0.15, rel=1e-14)
    n, q = turn_condition(np.array([0.0, math.radians(30)]), 50.0)
    assert n[0] == 1.0 and q[0] == 0.0
    assert n[1] == pytest.approx(2 / math.sqrt(3))


def test_a320_10000m_mach07_closing_note_point():
    lim = turn_limits(fd.get_aircraft("A320"), altitude=10000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    # a(10000 m) = sqrt(1.4 × 287.05 × (288.15 − 65)) = 299.4617 m/s -> V = 209.6232 m/s
    assert lim.speed == pytest.approx(209.6232, abs=1e-3)
    assert lim.level_status == "ok"
    assert lim.limited_by == "thrust"
    assert math.degrees(lim.max_bank) == pytest.approx(58.29, abs=0.01)
    # The stall bank is where the trimmed angle of attack reaches the end of the front side, the
    # peak of the trimmed lift coefficient C_Le (SPEC decision 4), in closed form from session 1.
    from flightdyn.studies.session1 import stall_alpha
    from flightdyn.analysis.trim import trim

    n, q = turn_condition(lim.stall_bank - 1e-7, lim.speed)
    tr = trim("A320", altitude=10000, mach=0.7, static_margin=0.2, mass_coeff=0.5, load_factor=n, pitch_rate=q)
    assert tr.alpha == pytest.approx(stall_alpha(fd.get_aircraft("A320"), static_margin=0.2, trimmed=True), abs=1e-4)
    assert 60 < math.degrees(lim.stall_bank) < 70
    assert lim.thrust_bank == lim.max_bank
    # derived quantities at the limit, by hand from the bank
    phi = lim.max_bank
    assert lim.max_load_factor == pytest.approx(1 / math.cos(phi), rel=1e-12)
    assert lim.min_radius == pytest.approx(lim.speed**2 / (G * math.tan(phi)), rel=1e-12)
    assert lim.max_rate == pytest.approx(G * math.tan(phi) / lim.speed, rel=1e-12)
    assert lim.dth == pytest.approx(1.0, abs=1e-4)  # full thrust at the thrust limit
    # the core trim's statuses either side of both limits
    assert _status("A320", 10000, lim.speed, phi - DELTA)[0] == "ok"
    assert _status("A320", 10000, lim.speed, phi + DELTA)[0] == "thrust-limited"
    assert _status("A320", 10000, lim.speed, lim.stall_bank - DELTA)[0] == "thrust-limited"
    assert _status("A320", 10000, lim.speed, lim.stall_bank + DELTA)[0] == "no-equilibrium"


def test_a320_limits_against_an_independent_fine_scan():
    # no bisection: trim 0 ... 80° every 0.005° in one batch and look for the first change of status
    lim = turn_limits(fd.get_aircraft("A320"), altitude=10000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    banks = np.deg2rad(np.arange(0.0, 80.0, 0.005))
    status, _ = _status("A320", 10000, lim.speed, banks)
    first_not_ok = banks[np.argmax(status != "ok")]
    first_no_eq = banks[np.argmax(status == "no-equilibrium")]
    assert abs(first_not_ok - lim.max_bank) <= np.deg2rad(0.005)
    assert abs(first_no_eq - lim.stall_bank) <= np.deg2rad(0.005)
    assert status[np.argmax(status != "ok")] == "thrust-limited"


def test_stall_limited_point():
    # 10 000 m, Mach 0.48: slow and high, the lift runs out before the thrust
    lim = turn_limits(fd.get_aircraft("A320"), altitude=10000, mach=0.48, static_margin=0.2, mass_coeff=0.5)
    assert lim.level_status == "ok" and lim.limited_by == "stall"
    assert np.isnan(lim.thrust_bank)
    assert lim.max_bank == pytest.approx(lim.stall_bank, abs=2 * BANK_TOLERANCE)
    assert _status("A320", 10000, lim.speed, lim.max_bank - DELTA)[0] == "ok"
    assert _status("A320", 10000, lim.speed, lim.max_bank + DELTA)[0] == "no-equilibrium"
    assert lim.dth < 1.0


def test_no_level_flight_points():
    # 10 000 m, Mach 0.3: no equilibrium even in straight flight
    lim = turn_limits(fd.get_aircraft("A320"), altitude=10000, mach=0.3, static_margin=0.2, mass_coeff=0.5)
    assert lim.level_status == "no-equilibrium" and lim.limited_by == "stall"
    assert np.isnan(lim.max_bank) and np.isnan(lim.stall_bank) and np.isnan(lim.min_radius)
    # 3000 m, Mach 0.8: straight flight already needs δ_th > 1
    lim = turn_limits(fd.get_aircraft("A320"), altitude=3000, mach=0.8, static_margin=0.2, mass_coeff=0.5)
    assert lim.level_status == "thrust-limited" and lim.limited_by == "thrust"
    assert np.isnan(lim.max_bank) and np.isnan(lim.thrust_bank)
    assert np.isfinite(lim.stall_bank)  # the equilibrium exists (with δ_th > 1) up to the stall
    assert _status("A320", 3000, lim.speed, lim.stall_bank - DELTA)[0] == "thrust-limited"
    assert _status("A320", 3000, lim.speed, lim.stall_bank + DELTA)[0] == "no-equilibrium"


@pytest.mark.parametrize("name", aircraft_names(), ids=aircraft_names())
def test_limits_consistent_with_trim_statuses_all_aircraft(name):
    altitude = np.array([3000.0, 6000.0, 10000.0])[:, None]
    mach = np.array([0.35, 0.5, 0.65, 0.8])[None, :]
    # the model's own limits (the aircraft's limit load factor is tested in test_limits.py)
    lim = turn_limits(fd.get_aircraft(name), altitude=altitude, mach=mach, static_margin=0.2, mass_coeff=0.5, load_factor_limit=None)
    assert np.shape(lim.max_bank) == (3, 4)
    h = np.broadcast_to(altitude, (3, 4))
    v = np.asarray(lim.speed)
    limited = np.asarray(lim.limited_by)
    assert set(limited.ravel()) <= {"thrust", "stall"}
    ok = np.isfinite(lim.max_bank)
    assert np.all(ok == (np.asarray(lim.level_status) == "ok"))
    bank = np.where(ok, lim.max_bank, 0.1)
    below, _ = _status(name, h, v, bank - DELTA)
    above, _ = _status(name, h, v, bank + DELTA)
    assert np.all(below[ok] == "ok")
    expected_above = np.where(limited == "thrust", "thrust-limited", "no-equilibrium")
    assert np.all(above[ok] == expected_above[ok])
    has_stall = np.isfinite(lim.stall_bank)
    sb = np.where(has_stall, lim.stall_bank, 0.1)
    assert np.all(_status(name, h, v, sb - DELTA)[0][has_stall] != "no-equilibrium")
    assert np.all(_status(name, h, v, sb + DELTA)[0][has_stall] == "no-equilibrium")
    # the limiting bank is the lesser of the two
    tb = np.where(np.isfinite(lim.thrust_bank), lim.thrust_bank, np.inf)
    sb_inf = np.where(has_stall, lim.stall_bank, np.inf)
    assert np.all(lim.max_bank[ok] <= np.minimum(tb, sb_inf)[ok] + 1e-12)


def test_batched_equals_looped():
    machs = [0.45, 0.6, 0.75]
    batch = turn_limits(fd.get_aircraft("B737-800"), altitude=8000, mach=np.array(machs), static_margin=0.2, mass_coeff=0.5)
    for i, m in enumerate(machs):
        one = turn_limits(fd.get_aircraft("B737-800"), altitude=8000, mach=m, static_margin=0.2, mass_coeff=0.5)
        assert batch.limited_by[i] == one.limited_by
        assert batch.max_bank[i] == pytest.approx(one.max_bank, abs=2 * BANK_TOLERANCE)
        assert batch.min_radius[i] == pytest.approx(one.min_radius, rel=1e-5)


def test_true_airspeed_input_and_record():
    lim_m = turn_limits(fd.get_aircraft("A320"), altitude=10000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    lim_v = turn_limits(fd.get_aircraft("A320"), altitude=10000, va=lim_m.speed, static_margin=0.2, mass_coeff=0.5)
    assert lim_v.max_bank == pytest.approx(lim_m.max_bank, abs=2 * BANK_TOLERANCE)
    rec = lim_m.record()
    assert rec["aircraft"] == "A320" and rec["limited_by"] == "thrust"
    assert rec["max_bank_deg"] == pytest.approx(math.degrees(lim_m.max_bank))
    assert rec["min_radius_nm"] == pytest.approx(lim_m.min_radius / 1852)
    assert rec["max_rate_deg_per_min"] == pytest.approx(math.degrees(lim_m.max_rate) * 60)
    assert rec["speed_kt"] == pytest.approx(lim_m.speed * 3600 / 1852)


def test_heavier_aircraft_turns_less():
    light = turn_limits(fd.get_aircraft("A320"), altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.1)
    heavy = turn_limits(fd.get_aircraft("A320"), altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=1.0)
    assert heavy.max_bank < light.max_bank
    assert heavy.min_radius > light.min_radius


def test_input_checks():
    with pytest.raises(InputError, match="bank tolerance"):
        turn_limits(fd.get_aircraft("A320"), altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5, bank_tolerance=0.0)
    with pytest.raises(InputError, match="Mach number"):
        turn_limits(fd.get_aircraft("A320"), altitude=8000, mach=1.2, static_margin=0.2, mass_coeff=0.5)
    with pytest.raises(InputError, match="altitude"):
        turn_limits(fd.get_aircraft("A320"), altitude=12000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    with pytest.raises(InputError, match="k_m"):
        turn_limits(fd.get_aircraft("A320"), altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.0)
    with pytest.raises(InputError, match="unknown aircraft"):
        turn_limits(fd.get_aircraft("A380"), altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    with pytest.raises(TypeError):
        turn_limits(fd.get_aircraft("A320"), 8000, 0.7)  # keyword-only


def test_grid_and_chart():
    ds = turn_limits_grid(fd.get_aircraft("A320"), altitudes=[3000.0, 10000.0], machs=[0.3, 0.5, 0.7])
    assert ds["max_bank"].dims == ("altitude", "mach") and ds["max_bank"].attrs["units"] == "rad"
    one = turn_limits(fd.get_aircraft("A320"), altitude=10000.0, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    assert float(ds["max_bank"].sel(altitude=10000.0, mach=0.7)) == pytest.approx(one.max_bank, abs=2 * BANK_TOLERANCE)
    assert str(ds["limited_by"].sel(altitude=10000.0, mach=0.3).item()) == "stall"
    fig = plot_turn_performance(grid=ds)
    labels = [(ax.get_xlabel(), ax.get_ylabel()) for ax in fig.axes]
    assert labels == [("Mach number M", "limiting bank φ (°)"), ("Mach number M", "minimum turn radius (NM)")]
    with pytest.raises(InputError, match="give an aircraft"):
        plot_turn_performance()
