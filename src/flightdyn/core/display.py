"""Text and HTML display of the result objects, for the terminal and for Jupyter.

The result classes (:class:`~flightdyn.analysis.trim.TrimResult`, :class:`~flightdyn.analysis.linear.LinearModel`,
:class:`~flightdyn.analysis.modes.ModeTable`, :class:`~flightdyn.turns.relations.LevelTurn`,
:class:`~flightdyn.turns.performance.TurnLimits`, :class:`~flightdyn.model.aircraft.Aircraft`,
:class:`~flightdyn.model.aircraft.Configuration`) keep only thin ``__repr__``, ``__str__`` and
``_repr_html_`` methods that call the functions of this module. Every renderer first builds a
:class:`Table` (title, status, rows of label / value / unit), then writes it as text or HTML, so
both show the same numbers. One point shows its values; a batch shows its shape, its status
counts and the range (min–max over the points with numbers) of each quantity.

Angles are shown in degrees, speeds in m/s (and knots for turns), everything else in SI.
Numbers are written with :data:`DIGITS` significant digits.
"""

from __future__ import annotations

import html
from collections import Counter
from dataclasses import dataclass

import numpy as np

from flightdyn.core.constants import KNOT, NAUTICAL_MILE
from flightdyn.core.palette import NEUTRAL_GREY, STATUS_COLOURS, readable_text_colour

#: Significant digits of every displayed number.
DIGITS = 6


@dataclass(frozen=True)
class Table:
    """What a result shows: a title, an optional status summary and rows.

    Attributes
    ----------
    title : str
        Object kind and what it is about, e.g. ``"TrimResult — A320"``.
    status : tuple of (str, int or None)
        Statuses with their counts (``None`` for one point).
    rows : tuple of (str, str, str)
        Label, formatted value, unit.
    header : tuple of str or None
        Column names when the rows are a matrix or a list of modes (then each row's value is a
        tuple of cells).
    note : str
        A line printed under the table.
    summary : str
        The body of the one-line ``repr`` when the rows are a matrix.
    """

    title: str
    status: tuple = ()
    rows: tuple = ()
    header: tuple | None = None
    note: str = ""
    summary: str = ""


def fmt(value) -> str:
    """A number with :data:`DIGITS` significant digits; ``nan`` for NaN, complex as ``a ± bj``.

    Examples
    --------
    >>> fmt(0.123456789), fmt(float("nan")), fmt(-0.5 + 2j)
    ('0.123457', 'nan', '-0.5 + 2j')
    """
    if np.iscomplexobj(value):
        re, im = float(np.real(value)), float(np.imag(value))
        if np.isnan(re) or np.isnan(im):
            return "nan"
        sign = "-" if im < 0 else "+"
        return f"{re:.{DIGITS}g} {sign} {abs(im):.{DIGITS}g}j"
    if isinstance(value, (str, np.str_)) or np.asarray(value).dtype.kind in "OU":
        return str(value)
    v = float(value)
    return "nan" if np.isnan(v) else f"{v:.{DIGITS}g}"


def is_batch(value) -> bool:
    """True for a batch (an array of one or more dimensions), False for one point (0-d)."""
    return np.ndim(value) > 0


def _range(value) -> str:
    """``min – max`` over the finite values of an array (one value if all equal)."""
    a = np.asarray(value, dtype=float)
    finite = a[np.isfinite(a)]
    if finite.size == 0:
        return "nan"
    lo, hi = finite.min(), finite.max()
    return fmt(lo) if lo == hi else f"{fmt(lo)} – {fmt(hi)}"


def _value(value, scale=1.0) -> str:
    if is_batch(value):
        return _range(np.asarray(value, dtype=float) * scale)
    return fmt(float(value) * scale)


def status_counts(status) -> tuple:
    """(status, count) pairs of an array of statuses, known statuses first in the order of
    :data:`STATUS_COLOURS`; (status, None) for one point."""
    if not is_batch(status):
        return ((str(status), None),)
    counts = Counter(np.asarray(status).ravel().tolist())
    order = {s: i for i, s in enumerate(STATUS_COLOURS)}
    return tuple(sorted(counts.items(), key=lambda item: (order.get(item[0], len(order)), item[0])))


