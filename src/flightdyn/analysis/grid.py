"""Trim, linearization and modes on whole grids of flight conditions, as an xarray.Dataset.

``trim_grid`` evaluates every combination of aircraft x altitude x Mach x static margin x mass
coefficient in one batched pass (no Python loop over points): trim (:func:`~flightdyn.analysis.trim.solve_trim`),
complex-step Jacobians, eigenvalues of A4 and of A5, and the two modes. The defaults are the
seed's session-2 grid (8 x 5 x 2 x 2 = 160 points per aircraft).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
import xarray as xr
from xarray.indexes import PandasIndex

from flightdyn.model.aircraft import Aircraft, NUMERIC_FIELDS, check_mass_coeff, check_static_margin, configure_parameters
from flightdyn.model.registry import get_aircraft, list_aircraft
from flightdyn.model.equations import speed_of_sound as unchecked_speed_of_sound
from flightdyn.core.errors import InputError
from flightdyn.core.status import STATUSES
from flightdyn.model.limits import envelope_code
from flightdyn.analysis.linear import jacobians
from flightdyn.analysis.modes import drop_altitude_root, eigenvalues, modes_from_eigenvalues
from flightdyn.analysis.trim import check_flight_condition, check_gamma, solve_trim

#: Session 2 grid of the seed (§5).
SEED_ALTITUDES = (3000.0, 4000.0, 5000.0, 6000.0, 7000.0, 8000.0, 9000.0, 10000.0)
SEED_MACHS = (0.4, 0.5, 0.6, 0.7, 0.8)
SEED_STATIC_MARGINS = (0.2, 1.0)
SEED_MASS_COEFFS = (0.1, 1.0)
DIMS = ("aircraft", "altitude", "mach", "static_margin", "mass_coeff")
#: Fixed-width string type of the status variable (the longest status has 14 characters).
STATUS_DTYPE = "<U14"
#: Points evaluated at once by the in-memory path: bounds the temporaries (~1 KB a point).
DEFAULT_CHUNK_POINTS = 50_000

_ATTRS = {
    "altitude": ("m", "pressure altitude h_G"),
    "mach": ("1", "Mach number"),
    "static_margin": ("1", "static margin m_s"),
    "mass_coeff": ("1", "mass coefficient k_m"),
    "status": ("", "trim status (ok, thrust-limited, no-equilibrium, idle-limited, not-converged)"),
    "alpha": ("rad", "trim angle of attack alpha_e"),
    "dphr": ("rad", "trim stabiliser deflection delta_PHR,e"),
    "dth": ("1", "trim throttle delta_th,e"),
    "va": ("m s-1", "true airspeed V_a"),
    "mass": ("kg", "aircraft mass m"),
    "cl": ("1", "trimmed lift coefficient C_Le"),
    "residual": ("m s-2", "max |f_3..6(x_e, u_e)| in SI units"),
    "alpha_max": ("rad", "angle of attack at the peak of the trimmed lift (end of the front side)"),
    "max_trimmed_lift_ratio": ("1", "peak trimmed lift / lift required (< 1: no equilibrium)"),
    "eigenvalues": ("s-1", "eigenvalues of A4: the phugoid pair, then the short-period pair"),
    "inside_envelope": ("", "inside the real envelope (M_MO, V_MO, ceiling, MTOW: flightdyn.model.limits)"),
    "envelope_code": ("", "why the point is outside the real envelope: bit flags (0 inside, -1 limits unknown)"),
}
_MODE_ATTRS = {
    "wn": ("rad s-1", "natural frequency"),
    "zeta": ("1", "damping ratio"),
    "period": ("s", "damped period"),
    "t_half": ("s", "time to half amplitude"),
    "t_double": ("s", "time to double amplitude"),
}
_MODE_NAMES = {"sp": "short period (A4)", "ph": "phugoid (A4)", "ph5": "phugoid (A5, with altitude)"}


def resolve_aircraft(aircraft) -> list[Aircraft]:
    """``"all"``, one name, an Aircraft, or a sequence of them → a list of aircraft."""
    if isinstance(aircraft, str) and aircraft.strip().lower() == "all":
        return list_aircraft()
    if isinstance(aircraft, (str, Aircraft)):
        return [get_aircraft(aircraft)]
    if isinstance(aircraft, Sequence) and len(aircraft) > 0:
        found = [get_aircraft(a) for a in aircraft]
        names = [a.name for a in found]
        if len(set(names)) != len(names):
            raise InputError(f"aircraft listed twice in {names}: name each aircraft once")
        return found
    raise InputError(f"aircraft = {aircraft!r}: give 'all', a name, or a list of names")


def _axis(values, default, name: str) -> np.ndarray:
    arr = np.atleast_1d(np.asarray(default if values is None else values, dtype=float))
    if arr.ndim != 1 or arr.size == 0:
        raise InputError(f"{name} must be a non-empty list of numbers")
    if len(set(arr.tolist())) != arr.size:  # (NaN is refused by the range checks that follow)
        raise InputError(f"{name} has repeated values {arr.tolist()}: each value once")
    return arr


def grid_axes(*, altitude=None, mach=None, static_margin=None, mass_coeff=None) -> dict[str, np.ndarray]:
    """The four numeric axes, checked; ``None`` takes the seed's value."""
    axes = {
        "altitude": _axis(altitude, SEED_ALTITUDES, "altitude"),
        "mach": _axis(mach, SEED_MACHS, "mach"),
        "static_margin": _axis(static_margin, SEED_STATIC_MARGINS, "static_margin"),
        "mass_coeff": _axis(mass_coeff, SEED_MASS_COEFFS, "mass_coeff"),
    }
    check_flight_condition(axes["altitude"][:, None], mach=axes["mach"][None, :])
    check_static_margin(axes["static_margin"])
    check_mass_coeff(axes["mass_coeff"])
    return axes


