"""``flightdyn slides``: the 15-minute oral as an editable deck, with a storyline and speaker notes.

``slides(aircraft, story=..., lang=..., out_dir=...)`` writes ``out_dir/<aircraft>-<story>.pptx``
(python-pptx: text boxes, tables and pictures, 16:9) and, with LibreOffice, the same slides as
``out_dir/<aircraft>-<story>.pdf``. Titles are findings, numbers come from the report's study
functions (:mod:`flightdyn.slides.facts`), notes say what to tell in 45–70 s per slide.
``fd.slides(...)`` is the function :func:`slides` (the package is imported with the top-level package, so that
the name ``slides`` of ``flightdyn`` stays the function whatever is imported after).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from flightdyn.core.errors import InputError
from flightdyn.i18n import check_lang
from flightdyn.slides.deck import Deck, Slide, reading_seconds

#: Storyline names, the default first.
STORY_NAMES = ("overview", "static-margin", "linear-vs-nonlinear", "fleet", "reality")


@dataclass(frozen=True)
class SlidesResult:
    """What :func:`slides` wrote.

    Attributes
    ----------
    deck : Deck
    pptx : Path
    pdf : Path or None
        None when the PDF was not asked for.
    """

    deck: Deck
    pptx: Path
    pdf: Path | None

    @property
    def talk_seconds(self) -> float:
        """Reading time of the main slides' notes at 130 words a minute (s)."""
        return self.deck.talk_seconds


def check_story(story: str) -> str:
    """Refuse an unknown storyline."""
    from flightdyn.slides.storylines import STORIES

    if story not in STORIES:
        raise InputError(f"storyline {story!r} is not available: choose among {', '.join(n for n in STORY_NAMES if n in STORIES)}")
    return story


def _fleet(ac, fleet):
    """The aircraft of the ``fleet`` storyline: ``ac`` first, then ``fleet`` (default: the six of the
    seed's table) without ``ac``, each once."""
    from flightdyn.model.aircraft import require_aircraft
    from flightdyn.model.registry import list_aircraft

    others = [require_aircraft(a) for a in (list_aircraft() if fleet is None else fleet)]
    out = [ac] + [a for a in others if a.name != ac.name]
    names = [a.name for a in out]
    if len(out) < 2:
        raise InputError(f"the fleet storyline compares several aircraft, got only {names}: give two or more")
    return out


def build_deck(aircraft=None, *, story: str = "overview", lang: str = "fr", fleet=None, keep: bool = False,
               speakers=None) -> Deck:
    """The slides of ``story`` for ``aircraft`` (an :class:`~flightdyn.Aircraft`; default the A320) in
    ``lang`` (nothing written). ``fleet``: the aircraft the ``fleet`` storyline compares it with
    (default the six of the seed's table). ``keep``: read the studies kept by ``flightdyn report``
    (or an earlier deck) instead of running them again, and keep those run here
    (:mod:`flightdyn.studies.store`). ``speakers``: 2 to 6 names (``"Alice,Bruno"`` or a sequence) sharing the
    main slides by talk time (:func:`flightdyn.slides.speakers.assign_speakers`)."""
    from flightdyn.model.aircraft import require_aircraft
    from flightdyn.model.registry import list_aircraft
    from flightdyn.slides.facts import FLEET_KEYS, facts
    from flightdyn.slides.storylines import STORIES, build

    ac = require_aircraft(list_aircraft()[0] if aircraft is None else aircraft)
    spec = STORIES[check_story(story)]
    lang = check_lang(lang)
    if speakers is not None:
        from flightdyn.slides.speakers import check_speakers

        speakers = check_speakers(speakers)  # before any work
    if story == "reality":
        from flightdyn.slides.reality_slides import check_references

        check_references(ac)  # before the studies: a file without references is refused at once
    if spec.fleet:
        found = [facts(ac, keep=keep)] + [facts(other, FLEET_KEYS, keep) for other in _fleet(ac, fleet)[1:]]
    else:
        found = facts(ac, keep=keep)
    deck = Deck(ac.name, story, lang, tuple(build(found, spec, lang)))
    if speakers is None:
        return deck
    from flightdyn.slides.speakers import assign_speakers

    return assign_speakers(deck, speakers)


def check_stories(stories) -> tuple[str, ...]:
    """Storylines, each once and in the order given; ``"all"`` is every storyline (:data:`STORY_NAMES`)."""
    names = [stories] if isinstance(stories, str) else list(stories)
    if not names:
        raise InputError(f"no storyline given: choose among {', '.join(STORY_NAMES)} or all")
    expanded = [n for name in names for n in (STORY_NAMES if name == "all" else (name,))]
    return tuple(dict.fromkeys(check_story(n) for n in expanded))


