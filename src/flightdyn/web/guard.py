"""The explorer's ASGI guard: the ``Host`` check (DNS rebinding), size limits, security headers.

The ``Host`` header is parsed as RFC 9110 defines it (``uri-host [ ":" port ]``): a name or an
IPv4 address, or an IPv6 address in brackets, then an optional decimal port. Anything else
(``127.0.0.1:8050@evil.example``, a path, a user part, spaces) is refused, whatever the list of
allowed names.

Cross-site requests to the API (``/api/...``) are refused with 403 before any work: a page of
another site could otherwise make the server compute with ``no-cors`` requests. A request is
cross-site when the browser says so (``Sec-Fetch-Site`` other than ``same-origin`` or ``none``)
or when its ``Origin`` is not the server's own (scheme ``http``, the ``Host`` it was sent to).
Clients that are not browsers send neither header and are served.
"""

from __future__ import annotations

import ipaddress
import re
from urllib.parse import urlsplit

from flightdyn.web.parsing import MAX_BODY_BYTES, MAX_QUERY_BYTES
from flightdyn.web.responses import error_response

#: Host names accepted by default (the server binds to loopback); ``testserver`` is the
#: host of Starlette's TestClient.
LOOPBACK_HOSTS = ("127.0.0.1", "localhost", "::1", "testserver")

_HOST = re.compile(r"(?:\[(?P<ip6>[0-9a-f:.]+)\]|(?P<name>[a-z0-9](?:[a-z0-9.-]{0,251}[a-z0-9])?))(?::(?P<port>[0-9]{1,5}))?")

#: ``Sec-Fetch-Site`` values of a request from the server's own page, or typed by the user.
SAME_ORIGIN_FETCH = ("same-origin", "none")
#: Paths refused to cross-site requests (every route of the JSON API).
API_PREFIX = "/api/"

SECURITY_HEADERS = [
    (b"x-content-type-options", b"nosniff"),
    (b"x-frame-options", b"DENY"),
    (b"referrer-policy", b"no-referrer"),
    (b"content-security-policy",
     b"default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; "
     b"connect-src 'self'; font-src 'self' data:; object-src 'none'; base-uri 'none'; frame-ancestors 'none'; "
     b"form-action 'self'"),
]


def parse_host(host: str) -> str | None:
    """The host name of a ``Host`` header (lower case, IPv6 without brackets), or None if malformed.

    Examples
    --------
    >>> parse_host("127.0.0.1:8050"), parse_host("[::1]:8050"), parse_host("LocalHost")
    ('127.0.0.1', '::1', 'localhost')
    >>> parse_host("127.0.0.1:18810@evil.example") is None, parse_host("a b") is None
    (True, True)
    """
    text = host.strip().lower()
    if ":" in text and not text.startswith("["):  # a bare IPv6 literal, as some clients send it
        try:
            return str(ipaddress.IPv6Address(text))
        except ValueError:
            pass
    match = _HOST.fullmatch(text)
    if match is None or (match["port"] is not None and int(match["port"]) > 65535):
        return None
    if match["ip6"] is not None:
        try:
            return str(ipaddress.IPv6Address(match["ip6"]))
        except ValueError:
            return None
    return match["name"]


def is_loopback(host: str) -> bool:
    """True for ``localhost`` and loopback addresses (127.0.0.0/8, ::1).

    Examples
    --------
    >>> is_loopback("127.0.0.1"), is_loopback("localhost"), is_loopback("0.0.0.0")
    (True, True, False)
    """
    text = host.strip().lower()
    name = parse_host(text) if text.startswith("[") else text
    if name == "localhost":
        return True
    try:
        return ipaddress.ip_address(name).is_loopback
    except ValueError:
        return False


def address_is_loopback(address: str) -> bool:
    """True when ``address``, a numeric IP address as a socket reports it, is a loopback address.

    This is decided from the address the server is bound to, never from how ``--host`` was
    spelled: ``127.1``, ``0x7f000001``, ``2130706433``, the machine's name or ``localhost`` all
    bind 127.0.0.1. An IPv4-mapped IPv6 address (``::ffff:127.0.0.1``) counts as its IPv4
    address; a zone (``%lo``) is ignored.

    Examples
    --------
    >>> address_is_loopback("127.0.0.1"), address_is_loopback("::1"), address_is_loopback("::ffff:127.0.0.1")
    (True, True, True)
    >>> address_is_loopback("0.0.0.0"), address_is_loopback("192.0.2.1"), address_is_loopback("localhost")
    (False, False, False)
    """
    try:
        ip = ipaddress.ip_address(str(address).split("%", 1)[0])
    except ValueError:
        return False
    mapped = getattr(ip, "ipv4_mapped", None)
    return (mapped or ip).is_loopback