def evaluate_grid(aircraft: list[Aircraft], axes: dict[str, np.ndarray], *, gamma: float = 0.0,
                  include_matrices: bool = False, altitude_mode: bool = False) -> xr.Dataset:
    """Trim + Jacobians + modes on the outer product of ``aircraft`` and ``axes`` (checked inputs).

    The compiled kernel (:func:`compiled_grid`) does the work, except with ``include_matrices`` or
    ``altitude_mode``, which need the full A and B: then the array path (:func:`solve_trim`,
    complex-step :func:`jacobians`) does.
    """
    if not (include_matrices or altitude_mode):
        return compiled_grid(aircraft, axes, gamma=gamma)
    n_ac = len(aircraft)
    params = {k: np.array([getattr(a, k) for a in aircraft]).reshape(n_ac, 1, 1, 1, 1) for k in NUMERIC_FIELDS}
    cfg = configure_parameters(
        params,
        static_margin=axes["static_margin"].reshape(1, 1, 1, -1, 1),
        mass_coeff=axes["mass_coeff"].reshape(1, 1, 1, 1, -1),
    )
    h = axes["altitude"].reshape(1, -1, 1, 1, 1)
    va = axes["mach"].reshape(1, 1, -1, 1, 1) * unchecked_speed_of_sound(h)
    out = solve_trim(cfg, h, va, gamma=gamma)
    a_full, b_full = jacobians(out["state"], out["control"], out["configuration"])
    md = modes_from_eigenvalues(eigenvalues(a_full[..., 2:, 2:]))
    mode_sets = [("sp", md.short_period), ("ph", md.phugoid)]
    if altitude_mode:
        mode_sets.append(("ph5", modes_from_eigenvalues(drop_altitude_root(eigenvalues(a_full[..., 1:, 1:]))).phugoid))

    values = {key: out[key] for key in ("alpha", "dphr", "dth", "va", "cl", "residual", "alpha_max",
                                         "max_trimmed_lift_ratio")}
    values["status"] = out["status"].astype(STATUS_DTYPE)
    values["eigenvalues"] = md.eigenvalues
    for prefix, mode in mode_sets:
        for key in _MODE_ATTRS:
            values[f"{prefix}_{key}"] = np.asarray(getattr(mode, key), dtype=float)
        values[f"{prefix}_eigenvalue"] = np.asarray(mode.eigenvalue, dtype=complex)
        values[f"{prefix}_oscillatory"] = np.asarray(mode.oscillatory, dtype=bool)
    matrices = {"A": a_full, "B": b_full} if include_matrices else {}
    return grid_dataset(aircraft, axes, values, np.broadcast_to(cfg.mass, out["va"].shape), gamma=gamma,
                        mode_prefixes=[prefix for prefix, _ in mode_sets], matrices=matrices)


