"""One message catalogue per language (issue 24, item 2): the same ids in every file, the same
placeholders, plural forms chosen by each language's rule; the tables' identifiers shown as words."""

from __future__ import annotations

import pytest

from flightdyn.i18n import LANGUAGES, CatalogueError, column, message
from flightdyn.i18n.catalogue import PLURAL_FORMS, messages, placeholders, plural_form


def test_every_language_has_every_message_with_the_same_placeholders():
    ids = {lang: set(messages(lang)) for lang in LANGUAGES}
    assert ids["en"] == ids["fr"], {lang: sorted(found - ids["en"]) for lang, found in ids.items()}
    for text_id, en in messages("en").items():
        fr = messages("fr")[text_id]
        assert type(en) is type(fr), text_id
        forms = (en, fr) if isinstance(en, str) else (*en.values(), *fr.values())
        if isinstance(en, dict):
            assert set(en) == set(fr) == set(PLURAL_FORMS), text_id
        assert len({placeholders(t) for t in forms}) == 1, text_id


@pytest.mark.parametrize("lang, count, form", [("en", 0, "other"), ("en", 1, "one"), ("en", 2, "other"),
                                               ("fr", 0, "one"), ("fr", 1, "one"), ("fr", 1.5, "one"),
                                               ("fr", 2, "other")])
def test_plural_rules(lang, count, form):
    """CLDR: English 'one' is n = 1 alone; French 'one' is 0 ≤ n < 2 (« 0 case change »)."""
    assert plural_form(lang, count) == form


def test_a_counted_message_agrees_with_its_count():
    assert message("turns.changed_cases", "en", count=1) == "1 printed cell changes"
    assert message("turns.changed_cases", "en", count=4) == "4 printed cells change"
    assert message("turns.changed_cases", "fr", count=0) == "0 case change"
    assert message("turns.changed_cases", "fr", count=4) == "4 cases changent"
    with pytest.raises(CatalogueError, match="count"):
        message("turns.changed_cases", "fr")
    with pytest.raises(CatalogueError, match=r"no message \[nothing\.here\]"):
        message("nothing.here", "en")


def test_an_identifier_is_shown_by_its_words_and_unit():
    assert column("ph_period_a4_s", "fr") == "période de la phugoïde, A4 (s)"
    assert column("ph_period_a4_s", "en") == "phugoid period, A4 (s)"
    assert column("not an identifier", "fr") == "not an identifier"
