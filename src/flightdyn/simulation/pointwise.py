"""Eq. (3) at one state, compiled: the right-hand side that scipy's adaptive solver calls.

:func:`flightdyn.simulation.trajectory.simulate` integrates the non-linear model with
``solve_ivp`` (DOP853), which calls f(x, u) once per stage, about 2 500 times per 100 s run. The
array model of :mod:`flightdyn.model.dynamics` costs about 0.2 ms a call on one state (numpy's
per-call overhead, and the partials it computes beside ẋ); this is the same
:func:`flightdyn.model.equations.derivative`, compiled by numba (cached on disk, keyed on the
model's sources), at a few microseconds a call. Nothing of the model is written here.

References
----------
Seed 000, eq. (3).
"""

from __future__ import annotations

import numba
import numpy as np

from flightdyn.model import compiled
from flightdyn.model import equations as eq

#: The sources the compiled code of this module is cached on (this file, the equations, the constants).
SOURCES = compiled.cache_keyed_on_model(__file__)
#: Seconds of the first compile of :func:`derivative_at`, announced when its cache is cold (3.4 s with the
#: two cores shared by a test suite, rounded).
COMPILE_SECONDS = 3.0


def coefficient_row(cfg) -> np.ndarray:
    """The coefficients ``p`` of one configuration (scalar fields) as the float64 row compiled code indexes."""
    return np.array([float(np.asarray(v, dtype=float)) for v in eq.params(cfg)])


@numba.njit(cache=True, error_model="numpy")
def derivative_at(p, x, dphr, dth):
    """ẋ = f(x, u) of eq. (3) at the state ``x`` (6,) and controls (δ_PHR rad, δ_th), as a new array (6,).

    ``p`` is :func:`coefficient_row`. Equal to :func:`flightdyn.model.dynamics.state_derivative` to the
    last few bits (the same source, compiled; ``tests/test_simulate.py``).
    """
    f = eq.derivative(x[1], x[2], x[3], x[4], x[5], dphr, dth, p, 0.0)
    out = np.empty(6)
    for j in range(6):
        out[j] = f[j]
    return out
