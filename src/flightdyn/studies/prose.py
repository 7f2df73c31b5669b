"""Texts kept out of the code: bilingual templates in a TOML file, filled with named values.

A template file (``studies/texts.toml``, ``slides/texts.toml``) holds one table per text, keyed
by a stable dotted id, with an ``en`` and an ``fr`` string naming the same ``{placeholders}``::

    [session1.q2.finding]
    en = "C_L is maximum at α = {stall_deg:.2f}°"
    fr = "C_L est maximal pour α = {stall_deg:.2f}°"

The code computes each value once and calls :func:`fill`. A placeholder may carry a Python
format spec (``{x:.2f}``), applied to a number by the language's :class:`~flightdyn.i18n.Locale`
(``0.25`` / ``0,25``, ``1.5 × 10⁻³``), or, before an aircraft name, a French article: ``{name:le}`` (``l'A320``,
``le B737-800``), ``{name:Le}`` (capitalised) or ``{name:du}`` (``de l'A320``, ``du B737-800``).
An unknown id, a missing value or templates whose two languages name different placeholders
raise :class:`TemplateError`.
"""

from __future__ import annotations

import string
import tomllib
from functools import lru_cache
from importlib import resources

from flightdyn.i18n import check_lang, locale

LANGS = ("en", "fr")


class TemplateError(LookupError):
    """A text id, a template or a value that does not fit."""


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


#: Format specs that put a French article before a name.
ARTICLES = {"le": le, "Le": lambda name: le(name, capital=True), "du": du}


class _Formatter(string.Formatter):
    """Fills a template in one language: a number is written by the language's
    :class:`~flightdyn.i18n.Locale` (its spec, ``.2f``, ``g`` …, kept); a string as it is."""

    def __init__(self, lang: str):
        super().__init__()
        self.locale = locale(lang)

    def format_field(self, value, format_spec):
        if format_spec in ARTICLES:
            return ARTICLES[format_spec](str(value))
        return self.locale.fill_field(value, format_spec)


_FORMATTERS = {lang: _Formatter(lang) for lang in LANGS}


def placeholders(template: str) -> frozenset[str]:
    """The names a template asks for.

    Examples
    --------
    >>> sorted(placeholders("{a} and {b:.2f}, {a:le} {{literal}}"))
    ['a', 'b']
    """
    names = set()
    for _, name, _, _ in string.Formatter().parse(template):
        if name is None:
            continue
        if not name.isidentifier():
            raise TemplateError(f"placeholder {{{name}}} in {template[:60]!r}…: use a plain name, computed by the code")
        names.add(name)
    return frozenset(names)


def _leaves(table: dict, prefix: str = ""):
    for key, value in table.items():
        path = f"{prefix}.{key}" if prefix else key
        if not isinstance(value, dict):
            raise TemplateError(f"{path}: a text is a table with 'en' and 'fr' strings")
        if set(value) & set(LANGS):
            yield path, value
        else:
            yield from _leaves(value, path)


@lru_cache(maxsize=None)
def templates(package: str, name: str = "texts.toml") -> dict[str, dict[str, str]]:
    """The texts of ``package``'s file ``name``: ``{id: {"en": template, "fr": template}}`` (cached).

    Every entry has exactly an English and a French string naming the same placeholders.
    """
    source = resources.files(package) / name
    found = {}
    for text_id, entry in _leaves(tomllib.loads(source.read_text(encoding="utf-8"))):
        if set(entry) != set(LANGS) or not all(isinstance(entry[lang], str) for lang in LANGS):
            raise TemplateError(f"{package}/{name} [{text_id}]: give exactly 'en' and 'fr' strings, not {sorted(entry)}")
        en, fr = placeholders(entry["en"]), placeholders(entry["fr"])
        if en != fr:
            raise TemplateError(f"{package}/{name} [{text_id}]: the placeholders differ, "
                                f"English only {sorted(en - fr)}, French only {sorted(fr - en)}")
        found[text_id] = dict(entry)
    return found


def fill(package: str, text_id: str, lang: str, /, **values) -> str:
    """Text ``text_id`` of ``package``'s ``texts.toml`` in ``lang``, its placeholders filled from ``values``.

    Values the template does not name are ignored, so one dict of values may serve a slide's
    title, bullets and notes.
    """
    entries = templates(package)
    if text_id not in entries:
        raise TemplateError(f"no text [{text_id}] in {package}/texts.toml")
    template = entries[text_id][check_lang(lang)]
    missing = placeholders(template) - set(values)
    if missing:
        raise TemplateError(f"text [{text_id}] needs the values {sorted(missing)}")
    return _FORMATTERS[lang].vformat(template, (), values)


def say(text_id: str, lang: str, /, **values) -> str:
    """:func:`fill` for the texts of the studies (``studies/texts.toml``)."""
    return fill(__package__, text_id, lang, **values)


def in_languages(write) -> dict[str, str]:
    """``{"en": write(locale("en")), "fr": write(locale("fr"))}``: a value the code writes itself (a list
    of numbers, say), once per language with its :class:`~flightdyn.i18n.Locale`, for :func:`texts`.

    Examples
    --------
    >>> in_languages(lambda loc: loc.join(loc.format(v, ".2f") for v in (0.5, -1.25)))["fr"]
    '0,50\u202f; −1,25'
    """
    return {lang: write(locale(lang)) for lang in LANGS}


def _in(value, lang):
    """``value`` in ``lang``: a ``{"en": ..., "fr": ...}`` dict gives its entry, anything else itself."""
    return value[lang] if isinstance(value, dict) and set(value) == set(LANGS) else value


def _fill_in(text_id: str, lang: str, values: dict) -> str:
    return say(text_id, lang, **{key: _in(value, lang) for key, value in values.items()})


def texts(text_id: str, /, **values) -> dict[str, str]:
    """``{"en": ..., "fr": ...}``: text ``text_id`` of the studies in each language, filled from the
    same values; a value given as ``{"en": ..., "fr": ...}`` (already written in each language) is
    taken in each language."""
    return {lang: _fill_in(text_id, lang, values) for lang in LANGS}


def both(text_id: str, /, **values) -> tuple[str, str]:
    """The English and the French text ``text_id`` of the studies: :func:`texts` as a pair."""
    found = texts(text_id, **values)
    return found["en"], found["fr"]


def listed(text_id: str, rows, /, sep: str | dict = ", ", empty: str | None = None) -> dict[str, str]:
    """``{"en": ..., "fr": ...}``: text ``text_id`` filled from each dict of ``rows`` and joined by
    ``sep`` (one string, or one per language); text ``empty`` when there is no row."""
    rows = list(rows)
    if not rows and empty is not None:
        return texts(empty)
    return {lang: _in(sep, lang).join(_fill_in(text_id, lang, row) for row in rows) for lang in LANGS}
