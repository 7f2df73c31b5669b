"""Worker processes that never outlive their parent, and SIGTERM handled like Ctrl-C.

:func:`worker_pool` gives a pool of worker processes that ignore Ctrl-C and die at once on
SIGTERM: the parent alone decides, and on any exception (an error, Ctrl-C, SIGTERM) it terminates
them and waits for them before its own clean-up runs, so no worker is left writing into a folder
being removed. A worker that dies on its own (killed, out of memory, a crash in a compiled
library) fails its job with :class:`WorkerDied` instead of leaving the parent waiting forever (as
a :class:`multiprocessing.pool.Pool` does: it replaces the worker and loses the job). :func:`terminate_like_interrupt` makes SIGTERM raise
:class:`Terminated`, a ``KeyboardInterrupt``, so that every ``finally`` block runs on ``kill``.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
from collections.abc import Iterator
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager

from flightdyn.core.errors import FlightdynError


class WorkerDied(FlightdynError):
    """A worker process ended without an answer (killed, out of memory, a crash): its job is lost."""


class Terminated(KeyboardInterrupt):
    """SIGTERM received: unwinds like Ctrl-C (exit status 143 at the command line)."""


#: The signals received since :func:`terminate_like_interrupt` (SIGINT, SIGTERM), in order.
_RECEIVED: list[int] = []


def _raise_terminated(signum, frame):  # noqa: ARG001 - signal handler signature
    _RECEIVED.append(signum)
    raise Terminated()


def _raise_interrupt(signum, frame):  # noqa: ARG001 - signal handler signature
    _RECEIVED.append(signum)
    raise KeyboardInterrupt()


def terminate_like_interrupt() -> None:
    """Make SIGTERM raise :class:`Terminated` in this (main) thread, and remember each Ctrl-C and SIGTERM.

    Ctrl-C still raises ``KeyboardInterrupt``; both are recorded for :func:`interruption_received`,
    since a signal that lands inside an extension's work may come out as another exception.

    Examples
    --------
    >>> terminate_like_interrupt()  # doctest: +SKIP
    """
    _RECEIVED.clear()
    signal.signal(signal.SIGTERM, _raise_terminated)
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:  # not where Ctrl-C is ignored
        signal.signal(signal.SIGINT, _raise_interrupt)


def interruption_received() -> KeyboardInterrupt | None:
    """The interruption of the last signal received (:class:`Terminated` for SIGTERM), or None."""
    if not _RECEIVED:
        return None
    return Terminated() if _RECEIVED[-1] == signal.SIGTERM else KeyboardInterrupt()


#: Environment variable naming a folder shared by the workers of one pool (:func:`first_in_pool`).
POOL_FOLDER_ENV = "FLIGHTDYN_POOL_FOLDER"


def first_in_pool(name: str) -> bool:
    """Whether this process is the first worker of its pool to claim ``name`` (True outside a pool).

    For what should happen once per command, not once per worker: the first compile of a kernel
    is announced by the first worker that starts it, not by each of them. The claim is a file
    created exclusively in the pool's folder, which goes with the pool.

    Examples
    --------
    >>> first_in_pool("announce the grid kernel")  # not in a pool
    True
    """
    import hashlib

    folder = os.environ.get(POOL_FOLDER_ENV)
    if not folder:
        return True
    try:
        os.close(os.open(os.path.join(folder, hashlib.sha256(name.encode()).hexdigest()[:32]),
                         os.O_CREAT | os.O_EXCL | os.O_WRONLY))
    except FileExistsError:
        return False
    except OSError:  # the folder is gone or not writable: say it rather than stay silent
        return True
    return True


def _worker_setup(folder: str) -> None:
    """A worker ignores Ctrl-C, dies at once on SIGTERM, and would spawn (not fork) any process of its own.

    The start method matters to numba: where it contains "fork", numba's parallel kernels make a
    named multiprocessing lock at their first call, which a worker killed by :meth:`Pool.terminate`
    never unregisters (Python's resource tracker then warns of a "leaked semaphore" on the
    command's stderr when it exits). A worker forks nothing, so numba needs no such lock there.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    multiprocessing.set_start_method("spawn", force=True)
    os.environ[POOL_FOLDER_ENV] = folder  # this worker's pool (first_in_pool)


class Job:
    """One submitted call: :meth:`get` returns its value or raises its error."""

    def __init__(self, future: Future, pool: "Pool"):
        self._future = future
        self._pool = pool

    def get(self):
        """The call's value (its exception re-raised); :class:`WorkerDied` if its worker ended without one."""
        try:
            return self._future.result()
        except BrokenProcessPool:
            codes = sorted({p.exitcode for p in self._pool.processes() if p.exitcode not in (None, 0)})
            how = ", ".join(f"signal {signal.Signals(-c).name}" if c < 0 else f"exit status {c}" for c in codes)
            raise WorkerDied(f"a worker process ended without an answer ({how or 'killed or crashed'}): "
                             "run again with --workers 1 to see its error") from None


class Pool:
    """Worker processes (:class:`concurrent.futures.ProcessPoolExecutor`) with ``apply_async``."""

    def __init__(self, processes: int):
        # forkserver: workers forked from a clean server process, not from this one (whose threads -
        # numba's, a web server's, a test runner's - a fork would copy mid-state); Python 3.14's default
        import tempfile

        self._folder = tempfile.mkdtemp(prefix="flightdyn-pool-")
        self._executor = ProcessPoolExecutor(processes, mp_context=multiprocessing.get_context("forkserver"),
                                             initializer=_worker_setup, initargs=(self._folder,))

    def processes(self) -> list:
        """The worker processes started so far."""
        return list((getattr(self._executor, "_processes", None) or {}).values())

    def apply_async(self, func, args=(), kwds=None) -> Job:
        """Submit ``func(*args, **kwds)``; collect with ``.get()``."""
        return Job(self._executor.submit(func, *args, **(kwds or {})), self)

    def close(self) -> None:
        """Let the submitted jobs finish, then stop the workers."""
        self._executor.shutdown(wait=True)
        self._remove_folder()

    def _remove_folder(self) -> None:
        import shutil

        shutil.rmtree(self._folder, ignore_errors=True)

    def terminate(self) -> None:
        """Stop every worker now (SIGTERM) and drop the jobs not started."""
        processes = self.processes()
        for process in processes:
            if process.is_alive():
                process.terminate()
        self._executor.shutdown(wait=True, cancel_futures=True)
        for process in processes:
            process.join()
        self._remove_folder()


@contextmanager
def worker_pool(processes: int) -> Iterator[Pool]:
    """A process pool terminated (not drained) when the block raises.

    Parameters
    ----------
    processes : int
        Number of worker processes (>= 1).

    Yields
    ------
    Pool
        Submit with ``apply_async``; collect with ``.get()`` (:class:`WorkerDied` if the worker died).

    Examples
    --------
    >>> with worker_pool(1) as pool:
    ...     pool.apply_async(abs, (-2,)).get()
    2
    """
    pool = Pool(processes)
    try:
        yield pool
        pool.close()
    except BaseException:
        pool.terminate()
        raise


def _stat_fields(pid: int) -> list[str] | None:
    """The fields of ``/proc/<pid>/stat`` after the command name (state, ppid, pgrp, session, ...)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None


def processes_where(field: int, value: int, *, zombies: bool = True) -> list[int]:
    """Processes whose stat ``field`` (1 ppid, 2 process group, 3 session) is ``value`` (Linux; [] elsewhere).

    ``zombies=False`` leaves out the processes that have exited and wait for their parent to reap
    them (state Z): they hold no file, no memory and no lock any more.
    """
    try:
        entries = os.listdir("/proc")
    except OSError:
        return []
    found = []
    for entry in entries:
        if entry.isdigit():
            fields = _stat_fields(int(entry))
            if fields is not None and len(fields) > field and int(fields[field]) == value \
                    and (zombies or fields[0] != "Z"):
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

