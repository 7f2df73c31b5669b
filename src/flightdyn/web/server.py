"""The explorer's HTTP server: uvicorn with read timeouts, a connection cap and quiet accept errors.

uvicorn alone keeps a connection open for as long as its client sends a request's head or body
slowly (a *slowloris*): 1,100 such connections used every file descriptor of a 1024 limit, every
request then timed out and the accept loop logged a traceback per attempt. Here:

- a request's head must arrive within :data:`HEADER_TIMEOUT_S` of the connection (or of the end
  of the previous answer), its body within :data:`BODY_TIMEOUT_S` of its head; otherwise the
  connection is closed (a request being computed is never cut: the clock stops once it is read);
- at most :func:`connection_cap` connections are open, well below the descriptor limit: beyond
  it the oldest connection still waiting for its head is closed to make room (the new one if none);
- accept errors (``EMFILE``, ``ENFILE``, ...) are logged as one line at most every
  :data:`ACCEPT_LOG_INTERVAL_S`, with the count of those not shown.
"""

from __future__ import annotations

import errno
import logging
import resource
import time

log = logging.getLogger("flightdyn.web")

#: Longest wait for the head of a request (request line and headers), s.
HEADER_TIMEOUT_S = 10.0
#: Longest wait for the body of a request once its head is read, s.
BODY_TIMEOUT_S = 30.0
#: Longest idle time of a kept-alive connection between two requests, s (uvicorn's setting).
KEEP_ALIVE_S = 5
#: Descriptors kept for everything but connections: worker pipes, files, imports, the listener.
FD_RESERVE = 64
#: Most connections, whatever the descriptor limit.
MAX_CONNECTIONS = 1000
#: Shortest interval between two log lines about the same kind of event, s.
ACCEPT_LOG_INTERVAL_S = 10.0
#: Errors of ``accept()`` that mean "out of resources", not a defect.
RESOURCE_ERRNOS = frozenset({errno.EMFILE, errno.ENFILE, errno.ENOBUFS, errno.ENOMEM})


