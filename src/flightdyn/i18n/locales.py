"""One locale per language: every number a person reads is written here (issue 24).

A :class:`Locale` writes a number the way its language does: the decimal mark, the thousands
(from 10 000 up: ``12 345`` by a narrow no-break space in French, ``12,345`` in English), the
minus sign (``−``), one scientific notation (``1.5 × 10⁻³``, never ``1.5e-03``), a unit after a
no-break space, a percentage, an angle. It writes numbers and nothing else: a string passes
through untouched, so identifiers (``CS-25.337``, ``2.6.2``, ``A320-200``, file names) never
meet it. The report, the slides, the figures' tick labels (:mod:`flightdyn.plotting.style`) and the
explorer (:meth:`Locale.to_json`, served by the web) all write their numbers with it.
"""

from __future__ import annotations

import math
import numbers
import re
from dataclasses import dataclass

#: No-break space: between a number and its unit, before ``%`` and before French ``:``.
NBSP = "\u00a0"
#: Narrow no-break space: French thousands, and before French ``; ! ?``.
NNBSP = "\u202f"
#: The minus sign (not the hyphen ``-``).
MINUS = "\u2212"
#: What a number that is not finite is written as.
MISSING = "–"

_SUPERSCRIPT = str.maketrans("0123456789-+", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺")
#: A number as Python or matplotlib writes it: sign, digits (grouped by commas or not), decimals,
#: exponent, percent sign.
_NUMERAL = re.compile(r"(?P<sign>[-+\u2212]?)(?P<int>\d{1,3}(?:,\d{3})+|\d*)(?:\.(?P<frac>\d*))?"
                      r"(?:[eE](?P<exp>[-+\u2212]?\d+))?(?P<pct>%?)")
#: A Python format spec: [[fill]align][sign][z][#][0][width][grouping][.precision][type].
_SPEC = re.compile(r"(?P<align>(?:.?[<>=^])?)(?P<sign>[-+ ]?)z?#?0?(?P<width>\d*)[,_]?(?:\.(?P<precision>\d+))?"
                   r"(?P<type>[bcdeEfFgGnosxX%]?)")
#: A word between spaces or brackets (its trailing punctuation apart): the unit :meth:`Locale.numerals_in` reads.
_WORD = re.compile(r"(?<![^\s(\[{=])([(\[{]?)([^\s()\[\]{},;:]+?)([)\]},;:]*)(?=\s|$|[)\]},;:])")
_NUMBER = r"[-+\u2212]?\d[\d,]*(?:\.\d+)?(?:e[-+\u2212]?\d+)?"
#: A word that is a number, or a range of two (``0.62–0.78``), with an angle, percent or per-second unit, or
#: the ``j`` of an imaginary part, glued.
_NUMBER_WORD = re.compile(rf"(?P<number>{_NUMBER})(?:(?P<dash>[–\u2212-])(?P<to>{_NUMBER}))?(?P<unit>[°%′″](?:/s)?|j)?")
#: What follows the integer part of a number already written with a decimal comma (``−0,1``).
_WRITTEN_DECIMAL = re.compile(r",\d")
#: ``:`` ``;`` ``!`` ``?`` ending a word, glued to it or after one plain space (French sets its own space there).
_PROSE_DOUBLE = re.compile(r"(?<=\S) ?([:;!?])(?=\s|$)")
#: Guillemets with the plain space (or none) inside them.
_GUILLEMET_OPEN, _GUILLEMET_CLOSE = re.compile(r"« ?"), re.compile(r" ?»")
#: A percent sign after a number, glued or after one plain space.
_PERCENT = re.compile(r"(?<=\d) ?%")
#: The plain space between a number and its unit, after the ``M`` of a Mach number (``M 0.78``) or after a
#: sign of (in)equality before a number (``ζ_sp = 0.49``): a line breaks there in no language.
_UNIT_SPACE = re.compile(r"(?<=\d) (?=(?:s|ms|min|h|m|km|NM|ft|kt|N|kN|t|kg|g|rad|deg)(?!\w)|/)|(?<=\bM) (?=\d)|(?<=[<>=≈≤≥]) (?=[\d\u2212-])")

#: One rounding per quantity a person reads (decimals), wherever it is written: a slide's title, its notes, its
#: figure and the report's finding say the same value the same way (issue 26, item 5).
QUANTITY_DECIMALS = {"period_s": 1, "lift_to_drag": 1}


@dataclass(frozen=True)
class Locale:
    """How a language writes numbers.

    Examples
    --------
    >>> from flightdyn.i18n import locale
    >>> fr, en = locale("fr"), locale("en")
    >>> fr.number(-12345.678, 1), en.number(-12345.678, 1)
    ('−12\u202f345,7', '−12,345.7')
    >>> fr.significant(0.0012345), en.sci(1.45e-05, 2), fr.percent(0.125, 1), en.unit(98.24, 1, "s")
    ('0,001234', '1.45 × 10⁻⁵', '12,5\u00a0%', '98.2\u00a0s')
    >>> fr.format(2.5, ".3f"), fr.format(1e-15, ".0e"), fr.format(10000.0, "g"), fr.format(0.105, "+.3f")
    ('2,500', '1 × 10⁻¹⁵', '10\u202f000', '+0,105')
    """

    lang: str
    decimal: str
    thousands: str
    percent_space: str
    list_separator: str
    #: ``"french"``: a no-break space before ``:`` and a narrow one before ``; ! ?``; ``"plain"``: none.
    punctuation: str = "plain"
    #: Numbers from this magnitude up have their thousands grouped (``1234``, ``12 345``).
    group_from: float = 10_000.0
    #: :meth:`significant` writes magnitudes outside [sci_below, sci_from) in scientific notation.
    sci_below: float = 1e-4
    sci_from: float = 1e9

    # ------------------------------------------------------------------ numbers
    def number(self, value, decimals: int = 1) -> str:
        """``value`` with ``decimals`` decimals (``12 345.7`` / ``12 345,7``; ``−0`` is ``0``)."""
        v = float(value)
        if not math.isfinite(v):
            return MISSING
        return self.numeral(f"{v:.{decimals}f}")

    def significant(self, value, digits: int = 4) -> str:
        """``value`` with ``digits`` significant digits, trailing zeros dropped; in scientific notation
        outside [:attr:`sci_below`, :attr:`sci_from`) (``10000``, not ``1e+04``)."""
        v = float(value)
        if not math.isfinite(v):
            return MISSING
        if v == 0:
            return "0"
        if not self.sci_below <= abs(v) < self.sci_from:
            mantissa, exponent = f"{v:.{digits - 1}e}".split("e")
            return self.numeral((mantissa.rstrip("0").rstrip(".") if "." in mantissa else mantissa) + "e" + exponent)
        decimals = max(0, digits - 1 - math.floor(math.log10(abs(v))))
        text = f"{v:.{decimals}f}"
        return self.numeral(text.rstrip("0").rstrip(".") if "." in text else text)

    def shortest(self, value) -> str:
        """``value`` in its shortest form (Python's ``g``: ``0.2``, ``10000``), never in e-notation."""
        return self.format(value, "g")

    def sci(self, value, decimals: int = 1) -> str:
        """``value`` as ``1.5 × 10⁻³`` (mantissa with ``decimals`` decimals)."""
        v = float(value)
        if not math.isfinite(v):
            return MISSING
        return self.numeral(f"{v:.{decimals}e}")

    def quantity(self, name: str, value, unit: str | None = None) -> str:
        """``value`` of the quantity ``name`` at its one rounding (:data:`QUANTITY_DECIMALS`), with ``unit`` after a
        no-break space if given (``98.2 s``, ``15.5``)."""
        decimals = QUANTITY_DECIMALS[name]
        return self.unit(value, decimals, unit) if unit else self.number(value, decimals)

    def unit(self, value, decimals: int, unit: str) -> str:
        """A number and its unit, after a no-break space (``98.2 s``)."""
        return f"{self.number(value, decimals)}{NBSP}{unit}"

    def percent(self, fraction, decimals: int = 0) -> str:
        """A fraction as a percentage (``13%`` / ``13 %``)."""
        v = float(fraction)
        return self.number(100.0 * v, decimals) + self.percent_space + "%" if math.isfinite(v) else MISSING

    def angle(self, degrees, decimals: int = 1) -> str:
        """An angle in degrees (``16.9°``)."""
        return self.number(degrees, decimals) + "°" if math.isfinite(float(degrees)) else MISSING

    def format(self, value, spec: str) -> str:
        """``value`` formatted by the Python format ``spec`` (``.2f``, ``,.0f``, ``g``, ``.1%``, ``.0e`` …),
        written in this locale; a width in the spec pads the result."""
        v = float(value)
        if not math.isfinite(v):
            return MISSING
        parts = _SPEC.fullmatch(spec)
        if parts is None or parts["type"] in "bcosxX" and parts["type"]:
            raise ValueError(f"format spec {spec!r} is not a number's")
        core = f"{value:{parts['sign']}{'.' + parts['precision'] if parts['precision'] else ''}{parts['type']}}"
        text = self.numeral(core)
        width = int(parts["width"] or 0)
        if len(text) < width:
            align = parts["align"][-1:] or ">"
            fill = parts["align"][:-1] or " "
            text = {"<": text.ljust, "^": text.center}.get(align, text.rjust)(width, fill)
        return text

    def fill_field(self, value, spec: str) -> str:
        """A template's field (``str.format``): a number (a 0-d array too) written by :meth:`format`;
        anything else, a string above all, as Python writes it."""
        if getattr(value, "ndim", None) == 0:  # a point of batched code
            value = value.item()
        if isinstance(value, numbers.Real) and not isinstance(value, bool):
            return self.format(value, spec)
        return format(value, spec)

    def numeral(self, text: str) -> str:
        """A number written as Python or matplotlib writes it (``-1234.5``, ``12,345``, ``1.5e-05``,
        ``−0.25``, ``12.5%``) in this locale; any other text is returned unchanged.

        Examples
        --------
        >>> from flightdyn.i18n import locale
        >>> locale("fr").numeral("-1.5e-05"), locale("fr").numeral("CS-25.337"), locale("en").numeral("15000")
        ('−1,5 × 10⁻⁵', 'CS-25.337', '15,000')
        """
        found = _NUMERAL.fullmatch(text.strip())
        if found is None or not (found["int"] or found["frac"]):
            return text
        digits = found["int"].replace(",", "") or "0"
        if abs(float(digits)) >= self.group_from and not found["exp"]:
            digits = f"{int(digits):,}".replace(",", self.thousands)
        out = digits + (self.decimal + found["frac"] if found["frac"] else "")
        if found["exp"]:
            exponent = int(found["exp"].replace(MINUS, "-"))
            out = f"{out} × 10{str(exponent).translate(_SUPERSCRIPT)}" if exponent else out
        negative = found["sign"] in ("-", MINUS) and any(c in "123456789" for c in out.split(" ×")[0])
        out = (MINUS if negative else "+" if found["sign"] == "+" else "") + out
        return out + (self.percent_space + "%" if found["pct"] else "")

    def numerals_in(self, text: str) -> str:
        """Every word of ``text`` that is a number as Python writes it (``0.2``, ``-1.5e-05``,
        ``(12.5%)``) written in this locale; every other word, identifiers included (``CS-25.337``,
        ``2.6.2``, ``A320-200``, ``m_s=0.2``), left as it is.

        For texts that hold numbers written by a library or kept as data (a rule of thumb's formula,
        ``φ ≈ 0.15 V``), written where they are shown.

        Examples
        --------
        >>> from flightdyn.i18n import locale
        >>> locale("fr").numerals_in("m_s 0.2, CS-25.337 (n = 2.5), OpenAP 2.6.2, 1e-05")
        'm_s 0,2, CS-25.337 (n = 2,5), OpenAP 2.6.2, 1 × 10⁻⁵'
        >>> locale("fr").numerals_in("α = 16.9°, 0.3°/s, M 0.62–0.78, A320-200, 12.5%")
        'α = 16,9°, 0,3°/s, M 0,62–0,78, A320-200, 12,5\u00a0%'
        >>> locale("fr").numerals_in("m_s = −0,1 et −0,00332")  # a number already written stays as it is
        'm_s = −0,1 et −0,00332'
        """
        if self.decimal == "." or not text:
            return text

        def word(m):
            found = _NUMBER_WORD.fullmatch(m.group(2))
            if found is None or _WRITTEN_DECIMAL.match(m.string, m.end()):  # ``−0,1``: already written
                return m.group(0)
            tail = self.numeral(found["to"]) if found["to"] else ""
            unit = self.percent_space + "%" if found["unit"] == "%" else found["unit"] or ""
            return m.group(1) + self.numeral(found["number"]) + (found["dash"] or "") + tail + unit + m.group(3)

        return _WORD.sub(word, text)

    def join(self, items) -> str:
        """Items of a list of numbers: ``0.5, 1.2`` / ``0,5 ; 1,2`` (a comma would be read as a decimal mark)."""
        return self.list_separator.join(items)

    # ------------------------------------------------------------------ prose
    def punctuate(self, text: str) -> str:
        """Prose as the language sets it: no line break between a number and its unit, after the ``M``
        of a Mach number or between ``=`` (``<``, ``≈`` …) and its number (a no-break space); in French also a no-break space before ``:``, a narrow one
        before ``; ! ?``, the language's percent space before ``%``, and no-break spaces inside guillemets. Numbers are not touched
        (they are written by the methods above).

        Examples
        --------
        >>> from flightdyn.i18n import locale
        >>> locale("fr").punctuate("À M 0,7 : 120 s ; « oui » à 5 %") == "À M\u00a00,7\u00a0: 120\u00a0s\u202f; «\u00a0oui\u00a0» à 5\u00a0%"
        True
        """
        if not text:
            return text
        text = _UNIT_SPACE.sub(NBSP, text)
        if self.punctuation != "french":
            return text
        text = _PROSE_DOUBLE.sub(lambda m: (NBSP if m.group(1) == ":" else NNBSP) + m.group(1), text)
        text = _GUILLEMET_CLOSE.sub(NBSP + "»", _GUILLEMET_OPEN.sub("«" + NBSP, text))
        return _PERCENT.sub(self.percent_space + "%", text)

    def to_json(self) -> dict:
        """The locale's rules for the explorer, which writes its numbers by them (``/api/locale``)."""
        return {"lang": self.lang, "decimal": self.decimal, "thousands": self.thousands, "minus": MINUS,
                "percent_space": self.percent_space, "unit_space": NBSP, "group_from": self.group_from,
                "sci_below": self.sci_below, "sci_from": self.sci_from, "missing": MISSING,
                "times_ten": " × 10", "superscripts": "⁰¹²³⁴⁵⁶⁷⁸⁹⁻"}


#: The conventions a catalogue's ``[locale]`` table gives (``i18n/en.toml``, ``i18n/fr.toml``).
FIELDS = ("decimal", "thousands", "percent_space", "list_separator", "punctuation")
PUNCTUATIONS = ("plain", "french")
