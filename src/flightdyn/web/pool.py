"""Worker processes of the explorer's heavy routes (simulations, designs, envelopes).

Each worker is one process with one pipe; it computes one request at a time. Because a request
owns its worker, the server can stop the work at once by ending that process: when the request
passes its deadline (:data:`HEAVY_DEADLINE_S` of CPU, answered 504), or when the server stops
(SIGTERM). When the client disconnects (a page superseding its request while a slider moves), the
worker may finish what it is doing within :data:`DRAIN_GRACE_S` — its answer thrown away — and stays
in the pool; past that it is ended. A worker that ended is replaced by a fresh one, which warms up
(imports, first solves: seconds) before it takes work. Workers never outlive the server: they are ended
on shutdown, and each also exits on its own within a second of its parent's death.

Each worker leads a session of its own and keeps its temporary files in a folder of its own
(``flightdyn-worker-*``, its ``TMPDIR``). Ending a worker ends every process of its session
(LibreOffice converting a deck, in a process group of its own, included) and removes that
folder, even when the worker itself was killed without a chance to clean up.
"""

from __future__ import annotations

import asyncio
import logging
import multiprocessing
import os
import shutil
import signal
import tempfile
import threading
import time
from collections.abc import Awaitable, Callable

from flightdyn.core.processes import processes_where
from flightdyn.slides.pdf import office_pipes, remove_pipes

_TICKS = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100

#: Longest computation of one heavy request, s of the worker's CPU (the worker runs niced, so its
#: wall time depends on what else runs); the worker is then ended and the answer is 504.
HEAVY_DEADLINE_S = 30.0
#: Longest wall time of one heavy request, in multiples of its CPU deadline (504 too).
WALL_FACTOR = 4.0
#: Longest wait for a free worker, s; the answer is then 503.
QUEUE_WAIT_MAX_S = 60.0
#: Longest warm-up of a new worker before it takes its first request, s.
WARM_UP_MAX_S = 120.0
#: Wall time a worker whose client left may take to finish its request before it is ended, s: a superseded
#: simulation (about 0.3–1.5 s) completes and the worker stays, rather than a fresh one warming up for seconds.
DRAIN_GRACE_S = 2.0
#: Interval of the checks for a disconnected client while a request waits or computes, s.
POLL_S = 0.1
#: Niceness added to each worker process: when the cores are short, the scheduler serves the
#: server process (the light routes, the event loop) first and the heavy work with what is left.
WORKER_NICE = 10

log = logging.getLogger("flightdyn.web")


class DeadlineExceeded(Exception):
    """The computation passed its deadline; its worker was ended (HTTP 504)."""


class WorkerUnavailable(Exception):
    """No worker could take or finish the request (HTTP 503): busy, stopped or stopping."""


class ClientGone(Exception):
    """The client closed the connection; its work was stopped."""


def session_members(session: int) -> list[int]:
    """Processes of ``session`` (Linux ``/proc``; empty elsewhere), zombies included."""
    return processes_where(3, session)


def kill_session(session: int, *, spare: int | None = None) -> None:
    """SIGKILL every process of ``session`` but ``spare`` (two passes: a process may fork meanwhile)."""
    for _ in range(2):
        for pid in session_members(session):
            if pid != spare:
                try:
                    os.kill(pid, signal.SIGKILL)
                except (ProcessLookupError, PermissionError):
                    pass


def _watch_parent(parent: int, tmp: str | None) -> None:
    """Exit this worker within a second once the server process that started it is gone (its
    session's other processes killed, its temporary folder removed)."""
    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(0.5)
        _leave(tmp)
        os._exit(0)

    threading.Thread(target=watch, name="flightdyn-parent-watch", daemon=True).start()


def _own_session(tmp: str | None) -> None:
    """Lead a new session, and keep temporary files in ``tmp`` (both removed with the worker)."""
    try:
        os.setsid()
    except OSError:  # already a leader
        pass
    if tmp is not None:
        os.environ["TMPDIR"] = tmp
        tempfile.tempdir = tmp


