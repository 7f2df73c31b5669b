"""One message catalogue per language: ``i18n/en.toml``, ``i18n/fr.toml`` (issue 24, item 2).

A language is one file, ``<lang>.toml``: its ``[locale]`` table says how it writes numbers (a
:class:`~flightdyn.i18n.Locale`) and which plural rule it follows; every other entry is a message,
named by a dotted id (``columns.drag_seed_n``, ``studies.session1.q2_lift.finding``). A message is a
template whose ``{placeholders}`` are filled by the language's locale (a number with its spec,
``{x:.2f}``, written by it; before an aircraft name a French article, ``{name:le}``; a string as it
is). A message that counts something has plural forms, a table ``one`` / ``other``, chosen by
``count``::

    [locale]
    decimal = ","
    thousands = "\\u202f"
    percent_space = "\\u00a0"
    list_separator = "\\u202f; "
    punctuation = "french"
    plural = "french"

    [report.changed_cases]
    one = "{count} case change"
    other = "{count} cases changent"

The package ships English and French. More languages are read from the folders named by the
environment variable ``FLIGHTDYN_CATALOGUES`` (separated by ``os.pathsep``), one file each; a
file must have every English id with the same placeholders (checked when it is first read).
"""

from __future__ import annotations

import os
import re
import string
import tomllib
from functools import lru_cache
from importlib import resources
from pathlib import Path

from flightdyn.core.errors import InputError
from flightdyn.i18n.locales import FIELDS, PUNCTUATIONS, Locale

#: The forms a counted message gives.
PLURAL_FORMS = ("one", "other")
#: The environment variable naming the folders of more catalogues.
CATALOGUES_ENV = "FLIGHTDYN_CATALOGUES"
#: A language's code, the name of its file: ``fr``, ``pt-BR``, ``xx``.
_CODE = re.compile(r"[a-z]{2,3}(?:-[A-Za-z0-9]{2,8})?")


class CatalogueError(LookupError):
    """A message id, a value or a catalogue file that does not fit."""


def _english_plural(count: float) -> str:
    return "one" if count == 1 else "other"


def _french_plural(count: float) -> str:
    return "one" if 0 <= abs(count) < 2 else "other"


#: CLDR's cardinal rules, by the name a catalogue gives in ``[locale] plural``: English ``one`` is
#: n = 1 alone, French ``one`` is 0 ≤ n < 2 (« 0 case change »).
PLURAL_RULES = {"english": _english_plural, "french": _french_plural}


# ---------------------------------------------------------------------------- the files
@lru_cache(maxsize=None)
def _files(extra: str) -> dict:
    found = {entry.name[:-5]: entry for entry in resources.files("flightdyn.i18n").iterdir()
             if entry.name.endswith(".toml")}
    for folder in filter(None, extra.split(os.pathsep)):
        if not Path(folder).is_dir():
            raise InputError(f"{CATALOGUES_ENV}: {folder!r} is not a folder of catalogues (<lang>.toml files)")
        for path in sorted(Path(folder).glob("*.toml")):
            if not _CODE.fullmatch(path.stem):
                raise InputError(f"catalogue {str(path)!r}: name it by its language's code, such as 'de.toml'")
            found.setdefault(path.stem, path)
    return found


def _catalogue_files() -> dict:
    return _files(os.environ.get(CATALOGUES_ENV, ""))


def languages() -> tuple[str, ...]:
    """The languages there is a catalogue for: English and French first, then any other in order.

    Examples
    --------
    >>> languages()[:2]
    ('en', 'fr')
    """
    codes = set(_catalogue_files())
    return tuple(c for c in ("en", "fr") if c in codes) + tuple(sorted(codes - {"en", "fr"}))


def check_lang(lang: str) -> str:
    """``lang`` when there is a catalogue for it, else an :class:`InputError` naming the languages."""
    if lang not in _catalogue_files():
        allowed = ", ".join(repr(code) for code in languages())
        raise InputError(f"language {lang!r} is not available: use {allowed}")
    return lang