def compiled_grid(aircraft: list[Aircraft], axes: dict[str, np.ndarray], *, gamma: float = 0.0,
                  chunk_points: int | None = None, progress=None) -> xr.Dataset:
    """:func:`evaluate_grid` through the compiled kernel (:mod:`flightdyn.analysis.kernel`).

    The kernel writes every output in place, so the memory is the output's; ``chunk_points`` only
    sets how often ``progress(done, total)`` is called.
    """
    from flightdyn.analysis import kernel  # lazy: numba is imported by grids only (start-up time)

    n_ac = len(aircraft)
    params = {k: np.array([getattr(a, k) for a in aircraft]).reshape(n_ac, 1, 1) for k in NUMERIC_FIELDS}
    cfg = configure_parameters(params, static_margin=axes["static_margin"].reshape(1, -1, 1),
                               mass_coeff=axes["mass_coeff"].reshape(1, 1, -1))
    table_shape = (n_ac, len(axes["static_margin"]), len(axes["mass_coeff"]))
    ptab = kernel.parameter_table(cfg, table_shape)
    codes, floats, cplx, bools, va = kernel.run_grid(ptab, axes["altitude"], axes["mach"], gamma,
                                                     chunk_points=chunk_points, progress=progress)
    shape = (n_ac, len(axes["altitude"]), len(axes["mach"])) + table_shape[1:]
    values = {name: floats[j].reshape(shape) for j, name in enumerate(kernel.FLOATS)}
    values["va"] = va.reshape(shape)
    values["status"] = np.take(np.array([str(s) for s in STATUSES], dtype=STATUS_DTYPE), codes).reshape(shape)
    values["eigenvalues"] = np.moveaxis(cplx[:4].reshape((4,) + shape), 0, -1)
    for j, name in enumerate(kernel.COMPLEX[4:], start=4):
        values[name] = cplx[j].reshape(shape)
    for j, name in enumerate(kernel.BOOLS):
        values[name] = bools[j].reshape(shape)
    mass = np.broadcast_to(np.broadcast_to(cfg.mass, table_shape)[:, None, None], shape)
    return grid_dataset(aircraft, axes, values, mass, gamma=gamma, mode_prefixes=["sp", "ph"])


#: Order of the variables of a grid Dataset (the array path's order, kept by the compiled path).
_ORDER = ("status", "alpha", "dphr", "dth", "va", "mass", "cl", "residual", "alpha_max", "max_trimmed_lift_ratio",
          "eigenvalues", "inside_envelope", "envelope_code")


def _variable(name, dims, data, units, long_name, **extra):
    attrs = {"units": units, "long_name": long_name} if units else {"long_name": long_name}
    return xr.Variable(dims, data, {**attrs, **extra}, fastpath=True)


