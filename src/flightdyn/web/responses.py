"""JSON answers of the web explorer: one document per answer; on failure ``{"error": message, "code": id,
"params": {...}}`` (SPEC, errors): the English sentence, and what the page needs to say it in its language."""

from __future__ import annotations

import json
from dataclasses import dataclass

from starlette.responses import Response

from flightdyn.core.jsonable import to_jsonable_tree


def json_bytes(doc) -> bytes:
    """``doc`` as compact UTF-8 JSON (numpy values converted; NaN is never written)."""
    try:
        return json.dumps(doc, allow_nan=False, separators=(",", ":"), ensure_ascii=False).encode("utf-8")
    except (TypeError, ValueError):
        return json.dumps(to_jsonable_tree(doc), allow_nan=False, separators=(",", ":"),
                          ensure_ascii=False).encode("utf-8")


def json_response(doc, status: int = 200):
    """A Starlette response holding :func:`json_bytes` of ``doc``."""
    return Response(json_bytes(doc), status_code=status, media_type="application/json")


def error_record(message: str, code: str = "error", params: dict | None = None) -> dict:
    """``{"error": message, "code": code, "params": params}``: an answer's failure (SPEC, errors)."""
    return {"error": message, "code": code, "params": to_jsonable_tree(dict(params or {}))}


def error_of(exc) -> dict:
    """:func:`error_record` of a :class:`~flightdyn.core.errors.FlightdynError`."""
    return error_record(str(exc), exc.code, exc.params)


def error_response(status: int, message: str | dict, code: str = "error", **params):
    """The failure ``message`` with ``status``: an :func:`error_record` (given whole, or made from
    ``message``, ``code`` and ``params``)."""
    doc = message if isinstance(message, dict) else error_record(message, code, params)
    return json_response(doc, status)


@dataclass(frozen=True)
class FileAnswer:
    """A route's answer that is a file to download (picklable, so a worker can send it back).

    Attributes
    ----------
    name : str
        File name offered to the browser.
    media_type : str
        Its MIME type.
    content : bytes
        Its bytes.
    """

    name: str
    media_type: str
    content: bytes

    def response(self):
        """The HTTP response: the bytes as an attachment."""
        return Response(self.content, media_type=self.media_type,
                        headers={"Content-Disposition": f'attachment; filename="{self.name}"'})