def slides(aircraft=None, *, story: str = "overview", lang: str = "fr", out_dir="slides", pdf: bool = True,
           fleet=None, keep: bool = False, speakers=None) -> SlidesResult:
    """Write the deck of ``story`` for ``aircraft``: ``out_dir/NAME-STORY.pptx`` and ``.pdf``.

    Parameters
    ----------
    aircraft : Aircraft, optional
        From :func:`flightdyn.get_aircraft` (a built-in or a file's); default the A320.
    story : str
        ``"overview"`` (default), ``"static-margin"``, ``"linear-vs-nonlinear"``, ``"fleet"`` or
        ``"reality"`` (the model against OpenAP, CS-25 and JSBSim).
    lang : str
        ``"fr"`` (default: the oral is in French) or ``"en"``.
    out_dir : str or Path
        Folder of the files (created).
    pdf : bool
        Also render the PDF with LibreOffice (:class:`~flightdyn.slides.pdf.PdfUnavailable` if it
        cannot; the PPTX is written first).
    fleet : sequence of Aircraft, optional
        The aircraft the ``fleet`` storyline compares ``aircraft`` with (default the seed's six).
    keep : bool
        Read the studies kept by ``flightdyn report`` instead of running them again, and keep
        those run here (``flightdyn slides`` does; :mod:`flightdyn.studies.store`).
    speakers : str or sequence of str, optional
        2 to 6 names: the main slides are shared among them by talk time, each slide names its speaker
        in its notes and its footer, and a hand-over sentence marks each change (default: not shared).

    Returns
    -------
    SlidesResult

    Examples
    --------
    >>> import flightdyn as fd, tempfile
    >>> result = fd.slides(fd.get_aircraft("A320"), out_dir=tempfile.mkdtemp(), pdf=False)  # doctest: +SKIP
    >>> result.pptx.name  # doctest: +SKIP
    'A320-overview.pptx'
    """
    check_story(story)
    return write_decks(aircraft, stories=(story,), lang=lang, out_dir=out_dir, pdf=pdf, fleet=fleet, keep=keep,
                       speakers=speakers)[0]


def write_decks(aircraft=None, *, stories=("overview",), lang: str = "fr", out_dir="slides", pdf: bool = True,
                fleet=None, keep: bool = False, speakers=None) -> list[SlidesResult]:
    """Write the decks of several ``stories`` (or ``"all"``) for ``aircraft``, as :func:`slides` writes one.

    The studies run once for all the decks, and one LibreOffice process renders every PDF (its start
    is most of a deck's PDF time). The PPTX files are written first, each whole; the PDFs are
    written only if every one was rendered.
    """
    from contextlib import ExitStack

    from flightdyn.core.files import atomic_output, check_output_dir, safe_name
    from flightdyn.model.aircraft import require_aircraft
    from flightdyn.model.registry import list_aircraft
    from flightdyn.slides.builder import write_pptx

    names = check_stories(stories)
    check_lang(lang)
    if speakers is not None:
        from flightdyn.slides.speakers import check_speakers

        speakers = check_speakers(speakers)
    ac = require_aircraft(list_aircraft()[0] if aircraft is None else aircraft)
    name = safe_name(ac.name)
    out = check_output_dir(out_dir)  # refused before any work
    with ExitStack() as stack:
        office = None
        if pdf:  # LibreOffice starts now, beside the decks' writing (most of its time is its start)
            from flightdyn.slides.pdf import convert_all, started_office

            office = stack.enter_context(started_office())
        decks = [build_deck(ac, story=story, lang=lang, fleet=fleet, keep=keep, speakers=speakers) for story in names]
        pptxs = []
        for deck in decks:
            pptx = out / f"{name}-{deck.story}.pptx"
            with atomic_output(pptx) as tmp:
                write_pptx(deck, tmp)
            pptxs.append(pptx)
        pdfs = [None] * len(decks)
        if pdf:
            pdfs = [p.with_suffix(".pdf") for p in pptxs]
            temporaries = [stack.enter_context(atomic_output(p)) for p in pdfs]
            convert_all(list(zip(pptxs, temporaries)), office=office)
    return [SlidesResult(deck, pptx, pdf_path) for deck, pptx, pdf_path in zip(decks, pptxs, pdfs)]


def deck_file(aircraft, story: str, lang: str, fmt: str, fleet=None) -> tuple[str, str, bytes]:
    """Build one deck file of an :class:`~flightdyn.Aircraft` in a temporary folder: ``(file name, media type, bytes)``.

    ``fmt`` is ``"pptx"`` or ``"pdf"``. Used by the web explorer's download (in a worker process).
    """
    import tempfile

    if fmt not in ("pptx", "pdf"):
        raise InputError(f"format {fmt!r} is not available: use pptx or pdf")
    media = {"pptx": "application/vnd.openxmlformats-officedocument.presentationml.presentation", "pdf": "application/pdf"}
    with tempfile.TemporaryDirectory(prefix="flightdyn-slides-") as tmp:
        result = slides(aircraft, story=story, lang=lang, out_dir=tmp, pdf=fmt == "pdf", fleet=fleet)
        path = result.pdf if fmt == "pdf" else result.pptx
        return path.name, media[fmt], path.read_bytes()


__all__ = ["Deck", "Slide", "SlidesResult", "STORY_NAMES", "build_deck", "check_stories", "check_story", "deck_file",
           "reading_seconds", "slides", "write_decks"]
