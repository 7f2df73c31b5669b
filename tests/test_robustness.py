"""Levels on both linear models, closed-loop levels with given gains, gain schedule (robustness.py)."""

from __future__ import annotations

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.qualities import handling
from flightdyn.qualities.control_design import design_phr_feedback
from flightdyn.core.errors import InputError
from flightdyn.qualities.handling import handling_from_eigenvalues, handling_from_grid
from flightdyn.qualities.robustness import closed_loop_eigenvalues, gain_schedule, grid_levels, level_counts


A320 = fd.get_aircraft("A320")


@pytest.fixture(scope="module")
def grid():
    return fd.trim_grid("A320", altitude=[6000, 10000], mach=[0.5, 0.7], include_matrices=True)


def test_open_loop_a4_levels_are_the_library_levels(grid):
    ours, ref = grid_levels(grid, model="a4", aircraft=A320), handling_from_grid(grid, aircraft=A320)
    np.testing.assert_array_equal(np.asarray(ours.overall), np.asarray(ref.overall))


def test_a5_levels_from_numpy_eigenvalues(grid):
    levels = grid_levels(grid, model="a5", aircraft=A320)
    ok = grid.status.values == "ok"
    a = grid.A.transpose("aircraft", "altitude", "mach", "static_margin", "mass_coeff", "row", "col").values
    for index in zip(*np.nonzero(ok)):
        a5 = a[index][1:, 1:]
        e = np.linalg.eigvals(a5)
        real = np.abs(e.imag) < 1e-12
        drop = np.argmin(np.where(real, np.abs(e), np.inf))  # the slow altitude (density) root
        tr = fd.trim("A320", **{d: float(grid[d].values[i]) for d, i in
                                zip(("altitude", "mach", "static_margin", "mass_coeff"), index[1:])})
        ref = handling_from_eigenvalues(np.delete(e, drop), n_alpha=handling.n_per_alpha_from_trim(tr))
        assert int(np.asarray(levels.phugoid)[index]) == int(ref.phugoid)
        assert int(np.asarray(levels.sp_damping)[index]) == int(ref.sp_damping)


def test_closed_loop_eigenvalues_match_numpy():
    tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=1.0)
    lin = fd.linearize(tr)
    k = design_phr_feedback(tr).K
    a4 = np.sort_complex(closed_loop_eigenvalues(lin.A4, lin.B4[:, :1], k, "a4"))
    np.testing.assert_allclose(a4, np.sort_complex(np.linalg.eigvals(lin.A4 - lin.B4[:, :1] @ k[None, :])), atol=1e-10)
    a5 = np.sort_complex(closed_loop_eigenvalues(lin.A5, lin.B5[:, :1], k, "a5"))
    ref = np.linalg.eigvals(lin.A5 - lin.B5[:, :1] @ np.concatenate([[0.0], k])[None, :])
    np.testing.assert_allclose(a5, np.sort_complex(ref), atol=1e-10)
    # NaN gains mean open loop
    nan = closed_loop_eigenvalues(lin.A4, lin.B4[:, :1], np.full(4, np.nan), "a4")
    np.testing.assert_allclose(np.sort_complex(nan), np.sort_complex(np.linalg.eigvals(lin.A4)), atol=1e-10)


def test_single_gain_over_a_grid_counts(grid):
    tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=1.0)
    k = design_phr_feedback(tr).K
    ok = grid.status.values == "ok"
    c = level_counts(grid_levels(grid, model="a5", gains=k, aircraft=A320), ok)
    assert sum(c.values()) == int(ok.sum())


def test_gain_schedule_interpolates_bilinearly():
    s = gain_schedule(fd.get_aircraft("A320"), altitudes=[6000, 10000], machs=[0.6, 0.8], static_margin=0.2, mass_coeff=1.0)
    assert s.designed.all()
    node = design_phr_feedback(fd.trim("A320", altitude=6000, mach=0.6, static_margin=0.2, mass_coeff=1.0)).K
    np.testing.assert_allclose(s.gains(6000, 0.6), node, rtol=1e-12)
    np.testing.assert_allclose(s.gains(8000, 0.6), 0.5 * (s.K[0, 0] + s.K[1, 0]), rtol=1e-12)
    np.testing.assert_allclose(s.gains(8000, 0.7), s.K.mean(axis=(0, 1)), rtol=1e-12)
    with pytest.raises(InputError, match="no extrapolation"):
        s.gains(11000, 0.7)
    with pytest.raises(InputError, match="increasing"):
        gain_schedule(fd.get_aircraft("A320"), altitudes=[9000, 6000], machs=[0.6, 0.8], static_margin=0.2, mass_coeff=1.0)


def test_bad_model_refused(grid):
    with pytest.raises(InputError, match="a4"):
        grid_levels(grid, model="a6", aircraft=A320)