def grid_dataset(aircraft: list[Aircraft], axes: dict[str, np.ndarray], values: dict, mass, *, gamma: float,
                 mode_prefixes, matrices: dict | None = None) -> xr.Dataset:
    """The Dataset of a grid from its arrays (shape aircraft x altitude x Mach x m_s x k_m), with attributes.

    The arrays become the Dataset's variables as they are (no copy); each variable is built once with
    its attributes, and the coordinates (one pandas index per dimension) once.
    """
    from flightdyn.model.limits import REASONS

    h = axes["altitude"].reshape(1, -1, 1, 1, 1)
    values = dict(values, mass=mass, **_envelope_flags(aircraft, h, axes["mach"].reshape(1, 1, -1, 1, 1), mass))
    data = {}
    for name in _ORDER:
        dims = DIMS + (("eig",) if name == "eigenvalues" else ())
        units, long_name = _ATTRS[name] if name in _ATTRS else ("", name)
        extra = {}
        if name == "envelope_code":
            extra = dict(flag_masks=[1 << k for k in range(len(REASONS))],
                         flag_meanings=" ".join(r.replace(" ", "_") for r in REASONS))
        data[name] = _variable(name, dims, values[name], units, long_name, **extra)
    for prefix in mode_prefixes:
        label = _MODE_NAMES[prefix]
        for key, (units, long_name) in _MODE_ATTRS.items():
            data[f"{prefix}_{key}"] = _variable(f"{prefix}_{key}", DIMS, values[f"{prefix}_{key}"], units,
                                                f"{label}: {long_name}")
        data[f"{prefix}_eigenvalue"] = _variable(f"{prefix}_eigenvalue", DIMS, values[f"{prefix}_eigenvalue"], "s-1",
                                                 f"{label}: eigenvalue (Im >= 0; dominant if real)")
        data[f"{prefix}_oscillatory"] = _variable(f"{prefix}_oscillatory", DIMS, values[f"{prefix}_oscillatory"], "",
                                                  f"{label}: complex pair (True) or real pair (False)")
    if matrices:
        data["A"] = _variable("A", DIMS + ("row", "col"), matrices["A"], "SI",
                              "state Jacobian df/dx, state [x_G, h_G, V_a, alpha, theta, q]")
        data["B"] = _variable("B", DIMS + ("row", "input"), matrices["B"], "SI", "input Jacobian df/du, input [dphr, dth]")
    attrs = dict(title="flightdyn trim grid", source="flightdyn: seed 000 model, eqs. (3), (18)-(24), (59)-(80)",
                 gamma_rad=float(gamma), Conventions="CF-1.8")
    coord_attrs = {name: {"units": _ATTRS[name][0], "long_name": _ATTRS[name][1]} for name in axes}
    coord_attrs["eig"] = {"long_name": "eigenvalue index (0-1 phugoid, 2-3 short period)"}
    coord_attrs["aircraft"] = {"long_name": "aircraft"}
    return assemble_dataset(data, {"aircraft": np.array([a.name for a in aircraft]), **axes, "eig": np.arange(4)},
                            coord_attrs, attrs)


#: xarray's constructor of a Dataset from checked parts (None: build through the public constructor).
_CONSTRUCT_DIRECT = getattr(xr.Dataset, "_construct_direct", None)


def assemble_dataset(data: dict, coords: dict, coord_attrs: dict, attrs: dict) -> xr.Dataset:
    """An ``xarray.Dataset`` of the variables ``data`` on the 1-D dimension coordinates ``coords``.

    Each coordinate gets its pandas index once and the variables are taken as they are (no copy, no
    alignment: they are built on these dimensions); through ``Dataset._construct_direct``, the
    constructor xarray itself uses after a merge, or the public constructor (the same Dataset) if
    this xarray has no such method.
    """
    indexes = {name: PandasIndex(pd.Index(np.asarray(values)), name) for name, values in coords.items()}
    variables = {}
    for name, index in indexes.items():
        for key, var in index.create_variables().items():
            var.attrs.update(coord_attrs.get(key, {}))
            variables[key] = var
    construct = _CONSTRUCT_DIRECT
    if construct is not None:
        try:
            sizes = {dim: n for var in data.values() for dim, n in zip(var.dims, var.shape)}
            return construct({**data, **variables}, set(variables), {**sizes, **{k: len(v) for k, v in coords.items()}},
                             dict(attrs), indexes)
        except TypeError:  # another signature: the public way
            pass
    return xr.Dataset(data, coords=xr.Coordinates(variables, indexes=indexes), attrs=attrs)


def _envelope_flags(aircraft: list[Aircraft], altitude, mach, mass) -> dict:
    """``inside_envelope`` and ``envelope_code`` of every grid point (:func:`flightdyn.model.limits.envelope_code`).

    The reasons are kept as bit flags (one byte a point, CF ``flag_masks``) so that big grids stay
    small; :func:`flightdyn.model.limits.reason_text` turns them into text. One batched call for the
    whole fleet (the limits of each aircraft along the first axis).
    """
    from flightdyn.model.limits import UNKNOWN_CODE, limit_arrays

    found = [limit_arrays(ac) for ac in aircraft]
    unknown = np.array([f is None for f in found]).reshape(-1, 1, 1, 1, 1)
    keys = next((tuple(f) for f in found if f is not None), ())
    limits = {k: np.array([np.nan if f is None else f[k] for f in found]).reshape(-1, 1, 1, 1, 1) for k in keys}
    shape = np.shape(mass)
    if keys:
        code = envelope_code(altitude, mach, mass=mass, load_factor=1.0, **limits)
        code = np.where(unknown, np.int8(UNKNOWN_CODE), np.broadcast_to(code, shape)).astype(np.int8, copy=False)
    else:
        code = np.full(shape, UNKNOWN_CODE, dtype=np.int8)
    return {"inside_envelope": code == 0, "envelope_code": code}


