"""Request parsing of the web explorer: JSON bodies, query strings and the parameters they hold.

Every failure here is the client's: :class:`BadRequest` (400), :class:`PayloadTooLarge` (413),
:class:`UnsupportedMediaType` (415) or :class:`~flightdyn.core.errors.InputError` (422), each with a
one-line message. Nothing is built before its size is known: a JSON body is refused beyond
:data:`MAX_JSON_DEPTH` levels or :data:`MAX_INTEGER_DIGITS` digits in a number, and a list of
``START:STOP:STEP`` ranges is counted (:func:`flightdyn.core.units.count_values`) before any value is made.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping

from flightdyn.core.errors import InputError
from flightdyn.core.units import count_values, parse_float, parse_values

#: Largest JSON body accepted, bytes (an aircraft record is about 500 bytes).
MAX_BODY_BYTES = 64 * 1024
#: Longest query string accepted, bytes.
MAX_QUERY_BYTES = 4096
#: Most parameters in one request.
MAX_PARAMETERS = 40
#: Deepest nesting of arrays and objects in a JSON body (an aircraft record needs 3).
MAX_JSON_DEPTH = 16
#: Most digits of an integer literal in a JSON body (Python refuses to convert beyond 4300).
MAX_INTEGER_DIGITS = 100
#: Longest text of one value (or of one item of a list), characters: the unit parser's time grows
#: with nesting (300 parentheses take 0.4 s), and no value needs more.
MAX_VALUE_CHARS = 200
#: Media type of every POST body.
JSON_MEDIA_TYPE = "application/json"


class BadRequest(Exception):
    """A body that is not a JSON object of parameters (HTTP 400)."""


class PayloadTooLarge(Exception):
    """A body over :data:`MAX_BODY_BYTES` (HTTP 413)."""


class UnsupportedMediaType(Exception):
    """A POST body that is not declared ``application/json`` (HTTP 415)."""


def describe_type(value) -> str:
    """A JSON value's kind in words: ``an object``, ``a list``, ``true/false``, ``null``, ``a number``, ``a text``."""
    words = {dict: "an object", list: "a list", bool: "true/false", type(None): "null", int: "a number",
             float: "a number", str: "a text"}
    return words.get(type(value), type(value).__name__)


# --------------------------------------------------------------------------------------------
# JSON bodies


def _integer(text: str) -> int:
    digits = len(text.lstrip("-"))
    if digits > MAX_INTEGER_DIGITS:
        raise BadRequest(f"the request body holds an integer of {digits} digits; at most {MAX_INTEGER_DIGITS} "
                         "are allowed")
    return int(text)


def _depth(doc) -> int:
    """Deepest nesting of lists and dicts in ``doc`` (iterative: no recursion limit)."""
    deepest, stack = 0, [(doc, 1)]
    while stack:
        value, level = stack.pop()
        if isinstance(value, dict):
            children = value.values()
        elif isinstance(value, list):
            children = value
        else:
            continue
        deepest = max(deepest, level)
        if deepest > MAX_JSON_DEPTH:
            break
        stack.extend((child, level + 1) for child in children)
    return deepest


def parse_json_body(body: bytes) -> dict:
    """The parameters of a POST body: one JSON object, at most :data:`MAX_JSON_DEPTH` levels deep.

    Raises
    ------
    BadRequest
        For bytes that are not JSON, too deep a nesting, too long an integer or a non-object.

    Examples
    --------
    >>> parse_json_body(b'{"mach": 0.7}')
    {'mach': 0.7}
    >>> parse_json_body(b'{"a": ' + b"[" * 20 + b"]" * 20 + b"}")
    Traceback (most recent call last):
    ...
    flightdyn.web.parsing.BadRequest: the request body is nested more than 16 levels deep (arrays and objects)
    """
    if not body.strip():
        return {}
    too_deep = BadRequest(f"the request body is nested more than {MAX_JSON_DEPTH} levels deep (arrays and objects)")
    try:
        doc = json.loads(body, parse_int=_integer)
    except RecursionError:
        raise too_deep from None
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise BadRequest(f"the request body is not valid JSON: {exc}") from None
    except ValueError as exc:  # a number json cannot convert: one line, never a traceback
        raise BadRequest(f"the request body is not valid JSON: {str(exc).splitlines()[0][:200]}") from None
    if not isinstance(doc, dict):
        raise BadRequest(f"the request body must be a JSON object of parameters, got {describe_type(doc)}")
    if _depth(doc) > MAX_JSON_DEPTH:
        raise too_deep
    return doc


