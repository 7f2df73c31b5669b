"""Mode shapes (issue 28): what each mode of A4 and of the 5-state model A5 moves, and how.

For a mode of eigenvalue λ with right eigenvector v (A v = λ v), a free motion in that mode alone is
Δx(t) = Re(ε v e^{λt}). A shape gives v twice:

- ``vector``, in physical units [Δh_G (m), ΔV_a (m/s), Δα (rad), Δθ (rad), Δq (rad/s)] per unit of the
  normalisation: θ = 1 rad at phase 0 for an oscillatory mode (the phugoid, the short period), the largest
  dimensionless component = 1 for a real mode (A5's slow altitude mode);
- ``scaled``, dimensionless on one scale for a phasor diagram: [Δh_G g / V_e², ΔV_a / V_e, Δα, Δθ,
  Δq c̄ / (2 V_e)] (the energy height, the relative speed, the angles, the reduced pitch rate);

each component's magnitude and phase (deg) are those of ``scaled``. The participation factor of state k in
a mode is Re Σ r_k l_k over the mode's eigenvalues (r: right, l: left eigenvectors, L = R⁻¹): a state's
factors over all modes sum to 1 (Pérez-Arriaga, Verghese & Schweppe 1982).

The non-linear model's linearisation about a trim is A5 on [h_G, V_a, α, θ, q] (x_G feeds nothing back):
started in an A5 mode, it leaves it only by its second-order terms, by an amount ∝ ε²
(:func:`excite_mode`); started in an A4 mode it leaves it at first order already, through the density
gradient that A4 drops (SPEC decision 8).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from flightdyn.analysis.linear import LinearModel
from flightdyn.analysis.modes import REAL_TOL, describe_pair, modes
from flightdyn.core import display
from flightdyn.core.constants import G0
from flightdyn.core.errors import InputError

__all__ = ["ModeShape", "ModeShapes", "mode_shapes", "modal_coordinates"]

#: The states of each model, in the order of its matrix.
STATES = {"A4": ("V_a", "alpha", "theta", "q"), "A5": ("h_G", "V_a", "alpha", "theta", "q")}
#: The modes each model's shapes describe, in order.
MODE_NAMES = {"A4": ("phugoid", "short_period"), "A5": ("phugoid", "short_period", "altitude")}


@dataclass(frozen=True, repr=False)
class ModeShape(display.Displayed):
    """One mode's shape at one point or over a batch (arrays of the batch shape, then the states).

    Attributes
    ----------
    mode, model : str
        ``"phugoid"``, ``"short_period"`` or ``"altitude"``; ``"A4"`` or ``"A5"``.
    states : tuple of str
        The state of each component.
    eigenvalue : ndarray, complex
        λ (the one with Im >= 0 of an oscillatory pair).
    vector : ndarray, complex, (..., n)
        The eigenvector in physical units, normalised (θ = 1 rad at phase 0, or largest scaled component 1).
    scaled : ndarray, complex, (..., n)
        The same eigenvector, dimensionless (see the module).
    participation : ndarray, (..., n)
        Each state's participation factor in this mode.
    """

    mode: str
    model: str
    states: tuple
    eigenvalue: np.ndarray
    vector: np.ndarray
    scaled: np.ndarray
    participation: np.ndarray

    @property
    def magnitude(self) -> np.ndarray:
        """|scaled| of each component."""
        return np.abs(self.scaled)

    @property
    def phase_deg(self) -> np.ndarray:
        """Phase of each component relative to the normalising one (deg, in (−180, 180])."""
        return np.rad2deg(np.angle(self.scaled))

    @property
    def oscillatory(self) -> np.ndarray:
        return np.abs(np.imag(self.eigenvalue)) > REAL_TOL * np.abs(self.eigenvalue)

    def _table(self) -> display.Table:
        return display.Table(f"ModeShape — {self.mode} ({self.model})", (), _rows(self),
                             header=("state", "magnitude", "phase (deg)", "participation"))


@dataclass(frozen=True, repr=False)
class ModeShapes(display.Displayed):
    """The shapes of every mode of A4 and of A5 at one point or over a batch."""

    a4: tuple
    a5: tuple

    def shape(self, mode: str, model: str = "A5") -> ModeShape:
        """The shape of ``mode`` (``"phugoid"``, ``"short_period"``, ``"altitude"``) in ``model``."""
        found = {(s.mode, s.model): s for s in self.a4 + self.a5}
        if (mode, model) not in found:
            raise InputError(f"mode {mode!r} of {model!r} is not known: the modes are "
                             + ", ".join(f"{m} ({k})" for m, k in found))
        return found[(mode, model)]

    def to_record(self) -> dict:
        """A JSON-ready record: per model and mode, the eigenvalue, its period, damping ratio and time to half
        (or double) amplitude (``None`` where they do not apply: no period or damping ratio for a real root), and
        per state the normalised component in physical units (real, imaginary), its dimensionless magnitude and
        phase, and the participation."""
        if np.ndim(self.a4[0].eigenvalue):
            raise InputError("a record holds one point: select one point of the batch first")
        record = {}
        for s in self.a4 + self.a5:
            record.setdefault(s.model, {})[s.mode] = {
                "eigenvalue": [float(np.real(s.eigenvalue)), float(np.imag(s.eigenvalue))], **_timing(s),
                "states": {name: {"vector": [float(v.real), float(v.imag)], "magnitude": float(m), "phase_deg": float(p),
                                  "participation": float(f)}
                           for name, v, m, p, f in zip(s.states, s.vector, s.magnitude, s.phase_deg, s.participation)}}
        return record

    def _table(self) -> display.Table:
        rows = tuple((f"{s.model} {s.mode}: {state}", cells, "") for s in self.a4 + self.a5
                     for state, cells in zip(s.states, _cells(s)))
        return display.Table("ModeShapes", (), rows, header=("magnitude", "phase (deg)", "participation"),
                             summary="; ".join(f"{s.model} {s.mode} λ={display.fmt(s.eigenvalue)}" for s in self.a4 + self.a5))


def _timing(s: ModeShape) -> dict:
    """``period_s``, ``zeta``, ``t_half_s``, ``t_double_s`` of one point's mode (:func:`describe_pair` of its
    eigenvalue and its conjugate; a real root has no period and no damping ratio)."""
    lam = complex(s.eigenvalue)
    mode = describe_pair(np.array([lam, lam.conjugate()]))
    value = lambda x: float(x) if np.isfinite(x) else None  # noqa: E731
    oscillatory = bool(mode.oscillatory)
    return {"period_s": value(mode.period), "zeta": value(mode.zeta) if oscillatory else None,
            "t_half_s": value(mode.t_half), "t_double_s": value(mode.t_double)}


def _cells(s: ModeShape):
    if np.ndim(s.eigenvalue):
        return [("batch", "", "")] * len(s.states)
    return [(display.fmt(m), display.fmt(p), display.fmt(f)) for m, p, f in zip(s.magnitude, s.phase_deg, s.participation)]


def _rows(s: ModeShape):
    return tuple((state, cells, "") for state, cells in zip(s.states, _cells(s)))


def _scales(linear: LinearModel, model: str) -> np.ndarray:
    """The factors that make each state dimensionless, shape (..., n): g/V_e², 1/V_e, 1, 1, c̄/(2 V_e)."""
    if linear.mean_chord_m is None:
        raise InputError("this linear model has no mean chord (mean_chord_m): build it with flightdyn.linearize(trim)")
    v_e = np.asarray(linear.state)[..., 2]
    chord = np.broadcast_to(np.asarray(linear.mean_chord_m, dtype=float), v_e.shape)
    one = np.ones_like(v_e)
    columns = [one / v_e, one, one, chord / (2.0 * v_e)]
    if model == "A5":
        columns = [G0 / v_e**2] + columns
    return np.stack(columns, axis=-1)


def _nearest(w, target) -> np.ndarray:
    """Index along the last axis of ``w`` of the eigenvalue nearest ``target`` (batch shape)."""
    return np.argmin(np.abs(w - np.asarray(target)[..., None]), axis=-1)


def _take(a, index):
    return np.take_along_axis(a, index[..., None], axis=-1)[..., 0]


def _column(a, index):
    """Column ``index`` (batch shape) of the matrices ``a`` (..., n, n)."""
    return np.take_along_axis(a, index[..., None, None], axis=-1)[..., 0]


def _shape(w, right, part, scales, mode_name, model, eigenvalue, pair):
    """One mode's :class:`ModeShape`: the eigenvector of ``eigenvalue``, normalised, and the participation
    factors of the mode's eigenvalues (both of ``pair``, or ``eigenvalue`` alone for a single real root)."""
    i = _nearest(w, eigenvalue)
    vector = _column(right, i)
    if pair is None:
        participation = _column(part, i)
    else:
        first, second = _nearest(w, pair[..., 0]), _nearest(w, pair[..., 1])
        participation = _column(part, first) + _column(part, second)
    scaled = vector * scales
    theta = STATES[model].index("theta")
    oscillatory = np.abs(np.imag(eigenvalue)) > REAL_TOL * np.abs(eigenvalue)
    largest = np.take_along_axis(scaled, np.argmax(np.abs(scaled), axis=-1)[..., None], axis=-1)[..., 0]
    reference = np.where(oscillatory, vector[..., theta], largest)
    with np.errstate(invalid="ignore", divide="ignore"):
        vector = vector / reference[..., None]
    return ModeShape(mode=mode_name, model=model, states=STATES[model], eigenvalue=np.asarray(eigenvalue),
                     vector=vector, scaled=vector * scales, participation=np.real(participation))