def trim_grid(
    aircraft="all",
    *,
    altitude=None,
    mach=None,
    static_margin=None,
    mass_coeff=None,
    gamma: float = 0.0,
    include_matrices: bool = False,
    altitude_mode: bool = False,
    chunks: dict | None = None,
    chunk_points: int = DEFAULT_CHUNK_POINTS,
    progress=None,
) -> xr.Dataset:
    """Trim, linearize and find the modes on a grid; defaults are the seed's session-2 grid.

    Parameters
    ----------
    aircraft : str, Aircraft or sequence, optional
        ``"all"`` (default: the six), a name, or a list.
    altitude : sequence of float, optional
        m; default 3000, 4000, …, 10000.
    mach : sequence of float, optional
        Default 0.4, 0.5, …, 0.8.
    static_margin : sequence of float, optional
        Default 0.2, 1.
    mass_coeff : sequence of float, optional
        Default 0.1, 1.
    gamma : float, optional
        Flight-path angle, rad (0: level flight).
    include_matrices : bool, optional
        Also store A (…, 6, 6) and B (…, 6, 2).
    altitude_mode : bool, optional
        Also give ``ph5_*``: the phugoid of the 5-state model [h_G, V_a, α, θ, q] (SPEC 8).
    chunks : dict, optional
        Dask chunk sizes per dimension, e.g. ``{"altitude": 10, "mach": 50}``: the result is a
        lazy, dask-backed Dataset computed chunk by chunk (on a ``dask.distributed`` cluster if a
        client is active). Dimensions not named keep one chunk.
    chunk_points : int, optional
        In memory (no ``chunks``), the grid is evaluated in blocks of at most this many points,
        which bounds the memory of the temporaries; the numbers do not depend on it.
    progress : callable, optional
        In memory, called with (points done, points in all) after each block.

    Returns
    -------
    xarray.Dataset
        Dims (aircraft, altitude, mach, static_margin, mass_coeff); variables ``status``,
        ``alpha``, ``dphr``, ``dth``, ``va``, ``mass``, ``cl``, ``residual``, ``eigenvalues``
        (complex, dim ``eig``), ``sp_*`` and ``ph_*`` (ω_n, ζ, period, t_half, t_double,
        eigenvalue, oscillatory), ``ph5_*`` with ``altitude_mode``. NaN where there is no equilibrium.

    Examples
    --------
    >>> ds = trim_grid("A320")
    >>> dict(ds.sizes)["altitude"], int(ds.status.size)
    (8, 160)
    """
    for name, flag in (("include_matrices", include_matrices), ("altitude_mode", altitude_mode)):
        if not isinstance(flag, bool):
            raise InputError(f"{name} must be True or False, got {flag!r}")
    gamma = float(check_gamma(gamma))
    axes = grid_axes(altitude=altitude, mach=mach, static_margin=static_margin, mass_coeff=mass_coeff)
    fleet = resolve_aircraft(aircraft)
    options = dict(gamma=gamma, include_matrices=include_matrices, altitude_mode=altitude_mode)
    if chunks is not None:
        return lazy_grid(fleet, axes, chunks=chunks, **options)
    return chunked_grid(fleet, axes, chunk_points=chunk_points, progress=progress, **options)


def _check_chunk_points(chunk_points) -> int:
    if isinstance(chunk_points, bool) or not isinstance(chunk_points, (int, np.integer)) or chunk_points < 1:
        raise InputError(f"chunk_points = {chunk_points!r}: give a whole number of points >= 1")
    return int(chunk_points)


