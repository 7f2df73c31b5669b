"""``flightdyn slides``: the deck of the 15-minute oral (PPTX and PDF) with speaker notes."""

from __future__ import annotations

import json
import sys

from flightdyn.cli._common import add_command, typed
from flightdyn.core.errors import InputError
from flightdyn.i18n import languages
from flightdyn.model.registry import get_aircraft, list_aircraft
from flightdyn.slides import STORY_NAMES, check_stories
from flightdyn.slides.deck import reading_seconds
from flightdyn.slides.speakers import check_speakers, talk_by_speaker


def register(sub) -> None:
    """Add the ``slides`` sub-command."""
    p = add_command(
        sub, "slides", help="write the deck of the oral: DIR/NAME-STORY.pptx and .pdf, with speaker notes",
        description="Write the slides of the 15-minute oral for an aircraft along a storyline: an editable "
        "DIR/NAME-STORY.pptx (16:9, text boxes, tables, pictures, speaker notes) and the same slides as "
        "DIR/NAME-STORY.pdf (rendered by LibreOffice). Prints the files and the talk time of the notes.",
        epilog="examples:\n  flightdyn slides --aircraft A320\n  flightdyn slides --aircraft my-a320.toml --lang en\n"
        "  flightdyn slides --story fleet --aircraft my-a320.toml A320 B737-800")
    p.add_argument("--aircraft", nargs="+", default=None, type=typed(get_aircraft, "aircraft"), metavar="NAME|FILE",
                   help="an aircraft name or a .toml/.json aircraft file (default A320); with --story fleet, several: "
                        "the first is compared with the others (default: with the six of the seed's table)")
    p.add_argument("--story", nargs="+", default=["overview"], choices=(*STORY_NAMES, "all"), metavar="AXIS",
                   help="storyline(s): " + ", ".join(STORY_NAMES) + " or all (default overview); several decks are "
                        "rendered to PDF by one LibreOffice")
    p.add_argument("--lang", default="fr", choices=languages(), help="language of the slides (default fr)")
    p.add_argument("--out", default="slides", metavar="DIR", help="output folder (default ./slides)")
    p.add_argument("--no-pdf", action="store_true", help="write the .pptx only")
    p.add_argument("--no-keep", dest="keep", action="store_false",
                   help="run the studies again instead of reading those kept by 'flightdyn report' (and keep none)")
    p.add_argument("--speakers", default=None, metavar="NAMES",
                   help="2 to 6 names separated by commas (\"Alice,Bruno,Chloé,Driss\"): the main slides are shared "
                        "among them by talk time, each slide names its speaker in its notes and footer")
    p.add_argument("--json", action="store_true", help="print one JSON document (a list of them for several decks)")
    p.set_defaults(func=cmd_slides)


def cmd_slides(args) -> int:
    """``flightdyn slides``."""
    stories = check_stories(args.story)
    fleet = None
    if args.aircraft is None:
        aircraft = list_aircraft()[0]
    else:
        aircraft = args.aircraft[0]
        if len(args.aircraft) > 1:
            if stories != ("fleet",):
                raise InputError(f"--aircraft takes one aircraft for the storyline {' '.join(stories)!r} "
                                 f"(got {len(args.aircraft)}); several only with --story fleet")
            fleet = args.aircraft[1:]
    speakers = None if args.speakers is None else check_speakers(args.speakers)  # refused before any work
    from flightdyn.slides import write_decks  # at call time: a test may stand in for it

    results = write_decks(aircraft, stories=stories, lang=args.lang, out_dir=args.out,
                            pdf=not args.no_pdf, fleet=fleet, keep=args.keep, speakers=speakers)
    if args.json:
        docs = [_json(result) for result in results]
        print(json.dumps(docs[0] if len(docs) == 1 else docs, ensure_ascii=False, indent=2))
        return 0
    for result in results:
        print(result.pptx)
        if result.pdf:
            print(result.pdf)
        deck = result.deck
        minutes, seconds = divmod(round(deck.talk_seconds), 60)
        print(f"{deck.story}: {len(deck.slides)} slides ({len(deck.main)} main, {len(deck.slides) - len(deck.main)} "
              f"backup); talk time of the main slides' notes at 130 words/min: {minutes} min {seconds:02d} s",
              file=sys.stderr)
        if deck.team:
            shares = ", ".join(f"{name} {divmod(round(t), 60)[0]} min {divmod(round(t), 60)[1]:02d} s"
                               for name, t in talk_by_speaker(deck).items())
            print(f"{deck.story}: speakers {shares}", file=sys.stderr)
    return 0


def _json(result) -> dict:
    deck = result.deck
    return {"aircraft": deck.aircraft, "story": deck.story, "lang": deck.lang, "pptx": str(result.pptx),
            "pdf": str(result.pdf) if result.pdf else None, "talk_time_s": round(deck.talk_seconds, 1),
            "speakers": {name: round(t, 1) for name, t in talk_by_speaker(deck).items()} if deck.team else None,
            "slides": [{"kind": s.kind, "title": s.title, "notes_s": round(reading_seconds(s.notes), 1),
                        **({"speakers": list(s.speakers)} if deck.team else {})} for s in deck.slides]}
