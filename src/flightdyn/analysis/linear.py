"""Exact Jacobians of f(x, u) and the linear models A, B, A4, B4 (session 2, Q5; SPEC decision 8).

The Jacobians are computed by complex step, ``∂f/∂x_j = Im f(x + i h e_j) / h`` with
h = 1e-30: no subtractive cancellation, so they are exact to machine precision (not the
0.1-step central difference of the course's helper code). Every model function is written to
be complex-analytic for that reason. All points of a batch are differentiated at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from flightdyn.core import display
from flightdyn.model.aircraft import Configuration
from flightdyn.model.dynamics import IDX4, IDX5, INPUT_NAMES, STATE_NAMES, state_derivative
from flightdyn.core.errors import InputError, NoEquilibriumError
from flightdyn.analysis.trim import TrimResult

_H = 1e-30


def jacobians(state, control, cfg: Configuration):
    """A = ∂f/∂x (..., 6, 6) and B = ∂f/∂u (..., 6, 2) at (x, u), by complex step.

    Parameters
    ----------
    state : array_like, shape (..., 6)
    control : array_like, shape (..., 2)
    cfg : Configuration

    Returns
    -------
    A : ndarray, shape (..., 6, 6)
    B : ndarray, shape (..., 6, 2)
    """
    x = np.asarray(state, dtype=float)
    u = np.asarray(control, dtype=float)
    nx, nu = x.shape[-1], u.shape[-1]
    # One batched evaluation: the perturbation index goes on a new leading axis.
    eye = np.eye(nx + nu)
    xs = x[None, ...] + 1j * _H * eye[:, None, :nx].reshape((nx + nu,) + (1,) * (x.ndim - 1) + (nx,))
    us = u[None, ...] + 1j * _H * eye[:, None, nx:].reshape((nx + nu,) + (1,) * (u.ndim - 1) + (nu,))
    with np.errstate(invalid="ignore", divide="ignore"):  # NaN rows: points with no equilibrium
        d = state_derivative(xs, us, cfg).imag / _H  # (nx + nu, ..., 6)
    d = np.moveaxis(d, 0, -1)  # (..., 6, nx + nu)
    return d[..., :nx], d[..., nx:]


def elevator_column(state, control, cfg: Configuration) -> np.ndarray:
    """∂f/∂δ_el (..., 6) at (x, u), by complex step: the column of B of the elevator, an input the seed keeps at 0
    (δ_el = 0, §7.9). δ_el enters eq. (75) alone, through C_mel δ_el: only q̇ = q̄ S c̄ C_mel / I_yy δ_el depends on it.

    Examples
    --------
    >>> import flightdyn as fd
    >>> tr = fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    >>> col = elevator_column(tr.state, tr.control, tr.configuration)
    >>> bool((col[:5] == 0).all()), bool(col[5] < 0)
    (True, True)
    """
    x = np.asarray(state, dtype=float)
    u = np.asarray(control, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        return state_derivative(x.astype(complex), u.astype(complex), cfg, delta_el=1j * _H).imag / _H


def a4_matrix(state, control, cfg: Configuration) -> np.ndarray:
    """A4 = ∂[V̇_a, α̇, θ̇, q̇]/∂[V_a, α, θ, q] (..., 4, 4) only, for eigenvalues on large grids.

    Complex step on V_a, α and q (three batched evaluations instead of eight); the θ column is
    exact in closed form, θ entering eq. (3) only through γ = θ − α:
    ∂V̇_a/∂θ = −g cos γ, ∂α̇/∂θ = −g sin γ / V_a, ∂θ̇/∂θ = ∂q̇/∂θ = 0.
    """
    from flightdyn.core.constants import G0

    x = np.asarray(state, dtype=float)
    u = np.asarray(control, dtype=float)
    cols = (2, 3, 5)
    xs = np.broadcast_to(x, (len(cols),) + x.shape).astype(complex)
    for k, j in enumerate(cols):
        xs[k, ..., j] += 1j * _H
    with np.errstate(invalid="ignore", divide="ignore"):
        d = state_derivative(xs, u[None, ...], cfg).imag[..., 2:] / _H  # (3, ..., 4)
    gamma = x[..., 4] - x[..., 3]
    theta_col = np.stack([-G0 * np.cos(gamma), -G0 * np.sin(gamma) / x[..., 2],
                          np.zeros_like(gamma), np.zeros_like(gamma)], axis=-1)
    return np.stack([d[0], d[1], theta_col, d[2]], axis=-1)


@dataclass(frozen=True, repr=False)
class LinearModel(display.Displayed):
    """Linearization of eq. (3) at (x_e, u_e): ẋ − ẋ_e ≈ A (x − x_e) + B (u − u_e).

    Attributes
    ----------
    A : ndarray, shape (..., 6, 6)
    B : ndarray, shape (..., 6, 2)
    state : ndarray, shape (..., 6)
        x_e.
    control : ndarray, shape (..., 2)
        u_e.
    status : str or ndarray
        The trim status of the point(s) (NaN matrices where there is no equilibrium).
    mean_chord_m : float or ndarray or None
        c̄ of the configuration (m): the length that makes the pitch rate dimensionless, q c̄ / (2 V_e), in the
        mode shapes (:func:`flightdyn.analysis.mode_shapes.mode_shapes`).
    """

    A: np.ndarray
    B: np.ndarray
    state: np.ndarray
    control: np.ndarray
    status: object = "ok"
    mean_chord_m: object = None

    @property
    def A4(self) -> np.ndarray:
        """Rows/columns [V_a, α, θ, q] of A (session 2, Q5)."""
        return self.A[..., IDX4, :][..., :, IDX4]

    @property
    def B4(self) -> np.ndarray:
        """Rows [V_a, α, θ, q] of B."""
        return self.B[..., IDX4, :]

    @property
    def A5(self) -> np.ndarray:
        """Rows/columns [h_G, V_a, α, θ, q] of A: keeps the density gradient (SPEC decision 8)."""
        return self.A[..., IDX5, :][..., :, IDX5]

    @property
    def B5(self) -> np.ndarray:
        """Rows [h_G, V_a, α, θ, q] of B."""
        return self.B[..., IDX5, :]

    def to_statespace(self, order: int = 4):
        """A ``control.StateSpace`` with named states and inputs (single point only).

        Parameters
        ----------
        order : {4, 5, 6}
            4: [V_a, α, θ, q] (A4, B4); 5: adds h_G; 6: the full state.
        """
        import control

        if np.ndim(self.A) != 2:
            raise InputError("to_statespace() needs a single point; index the batch first")
        if not np.isfinite(self.A).all():
            raise NoEquilibriumError(f"no state space at a point with status {str(self.status)!r}: there is no equilibrium to linearize")
        idx = {4: IDX4, 5: IDX5, 6: tuple(range(6))}.get(order)
        if idx is None:
            raise InputError(f"order = {order!r} is not allowed: use 4, 5 or 6")
        a = self.A[np.ix_(idx, idx)]
        b = self.B[list(idx), :]
        names = [STATE_NAMES[i] for i in idx]
        return control.ss(a, b, np.eye(len(idx)), np.zeros((len(idx), 2)),
                          states=names, inputs=list(INPUT_NAMES), outputs=names)

    def _table(self) -> display.Table:
        return linear_table(self)


def linearize(trim_result: TrimResult) -> LinearModel:
    """Linear model A, B of eq. (3) at a trim (one point or a batch).

    Examples
    --------
    >>> import flightdyn as fd
    >>> lin = fd.linearize(fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5))
    >>> lin.A4.shape, lin.B4.shape
    ((4, 4), (4, 2))
    """
    a, b = jacobians(trim_result.state, trim_result.control, trim_result.configuration)
    return LinearModel(A=a, B=b, state=np.asarray(trim_result.state), control=np.asarray(trim_result.control),
                       status=trim_result.status, mean_chord_m=np.asarray(trim_result.configuration.mean_chord))


def linear_table(lin) -> display.Table:
    """The :class:`Table` of a :class:`~flightdyn.analysis.linear.LinearModel`: A4 and B4 for one point."""
    names = [STATE_NAMES[i] for i in IDX4]
    if display.is_batch(lin.status):
        rows = (display.shape_row(np.shape(lin.status)), ("A", f"(..., {lin.A.shape[-2]}, {lin.A.shape[-1]})", "SI"),
                ("B", f"(..., {lin.B.shape[-2]}, {lin.B.shape[-1]})", "SI"))
        return display.Table("LinearModel", display.status_counts(lin.status), rows, summary=display.pick(rows, "shape"))
    a4, b4 = np.asarray(lin.A4), np.asarray(lin.B4)
    x = ", ".join(f"{n}={display.fmt(v)}" for n, v in zip(STATE_NAMES, np.asarray(lin.state)))
    rows = tuple((f"d{names[i]}/dt", tuple(display.fmt(v) for v in a4[i]) + tuple(display.fmt(v) for v in b4[i]), "")
                 for i in range(4))
    return display.Table("LinearModel — A4 | B4", display.status_counts(lin.status), rows,
                         header=tuple(names) + INPUT_NAMES, note="x = [V_a (m/s), α (rad), θ (rad), q (rad/s)], u = [δ_PHR (rad), δ_th]; "
                         "ẋ − ẋ_e = A4 (x − x_e) + B4 (u − u_e)", summary=f"A (6, 6), B (6, 2) at {x}")
