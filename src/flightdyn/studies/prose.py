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

from flightdyn.i18n import CatalogueError, languages, locale, text, translate
from flightdyn.i18n.catalogue import du, fill_template, le, messages

__all__ = ["TemplateError", "both", "du", "fill", "in_languages", "le", "listed", "say", "templates", "texts",
           "translated", "words"]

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


def in_languages(write) -> dict[str, str]:
    """``{lang: write(locale(lang))}`` for every language: a value the code writes itself (a list of
    numbers, say), once per language with its :class:`~flightdyn.i18n.Locale`, for :func:`texts`.

    Examples
    --------
    >>> in_languages(lambda loc: loc.join(loc.format(v, ".2f") for v in (0.5, -1.25)))["fr"]
    '0,50\u202f; −1,25'
    """
    return {lang: write(locale(lang)) for lang in languages()}


def words(key: str) -> dict[str, str]:
    """``{lang: text(key, lang)}`` for every language: the label ``key`` (``labels.<key>``) as a
    study's title, a legend or a value of :func:`texts` takes it."""
    return {lang: text(key, lang) for lang in languages()}


def translated(value: str) -> dict[str, str]:
    """``{lang: translate(value, lang)}`` for every language: an English phrase a table or a chart
    wrote (:func:`flightdyn.i18n.translate`), as :func:`texts` takes it."""
    return {lang: translate(value, lang) for lang in languages()}


def _in(value, lang):
    """``value`` in ``lang``: a ``{lang: ...}`` dict of every language gives its entry, anything else itself."""
    return value[lang] if isinstance(value, dict) and set(value) == set(languages()) else value


def _fill_in(text_id: str, lang: str, values: dict) -> str:
    return say(text_id, lang, **{key: _in(value, lang) for key, value in values.items()})


def texts(text_id: str, /, **values) -> dict[str, str]:
    """``{"en": ..., "fr": ..., …}``: text ``text_id`` of the studies in every language, filled from
    the same values; a value given as such a dict (already written in each language) is taken in
    each language."""
    return {lang: _fill_in(text_id, lang, values) for lang in languages()}


def both(text_id: str, /, **values) -> tuple[str, str]:
    """The English and the French text ``text_id`` of the studies: :func:`texts` as a pair."""
    found = texts(text_id, **values)
    return found["en"], found["fr"]


def listed(text_id: str, rows, /, sep: str | dict = ", ", empty: str | None = None) -> dict[str, str]:
    """``{lang: ...}``: text ``text_id`` filled from each dict of ``rows`` and joined by
    ``sep`` (one string, or one per language); text ``empty`` when there is no row."""
    rows = list(rows)
    if not rows and empty is not None:
        return texts(empty)
    return {lang: _in(sep, lang).join(_fill_in(text_id, lang, row) for row in rows) for lang in languages()}
