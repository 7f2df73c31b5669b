"""The seed's three tables of exact values (seed 001, last page): radius, rate and half-turn time
over TAS x bank, rounded as the seed prints them, and the cells a change of gravity alters.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Literal, NamedTuple

import numpy as np

from flightdyn.core.constants import G0, NAUTICAL_MILE
from flightdyn.core.errors import InputError
from flightdyn.turns.relations import DEG_PER_MIN, SEED_G, level_turn_aviation

#: Axes of the seed's three tables: true airspeed (kt) and bank (°) (last page of seed 001).
SEED_SPEEDS_KT = (120.0, 140.0, 160.0, 180.0, 200.0, 220.0, 240.0, 260.0, 280.0)
SEED_BANKS_DEG = (10.0, 15.0, 20.0, 25.0, 27.0, 30.0)

#: A table's name in the CLI and JSON contract (``--table half-turn``).
TableKind = Literal["radius", "rate", "half-turn"]


class TableSpec(NamedTuple):
    """What a seed table shows.

    Attributes
    ----------
    quantity : str
        The :class:`~flightdyn.turns.relations.LevelTurn` attribute (``radius``, ``rate``,
        ``half_turn_time``).
    unit : str
        Unit printed.
    decimals : int
        Decimals of the seed's printing.
    from_si : callable
        SI value -> printed unit.
    """

    quantity: str
    unit: str
    decimals: int
    from_si: Callable


#: The seed's three tables, by their contract name.
TABLE_KINDS: dict[str, TableSpec] = {
    "radius": TableSpec("radius", "NM", 1, lambda x: x / NAUTICAL_MILE),
    "rate": TableSpec("rate", "°/min", 0, lambda x: x / DEG_PER_MIN),
    "half-turn": TableSpec("half_turn_time", "s", 0, lambda x: x),
}


def _round_half_up(x, decimals: int):
    scale = 10.0 ** decimals
    return np.floor(np.asarray(x) * scale + 0.5) / scale


@dataclass(frozen=True)
class TurnTable:
    """One of the seed's tables of exact values: a quantity over TAS (rows) x bank (columns).

    Attributes
    ----------
    quantity : {"radius", "rate", "half-turn"}
        Turn radius, rate of turn, or time for a 180° turn.
    unit : str
        "NM", "°/min" or "s".
    decimals : int
        Decimals the seed prints (1 for the radius, 0 otherwise).
    speeds_kt : ndarray, shape (n_speed,)
        TAS of the rows, kt.
    banks_deg : ndarray, shape (n_bank,)
        Bank of the columns, deg.
    values : ndarray, shape (n_speed, n_bank)
        The exact values rounded half-up at the seed's precision.
    exact : ndarray, shape (n_speed, n_bank)
        The exact values.
    g : float
        Gravity used, m/s².
    """

    quantity: str
    unit: str
    decimals: int
    speeds_kt: np.ndarray
    banks_deg: np.ndarray
    values: np.ndarray
    exact: np.ndarray
    g: float


def turn_table(kind: TableKind, *, g=G0, speeds_kt=SEED_SPEEDS_KT, banks_deg=SEED_BANKS_DEG) -> TurnTable:
    """One of the seed's three tables of exact values, at the seed's precision.

    Parameters
    ----------
    kind : {"radius", "rate", "half-turn"}
        Radius (NM, 0.1), rate of turn (°/min, 1) or time for 180° (s, 1).
    g : float, optional
        Gravity, m/s². Default :data:`~flightdyn.core.constants.G0`; with :data:`SEED_G` = 9.81 the
        default axes give the seed's table cell for cell.
    speeds_kt : array_like, shape (n_speed,), optional
        TAS of the rows, kt (default the seed's 120–280 kt every 20 kt).
    banks_deg : array_like, shape (n_bank,), optional
        Bank of the columns, deg (default the seed's 10, 15, 20, 25, 27, 30°).

    Returns
    -------
    TurnTable

    Raises
    ------
    InputError
        For an unknown ``kind`` or a value outside its range.

    References
    ----------
    Seed 001, last page ("Valeurs théoriques"): tables of R (Nm), ω (°/mn), T180 (s).

    Examples
    --------
    >>> t = turn_table("radius", g=9.81)
    >>> t.values[0].tolist()
    [1.2, 0.8, 0.6, 0.4, 0.4, 0.4]
    >>> turn_table("half-turn", g=9.81).values[3, 4]
    np.float64(58.0)
    """
    if kind not in TABLE_KINDS:
        raise InputError(f"table = {kind!r} is not a table of the seed; choose one of {', '.join(TABLE_KINDS)}")
    spec = TABLE_KINDS[kind]
    va_kt = np.asarray(speeds_kt, dtype=float)
    bank_deg = np.asarray(banks_deg, dtype=float)
    if va_kt.ndim != 1 or bank_deg.ndim != 1 or va_kt.size == 0 or bank_deg.size == 0:
        raise InputError("speeds_kt and banks_deg must be non-empty one-dimensional axes")
    turn = level_turn_aviation(speed_kt=va_kt[:, None], bank_deg=bank_deg[None, :], g=g)
    exact = spec.from_si(np.asarray(getattr(turn, spec.quantity)))
    values = _round_half_up(exact, spec.decimals)
    return TurnTable(kind, spec.unit, spec.decimals, va_kt, bank_deg, values, exact, float(g))


#: The shortcut of each table: name, kind, what it holds, the seed's title, a row and its printed values.
_SHORTCUTS = (
    ("radius_table", "radius", "turn radius, NM to 0.1", "Rayon R du virage, en Nm",
     -1, [6.5, 4.3, 3.1, 2.4, 2.2, 2.0]),
    ("rate_table", "rate", "rate of turn, °/min to 1", "Vitesse ω du virage, en degrés par minute",
     0, [96, 146, 199, 255, 278, 315]),
    ("half_turn_table", "half-turn", "time for a half turn (180°), s to 1", "Durée d'un demi-tour (180°), en secondes",
     0, [112, 74, 54, 42, 39, 34]),
)


def _shortcut(name: str, kind: str, what: str, title: str, row: int, printed: list) -> Callable:
    """``name(*, g=G0)``: :func:`turn_table` of ``kind`` on the seed's axes."""

    def table(*, g=G0) -> TurnTable:
        return turn_table(kind, g=g)

    table.__name__ = table.__qualname__ = name
    table.__doc__ = f"""The seed's table of {what}, V = 120–280 kt x φ = 10–30°: ``turn_table("{kind}", g=g)``.

    Parameters
    ----------
    g : float, optional
        Gravity, m/s² (9.81 reproduces the seed).

    Returns
    -------
    TurnTable

    References
    ----------
    Seed 001, last page, "{title}".

    Examples
    --------
    >>> {name}(g=9.81).values[{row}].tolist() == {printed}
    True
    """
    return table


globals().update({row[0]: _shortcut(*row) for row in _SHORTCUTS})


class CellChange(NamedTuple):
    """A cell of a seed table whose printed value changes with the gravity.

    Attributes
    ----------
    table : str
        "radius", "rate" or "half-turn".
    speed_kt, bank_deg : float
        Row and column.
    reference_value, value : float
        The printed value with the reference gravity (the seed's) and with the new one.
    reference_exact, exact : float
        The unrounded values.
    """

    table: str
    speed_kt: float
    bank_deg: float
    reference_value: float
    value: float
    reference_exact: float
    exact: float


def gravity_changes(*, g=G0, reference_g=SEED_G) -> tuple[CellChange, ...]:
    """Cells of the seed's three tables whose printed value differs between two gravities.

    Parameters
    ----------
    g : float, optional
        The new gravity, m/s² (default standard gravity 9.80665).
    reference_g : float, optional
        The gravity of the reference tables, m/s² (default the seed's 9.81).

    Returns
    -------
    tuple of CellChange
        Table by table, row by row.

    References
    ----------
    Seed 001 §2 (g = 9.81 m/s²) and last page; SPEC decision 1.

    Examples
    --------
    >>> [(c.table, c.speed_kt, c.bank_deg, c.reference_value, c.value) for c in gravity_changes()][:2]
    [('rate', 160.0, 30.0, 237.0, 236.0), ('half-turn', 160.0, 10.0, 149.0, 150.0)]
    """
    out = []
    for kind in TABLE_KINDS:
        ref = turn_table(kind, g=reference_g)
        new = turn_table(kind, g=g)
        for i, j in np.argwhere(ref.values != new.values):
            out.append(CellChange(kind, float(ref.speeds_kt[i]), float(ref.banks_deg[j]), float(ref.values[i, j]),
                                  float(new.values[i, j]), float(ref.exact[i, j]), float(new.exact[i, j])))
    return tuple(out)
