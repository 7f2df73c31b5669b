"""Which trim point a study uses when the seed says "choose one" (sessions 2 and 3)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from flightdyn.core.errors import NoEquilibriumError
from flightdyn.core.status import Status

#: The point the rule aims for: a cruise-like condition of the seed grid.
PREFERRED_POINT = {"altitude": 8000.0, "mach": 0.7, "static_margin": 0.2, "mass_coeff": 1.0}
POINT_DIMS = ("altitude", "mach", "static_margin", "mass_coeff")


def stable_ok(ds: xr.Dataset) -> xr.DataArray:
    """Points with status ``ok`` whose four eigenvalues of A4 all have a negative real part."""
    eig = ds["eigenvalues"]
    return (ds["status"] == Status.OK) & (np.real(eig) < 0).all("eig")


def choose_point(ds: xr.Dataset, *, preferred: dict | None = None) -> dict:
    """The session-3 rule: among the ``ok`` points with all eigenvalues of A4 in the left half
    plane, the one nearest to ``preferred`` (default :data:`PREFERRED_POINT`), distance measured
    in grid steps on each axis. ``ds`` is a one-aircraft :func:`~flightdyn.trim_grid` dataset.

    Returns
    -------
    dict
        ``{"altitude", "mach", "static_margin", "mass_coeff"}`` of the chosen point.

    Raises
    ------
    NoEquilibriumError
        If no point of the grid qualifies (an :class:`~flightdyn.InputError`).
    """
    target = dict(PREFERRED_POINT if preferred is None else preferred)
    good = stable_ok(ds)
    if "aircraft" in good.dims:
        good = good.squeeze("aircraft", drop=True)
    if not bool(good.any()):
        raise NoEquilibriumError("no point of the seed grid is 'ok' with all eigenvalues of A4 stable: give the trim "
                                 "point explicitly")
    dist = xr.zeros_like(good, dtype=float)
    for dim in POINT_DIMS:
        axis = ds[dim].values
        step = np.min(np.diff(np.sort(axis))) if axis.size > 1 else 1.0
        dist = dist + ((ds[dim] - target.get(dim, axis[0])) / step) ** 2
    dist = dist.where(good)
    flat = int(np.nanargmin(dist.values))
    index = np.unravel_index(flat, dist.shape)
    return {dim: float(ds[dim].values[index[dist.dims.index(dim)]]) for dim in POINT_DIMS}
