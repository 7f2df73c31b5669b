"""Shared pieces of the command line: one-line errors, JSON output, typed arguments."""

from __future__ import annotations

import argparse
import json
import math
import sys

from flightdyn.core.errors import InputError
from flightdyn.core.jsonable import to_jsonable_tree as to_jsonable


class CLIUsageError(InputError):
    """A usage error found by argparse (missing flag, unknown option, bad choice)."""


class ArgumentParser(argparse.ArgumentParser):
    """An argparse parser whose errors are one line and raise instead of exiting."""

    def error(self, message):  # noqa: D401 - argparse API
        raise CLIUsageError(f"{self.prog}: {message} (see '{self.prog} --help')")

    def _get_values(self, action, arg_strings):  # noqa: D401 - argparse API
        # argparse drops a '--' given as an option's value and hands back an empty list, which the
        # typed converters never see: refuse it here, by name.
        if action.option_strings and "--" in arg_strings:
            self.error(f"argument {'/'.join(action.option_strings)}: '--' is not a value")
        return super()._get_values(action, arg_strings)


def add_command(subparsers, name: str, *, help: str, description: str, epilog: str | None = None):
    """Add the sub-command ``name`` whose description and epilog are printed as written (line breaks kept)."""
    return subparsers.add_parser(name, help=help, description=description, epilog=epilog,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)


def bounded_int(what: str, low: int, high: int):
    """An argparse type: a whole number in [low, high], else a one-line error naming ``what`` and the range."""

    def convert(text):
        try:
            value = int(str(text).strip())
        except ValueError:
            raise argparse.ArgumentTypeError(f"malformed {what} {text!r}: expected an integer {low}-{high}") from None
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"{what} = {value} is outside the allowed range [{low}, {high}]")
        return value

    convert.__name__ = what
    return convert


def typed(parse, what: str):
    """Wrap a parser from :mod:`flightdyn.core.units` for argparse: InputError stays one line."""

    def convert(text):
        try:
            return parse(text)
        except InputError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None

    convert.__name__ = what
    return convert


def print_json(document) -> None:
    """One JSON document on stdout (NaN as null)."""
    json.dump(to_jsonable(document), sys.stdout, indent=2, allow_nan=False)
    sys.stdout.write("\n")


def fmt(value, digits: int = 4, *, width: int = 0) -> str:
    """A number for a terminal table: '-' for NaN/None."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        text = "-"
    else:
        text = f"{value:.{digits}g}" if isinstance(value, float) else str(value)
    return text.rjust(width) if width else text


def table(headers: list[str], rows: list[list[str]]) -> str:
    """A plain aligned text table."""
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(headers)]
    line = "  ".join(h.rjust(w) for h, w in zip(headers, widths))
    out = [line, "  ".join("-" * w for w in widths)]
    out += ["  ".join(c.rjust(w) for c, w in zip(r, widths)) for r in rows]
    return "\n".join(out)
