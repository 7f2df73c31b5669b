"""Selecting and joining trims into the flat batches that :func:`flightdyn.simulation.batch.simulate_batch` flies.

A :class:`~flightdyn.analysis.trim.TrimResult` of any shape is indexed (:func:`select_trims`) or
several are joined, whatever their aircraft (:func:`concat_trims`); the configuration follows
its points.

References
----------
Seed 000 §6 (session 3: wind shear over many trims); SPEC decision 7.
"""

from __future__ import annotations

from dataclasses import fields

import numpy as np

from flightdyn.analysis.trim import TrimResult
from flightdyn.core.errors import InputError
from flightdyn.model.aircraft import Configuration
from flightdyn.qualities.feedback_batch import flat_configuration



def trim_shape(tr: TrimResult) -> tuple[int, ...]:
    """The shape of the points of a (batched) trim."""
    return np.shape(tr.status)


def _field_arrays(tr: TrimResult) -> dict:
    shape = trim_shape(tr)
    out = {}
    for f in fields(tr):
        value = getattr(tr, f.name)
        if f.name in ("configuration", "aircraft"):
            continue
        arr = np.asarray(value)
        tail = (arr.shape[-1],) if f.name in ("state", "control") else ()
        out[f.name] = np.broadcast_to(arr, shape + tail)
    return out


def select_trims(trim_result: TrimResult, index) -> TrimResult:
    """The trims ``trim_result[index]`` of a batch (a boolean mask or integer indices).

    Parameters
    ----------
    trim_result : TrimResult
        A batch from :func:`flightdyn.analysis.trim`.
    index : int, array_like of bool or int, or slice
        Which points to keep, on the batch's leading axes.

    Returns
    -------
    TrimResult
        The same fields, indexed: a single point (scalars) for an integer index.

    Examples
    --------
    >>> import numpy as np, flightdyn as fd
    >>> tr = fd.trim("A320", altitude=11000, mach=[0.3, 0.7], static_margin=0.2, mass_coeff=1.0)
    >>> tr.status.tolist(), select_trims(tr, tr.success).status.tolist()
    (['no-equilibrium', 'ok'], ['ok'])
    """
    if not isinstance(trim_result, TrimResult):
        raise InputError(f"trim_result must be a TrimResult from flightdyn.analysis.trim(), got {type(trim_result).__name__}")
    if not trim_shape(trim_result):
        raise InputError("trim_result is a single point: there is nothing to select")
    if not isinstance(index, slice):
        index = np.asarray(index)
        if index.dtype.kind not in "biu":
            raise InputError(f"index must be a boolean mask or integer indices, got {index.dtype}")
    values = {}
    for name, arr in _field_arrays(trim_result).items():
        value = np.array(arr[index])
        values[name] = value.item() if value.ndim == 0 else value
    cfg = trim_result.configuration.reshape(trim_shape(trim_result))[index]
    return TrimResult(configuration=cfg, aircraft=trim_result.aircraft, **values)


def concat_trims(*trim_results: TrimResult) -> TrimResult:
    """Join trims (single points or batches, any aircraft) into one flat batch.

    Parameters
    ----------
    *trim_results : TrimResult
        Each is flattened; their order is kept.

    Returns
    -------
    TrimResult
        Shape (sum of the sizes,); ``aircraft`` is the common aircraft or None.

    Examples
    --------
    >>> import flightdyn as fd
    >>> a = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    >>> b = fd.trim("B737-800", altitude=3000, mach=[0.4, 0.5], static_margin=0.2, mass_coeff=0.5)
    >>> tr = concat_trims(a, b)
    >>> tr.state.shape, tr.aircraft is None
    ((3, 6), True)
    """
    if not trim_results or not all(isinstance(t, TrimResult) for t in trim_results):
        raise InputError("concat_trims() takes one or more TrimResult")
    values: dict[str, list] = {}
    cfgs = []
    for t in trim_results:
        shape = trim_shape(t)
        size = int(np.prod(shape, dtype=int))
        for name, arr in _field_arrays(t).items():
            values.setdefault(name, []).append(arr.reshape((size,) + arr.shape[len(shape):]))
        cfgs.append(flat_configuration(t.configuration, shape))
    joined = {name: np.concatenate(parts, axis=0) for name, parts in values.items()}
    cfg = Configuration(**{f.name: np.concatenate([np.asarray(getattr(c, f.name)).reshape(-1) for c in cfgs])
                           for f in fields(Configuration)})
    names = {getattr(t.aircraft, "name", None) for t in trim_results}
    aircraft = trim_results[0].aircraft if len(names) == 1 else None
    return TrimResult(configuration=cfg, aircraft=aircraft, **joined)



__all__ = ["concat_trims", "select_trims"]
