"""``flightdyn slides``: the 15-minute oral as an editable deck, with a storyline and speaker notes.

``slides(aircraft, story=..., lang=..., out_dir=...)`` writes ``out_dir/<aircraft>-<story>.pptx``
(python-pptx: text boxes, tables and pictures, 16:9) and, with LibreOffice, the same slides as
``out_dir/<aircraft>-<story>.pdf``. Titles are findings, numbers come from the report's study
functions (:mod:`flightdyn.slides.facts`), notes say what to tell in 45–70 s per slide.
The package itself is callable: ``fd.slides(...)`` is :func:`slides`.
"""

from __future__ import annotations

import sys
import types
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


def build_deck(aircraft="A320", *, story: str = "overview", lang: str = "fr") -> Deck:
    """The slides of ``story`` for ``aircraft`` in ``lang`` (nothing written)."""
    from flightdyn.model.registry import get_aircraft
    from flightdyn.slides.facts import facts, fleet_facts
    from flightdyn.slides.storylines import STORIES, build

    ac = get_aircraft(aircraft)
    spec = STORIES[check_story(story)]
    lang = check_lang(lang)
    if spec.fleet:
        found = [facts(ac)] + [f for f in fleet_facts(exclude=ac.name)]
    else:
        found = facts(ac)
    return Deck(ac.name, story, lang, tuple(build(found, spec, lang)))


def slides(aircraft="A320", *, story: str = "overview", lang: str = "fr", out_dir="slides", pdf: bool = True) -> SlidesResult:
    """Write the deck of ``story`` for ``aircraft``: ``out_dir/NAME-STORY.pptx`` and ``.pdf``.

    Parameters
    ----------
    aircraft : str or Aircraft
        One of the six aircraft (any spelling :func:`flightdyn.get_aircraft` accepts) or a file.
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

    Returns
    -------
    SlidesResult

    Examples
    --------
    >>> import flightdyn as fd, tempfile
    >>> result = fd.slides("A320", out_dir=tempfile.mkdtemp(), pdf=False)  # doctest: +SKIP
    >>> result.pptx.name  # doctest: +SKIP
    'A320-overview.pptx'
    """
    from flightdyn.model.registry import get_aircraft
    from flightdyn.core.files import atomic_output, check_output_dir, safe_name
    from flightdyn.slides.builder import write_pptx

    check_story(story)
    check_lang(lang)
    name = safe_name(get_aircraft(aircraft).name)
    out = check_output_dir(out_dir)  # refused before any work
    deck = build_deck(aircraft, story=story, lang=lang)
    pptx = out / f"{name}-{deck.story}.pptx"
    with atomic_output(pptx) as tmp:
        write_pptx(deck, tmp)
    pdf_path = None
    if pdf:
        from flightdyn.slides.pdf import convert

        pdf_path = pptx.with_suffix(".pdf")
        with atomic_output(pdf_path) as tmp:
            convert(pptx, tmp)
    return SlidesResult(deck, pptx, pdf_path)


def deck_file(aircraft: str, story: str, lang: str, fmt: str) -> tuple[str, str, bytes]:
    """Build one deck file in a temporary folder: ``(file name, media type, bytes)``.

    ``fmt`` is ``"pptx"`` or ``"pdf"``. Used by the web explorer's download (in a worker process).
    """
    import tempfile

    if fmt not in ("pptx", "pdf"):
        raise InputError(f"format {fmt!r} is not available: use pptx or pdf")
    media = {"pptx": "application/vnd.openxmlformats-officedocument.presentationml.presentation", "pdf": "application/pdf"}
    with tempfile.TemporaryDirectory(prefix="flightdyn-slides-") as tmp:
        result = slides(aircraft, story=story, lang=lang, out_dir=tmp, pdf=fmt == "pdf")
        path = result.pdf if fmt == "pdf" else result.pptx
        return path.name, media[fmt], path.read_bytes()


class _CallableModule(types.ModuleType):
    """``flightdyn.slides`` is both this package and the function :func:`slides`."""

    def __call__(self, *args, **kwargs):
        return slides(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule

__all__ = ["Deck", "Slide", "SlidesResult", "STORY_NAMES", "build_deck", "check_story", "deck_file", "reading_seconds", "slides"]
