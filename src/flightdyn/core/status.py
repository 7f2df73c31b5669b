"""The vocabularies shared by every layer: the status of a trim point and the flight-phase category.

They are :class:`enum.StrEnum` members, so they compare equal to, print as and serialise to the
strings of the JSON contract (SPEC decision 4): ``Status.NO_EQUILIBRIUM == "no-equilibrium"``,
``json.dumps(Status.OK) == '"ok"'``; numpy stores them as plain strings.

>>> Status("thrust-limited") is Status.THRUST_LIMITED
True
>>> [str(s) for s in EQUILIBRIUM_STATUSES]
['ok', 'thrust-limited', 'idle-limited']
>>> DEFAULT_CATEGORY == "B"
True
"""

from enum import StrEnum


class Status(StrEnum):
    """Outcome of a trim (SPEC decision 4), in the order the grids count them."""

    OK = "ok"                            #: an equilibrium with 0 <= δ_th <= 1
    THRUST_LIMITED = "thrust-limited"    #: the equilibrium needs more than full thrust (δ_th > 1)
    NO_EQUILIBRIUM = "no-equilibrium"    #: the trimmed lift cannot carry the weight: no α solves it
    IDLE_LIMITED = "idle-limited"        #: the equilibrium needs less than idle (δ_th < 0)
    NOT_CONVERGED = "not-converged"      #: the solver stopped before the residuals fell below tolerance


#: Every status, in the order of :class:`Status` (the grids' counts and the JSON follow it).
STATUSES: tuple[Status, ...] = tuple(Status)
#: Statuses whose equilibrium exists and carries numbers.
EQUILIBRIUM_STATUSES: tuple[Status, ...] = (Status.OK, Status.THRUST_LIMITED, Status.IDLE_LIMITED)


class Category(StrEnum):
    """Flight-phase category of MIL-F-8785C: A (non-terminal, rapid manoeuvres), B (cruise), C (terminal)."""

    A = "A"
    B = "B"
    C = "C"


#: Every category, A to C.
CATEGORIES: tuple[Category, ...] = tuple(Category)
#: The seed's category: cruise (B).
DEFAULT_CATEGORY = Category.B
