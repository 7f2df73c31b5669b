"""One message catalogue per language: ``i18n/en.toml`` and ``i18n/fr.toml`` (issue 24, item 2).

A message is named by a dotted id (``columns.drag_seed_n``); its text is a template whose
``{placeholders}`` are filled by the language's :class:`~flightdyn.i18n.Locale` (a number with its
spec, ``{x:.2f}``, written by it; a string as it is). A message that counts something has plural
forms, a table ``one`` / ``other``, chosen by ``count`` with the language's rule (French: 0 and 1
are singular; English: 1 alone)::

    [columns]
    drag_seed_n = "drag, course model (N)"

    [report.changed_cases]
    one = "{count} case changes"
    other = "{count} cases change"

Adding a language is one more file with the same ids (``tests/test_catalogue.py`` checks that
every file has every id, with the same placeholders and plural forms).

So far the catalogue holds the headers of the tables a person reads (a table's columns are the
data's identifiers; :func:`column` gives the words) and the counted phrases; the texts of the
findings and slides are still in ``studies/texts.toml`` and ``slides/texts.toml``.
"""

from __future__ import annotations

import string
import tomllib
from functools import lru_cache
from importlib import resources

from flightdyn.i18n.locales import locale

#: The forms a counted message gives, per language's rule.
PLURAL_FORMS = ("one", "other")


class CatalogueError(LookupError):
    """A message id, a value or a catalogue file that does not fit."""


def plural_form(lang: str, count: float) -> str:
    """``one`` or ``other`` for ``count`` in ``lang`` (CLDR's rule: French 0 ≤ n < 2 is ``one``)."""
    if lang == "fr":
        return "one" if 0 <= abs(count) < 2 else "other"
    return "one" if count == 1 else "other"


def _flatten(table: dict, prefix: str = "") -> dict[str, str | dict]:
    out = {}
    for key, value in table.items():
        path = f"{prefix}.{key}" if prefix else key
        if isinstance(value, dict) and set(value) <= set(PLURAL_FORMS) and value:
            out[path] = dict(value)
        elif isinstance(value, dict):
            out.update(_flatten(value, path))
        else:
            out[path] = value
    return out


@lru_cache(maxsize=None)
def messages(lang: str) -> dict[str, str | dict]:
    """Every message of ``lang``'s catalogue, by id (a plural message is ``{"one": …, "other": …}``)."""
    from flightdyn.i18n import check_lang

    source = resources.files("flightdyn.i18n") / f"{check_lang(lang)}.toml"
    return _flatten(tomllib.loads(source.read_text(encoding="utf-8")))


class _Filler(string.Formatter):
    def __init__(self, lang: str):
        super().__init__()
        self.locale = locale(lang)

    def format_field(self, value, format_spec):
        return self.locale.fill_field(value, format_spec)


def message(text_id: str, lang: str, /, count: float | None = None, **values) -> str:
    """Message ``text_id`` in ``lang``, its placeholders filled from ``values`` (``count`` too, which
    also chooses the plural form of a counted message)."""
    found = messages(lang).get(text_id)
    if found is None:
        raise CatalogueError(f"no message [{text_id}] in flightdyn/i18n/{lang}.toml")
    if isinstance(found, dict):
        if count is None:
            raise CatalogueError(f"message [{text_id}] counts something: give count=")
        found = found[plural_form(lang, count)]
    if count is not None:
        values["count"] = count
    try:
        return _Filler(lang).vformat(found, (), values)
    except KeyError as exc:
        raise CatalogueError(f"message [{text_id}] needs the value {exc}") from None


def has_message(text_id: str, lang: str = "en") -> bool:
    """Whether ``lang``'s catalogue has message ``text_id``."""
    return text_id in messages(lang)


def column(name: str, lang: str) -> str:
    """The header a person reads for the data column ``name`` (an identifier such as
    ``ph_period_a4_s``): its words and unit in ``lang`` (``columns.<name>``), or ``name`` itself when
    the catalogue has none (a header that is already words)."""
    key = f"columns.{name}"
    return message(key, lang) if has_message(key, lang) else name


def placeholders(template: str) -> frozenset[str]:
    """The names a template asks for."""
    return frozenset(name for _, name, _, _ in string.Formatter().parse(template) if name)