def check_media_type(content_type: str | None) -> None:
    """Refuse a POST body not declared ``application/json`` (a cross-origin form can send only others).

    Examples
    --------
    >>> check_media_type("application/json; charset=utf-8")
    >>> check_media_type("text/plain")
    Traceback (most recent call last):
    ...
    flightdyn.web.parsing.UnsupportedMediaType: a POST body must be application/json, got 'text/plain'
    """
    media = (content_type or "").split(";", 1)[0].strip().lower()
    if media != JSON_MEDIA_TYPE:
        raise UnsupportedMediaType(f"a POST body must be {JSON_MEDIA_TYPE}, got {(content_type or 'none')[:60]!r}")


async def read_body(request) -> dict:
    """The JSON object of a POST request, read in chunks up to :data:`MAX_BODY_BYTES`."""
    check_media_type(request.headers.get("content-type"))
    chunks, size = [], 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > MAX_BODY_BYTES:
            raise PayloadTooLarge()
        chunks.append(chunk)
    return parse_json_body(b"".join(chunks))


def query_params(request) -> dict:
    """The query string's parameters; a name given twice is refused."""
    raw = {}
    for key, value in request.query_params.multi_items():
        if key in raw:
            raise InputError(f"parameter '{key[:40]}' is given twice: give it once (lists are comma-separated)")
        raw[key] = value
    return raw


# --------------------------------------------------------------------------------------------
# Lists of values and ranges


# --------------------------------------------------------------------------------------------
# Parameters of one request