def block_shape(sizes: tuple[int, ...], chunk_points: int) -> tuple[int, ...]:
    """Block sizes per dimension with at most ``chunk_points`` points, trailing dimensions whole first."""
    block = [1] * len(sizes)
    room = chunk_points
    for i in range(len(sizes) - 1, -1, -1):
        take = max(1, min(sizes[i], room))
        block[i] = take
        room = max(1, room // take)
        if take < sizes[i]:
            break
    return tuple(block)


def chunked_grid(fleet: list[Aircraft], axes: dict[str, np.ndarray], *, chunk_points: int = DEFAULT_CHUNK_POINTS,
                 progress=None, **options) -> xr.Dataset:
    """:func:`evaluate_grid` block by block into preallocated arrays (bounded memory, same numbers)."""
    chunk_points = _check_chunk_points(chunk_points)
    if not (options.get("include_matrices") or options.get("altitude_mode")):
        return compiled_grid(fleet, axes, gamma=options.get("gamma", 0.0), chunk_points=chunk_points, progress=progress)
    names = ("aircraft",) + tuple(axes)
    sizes = (len(fleet),) + tuple(len(v) for v in axes.values())
    total = int(np.prod(sizes))
    if total <= chunk_points:
        ds = evaluate_grid(fleet, axes, **options)
        if progress:
            progress(total, total)
        return ds
    block = block_shape(sizes, chunk_points)
    starts = [range(0, n, b) for n, b in zip(sizes, block)]
    out = None
    done = 0
    for corner in np.array(np.meshgrid(*starts, indexing="ij")).reshape(len(sizes), -1).T:
        sl = [slice(int(c), int(min(c + b, n))) for c, b, n in zip(corner, block, sizes)]
        part = evaluate_grid(fleet[sl[0]], {k: v[s] for (k, v), s in zip(axes.items(), sl[1:])}, **options)
        if out is None:
            out = {name: np.empty(sizes + part[name].shape[len(sizes):], dtype=part[name].dtype)
                   for name in part.data_vars}
            template = part
        for name in part.data_vars:
            out[name][tuple(sl)] = part[name].values
        done += part["status"].size
        if progress:
            progress(done, total)
    coords = {"aircraft": [a.name for a in fleet], **axes}
    data = {name: (template[name].dims, out[name], template[name].attrs) for name in template.data_vars}
    ds = xr.Dataset(data, coords={**coords, **{k: template[k] for k in template.coords if k not in names}},
                    attrs=template.attrs)
    for name in names:
        ds[name].attrs.update(template[name].attrs)
    return ds


def lazy_grid(fleet: list[Aircraft], axes: dict[str, np.ndarray], *, chunks: dict, **options) -> xr.Dataset:
    """A dask-backed grid: one :func:`evaluate_grid` call per chunk (``xarray.map_blocks``)."""
    import dask.array as da

    if not isinstance(chunks, dict):
        raise InputError(f"chunks = {chunks!r}: give a dict such as {{'altitude': 10, 'mach': 50}}")
    unknown = sorted(set(chunks) - set(DIMS))
    if unknown:
        raise InputError(f"chunks has unknown dimension(s) {', '.join(unknown)}: use {', '.join(DIMS)}")
    sizes = {"aircraft": len(fleet), **{k: len(v) for k, v in axes.items()}}
    for dim, size in chunks.items():
        if isinstance(size, bool) or not isinstance(size, (int, np.integer)) or size < 1:
            raise InputError(f"chunk size for {dim} = {size!r}: give a whole number >= 1")
    blocks = {d: min(int(chunks.get(d, sizes[d])), sizes[d]) for d in DIMS}
    by_name = {a.name: a for a in fleet}
    sample = evaluate_grid(fleet[:1], {k: v[:1] for k, v in axes.items()}, **options)
    coords = {"aircraft": [a.name for a in fleet], **axes}
    extra = {k: sample[k] for k in sample.coords if k not in coords}
    shape = tuple(sizes[d] for d in DIMS)
    driver = xr.DataArray(da.zeros(shape, chunks=tuple(blocks[d] for d in DIMS), dtype="i1"), dims=DIMS, coords=coords)
    template_vars = {}
    for name, var in sample.data_vars.items():
        tail = var.shape[len(DIMS):]
        lazy = da.empty(shape + tail, chunks=tuple(blocks[d] for d in DIMS) + tail, dtype=var.dtype)
        template_vars[name] = (var.dims, lazy, var.attrs)
    template = xr.Dataset(template_vars, coords={**coords, **extra}, attrs=sample.attrs)
    for name in coords:
        template[name].attrs.update(sample[name].attrs)

    def block(part: xr.DataArray) -> xr.Dataset:
        sub_axes = {k: part[k].values for k in axes}
        return evaluate_grid([by_name[n] for n in part["aircraft"].values], sub_axes, **options)

    return xr.map_blocks(block, driver, template=template)


def status_counts(ds: xr.Dataset) -> dict[str, int]:
    """Number of points per status (the three of SPEC decision 4 always present)."""
    values, counts = np.unique(np.asarray(ds["status"]).ravel(), return_counts=True)
    found = dict(zip(values.tolist(), counts.tolist()))
    base = {"ok": 0, "thrust-limited": 0, "no-equilibrium": 0}
    base.update(found)
    return base


def to_netcdf_ready(ds: xr.Dataset) -> xr.Dataset:
    """Every complex variable ``X`` split into ``X_real`` and ``X_imag`` (NetCDF has no complex type)."""
    out = ds.copy()
    for name in [n for n, v in ds.data_vars.items() if v.dtype.kind == "c"]:
        attrs = dict(ds[name].attrs)
        long_name = attrs.pop("long_name", name)
        out[f"{name}_real"] = ds[name].real.assign_attrs(attrs, long_name=f"real part of {long_name}")
        out[f"{name}_imag"] = ds[name].imag.assign_attrs(attrs, long_name=f"imaginary part of {long_name}")
        out = out.drop_vars(name)
    for name in [n for n, v in out.data_vars.items() if v.dtype.kind == "b"]:
        out[name] = out[name].astype("i1").assign_attrs(out[name].attrs, flag_values="0 1")
    return out


def netcdf_bytes(ds: xr.Dataset) -> bytes:
    """The NetCDF4 file of ``ds`` (h5netcdf), made in memory; the caller writes the bytes.

    HDF5 never writes to the disk itself: on a full disk its failed flush left an open file
    behind, and the interpreter crashed at exit (segmentation fault, exit 139). Written by Python,
    a full disk is an ``OSError`` like any other, and the file is removed whole.

    Examples
    --------
    >>> netcdf_bytes(xr.Dataset({"a": ("x", [1.0, 2.0])}))[:4]
    b'\\x89HDF'
    """
    return bytes(ds.to_netcdf(engine="h5netcdf"))


def write_grid(ds: xr.Dataset, path) -> None:
    """Write a grid dataset to ``.nc`` (NetCDF4 through h5netcdf) or ``.csv`` (one row a point).

    The file is written whole or not at all (:func:`flightdyn.core.files.atomic_output`): an
    interrupted write leaves a previous file of that name as it was.
    """
    from pathlib import Path

    from flightdyn.core.files import atomic_output

    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in (".nc", ".csv"):
        raise InputError(f"output file {str(path)!r}: the suffix must be .nc or .csv")
    ready = to_netcdf_ready(ds)
    if suffix == ".csv":
        frame = ready.drop_dims("eig")
        table = frame.to_dataframe().reset_index()
        eig = ready[["eigenvalues_real", "eigenvalues_imag"]].to_dataframe().unstack("eig")
        eig.columns = [f"{name.replace('eigenvalues_', 'eig')}{k}" for name, k in eig.columns]
        table = table.merge(eig.reset_index(), on=list(DIMS))
    with atomic_output(path) as tmp:
        if suffix == ".nc":
            tmp.write_bytes(netcdf_bytes(ready))
        else:
            table.to_csv(tmp, index=False, float_format="%.10g")


def read_grid(path) -> xr.Dataset:
    """Read a ``.nc`` file written by :func:`write_grid`, complex variables restored."""
    ds = xr.load_dataset(path, engine="h5netcdf")
    for name in [n[: -len("_real")] for n in ds.data_vars if n.endswith("_real") and f"{n[:-5]}_imag" in ds]:
        attrs = dict(ds[f"{name}_real"].attrs)
        attrs["long_name"] = attrs.get("long_name", name).replace("real part of ", "")
        ds[name] = (ds[f"{name}_real"] + 1j * ds[f"{name}_imag"]).assign_attrs(attrs)
        ds = ds.drop_vars([f"{name}_real", f"{name}_imag"])
    for name in [n for n in ds.data_vars if n.endswith("_oscillatory")]:
        ds[name] = ds[name].astype(bool)
    return ds
