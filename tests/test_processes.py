"""Worker pools: a worker that dies fails its job (no endless wait); an error stops every worker."""

import os
import signal
import time

import pytest

from flightdyn.core.processes import WorkerDied, worker_pool


def _die(_):
    os.kill(os.getpid(), signal.SIGKILL)  # as the out-of-memory killer would


def _slow(seconds):
    time.sleep(seconds)
    return os.getpid()


def test_a_dead_worker_fails_its_job_instead_of_hanging():
    """multiprocessing.Pool replaces a killed worker and waits forever for its job; ours says so."""
    start = time.monotonic()
    with pytest.raises(WorkerDied, match="ended without an answer \\(signal SIGKILL\\)"):
        with worker_pool(1) as pool:
            pool.apply_async(_die, (0,)).get()
    assert time.monotonic() - start < 60


def test_an_error_terminates_the_workers():
    pids = []
    with pytest.raises(RuntimeError):
        with worker_pool(2) as pool:
            jobs = [pool.apply_async(_slow, (0.2,)) for _ in range(2)]
            pids = [j.get() for j in jobs]
            pool.apply_async(_slow, (30,))
            raise RuntimeError("stop")
    for pid in pids:  # the workers are gone (terminated and joined, not left running the 30 s job)
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)