def same_origin(origin: str, host: str) -> bool:
    """True when the ``Origin`` header ``origin`` is this server's, reached with ``Host: host``.

    The server speaks plain HTTP: the origin must be ``http://`` followed by the same name (any
    case) and port (80 when absent) as the ``Host`` header. ``null`` (a sandboxed page, a file)
    is never the same origin.

    Examples
    --------
    >>> same_origin("http://127.0.0.1:8050", "127.0.0.1:8050"), same_origin("http://LOCALHOST", "localhost:80")
    (True, True)
    >>> same_origin("http://evil.example", "127.0.0.1:8050"), same_origin("null", "127.0.0.1:8050")
    (False, False)
    >>> same_origin("https://127.0.0.1:8050", "127.0.0.1:8050"), same_origin("http://127.0.0.1:8051", "127.0.0.1:8050")
    (False, False)
    """
    try:
        url, ours = urlsplit(origin.strip()), urlsplit("http://" + host.strip())
        theirs, mine = (url.hostname, url.port or 80), (ours.hostname, ours.port or 80)
    except ValueError:  # a port out of range, a malformed IPv6 literal
        return False
    return url.scheme.lower() == "http" and not url.path.strip("/") and theirs[0] is not None and theirs == mine


def cross_site_problem(headers: dict, path: str) -> str | None:
    """Why a request to ``path`` with ``headers`` (lower-case bytes names) is refused as cross-site, or None."""
    if not path.startswith(API_PREFIX):
        return None
    site = headers.get(b"sec-fetch-site")
    if site is not None and site.decode("latin-1").strip().lower() not in SAME_ORIGIN_FETCH:
        return (f"cross-site request refused: Sec-Fetch-Site is {site.decode('latin-1')[:40]!r}; the API answers only "
                "the explorer's own page (same-origin) or a request typed by the user")
    origin = headers.get(b"origin")
    if origin is not None and not same_origin(origin.decode("latin-1"), headers.get(b"host", b"").decode("latin-1")):
        return (f"cross-site request refused: Origin {origin.decode('latin-1')[:80]!r} is not this server; the API "
                "answers only the explorer's own page")
    return None


class Guard:
    """ASGI middleware: Host check, cross-site refusal, size limits before the app runs, security headers."""

    def __init__(self, app, *, allowed_hosts: tuple[str, ...] | None):
        self.app = app
        self.allowed_hosts = None if allowed_hosts is None else {parse_host(h) or h.lower() for h in allowed_hosts}

    def problem(self, scope) -> tuple[int, str] | None:
        """(status, message) refusing the request before the application sees it, or None."""
        headers = dict(scope.get("headers") or [])
        host = headers.get(b"host", b"").decode("latin-1")
        name = parse_host(host)
        if name is None and (host or self.allowed_hosts is not None):
            return 400, f"malformed Host header {host[:80]!r}: expected a name or address and an optional port"
        if self.allowed_hosts is not None and name not in self.allowed_hosts:
            return 400, f"host {host[:80]!r} is not served here: use http://127.0.0.1 or http://localhost"
        cross_site = cross_site_problem(headers, scope.get("path", ""))
        if cross_site is not None:
            return 403, cross_site
        if len(scope.get("query_string", b"")) > MAX_QUERY_BYTES:
            return 414, f"the query string has {len(scope['query_string'])} bytes; at most {MAX_QUERY_BYTES} are allowed"
        length = headers.get(b"content-length")
        if length is not None and (not length.isdigit() or int(length) > MAX_BODY_BYTES):
            return 413, f"the request body is larger than {MAX_BODY_BYTES} bytes, the most allowed"
        return None

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return

        async def send_secured(message):
            if message["type"] == "http.response.start":
                message = dict(message)
                message["headers"] = list(message.get("headers") or []) + SECURITY_HEADERS
            await send(message)

        problem = self.problem(scope)
        if problem is not None:
            await error_response(*problem)(scope, receive, send_secured)
            return
        await self.app(scope, receive, send_secured)
