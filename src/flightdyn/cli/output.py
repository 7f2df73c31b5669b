"""The command line's standard output: checked before any work, transliterated where it is not UTF-8.

A terminal (or ``PYTHONIOENCODING``) in Latin-1 or ASCII cannot show ``φ``, ``λ``, ``≤`` or ``—``;
instead of failing half-way through a table with ``UnicodeEncodeError``, every character the
encoding lacks is written in plain letters (``phi``, ``lambda``, ``<=``, ``-``), so each line
comes out whole. A closed standard output (``flightdyn aircraft --json >&-``) is refused before
the command runs, in one line on stderr.
"""

from __future__ import annotations

import codecs
import io
import os
import sys
import unicodedata

#: Name of the codec error handler registered here.
ERRORS = "flightdyn-transliterate"

#: Plain spellings of the symbols flightdyn prints (other characters: their name or decomposition).
PLAIN = {"—": "-", "–": "-", "−": "-", "≤": "<=", "≥": ">=", "×": "x", "→": "->", "≈": "~", "±": "+/-",
         "°": "deg", "·": ".", "…": "...", "\u202f": " ", "\u00a0": " ", "²": "2", "³": "3", "¹": "1", "⁻": "-",
         "⁰": "0", "⁴": "4", "⁵": "5", "⁶": "6", "⁷": "7", "⁸": "8", "⁹": "9", "√": "sqrt", "∞": "inf",
         "«": '"', "»": '"', "’": "'", "‘": "'", "“": '"', "”": '"', "µ": "u", "Δ": "Delta"}


def plain(char: str) -> str:
    """An ASCII spelling of one character.

    Examples
    --------
    >>> plain("φ"), plain("Δ"), plain("≤"), plain("é"), plain("😀")
    ('phi', 'Delta', '<=', 'e', '?')
    """
    if char in PLAIN:
        return PLAIN[char]
    name = unicodedata.name(char, "")
    for prefix, case in (("GREEK SMALL LETTER ", str.lower), ("GREEK CAPITAL LETTER ", str.capitalize)):
        if name.startswith(prefix):
            return case(name[len(prefix):].split()[0])
    decomposed = unicodedata.normalize("NFKD", char).encode("ascii", "ignore").decode("ascii")
    return decomposed or "?"


def _transliterate(error: UnicodeEncodeError) -> tuple[str, int]:
    return "".join(plain(c) for c in error.object[error.start:error.end]), error.end


codecs.register_error(ERRORS, _transliterate)


def stdout_problem() -> str | None:
    """Why standard output cannot be written (closed, no descriptor), or None."""
    closed = "standard output is closed: nothing could be printed; run the command with an output (e.g. '> file')"
    out = sys.stdout
    if out is None or getattr(out, "closed", False):
        return closed
    try:
        fd = out.fileno()
    except (io.UnsupportedOperation, AttributeError):  # an in-memory stream (tests, an embedding program): fine
        return None
    except (OSError, ValueError):
        return closed
    try:
        os.fstat(fd)
    except OSError:
        return closed
    return None


def transliterate_stdout() -> None:
    """Make characters that standard output's encoding lacks come out in plain letters (UTF-8 untouched)."""
    out = sys.stdout
    encoding = getattr(out, "encoding", None)
    if not encoding or not hasattr(out, "reconfigure"):
        return
    try:
        if codecs.lookup(encoding).name == "utf-8":
            return
        out.reconfigure(errors=ERRORS)
    except (LookupError, ValueError, OSError):
        pass