class Params:
    """The raw parameters of one request (query string or JSON object), parsed on demand.

    Unknown names are refused, as the command line refuses unknown flags.
    """

    def __init__(self, raw: Mapping, allowed: Mapping[str, str], route: str):
        if len(raw) > MAX_PARAMETERS:
            raise InputError(f"{len(raw)} parameters; at most {MAX_PARAMETERS} are allowed")
        unknown = sorted(set(raw) - set(allowed))
        if unknown:
            names = ", ".join(repr(u[:40]) for u in unknown[:5])
            allowed_text = ", ".join(allowed) if allowed else "none"
            raise InputError(f"unknown parameter{'s' if len(unknown) > 1 else ''} {names} for {route}: "
                             f"allowed are {allowed_text}")
        self.raw = dict(raw)
        self.allowed = allowed

    def given(self, name: str) -> bool:
        """True when ``name`` was sent (even empty)."""
        return self.raw.get(name) is not None

    def checked(self, name: str, check: Callable, *args, **kwargs):
        """``check(*args, **kwargs)``, the model's check of the value of parameter ``name``: the InputError it raises names
        that parameter (:meth:`~flightdyn.core.errors.FlightdynError.about`), so the page marks it and says it in
        its own words."""
        try:
            return check(*args, **kwargs)
        except InputError as exc:
            raise exc.about(name, self.text(name)) from None

    def text(self, name: str) -> str | None:
        """The value of ``name`` as text (numbers of a JSON body converted), or None."""
        value = self.raw.get(name)
        if value is None:
            return None
        if isinstance(value, bool) or not isinstance(value, (str, int, float)):
            raise InputError(f"parameter '{name}' must be a number or a text ({self.allowed[name]}), "
                             f"got {describe_type(value)}")
        return value.strip() if isinstance(value, str) else repr(value)

    def get(self, name: str, parse: Callable[[str], object], *, default=None, required: bool = False):
        """``parse(text)`` of ``name``; ``default`` when absent; an error naming it when required."""
        text = self.text(name)
        if text is None:
            if required:
                raise InputError(f"missing parameter '{name}': {self.allowed[name]}", code="parameter_missing", name=name)
            return default
        return self._parse(name, text, parse)

    def _parse(self, name: str, text, parse: Callable):
        """``parse(text)``; any other exception of a text parser (pint's on ``1/0`` or ``2Ý·``) is bad input too.

        A power (``**`` or ``^``) is refused before parsing: the unit parser would compute
        ``9**9**9`` digit by digit, for minutes, and no parameter needs one.
        """
        for item in [text] if isinstance(text, str) else text:
            if len(item) > MAX_VALUE_CHARS:
                raise InputError(f"{name} {item[:40]!r}... has {len(item)} characters; at most {MAX_VALUE_CHARS} are "
                                 f"allowed: expected {self.allowed[name]}")
            if "**" in item or "^" in item:
                raise InputError(f"{name} {item[:60]!r}: powers (** or ^) are not accepted; expected "
                                 f"{self.allowed[name]}")
        shown = text[:60] if isinstance(text, str) else ", ".join(text)[:60]
        try:
            return parse(text)
        except InputError as exc:
            raise exc.about(name, shown)
        except Exception:  # noqa: BLE001 - parsers only read the text: whatever they raise, the text is bad
            raise InputError(f"malformed {name} {text[:60]!r}: expected {self.allowed[name]}", name=name,
                             value=shown) from None

    def parts(self, name: str, default: str | None = None) -> list[str] | None:
        """The comma-separated values or ranges of ``name`` as texts (None when absent, no default)."""
        value = self.raw.get(name)
        if value is None:
            value = default
        if value is None:
            return None
        if isinstance(value, list):
            parts = [self._item(name, v) for v in value]
        else:
            parts = [part.strip() for part in self._item(name, value).split(",") if part.strip()]
        if not parts:
            raise InputError(f"parameter '{name}' is empty: {self.allowed[name]}")
        return parts

    def count(self, name: str, parse: Callable[[str], float], *, default: str | None = None,
              most: int | None = None) -> tuple[int, bool]:
        """(values ``name`` stands for, whether all were counted): its ranges counted, not built.

        (0, True) when absent. With ``most``, counting stops once past it (see :func:`flightdyn.core.units.count_values`).
        """
        parts = self.parts(name, default)
        if parts is None:
            return 0, True
        return self._parse(name, parts, lambda texts: count_values(texts, parse, name, most=most))

    def items(self, name: str, parse: Callable[[str], object], what: str, *, default: str | None = None,
              most: int | None = None) -> list | None:
        """A list: several comma-separated values or START:STOP:STEP ranges (STOP included).

        With ``most``, more values than that are refused before any is made.
        """
        parts = self.parts(name, default)
        if parts is None:
            return None
        if most is not None:
            count, complete = self.count(name, parse, default=default, most=most)
            if count > most:
                raise InputError(f"{name} has {count}{'' if complete else ' or more'} values; at most {most} "
                                 "are allowed")
        return self._parse(name, parts, lambda values: parse_values(values, parse, what))

    def _item(self, name: str, value) -> str:
        if isinstance(value, bool) or not isinstance(value, (str, int, float)):
            raise InputError(f"parameter '{name}' must hold numbers or texts ({self.allowed[name]}), "
                             f"got {describe_type(value)}")
        return value if isinstance(value, str) else repr(value)


def float_parser(what: str) -> Callable[[str], float]:
    """A parser of a bare number named ``what`` in its messages."""
    return lambda text: parse_float(text, what)


def choice_parser(name: str, choices: tuple[str, ...]) -> Callable[[str], str]:
    """A parser of one of ``choices`` (any case, ``_`` for ``-``)."""
    def parse(text: str) -> str:
        key = text.strip().lower().replace("_", "-")
        for choice in choices:
            if key == choice.lower():
                return choice
        raise InputError(f"{name} = {text!r} is not allowed: use one of {', '.join(choices)}")

    return parse


def flag_parser(name: str) -> Callable[[str], bool]:
    """A parser of true/false (1/0, yes/no, on/off)."""
    def parse(text: str) -> bool:
        key = text.strip().lower()
        if key in ("1", "true", "yes", "on"):
            return True
        if key in ("0", "false", "no", "off"):
            return False
        raise InputError(f"{name} = {text!r} is not allowed: use true or false")

    return parse