def pick(rows, *labels) -> str:
    """``label=value unit`` of the rows named ``labels``, for a one-line summary."""
    chosen = {label: (value, unit) for label, value, unit in rows if label in labels}
    return ", ".join(f"{label}={chosen[label][0]}{' ' + chosen[label][1] if chosen[label][1] else ''}"
                     for label in labels if label in chosen)


def shape_row(shape) -> tuple:
    """The row that shows a batch's shape and its number of points."""
    n = int(np.prod(shape)) if shape else 1
    return ("shape", f"{tuple(int(s) for s in shape)} ({n} points)", "")


# --------------------------------------------------------------------------------------------
# Tables of each result
# --------------------------------------------------------------------------------------------

def trim_table(tr) -> Table:
    """The :class:`Table` of a :class:`~flightdyn.analysis.trim.TrimResult`."""
    name = tr.aircraft.name if tr.aircraft is not None else "aircraft"
    deg = np.rad2deg(1.0)
    rows = [shape_row(np.shape(tr.status))] if is_batch(tr.status) else []
    rows += [
        ("altitude h", _value(tr.altitude), "m"),
        ("Mach", _value(tr.mach), ""),
        ("V_a", _value(tr.va), "m/s"),
        ("flight path γ", _value(tr.gamma, deg), "deg"),
        ("static margin m_s", _value(tr.configuration.static_margin), ""),
        ("mass coefficient k_m", _value(tr.configuration.mass_coeff), ""),
        ("mass m", _value(tr.configuration.mass), "kg"),
        ("α_e", _value(tr.alpha, deg), "deg"),
        ("δ_PHR,e", _value(tr.dphr, deg), "deg"),
        ("δ_th,e", _value(tr.dth), ""),
        ("C_Le", _value(tr.cl), ""),
        ("residual", _value(tr.residual), "SI"),
    ]
    if np.any(np.asarray(tr.load_factor) != 1.0):
        rows.insert(4, ("load factor n", _value(tr.load_factor), ""))
    summary = pick(rows, "shape", "altitude h", "Mach", "α_e", "δ_PHR,e", "δ_th,e")
    return Table(f"TrimResult — {name}", status_counts(tr.status), tuple(rows), summary=summary)


MODE_COLUMNS = ("eigenvalue (1/s)", "ω_n (rad/s)", "ζ", "period (s)", "t_half (s)", "t_double (s)")


def _mode_cells(mode) -> tuple:
    if is_batch(mode.wn):
        re = np.real(mode.eigenvalue)
        im = np.where(np.isfinite(re), np.abs(np.imag(mode.eigenvalue)), np.nan)
        eig = f"Re {_range(re)}, Im {_range(im)}"
        return (eig,) + tuple(_range(v) for v in (mode.wn, mode.zeta, mode.period, mode.t_half, mode.t_double))
    return tuple(fmt(v) for v in (mode.eigenvalue, mode.wn, mode.zeta, mode.period, mode.t_half, mode.t_double))


def modes_table(md) -> Table:
    """The :class:`Table` of a :class:`~flightdyn.analysis.modes.ModeTable`: one row per mode."""
    shape = np.shape(md.short_period.wn)
    rows = (("short period", _mode_cells(md.short_period), ""), ("phugoid", _mode_cells(md.phugoid), ""))
    note = f"batch of shape {tuple(shape)}: ranges over the points" if shape else ""
    summary = "; ".join(f"{label}: ω_n={cells[1]} rad/s, ζ={cells[2]}, period={cells[3]} s" for label, cells, _ in rows)
    return Table("ModeTable", (), rows, header=MODE_COLUMNS, note=note, summary=summary)