def _flatten(table: dict, prefix: str = "") -> dict[str, str | dict]:
    out = {}
    for key, value in table.items():
        path = f"{prefix}.{key}" if prefix else key
        if isinstance(value, dict) and value and set(value) <= set(PLURAL_FORMS):
            out[path] = dict(value)
        elif isinstance(value, dict):
            out.update(_flatten(value, path))
        elif isinstance(value, str):
            out[path] = value
        else:
            raise CatalogueError(f"message [{path}]: a text is a string, not {value!r}")
    return out


@lru_cache(maxsize=None)
def _read(lang: str, source) -> tuple[dict, dict]:
    try:
        table = tomllib.loads(source.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise CatalogueError(f"catalogue {lang}.toml cannot be read: {exc}") from None
    return table.pop("locale", None) or {}, _flatten(table)


def _source(lang: str):
    return _catalogue_files()[check_lang(lang)]


def _table(lang: str) -> tuple[dict, dict]:
    return _read(lang, _source(lang))


def messages(lang: str) -> dict[str, str | dict]:
    """Every message of ``lang``'s catalogue, by id (a plural message is ``{"one": …, "other": …}``);
    a catalogue other than English is first checked against it (:func:`differences`)."""
    if lang != "en":
        _check_against_english(lang, _source(lang))
    return _table(lang)[1]


@lru_cache(maxsize=None)
def _check_against_english(lang: str, source) -> None:
    wrong = differences(lang)
    if wrong:
        raise CatalogueError(f"catalogue {lang}.toml does not fit the English one: {'; '.join(wrong[:5])}"
                             + (f" (and {len(wrong) - 5} more)" if len(wrong) > 5 else ""))


def differences(lang: str) -> list[str]:
    """What ``lang``'s catalogue lacks or has wrong against the English one: missing or unknown
    ids, placeholders that differ, plural forms where the English has none (or the other way)."""
    english, other = _table("en")[1], _table(lang)[1]
    wrong = [f"[{text_id}] missing" for text_id in english if text_id not in other]
    wrong += [f"[{text_id}] unknown" for text_id in other if text_id not in english]
    for text_id in english.keys() & other.keys():
        en, xx = english[text_id], other[text_id]
        if isinstance(en, dict) != isinstance(xx, dict):
            wrong.append(f"[{text_id}] plural forms in one language only")
            continue
        forms = [*en.values(), *xx.values()] if isinstance(en, dict) else [en, xx]
        if isinstance(en, dict) and set(en) != set(xx):
            wrong.append(f"[{text_id}] plural forms {sorted(xx)}, not {sorted(en)}")
        if len({placeholders(template) for template in forms}) > 1:
            wrong.append(f"[{text_id}] placeholders {sorted(placeholders(forms[-1]))}, "
                         f"not {sorted(placeholders(forms[0]))}")
    return wrong


def locale(lang: str) -> Locale:
    """The :class:`~flightdyn.i18n.Locale` of ``lang``, from its catalogue's ``[locale]`` table."""
    return _locale(lang, _source(lang))


@lru_cache(maxsize=None)
def _locale(lang: str, source) -> Locale:
    table = _read(lang, source)[0]
    missing = [name for name in (*FIELDS, "plural") if not isinstance(table.get(name), str)]
    if missing:
        raise CatalogueError(f"catalogue {lang}.toml: its [locale] table needs {', '.join(missing)}")
    if table["punctuation"] not in PUNCTUATIONS or table["plural"] not in PLURAL_RULES:
        raise CatalogueError(f"catalogue {lang}.toml: [locale] punctuation is one of {PUNCTUATIONS}, "
                             f"plural one of {tuple(PLURAL_RULES)}")
    return Locale(lang, **{name: table[name] for name in FIELDS})


def plural_form(lang: str, count: float) -> str:
    """``one`` or ``other`` for ``count`` in ``lang``, by its catalogue's rule."""
    return PLURAL_RULES[_table(lang)[0].get("plural", "english")](count)


# ---------------------------------------------------------------------------- filling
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


class _Filler(string.Formatter):
    """Fills a template in one language: a number written by its locale (the spec, ``.2f``, ``g``
    …, kept), a name after its article (``{name:le}``), a string as it is."""

    def __init__(self, lang: str):
        super().__init__()
        self.locale = locale(lang)

    def format_field(self, value, format_spec):
        if format_spec in ARTICLES:
            return ARTICLES[format_spec](str(value))
        return self.locale.fill_field(value, format_spec)


@lru_cache(maxsize=None)
def _filler(lang: str, source) -> _Filler:
    return _Filler(lang)


def fill_template(template: str, lang: str, text_id: str, values: dict) -> str:
    """``template`` (message ``text_id`` of ``lang``) filled from ``values``; values it does not name are ignored."""
    missing = placeholders(template) - set(values)
    if missing:
        raise CatalogueError(f"message [{text_id}] needs the values {sorted(missing)}")
    return _filler(lang, _source(lang)).vformat(template, (), values)


def message(text_id: str, lang: str, /, count: float | None = None, **values) -> str:
    """Message ``text_id`` in ``lang``, its placeholders filled from ``values`` (``count`` too, which
    also chooses the plural form of a counted message)."""
    found = messages(lang).get(text_id)
    if found is None:
        raise CatalogueError(f"no message [{text_id}] in the catalogue {lang}.toml")
    if isinstance(found, dict):
        if count is None:
            raise CatalogueError(f"message [{text_id}] counts something: give count=")
        found = found[plural_form(lang, count)]
    if count is not None:
        values["count"] = count
    return fill_template(found, lang, text_id, values)


def has_message(text_id: str, lang: str = "en") -> bool:
    """Whether ``lang``'s catalogue has message ``text_id``."""
    return text_id in messages(lang)


def column(name: str, lang: str) -> str:
    """The header a person reads for the data column ``name`` (an identifier such as
    ``ph_period_a4_s``): its words and unit in ``lang`` (``columns.<name>``), or ``name`` itself when
    the catalogue has none (a header that is already words)."""
    key = f"columns.{name}"
    return message(key, lang) if has_message(key, lang) else name


@lru_cache(maxsize=None)
def _phrases(source) -> dict[str, str]:
    english = _read("en", source)[1]
    return {text: text_id for text_id, text in english.items() if text_id.startswith("phrases.")}


def translate(value: str, lang: str) -> str:
    """``value``, a text a chart or a table wrote in English, in ``lang``: a whole label or cell that
    is a phrase of the catalogue (``phrases.*``, found by its English text) first; else every phrase
    of more than one word inside it, longest first, so that a short word is never translated inside
    another.

    Examples
    --------
    >>> translate("thrust-limited", "fr"), translate("Mach number M", "fr"), translate("Mach number M", "en")
    ('poussée insuffisante', 'nombre de Mach M', 'Mach number M')
    """
    if lang == "en" or not isinstance(value, str):
        return value
    phrases = _phrases(_source("en"))
    if value in phrases:
        return message(phrases[value], lang)
    out = value
    for english in sorted((p for p in phrases if " " in p or "-" in p or "|" in p), key=len, reverse=True):
        if english in out:
            out = out.replace(english, message(phrases[english], lang))
    return out


def explorer_texts(lang: str) -> dict:
    """The explorer's texts in ``lang``: ``{"messages": {key: text}, "plotly": {English: text}}`` (the
    ``explorer.*`` messages, unfilled: the page fills their ``{placeholders}``; ``explorer_plotly.*``,
    the texts of the charts' mode bar, by their English text)."""
    english, found = messages("en"), messages(lang)
    return {"messages": {text_id[len("explorer."):]: text for text_id, text in found.items()
                         if text_id.startswith("explorer.")},
            "plotly": {english[text_id]: text for text_id, text in found.items() if text_id.startswith("explorer_plotly.")}}


def placeholders(template: str) -> frozenset[str]:
    """The names a template asks for; a placeholder is a plain name (the code computes its value).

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
            raise CatalogueError(f"placeholder {{{name}}} in {template[:60]!r}…: use a plain name, computed by the code")
        names.add(name)
    return frozenset(names)
