"""One mode alone (issue 28, item 3): the linear and the non-linear model started from a trim plus the real
part of ε times a mode's normalised eigenvector, Δx(0) = Re(ε v), and what each run is made of over time,
its modal coordinates (:func:`flightdyn.analysis.mode_shapes.modal_coordinates`).

The linear run stays in its mode (it is an eigen-motion, Re(ε v e^{λt})); the non-linear run leaks into the
other modes only through its second-order terms when the mode is one of A5's (the model the non-linear one
linearises to), by an amount ∝ ε² — and at first order already for an A4 mode, whose model drops the density
gradient.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from flightdyn.analysis.linear import linearize
from flightdyn.analysis.mode_shapes import MODE_NAMES, STATES, ModeShape, mode_shapes, modal_coordinates
from flightdyn.core import display
from flightdyn.core.errors import InputError
from flightdyn.model.dynamics import STATE_NAMES

__all__ = ["ModeExcitation", "excite_mode"]

#: Default run length in periods of the excited mode (or in times to half amplitude for a real mode).
PERIODS = 2.0
#: Output samples per run.
SAMPLES = 801


@dataclass(frozen=True, repr=False)
class ModeExcitation(display.Displayed):
    """Both runs from Δx(0) = Re(ε v) and their modal coordinates.

    Attributes
    ----------
    shape : ModeShape
        The excited mode's shape (its ``vector`` is v).
    amplitude : float
        ε: the amplitude of the normalising component (θ in rad for an oscillatory mode).
    linear, nonlinear : SimulationResult
        The linear run (the model of ``shape.model``) and the non-linear one, on the same times.
    modal_linear, modal_nonlinear : dict of str to ndarray (complex, one value per sample)
        Each mode's coordinate c(t) in the run (c(0) = ε/2 for the excited oscillatory mode).
    """

    shape: ModeShape
    amplitude: float
    linear: object
    nonlinear: object
    modal_linear: dict
    modal_nonlinear: dict

    def leak(self, run: str = "nonlinear") -> float:
        """The largest |c(t)| of the other modes over the run, relative to ε."""
        coordinates = self.modal_nonlinear if run == "nonlinear" else self.modal_linear
        others = [np.max(np.abs(c)) for name, c in coordinates.items() if name != self.shape.mode]
        return float(max(others) / self.amplitude)

    def _table(self) -> display.Table:
        rows = (("mode", f"{self.shape.mode} ({self.shape.model})", ""), ("amplitude ε", display.fmt(self.amplitude), ""),
                ("leak, linear run", display.fmt(self.leak("linear")), "of ε"),
                ("leak, non-linear run", display.fmt(self.leak("nonlinear")), "of ε"))
        return display.Table("ModeExcitation", (), rows)


def _deviations(result, model: str) -> np.ndarray:
    """The run's deviations from the trim on ``model``'s states, one row per sample."""
    d = result.deviations()
    return np.stack([d[name].values for name in STATES[model]], axis=-1)


def excite_mode(trim_result, mode: str = "phugoid", amplitude: float = 0.01, *, model: str = "A5",
                duration: float | None = None, rtol: float = 1e-11) -> ModeExcitation:
    """Fly ``mode`` of ``model`` alone from ``trim_result`` (one point): the linear model and the non-linear one
    from x_e + Re(ε v), ε = ``amplitude`` (rad of θ for an oscillatory mode), over ``duration`` s (default
    :data:`PERIODS` periods).

    Raises
    ------
    InputError
        An unknown mode or model, an amplitude that is not in (0, 0.2], a batch of trims.

    Examples
    --------
    >>> import flightdyn as fd
    >>> run = fd.excite_mode(fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=1.0),
    ...                      "short_period", 0.005, duration=10.0)
    >>> run.leak("linear") < 1e-10, run.leak("nonlinear") < 1e-2
    (True, True)
    """
    from flightdyn.simulation.trajectory import simulate, simulate_linear

    if model not in MODE_NAMES or mode not in MODE_NAMES[model]:
        raise InputError(f"mode {mode!r} of model {model!r} is not known: choose one of "
                         + "; ".join(f"{k}: {', '.join(v)}" for k, v in MODE_NAMES.items()))
    if not (np.isfinite(amplitude) and 0.0 < amplitude <= 0.2):
        raise InputError(f"amplitude = {amplitude!r} is not allowed: a small angle in (0, 0.2] rad")
    if np.ndim(trim_result.state) != 1:
        raise InputError("excite_mode flies one trim point, not a batch: select one point first")
    shapes = mode_shapes(linearize(trim_result))
    shape = shapes.shape(mode, model)
    if duration is None:
        lam = complex(shape.eigenvalue)
        duration = PERIODS * (2 * np.pi / abs(lam.imag) if abs(lam.imag) > 0 else np.log(2.0) / max(abs(lam.real), 1e-9))
        duration = float(min(duration, 3600.0))
    deviation = np.zeros(len(STATE_NAMES))
    for name, value in zip(shape.states, np.real(amplitude * shape.vector)):
        deviation[STATE_NAMES.index(name)] = value
    dt = duration / (SAMPLES - 1)
    lin = simulate_linear(linearize(trim_result), duration=duration, dt=dt, initial_deviation=deviation,
                          order=4 if model == "A4" else 5)
    non = simulate(trim_result, duration=duration, t_eval=lin.data.time.values, initial_deviation=deviation, rtol=rtol)
    return ModeExcitation(shape=shape, amplitude=float(amplitude), linear=lin, nonlinear=non,
                          modal_linear=modal_coordinates(shapes, _deviations(lin, model), model),
                          modal_nonlinear=modal_coordinates(shapes, _deviations(non, model), model))