def level_turn_table(turn) -> Table:
    """The :class:`Table` of a :class:`~flightdyn.turns.relations.LevelTurn`."""
    rows = [shape_row(np.shape(turn.speed))] if is_batch(turn.speed) else []
    rows += [
        ("speed V", _value(turn.speed), "m/s"),
        ("speed V", _value(turn.speed, 1.0 / KNOT), "kt"),
        ("bank φ", _value(turn.bank, np.rad2deg(1.0)), "deg"),
        ("radius R", _value(turn.radius), "m"),
        ("radius R", _value(turn.radius, 1.0 / NAUTICAL_MILE), "NM"),
        ("rate ω", _value(turn.rate, np.rad2deg(1.0)), "deg/s"),
        ("half turn T180", _value(turn.half_turn_time), "s"),
        ("load factor n", _value(turn.load_factor), ""),
        ("gravity g", fmt(turn.g), "m/s²"),
    ]
    return Table("LevelTurn", (), tuple(rows),
                 summary=pick(rows, "shape", "bank φ", "radius R", "rate ω", "half turn T180", "load factor n"))


def turn_limits_table(lim) -> Table:
    """The :class:`Table` of a :class:`~flightdyn.turns.performance.TurnLimits`."""
    deg = np.rad2deg(1.0)
    rows = [shape_row(np.shape(lim.max_bank))] if is_batch(lim.max_bank) else []
    rows += [
        ("altitude h", _value(lim.altitude), "m"),
        ("Mach", _value(lim.mach), ""),
        ("speed V", _value(lim.speed), "m/s"),
        ("static margin m_s", _value(lim.static_margin), ""),
        ("mass coefficient k_m", _value(lim.mass_coeff), ""),
        ("level-flight status", ", ".join(f"{s} {n}" if n is not None else s
                                          for s, n in status_counts(lim.level_status)), ""),
        ("limited by", ", ".join(f"{s} {n}" if n is not None else s for s, n in status_counts(lim.limited_by)), ""),
        ("max bank φ", _value(lim.max_bank, deg), "deg"),
        ("stall bank", _value(lim.stall_bank, deg), "deg"),
        ("thrust bank", _value(lim.thrust_bank, deg), "deg"),
        ("min radius R", _value(lim.min_radius), "m"),
        ("max rate ω", _value(lim.max_rate, deg), "deg/s"),
        ("max load factor n", _value(lim.max_load_factor), ""),
    ]
    summary = pick(rows, "shape", "altitude h", "Mach", "limited by", "max bank φ", "max load factor n")
    return Table(f"TurnLimits — {lim.aircraft.name}", (), tuple(rows), summary=summary)


#: Fields of a Configuration with their units, in display order.
CONFIGURATION_FIELDS = {
    "static_margin": "", "mass_coeff": "", "mass": "kg", "inertia": "kg m²", "max_thrust": "N",
    "tail_arm": "m", "tail_volume": "", "cl_w_alpha": "1/rad", "cl_t_alpha": "1/rad", "cl0": "",
    "cl_alpha": "1/rad", "cl_dphr": "1/rad", "cl_q": "m", "cm_alpha": "1/rad", "cm_dphr": "1/rad", "cm_q": "",
}


def configuration_table(cfg) -> Table:
    """The :class:`Table` of a :class:`~flightdyn.model.aircraft.Configuration`."""
    shape = cfg.shape
    rows = [shape_row(shape)] if shape else []
    rows += [(key, _value(getattr(cfg, key)), unit) for key, unit in CONFIGURATION_FIELDS.items()]
    return Table("Configuration", (), tuple(rows),
                 summary=pick(rows, "shape", "static_margin", "mass_coeff", "mass", "cm_alpha"))


# --------------------------------------------------------------------------------------------
# Writers
# --------------------------------------------------------------------------------------------

def _status_text(status) -> str:
    return ", ".join(s if n is None else f"{s} {n}" for s, n in status)