def worker_main(conn, parent: int, task: Callable[[str, dict], tuple], warm_up: Callable[[], None],
                tmp: str | None = None) -> None:
    """The loop of one worker process: ``warm_up()``, say ``ready``, then answer each request
    ``(path, raw)`` with ``task(path, raw)`` until EOF."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl+C reaches the whole group: the server ends us
    _own_session(tmp)
    _watch_parent(parent, tmp)
    try:
        os.nice(WORKER_NICE)
    except OSError:  # not permitted here: the worker runs at the server's priority
        pass
    try:
        warm_up()
        conn.send(("ready", None))
        while True:
            try:
                path, raw = conn.recv()
            except (EOFError, OSError):  # the server closed the pipe, or died
                return
            conn.send(task(path, raw))
    finally:
        _leave(tmp)


def _leave(tmp: str | None) -> None:
    """What a worker does on its way out: the other processes of its session killed, its folder removed."""
    pipes = office_pipes(session_members(os.getpid()))
    kill_session(os.getpid(), spare=os.getpid())
    remove_pipes(pipes)
    if tmp is not None:
        shutil.rmtree(tmp, ignore_errors=True)


class _Worker:
    def __init__(self, context, task, warm_up):
        ours, theirs = context.Pipe(duplex=True)
        self.tmp = tempfile.mkdtemp(prefix="flightdyn-worker-")
        self.pipes: set = set()
        try:
            self.process = context.Process(target=worker_main, args=(theirs, os.getpid(), task, warm_up, self.tmp),
                                           daemon=True, name="flightdyn-heavy-worker")
            self.process.start()
        except BaseException:  # not started: nothing will remove its folder but this
            shutil.rmtree(self.tmp, ignore_errors=True)
            ours.close()
            raise
        finally:
            theirs.close()
        self.conn = ours
        self.ready = False

    def check_ready(self) -> bool:
        """Read the worker's ``ready`` message if it has come (an idle worker sends nothing else)."""
        if not self.ready and self.process.is_alive() and self.conn.poll():
            try:
                self.ready = self.conn.recv()[0] == "ready"
            except (EOFError, OSError):
                pass
        return self.ready

    def cpu_s(self) -> float | None:
        """CPU seconds used so far by the worker process (None where ``/proc`` does not tell)."""
        try:
            with open(f"/proc/{self.process.pid}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            return (int(fields[11]) + int(fields[12])) / _TICKS
        except (OSError, IndexError, ValueError):
            return None

    def kill(self) -> None:
        """SIGKILL the worker and every process of its session (safe in a signal handler).

        LibreOffice's pipes in ``/tmp`` held by the session are noted first; :meth:`close` removes them.
        """
        pid = self.process.pid
        if pid is not None:
            self.pipes.update(office_pipes(session_members(pid)))
        try:
            self.process.kill()
        except (OSError, ValueError):  # already reaped or closed
            pass
        if pid is not None:
            kill_session(pid)

    def close(self, timeout: float = 2.0) -> None:
        self.kill()
        if self.process.pid is not None:
            # again, before the join reaps the worker: until then its pid (the session's id) cannot be
            # given to another process, so this kills only what the worker started in its last instant
            kill_session(self.process.pid)
        self.process.join(timeout)
        self.conn.close()
        shutil.rmtree(self.tmp, ignore_errors=True)
        remove_pipes(self.pipes)


class _Ticket:
    """A request's place in the queue for a worker, in the event loop that awaits it."""

    def __init__(self, loop):
        self.loop = loop
        self.woken = loop.create_future()

    def wake(self) -> None:
        """Wake the waiting request (from any thread)."""
        try:
            self.loop.call_soon_threadsafe(lambda: self.woken.done() or self.woken.set_result(None))
        except RuntimeError:  # its event loop has closed: nobody waits any more
            pass

    async def wait(self, timeout: float) -> None:
        """Until woken or ``timeout`` s passed; then ready to wait again."""
        try:
            await asyncio.wait_for(asyncio.shield(self.woken), timeout)
        except asyncio.TimeoutError:
            pass
        if self.woken.done():
            self.woken = self.loop.create_future()


class HeavyWorkers:
    """``count`` worker processes for the heavy routes; ``count`` 0 computes them in server threads.

    Parameters
    ----------
    count : int
        Worker processes (each computes one request at a time).
    deadline : float, optional
        Longest computation of one request, s (default :data:`HEAVY_DEADLINE_S`).
    task : callable
        ``task(path, raw) -> (kind, payload)``, what a worker computes for each request
        (:func:`flightdyn.web.app.heavy_task`); a module-level function, sent to the worker by name.
    warm_up : callable
        Called once in each new worker before it takes work (a module-level function, or a
        :func:`functools.partial` of one).
    """

    def __init__(self, count: int, *, deadline: float = HEAVY_DEADLINE_S, task: Callable[[str, dict], tuple],
                 warm_up: Callable[[], None]):
        self.count = count
        self.deadline = deadline
        self._task = task
        self._warm_up = warm_up
        self._context = None
        self._idle: list[_Worker] = []
        self._busy: list[_Worker] = []
        self._waiters: list = []
        self._lock = threading.Lock()
        self._closed = False
        self._draining: set = set()

    def _spawn(self) -> _Worker:
        if self._context is None:
            self._context = multiprocessing.get_context("spawn")
        return _Worker(self._context, self._task, self._warm_up)

    def start(self) -> None:
        """Start the workers and their warm-up now (no-op with ``count`` 0)."""
        with self._lock:
            self._closed = False
            while len(self._idle) + len(self._busy) < self.count:
                self._idle.append(self._spawn())

    @property
    def ready(self) -> bool:
        """True when no worker is needed or every worker has warmed up."""
        with self._lock:
            workers = self._idle + self._busy
            return self.count == 0 or (len(workers) == self.count and all(w.check_ready() for w in self._idle))

    @property
    def pids(self) -> list[int]:
        """Process ids of the current workers."""
        with self._lock:
            return [w.process.pid for w in self._idle + self._busy]

    def _take(self) -> _Worker | None:
        if self._idle:
            worker = self._idle.pop(0)
        elif len(self._busy) < self.count:
            worker = self._spawn()
        else:
            return None
        self._busy.append(worker)
        return worker

    async def _acquire(self, disconnected: Callable[[], Awaitable[bool]]) -> _Worker:
        """A worker for this request, first come first served (the head of the queue takes it)."""
        loop = asyncio.get_running_loop()
        end = loop.time() + QUEUE_WAIT_MAX_S
        ticket = _Ticket(loop)
        with self._lock:
            self._waiters.append(ticket)
        try:
            while True:
                with self._lock:
                    if self._closed:
                        raise WorkerUnavailable("the server is stopping")
                    worker = self._take() if self._waiters[0] is ticket else None
                    if worker is not None:
                        self._waiters.pop(0)
                        return worker
                await ticket.wait(POLL_S)
                if await disconnected():
                    raise ClientGone()
                if loop.time() > end:
                    raise WorkerUnavailable(f"all {self.count} computing workers stayed busy for "
                                            f"{QUEUE_WAIT_MAX_S:g} s; try again later")
        finally:
            with self._lock:
                if ticket in self._waiters:
                    self._waiters.remove(ticket)
                head = self._waiters[0] if self._waiters else None
            if head is not None:  # the next in line may take an idle worker now
                head.wake()

    def _release(self, worker: _Worker, healthy: bool) -> None:
        with self._lock:
            if worker in self._busy:
                self._busy.remove(worker)
            if healthy and not self._closed:
                self._idle.append(worker)
        if not healthy:
            worker.close()
            if not self._closed:
                with self._lock:  # a fresh worker warms up now rather than on the next request
                    if len(self._idle) + len(self._busy) < self.count:
                        self._idle.append(self._spawn())
        with self._lock:
            head = self._waiters[0] if self._waiters else None
        if head is not None:
            head.wake()

    async def _receive(self, worker: _Worker, timeout: float, disconnected, what: str, *, wall: float | None = None):
        """The next message of ``worker``, while the client stays and the worker has used less than
        ``timeout`` s of CPU on it (and less than ``wall`` s, by default :data:`WALL_FACTOR` times that)."""
        loop = asyncio.get_running_loop()
        readable = asyncio.Event()
        fd = worker.conn.fileno()
        loop.add_reader(fd, readable.set)
        try:
            cpu0 = worker.cpu_s()
            end = loop.time() + (WALL_FACTOR * timeout if wall is None else wall)
            while not worker.conn.poll():
                remaining = end - loop.time()
                now = worker.cpu_s()
                used = now - cpu0 if cpu0 is not None and now is not None else 0.0
                if remaining <= 0 or used > timeout:
                    raise DeadlineExceeded(what)
                try:
                    await asyncio.wait_for(readable.wait(), min(POLL_S, remaining))
                except asyncio.TimeoutError:
                    pass
                readable.clear()
                if self._closed:
                    raise WorkerUnavailable("the server is stopping")
                if await disconnected():
                    raise ClientGone()
        finally:
            loop.remove_reader(fd)
        try:
            return worker.conn.recv()
        except (EOFError, OSError):
            raise WorkerUnavailable("a computing worker stopped during the request; it was restarted: "
                                    "try again") from None

    async def run(self, path: str, raw: dict, *, disconnected: Callable[[], Awaitable[bool]]) -> tuple[str, object]:
        """Compute ``path`` with ``raw`` parameters in a worker: ``(kind, payload)`` of its ``task``.

        Raises
        ------
        DeadlineExceeded
            After :attr:`deadline` s of computation (the worker is ended and replaced).
        ClientGone
            When ``disconnected()`` turns true (the worker, if computing, is ended and replaced).
        WorkerUnavailable
            When every worker stays busy, a worker dies, or the server stops.
        """
        worker = await self._acquire(disconnected)
        healthy = handed = False
        warming = not worker.ready
        try:
            if warming:
                message = await self._receive(worker, WARM_UP_MAX_S, disconnected, "the worker's warm-up")
                worker.ready = message[0] == "ready"
                warming = False
            worker.conn.send((path, raw))
            answer = await self._receive(worker, self.deadline, disconnected, path)
            healthy = True
            return answer
        except ClientGone:
            handed = not self._closed  # the worker finishes in the background (or is ended there)
            if handed:
                task = asyncio.get_running_loop().create_task(self._finish_or_end(worker, warming))
                self._draining.add(task)
                task.add_done_callback(self._draining.discard)
            raise
        except (OSError, ValueError) as exc:  # a pipe closed under us: the worker is gone
            raise WorkerUnavailable(f"the computing worker is not available ({exc}); try again") from None
        finally:
            if not handed:
                self._release(worker, healthy)

    async def _finish_or_end(self, worker: _Worker, warming: bool) -> None:
        """The worker of a request whose client left: it finishes its warm-up, or its request within
        :data:`DRAIN_GRACE_S` (the answer is thrown away), and goes back to the pool; else it is ended."""
        async def stays() -> bool:
            return False

        healthy = False
        try:
            if warming:
                message = await self._receive(worker, WARM_UP_MAX_S, stays, "the worker's warm-up")
                worker.ready = healthy = message[0] == "ready"
            else:
                await self._receive(worker, DRAIN_GRACE_S, stays, "a request whose client left", wall=DRAIN_GRACE_S)
                healthy = True
        except (DeadlineExceeded, WorkerUnavailable, OSError, ValueError):
            healthy = False
        finally:
            self._release(worker, healthy)

    def terminate_now(self) -> None:
        """End every worker at once, without waiting or locking (safe in a signal handler)."""
        self._closed = True
        for worker in list(self._idle) + list(self._busy):
            worker.kill()

    def shutdown(self) -> None:
        """Stop the workers now: running work is ended, waiting requests get 503."""
        self._closed = True
        with self._lock:
            workers, self._idle, self._busy = self._idle + self._busy, [], []
        for worker in workers:
            worker.kill()
        for worker in workers:
            worker.close()
        if workers:
            log.debug("stopped %d heavy workers", len(workers))
