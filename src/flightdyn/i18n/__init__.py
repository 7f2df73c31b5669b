"""Every word and number a person reads, in their language (the course is in French).

A language is one catalogue file, ``en.toml``, ``fr.toml`` (``catalogue.py``): its ``[locale]`` table
says how the language writes numbers (:class:`Locale`, ``locales.py``: every number a person reads is
written by it); its messages are the findings of the studies (``studies.*``), the texts of the oral
(``slides.*``), the labels (``text(key, lang)``: axis labels carry their unit), the tables' headers
(:func:`column`), the counted phrases (:func:`message`) and the phrases that library charts and
tables still write in English, found by their English text (:func:`translate`).
"""

from __future__ import annotations

from flightdyn.i18n.catalogue import (CatalogueError, check_lang, column, explorer_texts, has_message, languages,
                                      locale, message, translate)
from flightdyn.i18n.locales import Locale

__all__ = ["CatalogueError", "Locale", "check_lang", "column", "explorer_texts", "has_message", "languages", "locale",
           "message", "text", "translate"]


def text(key: str, lang: str = "en") -> str:
    """The label ``key`` in ``lang``: message ``labels.<key>`` of the catalogue."""
    return message(f"labels.{key}", check_lang(lang))