def _model_shapes(linear: LinearModel, model: str) -> tuple:
    a = linear.A4 if model == "A4" else linear.A5
    w, right = np.linalg.eig(a)
    left = np.linalg.inv(right)
    part = right * np.swapaxes(left, -1, -2)  # part[..., k, i] = r_ki l_ik: Σ_i = 1 for each state k
    table = modes(linear, order=4 if model == "A4" else 5)
    scales = _scales(linear, model)
    shapes = [_shape(w, right, part, scales, name, model, getattr(table, name).eigenvalue, getattr(table, name).pair)
              for name in ("phugoid", "short_period")]
    if model == "A5":  # the fifth root: real, of smallest modulus (analysis.modes.drop_altitude_root)
        score = np.abs(w) + np.where(np.abs(w.imag) > REAL_TOL * np.abs(w), np.inf, 0.0)
        root = _take(w, np.argmin(score, axis=-1)).real + 0j
        shapes.append(_shape(w, right, part, scales, "altitude", model, root, None))
    return tuple(shapes)


def mode_shapes(linear: LinearModel) -> ModeShapes:
    """The shapes of the phugoid and the short period of A4, and of the phugoid, the short period and the
    altitude mode of A5, at one point or over a batch (:class:`ModeShapes`).

    Examples
    --------
    >>> import flightdyn as fd
    >>> ms = fd.mode_shapes(fd.linearize(fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=1.0)))
    >>> ph = ms.shape("phugoid", "A4")
    >>> bool(ph.magnitude[1] < 0.1 * ph.magnitude[2])  # α hardly moves in the phugoid, θ and V do
    True
    """
    return ModeShapes(a4=_model_shapes(linear, "A4"), a5=_model_shapes(linear, "A5"))


def modal_coordinates(shapes: ModeShapes, deviations, model: str = "A5") -> dict:
    """The modal coordinates of state deviations ``deviations`` (..., n) of ``model``'s states at one point (a
    time series: one row per sample): for each mode,
    the coefficient c(t) of its normalised vector v in Δx = Σ Re-pairs (c v + c̄ v̄) (for a real mode, c v);
    a motion started at Re(ε v) has c(0) = ε/2 in its oscillatory mode and 0 in the others."""
    own = shapes.a4 if model == "A4" else shapes.a5
    columns, names = [], []
    for s in own:
        columns.append(s.vector)
        names.append(s.mode)
        if np.all(s.oscillatory):
            columns.append(np.conj(s.vector))
            names.append(None)
    basis = np.stack(columns, axis=-1)  # (n, n) at one point
    coefficients = np.asarray(deviations, dtype=complex) @ np.linalg.inv(basis).T  # (..., n): Δx = basis @ c
    return {name: coefficients[..., k] for k, name in enumerate(names) if name is not None}