def to_text(table: Table) -> str:
    """Plain-text rendering of a :class:`Table` (what ``str(result)`` prints)."""
    lines = [table.title + (f"  [{_status_text(table.status)}]" if table.status else "")]
    if table.header:
        cells = [[label] + list(value) for label, value, _ in table.rows]
        head = [""] + list(table.header)
        widths = [max(len(str(r[j])) for r in cells + [head]) for j in range(len(head))]
        lines.append("  ".join(h.rjust(w) if j else h.ljust(w) for j, (h, w) in enumerate(zip(head, widths))))
        for row in cells:
            lines.append("  ".join(str(c).rjust(w) if j else str(c).ljust(w) for j, (c, w) in enumerate(zip(row, widths))))
    else:
        wl = max((len(r[0]) for r in table.rows), default=0)
        wv = max((len(r[1]) for r in table.rows), default=0)
        lines += [f"  {label.ljust(wl)}  {value.rjust(wv)} {unit}".rstrip() for label, value, unit in table.rows]
    if table.note:
        lines.append(f"  ({table.note})")
    return "\n".join(lines)


def _status_html(status) -> str:
    spans = []
    for s, n in status:
        colour = STATUS_COLOURS.get(s, NEUTRAL_GREY)  # the charts' colours, as a badge with readable text
        count = "" if n is None else f" {n}"
        spans.append(f'<span class="fd-status" style="background:{colour};color:{readable_text_colour(colour)};'
                     f'padding:0 0.3em;border-radius:0.2em">{html.escape(s)}</span>{count}')
    return ", ".join(spans)


def to_html(table: Table) -> str:
    """HTML rendering of a :class:`Table` (what Jupyter shows): a small table with units and the
    status in colour."""
    e = html.escape
    out = ['<div class="flightdyn-display">', f"<strong>{e(table.title)}</strong>"]
    if table.status:
        out.append(f" — {_status_html(table.status)}")
    out.append('<table style="border-collapse:collapse;font-variant-numeric:tabular-nums">')
    if table.header:
        out.append("<thead><tr><th></th>" + "".join(f"<th>{e(h)}</th>" for h in table.header) + "</tr></thead>")
    out.append("<tbody>")
    for label, value, unit in table.rows:
        if table.header:
            out.append(f'<tr><th style="text-align:left">{e(label)}</th>'
                       + "".join(f'<td style="text-align:right">{e(c)}</td>' for c in value) + "</tr>")
        else:
            out.append(f'<tr><th style="text-align:left">{e(label)}</th><td style="text-align:right">{e(value)}</td>'
                       f"<td>{e(unit)}</td></tr>")
    out.append("</tbody></table>")
    if table.note:
        out.append(f"<small>{e(table.note)}</small>")
    out.append("</div>")
    return "".join(out)


def short_repr(table: Table) -> str:
    """One line: ``<title [status]: first rows>`` (what ``repr(result)`` prints)."""
    status = f" [{_status_text(table.status)}]" if table.status else ""
    return f"<{table.title}{status}: {table.summary}>" if table.summary else f"<{table.title}{status}>"


def table(obj) -> Table:
    """The :class:`Table` of any displayable result: its ``_table()``."""
    return obj._table()


def text(obj) -> str:
    """Multi-line text of a result: its ``__str__``."""
    return to_text(table(obj))


def html_table(obj) -> str:
    """HTML of a result: its ``_repr_html_``."""
    return to_html(table(obj))


def one_line(obj) -> str:
    """One-line summary of a result: its ``__repr__``."""
    return short_repr(table(obj))


class Displayed:
    """Mixin of the result and data classes: a one-line ``repr``, a text table for ``str`` and an
    HTML table for notebooks (``_repr_html_``), all rendered by this module.

    A dataclass using it is declared with ``repr=False`` so that this ``__repr__`` is kept.
    """

    __slots__ = ()

    def _table(self) -> Table:
        """The :class:`Table` of this object (each class says which rows it shows)."""
        raise NotImplementedError(f"{type(self).__name__} has no display table")

    def __repr__(self) -> str:
        return one_line(self)

    def __str__(self) -> str:
        return text(self)

    def _repr_html_(self) -> str:
        return html_table(self)
