"""The studies' texts: messages of the catalogue (``i18n/<lang>.toml``), filled with named values.

The findings of the studies are the catalogue's ``studies.*`` messages, the oral's its ``slides.*``
ones; each names its values by ``{placeholders}``::

    [studies.session1.q2_lift]
    finding = "C_L is maximum at α = {stall_deg:.2f}°"

The code computes each value once and calls :func:`say` (or :func:`texts` for every language at
once). A placeholder may carry a Python format spec (``{x:.2f}``), applied to a number by the
language's :class:`~flightdyn.i18n.Locale` (``0.25`` / ``0,25``, ``1.5 × 10⁻³``), or, before an
aircraft name, a French article: ``{name:le}`` (``l'A320``, ``le B737-800``), ``{name:Le}``
(capitalised) or ``{name:du}`` (``de l'A320``, ``du B737-800``). An unknown id or a missing value
raises :class:`TemplateError`.
"""

from __future__ import annotations

from collections.abc import Mapping

from flightdyn.i18n import CatalogueError, languages, locale, message, text, translate
from flightdyn.i18n.catalogue import du, fill_template, le, messages

__all__ = ["Said", "TemplateError", "both", "counted", "du", "fill", "in_languages", "le", "listed", "numbers_listed",
           "say", "templates", "texts", "translated", "words"]

#: A text id, a template or a value that does not fit (the catalogue's error).
TemplateError = CatalogueError

#: The part of the catalogue each package's texts are in.
_PARTS = {"flightdyn.studies": "studies", "flightdyn.slides": "slides"}


def templates(package: str) -> dict[str, dict[str, str]]:
    """The texts of ``package`` (``flightdyn.studies`` or ``flightdyn.slides``):
    ``{id: {lang: template}}``, one template per language of the catalogue."""
    head = _PARTS[package] + "."
    found: dict[str, dict[str, str]] = {}
    for lang in languages():
        for text_id, template in messages(lang).items():
            if text_id.startswith(head):
                found.setdefault(text_id[len(head):], {})[lang] = template
    return found


def fill(package: str, text_id: str, lang: str, /, **values) -> str:
    """Text ``text_id`` of ``package`` (message ``studies.<text_id>`` or ``slides.<text_id>``) in ``lang``, its placeholders filled from ``values``.

    Values the template does not name are ignored, so one dict of values may serve a slide's
    title, bullets and notes.
    """
    full_id = f"{_PARTS[package]}.{text_id}"
    template = messages(lang).get(full_id)
    if not isinstance(template, str):
        raise TemplateError(f"no text [{full_id}] in the catalogue {lang}.toml")
    return fill_template(template, lang, full_id, values)


def say(text_id: str, lang: str, /, **values) -> str:
    """:func:`fill` for the texts of the studies (messages ``studies.*``)."""
    return fill(__package__, text_id, lang, **values)


class Said(Mapping):
    """A text in every language of the catalogue, written when it is read: ``said[lang]``.

    What a study keeps is the message and the values that fill it, not its sentences: a language
    the catalogue gains later (a third ``<lang>.toml``, the pseudo-locale of the tests) says a
    study computed before. ``write(lang, *args)`` is a function of this module or of a study's
    (by name, so that a kept study pickles); a read of a language the catalogue does not have
    raises ``KeyError``. Equal to the ``{lang: text}`` dict of its texts.
    """

    def __init__(self, write, *args):
        self._write, self._args = write, args

    def __getitem__(self, lang: str) -> str:
        if lang not in languages():
            raise KeyError(lang)
        return self._write(lang, *self._args)

    def __iter__(self):
        return iter(languages())

    def __len__(self) -> int:
        return len(languages())

    def __repr__(self) -> str:
        return f"Said({self['en']!r}, …)"


def _written(lang: str, write, args) -> str:
    return write(locale(lang), *args)


def in_languages(write, *args) -> Said:
    """``{lang: write(locale(lang), *args)}`` for every language: a value the code writes itself (a
    list of numbers, say), with each language's :class:`~flightdyn.i18n.Locale`, for :func:`texts`.
    ``write`` is a module-level function (a kept study pickles it by name).

    Examples
    --------
    >>> in_languages(numbers_listed, (0.5, -1.25), ".2f")["fr"]
    '0,50\u202f; −1,25'
    """
    return Said(_written, write, args)


def numbers_listed(loc, values, spec: str) -> str:
    """``values`` each written by ``loc`` with the format ``spec``, joined by its list separator."""
    return loc.join(loc.format(v, spec) for v in values)


def _word(lang: str, key: str) -> str:
    return text(key, lang)


def words(key: str) -> Said:
    """``{lang: text(key, lang)}`` for every language: the label ``key`` (``labels.<key>``) as a
    study's title, a legend or a value of :func:`texts` takes it."""
    return Said(_word, key)


def _counted(lang: str, text_id: str, count) -> str:
    return message(text_id, lang, count=count)


def counted(text_id: str, count) -> Said:
    """``{lang: message(text_id, lang, count=count)}``: a counted message (its plural form chosen by each
    language's rule) as a value of :func:`texts`."""
    return Said(_counted, text_id, count)


def _translated(lang: str, value: str) -> str:
    return locale(lang).numerals_in(translate(value, lang))


def translated(value: str) -> Said:
    """``{lang: translate(value, lang)}`` for every language: an English phrase a table or a chart
    wrote (:func:`flightdyn.i18n.translate`), its numbers written by the language's locale
    (« R ≈ 0,955 V / ω »), as :func:`texts` takes it."""
    return Said(_translated, value)


def _in(value, lang):
    """``value`` in ``lang``: a :class:`Said` gives its text in ``lang``, anything else is itself (a text
    in several languages given as a plain dict is refused: it would miss a language added later)."""
    if isinstance(value, Said):
        return value[lang]
    if isinstance(value, dict) and "en" in value:
        raise TypeError(f"a value in several languages given as a dict ({sorted(value)}): use words(), texts() or in_languages()")
    return value


def _fill_in(text_id: str, lang: str, values: dict) -> str:
    return say(text_id, lang, **{key: _in(value, lang) for key, value in values.items()})


def _text(lang: str, text_id: str, values: dict) -> str:
    return _fill_in(text_id, lang, values)


def _check(text_id: str, values: dict) -> None:
    """Fill ``text_id`` in English now: an unknown id or a missing value fails where the study is computed."""
    _fill_in(text_id, "en", values)


def texts(text_id: str, /, **values) -> Said:
    """``{"en": ..., "fr": ..., …}``: text ``text_id`` of the studies in every language, filled from
    the same values when read (:class:`Said`); a value given as a :class:`Said` is taken in each
    language."""
    _check(text_id, values)
    return Said(_text, text_id, values)


def both(text_id: str, /, **values) -> tuple[str, str]:
    """The English and the French text ``text_id`` of the studies: :func:`texts` as a pair."""
    found = texts(text_id, **values)
    return found["en"], found["fr"]


def _listed(lang: str, text_id: str, rows: list, sep, empty) -> str:
    if not rows and empty is not None:
        return _fill_in(empty, lang, {})
    return _in(sep, lang).join(_fill_in(text_id, lang, row) for row in rows)


def listed(text_id: str, rows, /, sep=", ", empty: str | None = None) -> Said:
    """``{lang: ...}``: text ``text_id`` filled from each dict of ``rows`` and joined by
    ``sep`` (one string, or a :class:`Said`), text ``empty`` when there is no row."""
    rows = list(rows)
    for row in rows[:1]:
        _check(text_id, row)
    return Said(_listed, text_id, rows, sep, empty)
