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


LEAK_SCRIPT = '''
import time
import numba
import numpy as np
from flightdyn.core.processes import worker_pool


@numba.njit(parallel=True)
def _total(x):
    s = 0.0
    for i in numba.prange(x.size):
        s += x[i]
    return s


def busy(marker):
    _total(np.ones(1000))  # numba's parallel threads start: a lock is made in this worker
    open(marker, "w").close()
    time.sleep(60)


if __name__ == "__main__":
    import os

    try:
        with worker_pool(1) as pool:
            pool.apply_async(busy, ("started",))
            for _ in range(600):  # until the worker has run the kernel and sleeps
                if os.path.exists("started"):
                    break
                time.sleep(0.1)
            raise RuntimeError("stop")
    except RuntimeError:
        print("stopped")
'''


def test_a_terminated_worker_leaves_no_leaked_semaphore_warning(tmp_path):
    """A worker killed after a numba parallel kernel ran: nothing but the command's own output on stderr
    (numba made a named lock there that the killed worker never unregistered; the resource tracker
    warned "leaked semaphore objects" when the report stopped on a full disk)."""
    import subprocess
    import sys

    script = tmp_path / "leak.py"
    script.write_text(LEAK_SCRIPT)
    proc = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert proc.stdout.strip() == "stopped", proc.stderr[-800:]
    assert "leaked" not in proc.stderr and proc.stderr.strip() == "", proc.stderr[-800:]


def _claim(name):
    import os
    import time

    from flightdyn.core.processes import POOL_FOLDER_ENV, first_in_pool

    time.sleep(0.3)  # both workers hold a job at once
    return first_in_pool(name), os.environ[POOL_FOLDER_ENV]


def test_one_worker_of_a_pool_claims_a_name():
    """The first compile is announced by one worker of a command, not by each (issue 23, item 6)."""
    from flightdyn.core.processes import first_in_pool

    with worker_pool(2) as pool:
        jobs = [pool.apply_async(_claim, ("compiling the grid kernel",)) for _ in range(4)]
        results = [job.get() for job in jobs]
        other = pool.apply_async(_claim, ("compiling the batched RK4",)).get()
    assert sorted(first for first, _ in results) == [False, False, False, True]
    assert other[0] is True  # another name: claimed again
    folders = {folder for _, folder in results}
    assert len(folders) == 1 and not os.path.exists(folders.pop())  # the pool's folder went with it
    assert first_in_pool("compiling the grid kernel")  # outside a pool, always
