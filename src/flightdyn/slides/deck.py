"""What a deck is made of: frozen slides (title, bullets, one figure or one table, notes), and
the reading time of the notes (about 130 words a minute, the pace of a clear oral)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

#: Speaking pace used to time the notes (words per minute).
WORDS_PER_MINUTE = 130.0
#: What a main slide's notes should take to say (s), and the whole talk (main slides, s).
SLIDE_SECONDS = (45.0, 70.0)
TALK_SECONDS = (13 * 60.0, 15 * 60.0)
MAX_BULLETS = 4


@dataclass(frozen=True)
class Table:
    """A small table: a header row and rows of already formatted cells."""

    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class Slide:
    """One slide.

    Attributes
    ----------
    kind : str
        ``"title"``, ``"plan"``, ``"content"``, ``"conclusion"`` or ``"backup"``.
    title : str
        A sentence stating the finding.
    bullets : tuple of str
        At most :data:`MAX_BULLETS` short bullets (the subtitle lines on the title slide).
    notes : str
        What to say (main slides), or likely questions and their answers (backup slides).
    figure : callable or None
        ``figure(lang)`` returns a matplotlib Figure drawn at slide size.
    table : Table or None
        At most one of ``figure`` and ``table``.
    speakers : tuple of str
        Who says this slide, in order (empty unless the talk is shared: :mod:`flightdyn.slides.speakers`).
    outline : tuple of (str, tuple of str)
        The plan slide's parts, each with the titles of its slides (empty on every other slide).
    """

    kind: str
    title: str
    notes: str
    bullets: tuple[str, ...] = ()
    figure: Callable | None = field(default=None, repr=False, compare=False)  # a drawing, not a comparable value
    table: Table | None = None
    speakers: tuple[str, ...] = ()
    outline: tuple[tuple[str, tuple[str, ...]], ...] = ()

    def __post_init__(self):
        if self.figure is not None and self.table is not None:
            raise ValueError(f"slide {self.title!r}: one figure or one table, not both")
        if len(self.bullets) > MAX_BULLETS:
            raise ValueError(f"slide {self.title!r}: {len(self.bullets)} bullets, at most {MAX_BULLETS}")
        if not self.notes.strip():
            raise ValueError(f"slide {self.title!r}: no speaker notes")

    @property
    def backup(self) -> bool:
        """True for the backup slides kept for the questions."""
        return self.kind == "backup"


def word_count(text: str) -> int:
    """Number of spoken words (white-space separated tokens, numbers included)."""
    return len(text.split())


def reading_seconds(text: str) -> float:
    """Time to say ``text`` at :data:`WORDS_PER_MINUTE` (s).

    Examples
    --------
    >>> reading_seconds(" ".join(["mot"] * 130))
    60.0
    """
    return word_count(text) / WORDS_PER_MINUTE * 60.0


@dataclass(frozen=True)
class Deck:
    """The slides of one storyline for one aircraft, in one language."""

    aircraft: str
    story: str
    lang: str
    slides: tuple[Slide, ...]
    #: The speakers the talk is shared among (empty: not shared).
    team: tuple[str, ...] = ()

    @property
    def main(self) -> tuple[Slide, ...]:
        """The slides of the talk (everything but the backup slides)."""
        return tuple(s for s in self.slides if not s.backup)

    @property
    def talk_seconds(self) -> float:
        """Reading time of the main slides' notes (s)."""
        return sum(reading_seconds(s.notes) for s in self.main)
