"""The talk shared among the team (issue 26, item 4): balanced by talk time, named in the notes and the footer."""

from __future__ import annotations

import itertools
import random
import re
import subprocess
import sys

import pytest

import flightdyn as fd
from flightdyn.core.errors import InputError
from flightdyn.slides import build_deck
from flightdyn.slides.deck import reading_seconds
from flightdyn.slides.speakers import BALANCE, balanced_cuts, check_speakers, sentences, talk_by_speaker

TEAM = ("Alice", "Bruno", "Chloé", "Driss", "Emma", "Farid")


def _longest(seconds, cuts):
    bounds = (0, *cuts, len(seconds))
    return max(sum(seconds[a:b]) for a, b in zip(bounds, bounds[1:]))


def test_balanced_cuts_is_the_best_partition_by_brute_force():
    rng = random.Random(7)
    for _ in range(40):
        seconds = [rng.uniform(5, 70) for _ in range(rng.randint(6, 11))]
        parts = rng.randint(2, 4)
        allowed = sorted(rng.sample(range(1, len(seconds)), rng.randint(parts - 1, len(seconds) - 1)))
        best = min(_longest(seconds, c) for c in itertools.combinations(allowed, parts - 1))
        cuts = balanced_cuts(seconds, parts, allowed)
        assert set(cuts) <= set(allowed) and _longest(seconds, cuts) == pytest.approx(best, rel=1e-12)


@pytest.fixture(scope="module")
def plain():
    return {lang: build_deck(fd.get_aircraft("A320"), story="overview", lang=lang) for lang in ("fr", "en")}


@pytest.mark.parametrize("n", [2, 3, 4, 5, 6])
@pytest.mark.parametrize("lang", ["fr", "en"])
def test_the_main_slides_are_shared_by_talk_time(plain, lang, n):
    team = TEAM[:n]
    deck = build_deck(fd.get_aircraft("A320"), story="overview", lang=lang, speakers=",".join(team))
    times = talk_by_speaker(deck)  # read back from the notes as written
    mean = sum(times.values()) / n
    assert set(times) == set(team) and all(abs(t - mean) <= BALANCE * mean for t in times.values()), times
    order = [team.index(name) for slide in deck.main for name in slide.speakers]
    assert order == sorted(order) and order[0] == 0 and order[-1] == n - 1  # consecutive parts, in the team's order
    hand_over = "Je laisse la parole à" if lang == "fr" else "I now hand over to"
    changes = sum(a != b for a, b in zip(order, order[1:]))
    said = sum(slide.notes.count(hand_over) for slide in deck.main)
    assert changes == n - 1 and said == changes
    for before, after in zip(plain[lang].slides, deck.slides):
        if before.backup:
            assert after == before  # anyone answers the questions
            continue
        assert re.match(r"\[[^\]]+\] ", after.notes)
        spoken = re.sub(r"\[[^\]]+\] ", "", after.notes)
        for sentence in sentences(before.notes):
            assert sentence in spoken
    words_added = sum(reading_seconds(s.notes) for s in deck.main) - plain[lang].talk_seconds
    assert 0 < words_added < 10 * n  # the tags and hand-over sentences, nothing else


def test_without_speakers_the_deck_is_as_before(plain):
    assert all(not s.speakers and not s.notes.startswith("[") for s in plain["fr"].slides)
    assert plain["fr"].team == ()


@pytest.mark.parametrize("names, text", [("Alice", "2 to 6"), ("A,B,C,D,E,F,G", "2 to 6"), ("Alice,,Bruno", "empty"),
                                         ("Alice,Bruno,Alice", "twice")])
def test_bad_teams_are_refused(names, text):
    with pytest.raises(InputError, match=text):
        check_speakers(names)


def test_cli_refuses_a_bad_team_in_one_line(tmp_path):
    run = subprocess.run([sys.executable, "-m", "flightdyn", "slides", "--speakers", "Alice", "--no-pdf", "--out",
                          str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and "Traceback" not in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1 and "2 to 6" in run.stderr
    assert not any(tmp_path.iterdir())


def test_the_footer_names_the_speakers_under_the_picture(tmp_path):
    pptx = pytest.importorskip("pptx")
    from pptx.util import Pt

    from flightdyn.slides.builder import write_pptx

    deck = build_deck(fd.get_aircraft("A320"), story="overview", lang="fr", speakers="Alice,Bruno,Chloé,Driss,Emma")
    path = write_pptx(deck, tmp_path / "deck.pptx")
    shown = pptx.Presentation(str(path)).slides
    for spec, slide in zip(deck.slides, shown):
        footers = [s for s in slide.shapes if s.has_text_frame and s.text_frame.text.startswith("Parole\u00a0: ")]
        if spec.backup:
            assert not footers
            continue
        (footer,) = footers
        assert footer.text_frame.text == "Parole\u00a0: " + " → ".join(spec.speakers)
        assert all(r.font.size >= Pt(18) for p in footer.text_frame.paragraphs for r in p.runs)
        for other in slide.shapes:
            if other.shape_type == 13:  # a picture: the footer starts under it
                assert footer.top >= other.top + other.height