def connection_cap(fd_limit: int) -> int:
    """Most open connections for a soft descriptor limit ``fd_limit``: half of what the reserve leaves.

    Examples
    --------
    >>> connection_cap(1024), connection_cap(256), connection_cap(1 << 20)
    (480, 96, 1000)
    """
    return max(8, min(MAX_CONNECTIONS, (int(fd_limit) - FD_RESERVE) // 2))


def accept_burst(cap: int) -> int:
    """Connections accepted in a row (the listen backlog) for a cap of ``cap`` connections.

    Examples
    --------
    >>> accept_burst(480), accept_burst(96), accept_burst(8)
    (128, 48, 16)
    """
    return max(16, min(128, cap // 2))


def descriptor_limit() -> int:
    """This process's soft limit of open file descriptors (``RLIMIT_NOFILE``)."""
    soft, _ = resource.getrlimit(resource.RLIMIT_NOFILE)
    return MAX_CONNECTIONS * 4 if soft == resource.RLIM_INFINITY else soft


class RateLimitedLog:
    """Log lines of one kind at most once per ``interval_s``, saying how many were not shown."""

    def __init__(self, interval_s: float = ACCEPT_LOG_INTERVAL_S):
        self.interval_s = interval_s
        self._last: dict[str, float] = {}
        self._hidden: dict[str, int] = {}

    def warning(self, kind: str, message: str) -> None:
        """Log ``message`` unless a line of ``kind`` was logged less than ``interval_s`` ago."""
        now = time.monotonic()
        last = self._last.get(kind)
        if last is not None and now - last < self.interval_s:
            self._hidden[kind] = self._hidden.get(kind, 0) + 1
            return
        hidden = self._hidden.pop(kind, 0)
        self._last[kind] = now
        log.warning("%s%s", message, f" ({hidden} more since the last such line)" if hidden else "")


def quiet_accept_errors(interval_s: float = ACCEPT_LOG_INTERVAL_S):
    """An event-loop exception handler logging resource errors of ``accept()`` as rate-limited lines.

    Any other context goes to the loop's default handler.
    """
    lines = RateLimitedLog(interval_s)

    def handler(loop, context) -> None:
        exc = context.get("exception")
        if isinstance(exc, OSError) and exc.errno in RESOURCE_ERRNOS:
            lines.warning("accept", f"cannot accept connections: {exc.strerror or exc} (retrying)")
            return
        loop.default_exception_handler(context)

    return handler


def protocol_class(*, max_connections: int, header_timeout_s: float, body_timeout_s: float):
    """uvicorn's h11 protocol with read deadlines and a cap on open connections."""
    import h11
    from uvicorn.protocols.http.h11_impl import H11Protocol

    lines = RateLimitedLog()
    read = (h11.DONE, h11.MUST_CLOSE, h11.CLOSED, h11.ERROR)

    class GuardedH11Protocol(H11Protocol):
        """One connection: its request must be read before a deadline; the number of them is capped."""

        def connection_made(self, transport) -> None:
            self._read_timer = None
            self._phase = None
            self._since = time.monotonic()
            super().connection_made(transport)
            if len(self.connections) > max_connections and not self._make_room():
                lines.warning("cap", f"more than {max_connections} connections: a new one was closed")
                transport.close()
                return
            self._watch()

        def _make_room(self) -> bool:
            """Close the oldest other connection still waiting for a request head; False if none."""
            waiting = [c for c in self.connections if c is not self and getattr(c, "_phase", None) == "head"]
            if not waiting:
                return False
            oldest = min(waiting, key=lambda c: c._since)
            lines.warning("cap", f"more than {max_connections} connections: the oldest idle one was closed")
            oldest._close()
            return True

        def _arm(self, phase: str, delay: float) -> None:
            self._disarm()
            self._phase = phase
            self._since = time.monotonic()
            self._read_timer = self.loop.call_later(delay, self._too_slow)

        def _disarm(self) -> None:
            if self._read_timer is not None:
                self._read_timer.cancel()
                self._read_timer = None
            self._phase = None

        def _watch(self) -> None:
            """Start, move or stop the read deadline after the protocol's state changed."""
            if self.transport is None or self.transport.is_closing():
                self._disarm()
                return
            state = self.conn.their_state
            if state in read:
                self._disarm()
            elif state is h11.SEND_BODY and self._phase != "body":
                self._arm("body", body_timeout_s)
            elif state is h11.IDLE and self._phase != "head":
                self._arm("head", header_timeout_s)

        def _too_slow(self) -> None:
            self._read_timer = None
            what = "head" if self._phase == "head" else "body"
            log.debug("closed a connection whose request %s did not arrive in time", what)
            self._close()

        def _close(self) -> None:
            self._disarm()
            if not self.transport.is_closing():
                self.transport.close()

        def data_received(self, data: bytes) -> None:
            super().data_received(data)
            self._watch()

        def on_response_complete(self) -> None:
            super().on_response_complete()
            self._phase = None  # the next request's head has its own deadline
            self._watch()

        def connection_lost(self, exc) -> None:
            self._disarm()
            super().connection_lost(exc)

    return GuardedH11Protocol


def server_config(app, *, log_level: str = "warning", access_log: bool = False, graceful_shutdown_s: float = 2.0,
                  header_timeout_s: float = HEADER_TIMEOUT_S, body_timeout_s: float = BODY_TIMEOUT_S,
                  max_connections: int | None = None):
    """The uvicorn configuration of ``flightdyn serve``.

    Parameters
    ----------
    app : ASGI application
    log_level : str, optional
        uvicorn's log level.
    access_log : bool, optional
        Log every request.
    graceful_shutdown_s : float, optional
        Longest wait for open requests at shutdown, s.
    header_timeout_s, body_timeout_s : float, optional
        Longest waits for a request's head and body, s.
    max_connections : int, optional
        Most open connections; default :func:`connection_cap` of the descriptor limit.

    Returns
    -------
    uvicorn.Config
    """
    import uvicorn

    cap = connection_cap(descriptor_limit()) if max_connections is None else int(max_connections)
    protocol = protocol_class(max_connections=cap, header_timeout_s=header_timeout_s, body_timeout_s=body_timeout_s)
    # asyncio accepts up to ``backlog`` connections in a row before any is closed: kept small, the
    # burst stays within the descriptors the cap leaves
    return uvicorn.Config(app, http=protocol, log_level=log_level, access_log=access_log,
                          timeout_keep_alive=KEEP_ALIVE_S, timeout_graceful_shutdown=graceful_shutdown_s,
                          h11_max_incomplete_event_size=16 * 1024, limit_concurrency=cap + 1,
                          backlog=accept_burst(cap))


def make_server(config):
    """uvicorn's server for ``config``, with quiet accept errors, ending the heavy workers on SIGTERM or SIGINT.

    On a signal uvicorn stops accepting connections, waits at most the graceful-shutdown time for
    open requests (a heavy one answers 503 at once: its worker is gone) and runs the application's
    shutdown, which joins the workers: the process exits within seconds and leaves no worker.
    """
    import asyncio

    import uvicorn

    class Server(uvicorn.Server):
        async def startup(self, sockets=None) -> None:
            asyncio.get_running_loop().set_exception_handler(quiet_accept_errors())
            await super().startup(sockets=sockets)

        def handle_exit(self, sig, frame) -> None:
            heavy = getattr(self.config.app.state, "heavy", None)
            if heavy is not None:
                heavy.terminate_now()
            super().handle_exit(sig, frame)

    return Server(config)
