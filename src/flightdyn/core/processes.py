"""Worker processes that never outlive their parent, and SIGTERM handled like Ctrl-C.

:func:`worker_pool` gives a :class:`multiprocessing.pool.Pool` whose workers ignore Ctrl-C and
die at once on SIGTERM: the parent alone decides, and on any exception (an error, Ctrl-C,
SIGTERM) it terminates them and waits for them before its own clean-up runs, so no worker is
left writing into a folder being removed. :func:`terminate_like_interrupt` makes SIGTERM raise
:class:`Terminated`, a ``KeyboardInterrupt``, so that every ``finally`` block runs on ``kill``.
"""

from __future__ import annotations

import multiprocessing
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
