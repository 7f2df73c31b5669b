"""Exceptions raised by flightdyn.

Every error caused by the caller's input is an :class:`InputError` (a ``ValueError``): its
message names the bad value, what is allowed and, where it helps, the fix. The command line
turns it into one line on stderr and exit status 2.
"""

from __future__ import annotations


class FlightdynError(Exception):
    """Base class of every error raised by flightdyn."""


class InputError(FlightdynError, ValueError):
    """A value given by the caller is outside what the model accepts."""


class AircraftDataError(InputError):
    """An aircraft data file is missing, malformed or has an invalid field."""


class NoEquilibriumError(InputError):
    """A computation needs an equilibrium where the trim found none (status ``no-equilibrium``).

    The report catches it per section and says so in a sentence (an aircraft that cannot fly level
    at the session's chosen point still gets every other section).
    """
