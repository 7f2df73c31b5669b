"""Worker processes that never outlive their parent, and SIGTERM handled like Ctrl-C.

:func:`worker_pool` gives a :class:`multiprocessing.pool.Pool` whose workers ignore Ctrl-C and
die at once on SIGTERM: the parent alone decides, and on any exception (an error, Ctrl-C,
SIGTERM) it terminates them and waits for them before its own clean-up runs, so no worker is
left writing into a folder being removed. :func:`terminate_like_interrupt` makes SIGTERM raise
:class:`Terminated`, a ``KeyboardInterrupt``, so that every ``finally`` block runs on ``kill``.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
from collections.abc import Iterator
from contextlib import contextmanager


class Terminated(KeyboardInterrupt):
    """SIGTERM received: unwinds like Ctrl-C (exit status 143 at the command line)."""


def _raise_terminated(signum, frame):  # noqa: ARG001 - signal handler signature
    raise Terminated()


def terminate_like_interrupt() -> None:
    """Make SIGTERM raise :class:`Terminated` in this (main) thread.

    Examples
    --------
    >>> terminate_like_interrupt()  # doctest: +SKIP
    """
    signal.signal(signal.SIGTERM, _raise_terminated)


def _worker_signals() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


@contextmanager
def worker_pool(processes: int) -> Iterator[multiprocessing.pool.Pool]:
    """A process pool terminated (not drained) when the block raises.

    Parameters
    ----------
    processes : int
        Number of worker processes (>= 1).

    Yields
    ------
    multiprocessing.pool.Pool
        Submit with ``apply_async``; collect with ``.get()``.

    Examples
    --------
    >>> with worker_pool(1) as pool:
    ...     pool.apply_async(abs, (-2,)).get()
    2
    """
    pool = multiprocessing.get_context().Pool(processes, initializer=_worker_signals)
    try:
        yield pool
        pool.close()
    except BaseException:
        pool.terminate()
        raise
    finally:
        pool.join()


def _stat_fields(pid: int) -> list[str] | None:
    """The fields of ``/proc/<pid>/stat`` after the command name (state, ppid, pgrp, session, ...)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None


def processes_where(field: int, value: int) -> list[int]:
    """Processes whose stat ``field`` (1 ppid, 2 process group, 3 session) is ``value`` (Linux; [] elsewhere)."""
    try:
        entries = os.listdir("/proc")
    except OSError:
        return []
    found = []
    for entry in entries:
        if entry.isdigit():
            fields = _stat_fields(int(entry))
            if fields is not None and len(fields) > field and int(fields[field]) == value:
                found.append(int(entry))
    return found


def unix_socket_paths(pids) -> list[str]:
    """Paths of the named Unix sockets that processes ``pids`` hold open (Linux ``/proc``; [] elsewhere).

    Examples
    --------
    >>> unix_socket_paths([]) == []
    True
    """
    inodes = set()
    for pid in pids:
        try:
            fds = os.listdir(f"/proc/{pid}/fd")
        except OSError:
            continue
        for fd in fds:
            try:
                target = os.readlink(f"/proc/{pid}/fd/{fd}")
            except OSError:
                continue
            if target.startswith("socket:["):
                inodes.add(target[len("socket:["):-1])
    if not inodes:
        return []
    try:
        with open("/proc/net/unix") as f:
            lines = f.read().splitlines()[1:]
    except OSError:
        return []
    return sorted({fields[7] for fields in (line.split() for line in lines) if len(fields) >= 8 and fields[6] in inodes})

