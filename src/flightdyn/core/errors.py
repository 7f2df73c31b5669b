"""Exceptions raised by flightdyn.

Every error caused by the caller's input is an :class:`InputError` (a ``ValueError``): its
message names the bad value, what is allowed and, where it helps, the fix. The command line
turns it into one line on stderr and exit status 2.
"""

from __future__ import annotations


class FlightdynError(Exception):
    """Base class of every error raised by flightdyn.

    Its message is one English sentence (the command line prints it). ``code``, a stable id, and
    ``params``, the values it names, let a front end write it in the user's language: the web answers
    ``{"error", "code", "params"}`` and the page fills message ``explorer.error.<code>`` of its
    catalogue (SPEC, errors).
    """

    #: The stable id of the kind of error (a subclass or a raise site may give a finer one).
    code = "error"

    def __init__(self, message: str = "", *, code: str | None = None, **params):
        super().__init__(message)
        if code is not None:
            self.code = code
        self.params = params

    def __reduce__(self):  # a worker process sends it back whole: message, code and params
        return _rebuilt, (type(self), str(self), self.code, self.params)

    def about(self, name: str, value: str):
        """This error, as the one of the request's parameter ``name`` given as the text ``value`` (when it
        names no parameter yet; ``params`` gains ``name`` and ``given``): the page marks that input and names
        it in its own words."""
        if "name" not in self.params:
            self.params.update(name=name, given=value)
            if self.code == "input":
                self.code = "parameter"
        return self


def _rebuilt(kind, message, code, params):
    return kind(message, code=code, **params)


class InputError(FlightdynError, ValueError):
    """A value given by the caller is outside what the model accepts."""

    code = "input"


class AircraftDataError(InputError):
    """An aircraft data file is missing, malformed or has an invalid field."""

    code = "aircraft_data"


class NoEquilibriumError(InputError):
    """A computation needs an equilibrium where the trim found none (status ``no-equilibrium``).

    The report catches it per section and says so in a sentence (an aircraft that cannot fly level
    at the session's chosen point still gets every other section).
    """

    code = "no_equilibrium"
