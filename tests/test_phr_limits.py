"""The PHR feedback with travel and rate limits (phr_limits.py)."""

from __future__ import annotations

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.qualities.control_design import design_phr_feedback
from flightdyn.core.errors import InputError
from flightdyn.qualities.phr_limits import A320_THS_LIMITS, PhrLimits, simulate_phr_limited
from flightdyn.simulation.trajectory import wind_shear, wind_shear_deviation


@pytest.fixture(scope="module")
def point():
    tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=1.0)
    return tr, design_phr_feedback(tr, ph_zeta_min=0.5).K


def test_wide_limits_reproduce_the_ideal_law(point):
    tr, k = point
    wide = PhrLimits(-1.0, 1.0, 10.0, 0.005, "test: far from any limit")
    run = simulate_phr_limited(tr, feedback=k, initial_deviation=wind_shear_deviation(tr), duration=60.0, dt=0.0025,
                               limits=wide, store_every=40)
    ideal = wind_shear(tr, duration=60.0, dt=0.1, feedback=k)
    assert not run.saturated[0]
    dev = np.abs(ideal["V_a"].values - tr.va).max()
    assert np.abs(run.states[:, 0, 2] - ideal["V_a"].values).max() < 0.02 * dev  # servo lag τ = 5 ms only


def test_rate_and_travel_are_respected(point):
    tr, k = point
    run = simulate_phr_limited(tr, feedback=10 * k, initial_deviation=wind_shear_deviation(tr), duration=20.0,
                               store_every=1)
    rate = np.abs(np.diff(run.dphr[:, 0])) / np.diff(run.time)
    assert rate.max() <= A320_THS_LIMITS.rate_max * (1 + 1e-9)
    assert run.rate_saturated[0] and run.time_at_rate_limit[0] > 0
    assert np.all(run.dphr >= A320_THS_LIMITS.travel_min - 1e-12) and np.all(run.dphr <= A320_THS_LIMITS.travel_max + 1e-12)


def test_open_loop_holds_the_trim_deflection(point):
    tr, _ = point
    run = simulate_phr_limited(tr, feedback=np.zeros(4), initial_deviation=wind_shear_deviation(tr), duration=5.0)
    assert not run.saturated[0] and np.all(run.dphr == tr.dphr)


def test_trim_outside_the_travel_is_not_flown():
    tr = fd.trim("A320", altitude=10000, mach=0.6, static_margin=1.0, mass_coeff=1.0)
    assert np.rad2deg(tr.dphr) < -13.5
    run = simulate_phr_limited(tr, feedback=np.zeros(4), initial_deviation=wind_shear_deviation(tr), duration=1.0)
    assert run.trim_outside_travel[0] and run.saturated[0] and np.isnan(run.states[-1, 0]).all()


def test_bad_step_refused(point):
    tr, k = point
    with pytest.raises(InputError, match="dt"):
        simulate_phr_limited(tr, feedback=k, initial_deviation=np.zeros(6), dt=0.1)
