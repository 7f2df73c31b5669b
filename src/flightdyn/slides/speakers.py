"""The talk shared among the team: who says which slides (the seed: « chaque personne de l'équipe devra
prendre la parole »).

The main slides (not the backup ones) are cut into as many consecutive parts as there are speakers, each
part's talk time (the reading time of its notes, :func:`~flightdyn.slides.deck.reading_seconds`) as close
as possible to the others': the cut that makes the longest part shortest (the linear partition problem,
solved exactly by dynamic programming over the cut points). Parts begin at slide boundaries; when no
such cut keeps every part within :data:`BALANCE` of the mean (five speakers for twelve slides of about a
minute each), a part may begin inside a slide, at the end of one of its sentences. Each slide's notes then
name their speaker, a speaker who hands over says so in one sentence, and the slide carries its speakers
in a small footer (:mod:`flightdyn.slides.builder`).
"""

from __future__ import annotations

import dataclasses
import re
from functools import lru_cache

from flightdyn.core.errors import InputError
from flightdyn.slides.deck import Deck, reading_seconds
from flightdyn.slides.text import say

#: Fewest and most speakers a talk is shared among.
MIN_SPEAKERS, MAX_SPEAKERS = 2, 6
#: Every speaker's talk time within this fraction of the mean.
BALANCE = 0.2
#: A sentence ends at . ! or ? followed by a space (a decimal point or a section number does not end one).
_SENTENCE_END = re.compile(r"(?<=[.!?])\s+(?=\S)")


def check_speakers(names) -> tuple[str, ...]:
    """The team's names, from ``"Alice,Bruno"`` or a sequence: 2 to 6, distinct, none empty.

    Examples
    --------
    >>> check_speakers(" Alice, Bruno ,Chloé")
    ('Alice', 'Bruno', 'Chloé')
    """
    items = names.split(",") if isinstance(names, str) else list(names)
    team = tuple(str(n).strip() for n in items)
    if any(not n for n in team):
        raise InputError(f"--speakers {names!r} has an empty name: give the names separated by commas, "
                         "e.g. \"Alice,Bruno,Chloé\"")
    if not MIN_SPEAKERS <= len(team) <= MAX_SPEAKERS:
        raise InputError(f"--speakers gives {len(team)} name{'s' if len(team) > 1 else ''}: a talk is shared among {MIN_SPEAKERS} to "
                         f"{MAX_SPEAKERS} speakers")
    if len(set(team)) != len(team):
        raise InputError(f"--speakers {names!r} names someone twice: give each speaker once")
    return team


def sentences(notes: str) -> list[str]:
    """The sentences of a slide's notes, in order."""
    return [s for s in _SENTENCE_END.split(notes.strip()) if s]


def balanced_cuts(seconds, parts: int, allowed) -> tuple[int, ...]:
    """Indices where parts 2 … ``parts`` begin in a sequence of durations ``seconds``, each an index of
    ``allowed``, so that the longest part is as short as possible (exact: dynamic programming).

    Examples
    --------
    >>> balanced_cuts([1, 1, 1, 1, 2, 2], 3, range(1, 6))
    (3, 5)
    """
    n = len(seconds)
    allowed = sorted(set(allowed) & set(range(1, n)))
    starts = [0] + allowed
    prefix = [0.0]
    for s in seconds:
        prefix.append(prefix[-1] + float(s))

    @lru_cache(maxsize=None)
    def best(k: int, i: int):
        """(longest part, cuts) for the items from starts[i] on, in k parts."""
        begin = starts[i]
        if k == 1:
            return prefix[n] - prefix[begin], ()
        found = (float("inf"), ())
        for j in range(i + 1, len(starts) - k + 2):
            head = prefix[starts[j]] - prefix[begin]
            tail, cuts = best(k - 1, j)
            worst = max(head, tail)
            if worst < found[0]:
                found = (worst, (starts[j],) + cuts)
        return found

    if parts > len(starts):
        raise InputError(f"{parts} speakers for {len(starts)} places to hand over: give fewer speakers")
    return best(parts, 0)[1]


def _balanced(times) -> bool:
    mean = sum(times) / len(times)
    return all(abs(t - mean) <= BALANCE * mean for t in times)


def share(deck: Deck, speakers) -> tuple[list[list[str]], list[float]]:
    """Who says each main slide's sentences: ``(speaker per sentence, per main slide; seconds per speaker)``."""
    team = check_speakers(speakers)
    units = [(k, sentence) for k, slide in enumerate(deck.main) for sentence in sentences(slide.notes)]
    seconds = [reading_seconds(sentence) for _, sentence in units]
    slide_starts = [i for i in range(1, len(units)) if units[i][0] != units[i - 1][0]]
    cuts = balanced_cuts(seconds, len(team), slide_starts)
    bounds = (0,) + cuts + (len(units),)
    times = [sum(seconds[a:b]) for a, b in zip(bounds, bounds[1:])]
    if not _balanced(times):  # parts may then begin inside a slide, at the end of a sentence
        cuts = balanced_cuts(seconds, len(team), range(1, len(units)))
        bounds = (0,) + cuts + (len(units),)
        times = [sum(seconds[a:b]) for a, b in zip(bounds, bounds[1:])]
    who = [team[sum(i >= c for c in cuts)] for i in range(len(units))]
    per_slide = [[] for _ in deck.main]
    for (k, _), name in zip(units, who):
        per_slide[k].append(name)
    return per_slide, times


def assign_speakers(deck: Deck, speakers) -> Deck:
    """``deck`` with its main slides shared among ``speakers`` (see the module): each slide's notes name
    their speaker (``[Alice]``), a hand-over sentence closes a speaker's part, and ``slide.speakers`` gives
    the names for the footer. The backup slides are left as they are (anyone answers the questions)."""
    team = check_speakers(speakers)
    per_slide, _ = share(deck, team)
    first_of_next = [names[0] for names in per_slide[1:]] + [None]
    out, main = [], iter(zip(deck.main, per_slide, first_of_next))
    for slide in deck.slides:
        if slide.backup:
            out.append(slide)
            continue
        spec, names, following = next(main)
        parts, current = [], None
        for sentence, name in zip(sentences(spec.notes), names):
            if name != current:
                if current is not None:  # a hand-over inside the slide, said by the one who leaves
                    parts.append(say("speakers.hand_over", deck.lang, next=name))
                parts.append(f"[{name}]")
                current = name
            parts.append(sentence)
        if following is not None and following != current:  # the next slide is someone else's
            parts.append(say("speakers.hand_over", deck.lang, next=following))
        out.append(dataclasses.replace(spec, notes=" ".join(parts), speakers=tuple(dict.fromkeys(names))))
    return dataclasses.replace(deck, slides=tuple(out), team=team)


_TAG = re.compile(r"\[([^\]]+)\]\s*")


def talk_by_speaker(deck: Deck) -> dict[str, float]:
    """Talk time (s) of each speaker of a deck shared by :func:`assign_speakers`, its notes read as they are
    (each ``[name]`` tag gives the sentences after it to that speaker; the tags are not said)."""
    times = {name: 0.0 for name in deck.team}
    for slide in deck.main:
        current = None
        for sentence in sentences(slide.notes):
            tag = _TAG.match(sentence)
            if tag and tag.group(1) in times:
                current, sentence = tag.group(1), sentence[tag.end():]
            if current is not None:
                times[current] += reading_seconds(sentence)
    return times
