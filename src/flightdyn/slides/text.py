"""Numbers written the way each language writes them: decimal comma and a non-breaking space
before units, ``%`` and thousands in French; a decimal point in English."""

from __future__ import annotations

import numpy as np

from flightdyn.i18n import check_lang

NBSP = "\u00a0"


def num(value: float, digits: int = 1, lang: str = "en") -> str:
    """``value`` with ``digits`` decimals, grouped by thousands (``12,345.6`` / ``12 345,6``).

    Examples
    --------
    >>> num(12345.67, 1, "fr") == "12\u00a0345,7"
    True
    >>> num(0.4856, 2, "en")
    '0.49'
    """
    check_lang(lang)
    value = float(value)
    if not np.isfinite(value):
        return "–"
    text = f"{value:,.{digits}f}"
    if abs(value) < 10000:
        text = text.replace(",", "")
    if text in ("-0", "-0.0", "-0.00", "-0.000"):
        text = text[1:]
    text = text.replace("-", "−")
    if lang == "fr":
        text = text.replace(",", NBSP).replace(".", ",")
    return text


def pct(fraction: float, digits: int = 0, lang: str = "en") -> str:
    """A fraction as a percentage: ``13%`` / ``13 %``."""
    return num(100.0 * fraction, digits, lang) + (NBSP + "%" if lang == "fr" else "%")


def unit(value: float, digits: int, name: str, lang: str = "en") -> str:
    """A number with its unit, separated by a non-breaking space (``98.2 s``)."""
    return f"{num(value, digits, lang)}{NBSP}{name}"


def deg(angle_rad: float, digits: int = 1, lang: str = "en") -> str:
    """An angle given in radians, written in degrees (``16.9°``)."""
    return num(np.rad2deg(angle_rad), digits, lang) + "°"


def tr(lang: str):
    """A chooser ``t(en, fr)`` for ``lang``."""
    check_lang(lang)
    return (lambda en, fr: fr) if lang == "fr" else (lambda en, fr: en)


_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def sci(value: float, digits: int = 1, lang: str = "en") -> str:
    """A small or large number as ``1.2 × 10⁻¹⁰`` (``1,2 × 10⁻¹⁰`` in French)."""
    mantissa, exponent = f"{float(value):.{digits}e}".split("e")
    return f"{num(float(mantissa), digits, lang)} × 10{str(int(exponent)).translate(_SUPERSCRIPT)}"


def g(value: float, lang: str = "en") -> str:
    """A parameter value in its shortest form (``0.2`` / ``0,2``)."""
    return f"{float(value):g}".replace(".", "," if lang == "fr" else ".").replace("-", "−")


def le(name: str, capital: bool = False) -> str:
    """A French definite article before an aircraft name: ``l'A321``, ``le B737-300``, ``l'Airbus A-320``.

    Examples
    --------
    >>> le("A321"), le("Boeing 737-800", capital=True)
    ("l'A321", 'Le Boeing 737-800')
    """
    article = "l'" if name[:1].upper() in "AEIOUY" else "le "
    return (article[0].upper() + article[1:] if capital else article) + name


def du(name: str) -> str:
    """``de`` + article before an aircraft name: ``de l'A320``, ``du B737-800``."""
    article = le(name)
    return "du " + name if article.startswith("le ") else "de " + article
