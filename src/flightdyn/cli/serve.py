"""The ``flightdyn serve`` command: the local web explorer (FastAPI + uvicorn).

Binds to 127.0.0.1:8050 by default. Any other address exposes the explorer to the network: the
command then says so on stderr, and the server accepts any ``Host`` header. On loopback (decided
from the address bound, whatever the spelling of ``--host``: ``127.1``, ``0x7f000001``, the
machine's name, ``localhost``, ``::1``) it accepts only the loopback names and the name given, a
guard against DNS rebinding.
"""

from __future__ import annotations

import errno
import socket
import sys

from flightdyn.cli._common import add_command, bounded_int, typed
from flightdyn.core.errors import FlightdynError, InputError
from flightdyn.model.registry import load_aircraft_file

DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 8050
#: Longest wait for open requests after SIGTERM or Ctrl+C, s; the heavy workers are ended at once.
SHUTDOWN_GRACE_S = 2.0

_EPILOG = """examples:
  flightdyn serve                       (http://127.0.0.1:8050)
  flightdyn serve --port 9000
  flightdyn serve --host 0.0.0.0        (reachable from the network: a warning is printed)

The page needs nothing from the internet: Plotly.js is served from the installed plotly package.
JSON API: /api/aircraft, /api/trim, /api/modes, /api/handling, /api/simulate, /api/feedback,
/api/envelope, /api/turn (the command line's flags as parameters); reference at /docs."""


def register(subparsers) -> None:
    """Add the ``serve`` sub-command to ``subparsers``."""
    p = add_command(
        subparsers, "serve", help="start the local web explorer (default http://127.0.0.1:8050)",
        description="Start the local web explorer: trim, poles, modes, responses, handling qualities, "
                    "feedback design, envelope maps and the turn calculator in the browser, over a JSON API "
                    "that mirrors this command line.",
        epilog=_EPILOG)
    p.add_argument("--host", default=DEFAULT_HOST,
                   help=f"address to bind (default {DEFAULT_HOST}, loopback only; 0.0.0.0 exposes it to the network)")
    p.add_argument("--port", type=bounded_int("port", 0, 65535), default=DEFAULT_PORT, help=f"TCP port, 0-65535 (default {DEFAULT_PORT}; 0: any free)")
    p.add_argument("--heavy-workers", type=bounded_int("heavy workers", 0, 16), default=None, metavar="N",
                   help="worker processes for simulations, designs and envelopes (default: CPUs - 1, 1 to 4; "
                        "0 computes them in the server process)")
    p.add_argument("--log-level", choices=("critical", "error", "warning", "info", "debug"), default="warning",
                   help="uvicorn's log level (default warning)")
    p.add_argument("--aircraft-file", action="append", default=[], metavar="FILE", type=typed(load_aircraft_file, "aircraft file"),
                   help="an aircraft file (.toml/.json) whose aircraft every tab offers beside the six (repeatable); "
                        "read here, at start: the explorer never reads a path sent by a client")
    p.add_argument("--exercises", metavar="FILE", default=None, type=typed(_exercises, "exercise file"),
                   help="a TOML file of guided exercises served instead of the shipped ones (?exercise=NAME; copy "
                        "flightdyn/web/exercises.toml and edit it); read here, at start")
    p.set_defaults(strict_numerics=False)
    p.set_defaults(func=cmd_serve)


def _exercises(path: str):
    from flightdyn.web.exercises import load_exercises  # lazy: the web package is this command's only

    return load_exercises(path)


def bind(host: str, port: int) -> socket.socket:
    """A listening TCP socket on (host, port), or a one-line error."""
    if not host.strip():
        raise InputError("--host is empty: give an address such as 127.0.0.1")
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM, flags=socket.AI_PASSIVE)
    except socket.gaierror as exc:
        raise InputError(f"--host {host[:60]!r} is not a known address: {exc.strerror}") from None
    except (UnicodeError, ValueError):
        raise InputError(f"--host {host[:60]!r} is not a host name or an IP address") from None
    family, kind, proto, _, address = infos[0]
    sock = socket.socket(family, kind, proto)
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind(address)
        sock.listen(128)
    except OSError as exc:
        sock.close()
        if exc.errno == errno.EADDRNOTAVAIL:
            raise InputError(f"--host {host[:60]!r} is not an address of this machine: use 127.0.0.1 (local) or "
                             "0.0.0.0 (every interface)") from None
        raise FlightdynError(f"cannot listen on {host}:{port}: {exc.strerror or exc}") from None
    sock.set_inheritable(True)
    return sock


def guarded_hosts(host: str, address: str, loopback_hosts: tuple[str, ...]) -> tuple[str, ...] | None:
    """The ``Host`` names the server accepts when bound to ``address`` for ``--host host``.

    None (any host) only when the bound address is not a loopback address; otherwise the
    loopback names and ``host`` as typed (so ``http://127.1:8050/`` works).

    Examples
    --------
    >>> guarded_hosts("127.1", "127.0.0.1", ("localhost",))
    ('localhost', '127.1')
    >>> guarded_hosts("0.0.0.0", "0.0.0.0", ("localhost",)) is None
    True
    """
    from flightdyn.web.guard import address_is_loopback

    if not address_is_loopback(address):
        return None
    return tuple(dict.fromkeys((*loopback_hosts, host.strip().lower())))


def cmd_serve(args) -> int:
    """``flightdyn serve``."""
    # lazy: uvicorn, starlette and the web application (about 0.3 s), needed by this command only
    from flightdyn.web.app import LOOPBACK_HOSTS, create_app
    from flightdyn.web.server import make_server, server_config

    sock = bind(args.host, args.port)
    address, port = sock.getsockname()[:2]
    hosts = guarded_hosts(args.host, address, LOOPBACK_HOSTS)
    if hosts is None:
        print(f"flightdyn: warning: serving on {args.host}:{port}, which is not a loopback address: anyone who can "
              "reach this machine can use the explorer (it reads and writes no files); use --host 127.0.0.1 to keep "
              "it local", file=sys.stderr)
    extra = [ac for found in args.aircraft_file for ac in found]
    names = [ac.name for ac in extra]
    if len(set(names)) != len(names):
        raise InputError(f"--aircraft-file: the files name an aircraft twice ({', '.join(names)}): rename one")
    app = create_app(allowed_hosts=hosts, heavy_workers=args.heavy_workers, aircraft=extra, exercises=args.exercises or ())
    shown = f"[{args.host}]" if ":" in args.host else args.host
    print(f"flightdyn explorer on http://{shown}:{port}/  (API reference: /docs; Ctrl+C to stop)", flush=True)
    config = server_config(app, log_level=args.log_level, access_log=args.log_level in ("info", "debug"),
                           graceful_shutdown_s=SHUTDOWN_GRACE_S)
    server = make_server(config)  # read timeouts, a connection cap, quiet accept errors (issue 22, item 9)
    try:
        server.run(sockets=[sock])
    finally:
        sock.close()
    return 0
