"""The ``flightdyn`` command line.

Each sub-command lives in a module of this package that exposes ``register(subparsers)``; the
handler is stored as ``func`` on its parser. Errors caused by the input exit with status 2 and
one line on stderr; other failures exit with status 1, also on one line — never a traceback.
"""

from __future__ import annotations

import errno
import importlib
import os
import signal
import sys
import warnings

from flightdyn import __version__
from flightdyn.cli._common import ArgumentParser
from flightdyn.cli.output import stdout_problem, transliterate_stdout
from flightdyn.core.errors import FlightdynError, InputError
from flightdyn.core.processes import Terminated, interruption_received, terminate_like_interrupt
from flightdyn.plotting.style import quiet_glyphs

COMMAND_MODULES = ("aircraft", "core", "turn", "report", "montecarlo", "serve", "validate", "slides")


def build_parser() -> ArgumentParser:
    """The argument parser with every sub-command registered."""
    parser = ArgumentParser(
        prog="flightdyn",
        description="Longitudinal flight dynamics of airliners (ENAC étude de synthèse) and level turns.",
        epilog="Every command takes --help; --json prints one JSON document on stdout.",
    )
    parser.add_argument("--version", action="version", version=f"flightdyn {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=ArgumentParser)
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(f".{name}", __name__)
        except ModuleNotFoundError as exc:
            if exc.name != f"{__name__}.{name}":
                raise
            continue
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``flightdyn`` console script; returns the exit status.

    SIGTERM unwinds like Ctrl-C (every temporary file is removed, every previous output kept);
    a floating-point warning is an error here, so no ``RuntimeWarning`` line reaches a user.
    """
    previous = {s: signal.getsignal(s) for s in (signal.SIGTERM, signal.SIGINT)}
    try:
        terminate_like_interrupt()
    except ValueError:  # not the main thread (e.g. called from a worker thread): leave signals alone
        previous = {}
    try:
        return _run(argv)
    except Terminated as exc:
        return _leave(exc, "terminated", 143)
    except KeyboardInterrupt as exc:
        _forget_interrupt()
        return _leave(exc, "interrupted", 130)
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


def _interruption_in(exc: BaseException) -> KeyboardInterrupt | None:
    """The Ctrl-C (or SIGTERM) that ``exc`` was made from, if any.

    A signal that lands inside the interpreter's or an extension's own work comes out as another
    exception, most often caused by it: a compiled module's initialisation reports it as
    ``ImportError: initialization failed``, a class being made as ``RuntimeError: Error calling
    __set_name__``. Where the chain lost it, the signal recorded on arrival still says it.
    """
    pending, seen = [exc], set()
    while pending:
        exc = pending.pop()
        if exc is None or id(exc) in seen:
            continue
        if isinstance(exc, KeyboardInterrupt):
            return exc
        seen.add(id(exc))
        pending += [exc.__cause__, exc.__context__]
    return interruption_received()


def _leave(exc: KeyboardInterrupt, message: str, status: int) -> int:
    """Say ``message`` and return ``status`` for the interruption ``exc``.

    An interruption that came out as another exception stopped the interpreter's or an extension's
    own work half-way (a compiled module's initialisation, for one), which can leave the
    interpreter unable to finalise (pybind11's modules then abort it): the process ends here, its
    temporary files already removed by the unwinding, with its output flushed and the same status.
    """
    _exit(message, status)
    if getattr(exc, "wrapped", False):
        for stream in (sys.stdout, sys.stderr):
            try:
                if stream is not None:
                    stream.flush()
            except (OSError, ValueError):
                pass
        os._exit(status)
    return status


def _forget_interrupt() -> None:
    """Let ``python -m flightdyn`` end with the status :func:`main` returns after Ctrl-C.

    CPython (3.11, 3.12) marks a KeyboardInterrupt that leaves an ``exec`` of a string (a dataclass
    being made when Ctrl-C lands, for one) and, under ``-m``, ends the process by SIGINT at exit
    whatever caught it. Each ``exec`` of a string clears that mark first: an empty one does.
    """
    exec("pass")  # noqa: S102 - a constant string, for the side effect above


def _run(argv) -> int:
    try:
        transliterate_stdout()  # a Latin-1 or ASCII terminal gets plain letters, not UnicodeEncodeError mid-table
        parser = build_parser()
        args = parser.parse_args(argv)
        if not getattr(args, "func", None):
            commands = ", ".join(sorted(parser._subparsers._group_actions[0].choices))
            return _exit(f"error: give a command: {commands} (see 'flightdyn --help')", 2)
        problem = stdout_problem()
        if problem is not None:  # before the work: its output could go nowhere
            return _exit(f"failure: {problem}", 1)
        with warnings.catch_warnings():
            if getattr(args, "strict_numerics", True):  # the server keeps its own policy per request
                warnings.simplefilter("error", RuntimeWarning)
            quiet_glyphs()  # a name in a script the fonts lack is drawn as boxes, without 7 warning lines
            return int(args.func(args) or 0)
    except InputError as exc:
        return _exit(f"error: {_one_line(exc)}", 2)
    except FlightdynError as exc:
        return _exit(f"failure: {_one_line(exc)}", 1)
    except BrokenPipeError:
        return 0
    except RuntimeWarning as exc:
        return _exit(f"failure: numerical trouble ({_one_line(exc)}): an input is outside what the model "
                     "can compute", 1)
    except MemoryError:
        return _exit("failure: out of memory: ask for fewer points", 1)
    except RecursionError:
        return _exit("failure: an input is nested too deeply", 1)
    except OSError as exc:
        return _exit(f"failure: {_os_failure(exc)}", 1)
    except (KeyboardInterrupt, SystemExit):
        raise
    except Exception as exc:  # noqa: BLE001 - the contract is one line, never a traceback
        interruption = _interruption_in(exc)
        if interruption is not None:
            interruption.wrapped = True
            raise interruption from None
        return _exit(f"failure: {type(exc).__name__}: {_one_line(exc)}", 1)


def _exit(message: str, status: int) -> int:
    """Print ``flightdyn: <message>`` on stderr (the one line of the contract); return ``status``."""
    if sys.stderr is not None:
        print(f"flightdyn: {message}", file=sys.stderr)
    return status


#: Errors of a write that mean the disk (or the user's quota) is full.
FULL_DISK_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT})


def _os_failure(exc: OSError) -> str:
    """The one line of a failed system call: a full disk in plain words, any other as the system says it.

    Every output is written aside and renamed at the end (:mod:`flightdyn.core.files`), so a
    failed write leaves the previous outputs as they were.
    """
    if exc.errno in FULL_DISK_ERRNOS:
        return ("no space left on the device: nothing was written and the previous outputs are kept; free some "
                "space or write elsewhere")
    return f"{type(exc).__name__}: {_one_line(exc)}"


def _one_line(exc: BaseException) -> str:
    """The message of ``exc`` on one line, control characters removed."""
    text = " ".join(str(exc).split())
    return "".join(c for c in text if c.isprintable())


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
