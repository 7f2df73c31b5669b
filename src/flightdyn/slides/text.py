"""The oral's words: the catalogue's ``slides.*`` messages filled with their values (:func:`say`,
:func:`text_slide`); the numbers written by the language's :class:`~flightdyn.i18n.Locale` (these
helpers only name its methods the way the slides call them)."""

from __future__ import annotations

import numpy as np

from flightdyn.i18n import locale
from flightdyn.slides.deck import Slide
from flightdyn.studies.prose import du, fill, le, templates

__all__ = ["deg", "du", "g", "le", "lift_to_drag", "num", "pct", "period", "say", "sci", "share_of", "text_slide", "unit"]


def num(value: float, digits: int = 1, lang: str = "en") -> str:
    """``value`` with ``digits`` decimals (:meth:`Locale.number <flightdyn.i18n.Locale.number>`).

    Examples
    --------
    >>> num(12345.67, 1, "fr") == "12\u202f345,7"
    True
    >>> num(0.4856, 2, "en")
    '0.49'
    """
    return locale(lang).number(value, digits)


def period(value_s: float, lang: str = "en", unit: str | None = None) -> str:
    """A period (s) at its one rounding (:data:`~flightdyn.i18n.locales.QUANTITY_DECIMALS`), with ``unit`` if given."""
    return locale(lang).quantity("period_s", value_s, unit)


def lift_to_drag(value: float, lang: str = "en") -> str:
    """A lift-to-drag ratio at its one rounding (:data:`~flightdyn.i18n.locales.QUANTITY_DECIMALS`)."""
    return locale(lang).quantity("lift_to_drag", value)


def pct(fraction: float, digits: int = 0, lang: str = "en") -> str:
    """A fraction as a percentage: ``13%`` / ``13 %``."""
    return locale(lang).percent(fraction, digits)


def unit(value: float, digits: int, name: str, lang: str = "en") -> str:
    """A number with its unit, separated by a non-breaking space (``98.2 s``)."""
    return locale(lang).unit(value, digits, name)


def deg(angle_rad: float, digits: int = 1, lang: str = "en") -> str:
    """An angle given in radians, written in degrees (``16.9°``)."""
    return locale(lang).angle(np.rad2deg(angle_rad), digits)


def sci(value: float, digits: int = 1, lang: str = "en") -> str:
    """A small or large number as ``1.2 × 10⁻¹⁰`` (``1,2 × 10⁻¹⁰`` in French)."""
    return locale(lang).sci(value, digits)


def g(value: float, lang: str = "en") -> str:
    """A parameter value in its shortest form (``0.2`` / ``0,2``)."""
    return locale(lang).shortest(value)


def say(text_id: str, lang: str, /, **values) -> str:
    """Text ``text_id`` of the oral (message ``slides.<text_id>``) in ``lang``, filled from ``values``
    (see :func:`flightdyn.studies.prose.fill`), set by the language's typography
    (:meth:`~flightdyn.i18n.Locale.punctuate`: in French no line break before « : », in any language none
    between a number and its unit)."""
    return locale(lang).punctuate(fill(__package__, text_id, lang, **values))


def bullet_ids(text_id: str) -> list[str]:
    """The ids ``text_id.bullets.0``, ``.1``, … that the catalogue holds, in order."""
    head = text_id + ".bullets."
    found = [key for key in templates(__package__) if key.startswith(head) and key[len(head):].isdigit()]
    return sorted(found, key=lambda key: int(key[len(head):]))


def text_slide(kind: str, text_id: str, lang: str, values: dict | None = None, /, **options):
    """The :class:`~flightdyn.slides.deck.Slide` whose title, bullets and notes are the texts
    ``text_id.title``, ``text_id.bullets.N`` and ``text_id.notes``, filled from ``values``;
    ``options`` (``figure``, ``table``) go to the slide."""
    values = values or {}
    bullets = tuple(say(key, lang, **values) for key in bullet_ids(text_id))
    return Slide(kind, say(f"{text_id}.title", lang, **values), say(f"{text_id}.notes", lang, **values), bullets, **options)


def share_of(part: int, whole: int, lang: str) -> str:
    """``part`` of ``whole`` as the slides say it: "all 12" ("les 12") or "9 of the 12" ("9 des 12")."""
    return say("text.share.all" if part == whole else "text.share.some", lang, part=part, whole=whole)
