"""flightdyn — longitudinal flight dynamics of airliners (ENAC étude de synthèse) and level turns.

The public API::

    import flightdyn as fd
    ac = fd.get_aircraft("A320")
    tr = fd.trim(ac, altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
    lin = fd.linearize(tr)          # lin.A, lin.B, lin.A4, lin.B4, lin.to_statespace()
    md = fd.modes(lin)              # md.short_period, md.phugoid
    ds = fd.trim_grid("all")        # xarray.Dataset on the seed's grid
    turn = fd.level_turn(speed=92.6, bank=0.47)

The package is layered (``ARCHITECTURE.md``): ``core`` → ``model`` → ``analysis`` →
``qualities``, ``simulation``, ``turns`` → ``envelope``, ``validation`` → ``plotting`` → the front
ends (``studies``, ``report``, ``slides``, ``cli``, ``web``). The numpy-only core of the API is
imported at once; the names that pull in xarray, scipy or matplotlib are imported on first use
(PEP 562), so that the command line starts fast.
"""

import importlib as _importlib

from flightdyn.analysis.linear import LinearModel, jacobians, linearize
from flightdyn.analysis.modes import Mode, ModeTable, modes
from flightdyn.analysis.trim import TrimResult, trim
from flightdyn.core.errors import AircraftDataError, FlightdynError, InputError
from flightdyn.core.status import STATUSES, Status
from flightdyn.model.aircraft import Aircraft, Configuration, configure
from flightdyn.model.dynamics import state_derivative
from flightdyn.model.registry import get_aircraft, list_aircraft, load_aircraft_file
from flightdyn.slides import slides  # the function: the package it comes from stays importable as flightdyn.slides

__version__ = "0.1.0"

_EXPORTS = {  # public name -> the module that defines it, imported on first use
    "status_counts": "analysis.grid", "trim_grid": "analysis.grid",
    "LevelTurn": "turns.relations", "level_turn": "turns.relations", "level_turn_aviation": "turns.relations",
    "turn_table": "turns.tables",
    "TurnLimits": "turns.performance", "turn_limits": "turns.performance",
    "simulate": "simulation.trajectory", "simulate_linear": "simulation.trajectory",
    "wind_shear": "simulation.trajectory",
    "simulate_batch": "simulation.batch", "monte_carlo": "simulation.montecarlo", "envelope_maps": "envelope",
    "validate": "validation", "real_limits": "model.limits", "inside_envelope": "model.limits",
    "mode_shapes": "analysis.mode_shapes", "ModeShapes": "analysis.mode_shapes", "excite_mode": "simulation.excitation",

}
_PACKAGES = ("core", "model", "analysis", "qualities", "simulation", "turns", "envelope", "validation", "plotting",
             "studies", "report", "cli", "web", "records", "i18n")

__all__ = [  # the names imported above, then those of _EXPORTS
    "Aircraft", "AircraftDataError", "Configuration", "FlightdynError", "InputError", "LinearModel", "Mode",
    "ModeTable", "STATUSES", "Status", "TrimResult", "configure", "get_aircraft", "jacobians", "linearize",
    "list_aircraft", "load_aircraft_file", "modes", "slides", "state_derivative", "trim",
    *_EXPORTS,
]


def __getattr__(name):
    if name in _EXPORTS:
        value = getattr(_importlib.import_module(f"flightdyn.{_EXPORTS[name]}"), name)
        globals()[name] = value
        return value
    if name in _PACKAGES:
        return _importlib.import_module(f"flightdyn.{name}")
    raise AttributeError(f"module 'flightdyn' has no attribute {name!r}")


def __dir__():
    """The public API (``__all__``), the packages, and the module's own dunder names."""
    return sorted({n for n in globals() if n.startswith("__")} | set(__all__) | set(_PACKAGES))
