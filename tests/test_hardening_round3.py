"""Hardening, round 3 (issue 22): each test is named after the attack it holds against.

Items 4-7 (outputs swapped in whole, concurrent swaps, a full disk) are in ``test_hardening_files.py``.

The items are numbered as in the issue. Where a reproduction needs a real process (a server, a
signal, a full disk), the test runs ``flightdyn`` as one and checks what the system reports
(``/proc``, the files left), not what the program says about itself.
"""

from __future__ import annotations

import json
import re
import socket
import subprocess
import sys
import time
import warnings

import pytest

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient

from flightdyn.cli import serve as serve_cli
from test_hardening_files import default_sigint
from flightdyn.web import create_app
from flightdyn.web.guard import LOOPBACK_HOSTS, Guard

COND = {"aircraft": "A320", "altitude": "8000", "mach": "0.7", "static_margin": "0.2", "mass_coeff": "0.5"}


def _scope(host: str, path: str = "/api/info", headers: dict | None = None) -> dict:
    raw = [(b"host", host.encode())] + [(k.encode(), v.encode()) for k, v in (headers or {}).items()]
    return {"type": "http", "method": "GET", "path": path, "query_string": b"", "headers": raw}


def _http(port: int, target: str, host: str, extra: str = "", timeout: float = 30.0) -> int:
    """The status of one GET of ``target`` on 127.0.0.1:``port`` with ``Host: host``."""
    with socket.create_connection(("127.0.0.1", port), timeout=timeout) as s:
        s.sendall(f"GET {target} HTTP/1.1\r\nHost: {host}\r\n{extra}Connection: close\r\n\r\n".encode())
        data = b""
        while chunk := s.recv(65536):
            data += chunk
    return int(data.split()[1])


# --- item 2: the DNS-rebinding guard holds for every spelling of loopback -----------------------


def _loopback_spellings() -> list[str]:
    names = ["127.0.0.1", "127.1", "0x7f000001", "2130706433", "localhost", "::1"]
    try:
        if serve_cli.bind(socket.gethostname(), 0).getsockname()[0].startswith("127."):
            names.append(socket.gethostname())
    except Exception:  # noqa: BLE001 - the machine's name does not resolve to loopback here
        pass
    return names


@pytest.mark.parametrize("spelling", _loopback_spellings())
def test_host_guard_on_for_every_loopback_spelling(spelling):
    try:
        sock = serve_cli.bind(spelling, 0)
    except Exception as exc:  # noqa: BLE001 - e.g. no IPv6 on this machine
        pytest.skip(f"cannot bind {spelling}: {exc}")
    with sock:
        address, port = sock.getsockname()[:2]
        hosts = serve_cli.guarded_hosts(spelling, address, LOOPBACK_HOSTS)
    assert hosts is not None, f"{spelling} binds {address}, a loopback address: the Host check must stay on"
    guard = Guard(None, allowed_hosts=hosts)
    assert guard.problem(_scope(f"evil.example:{port}"))[0] == 400
    assert guard.problem(_scope(f"127.0.0.1:{port}")) is None
    assert guard.problem(_scope(f"localhost:{port}")) is None


def test_host_guard_off_only_for_a_network_address():
    with serve_cli.bind("0.0.0.0", 0) as sock:
        assert serve_cli.guarded_hosts("0.0.0.0", sock.getsockname()[0], LOOPBACK_HOSTS) is None


@pytest.mark.parametrize("spelling", ["127.1", "0x7f000001"])
def test_served_on_loopback_spelling_refuses_foreign_host(tmp_path, spelling):
    log = open(tmp_path / "serve.log", "w")
    proc = subprocess.Popen([sys.executable, "-m", "flightdyn", "serve", "--host", spelling, "--port", "0",
                             "--heavy-workers", "0"], stdout=subprocess.PIPE, stderr=log, text=True)
    try:
        match = re.search(r":(\d+)/", proc.stdout.readline())
        assert match, (tmp_path / "serve.log").read_text()
        port = int(match.group(1))
        assert _http(port, "/api/aircraft", "evil.example") == 400
        assert _http(port, "/api/aircraft", f"127.0.0.1:{port}") == 200
    finally:
        proc.kill()
        proc.wait(10)
    assert "not a loopback address" not in (tmp_path / "serve.log").read_text()


# --- item 3: cross-site requests are refused on every API route --------------------------------


@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(heavy_workers=0)) as c:
        yield c


def _api_paths() -> list[str]:
    from flightdyn.web.app import ROUTES

    return sorted(ROUTES)


CROSS_SITE = [{"sec-fetch-site": "cross-site"}, {"sec-fetch-site": "same-site"}, {"origin": "http://evil.example"},
              {"origin": "null"}, {"origin": "http://testserver:8051"}, {"origin": "https://testserver"},
              {"sec-fetch-site": "same-origin", "origin": "http://evil.example"}]


@pytest.mark.parametrize("path", _api_paths())
def test_cross_site_request_refused_on_every_api_route(client, path):
    from flightdyn.web import app as webapp

    for headers in CROSS_SITE:
        r = client.get(path, headers=headers)
        assert r.status_code == 403, (headers, r.status_code, r.text[:200])
        message = r.json()["error"]
        assert "cross-site" in message and "\n" not in message
        if webapp.ROUTES[path].post:
            assert client.post(path, json=COND, headers=headers).status_code == 403


def test_same_origin_requests_accepted(client):
    for headers in ({}, {"sec-fetch-site": "same-origin"}, {"sec-fetch-site": "none"},
                    {"origin": "http://testserver", "sec-fetch-site": "same-origin"}, {"origin": "http://TestServer:80"}):
        assert client.get("/api/aircraft", headers=headers).status_code == 200, headers
    assert client.post("/api/trim", json=COND, headers={"origin": "http://testserver"}).status_code == 200
    # the page itself and its files are not API routes: a link from elsewhere may open them
    assert client.get("/", headers={"sec-fetch-site": "cross-site"}).status_code == 200


# --- item 10: a client gone mid-body is one log line; a NUL in a slide's aircraft is a 4xx ------


def test_client_disconnect_mid_body_is_one_log_line(client, caplog):
    import asyncio
    import logging

    app = client.app
    body = json.dumps(COND).encode()
    messages = [{"type": "http.request", "body": body[:10], "more_body": True}, {"type": "http.disconnect"}]
    sent = []

    async def receive():
        return messages.pop(0) if messages else {"type": "http.disconnect"}

    async def send(message):
        sent.append(message)

    scope = _scope("testserver", "/api/modes") | {
        "method": "POST", "scheme": "http", "http_version": "1.1", "root_path": "", "raw_path": b"/api/modes",
        "server": ("testserver", 80), "client": ("127.0.0.1", 5000), "app": app,
        "headers": [(b"host", b"testserver"), (b"content-type", b"application/json"),
                    (b"content-length", str(len(body)).encode())]}
    with caplog.at_level(logging.INFO):
        asyncio.run(app(scope, receive, send))  # raised ClientDisconnect before the fix
    records = [r for r in caplog.records if r.levelno >= logging.WARNING or r.exc_info]
    assert len(records) == 1 and records[0].exc_info is None, [r.getMessage() for r in caplog.records]
    assert "\n" not in records[0].getMessage()


@pytest.mark.parametrize("name", ["\x00.toml", "%00.toml", "a\x00", "\x1b[31m"])
def test_slides_bad_aircraft_name_is_4xx(name):
    with TestClient(create_app(heavy_workers=0), raise_server_exceptions=False) as c:
        r = c.get("/api/slides", params={"aircraft": name})
    assert 400 <= r.status_code < 500, (r.status_code, r.text[:200])
    assert "\n" not in r.json()["error"]


# --- item 11: an envelope's size is counted in the server, before it waits for a worker ---------


def test_envelope_size_refused_before_queueing(monkeypatch):
    with TestClient(create_app(heavy_workers=0), raise_server_exceptions=False) as c:
        heavy = c.app.state.heavy

        async def queued(*args, **kwargs):
            raise AssertionError("the envelope was queued for a worker before its size was checked")

        from flightdyn.web.app import WARM

        assert WARM.wait(60)  # the light routes' warm-up, in a thread of the server, is over
        monkeypatch.setattr(heavy, "count", 1)
        monkeypatch.setattr(heavy, "run", queued)
        body = {"aircraft": "A320", "static_margin": 0.2, "mass_coeff": 0.5, "mach": "0.7",
                "altitude": ",".join(["0:11000:0.5"] * 50)}  # 50 ranges of 22 001 values
        start = time.perf_counter()
        r = c.post("/api/envelope", json=body)
        assert time.perf_counter() - start < 1.0
        assert r.status_code == 422, r.text[:200]
        assert r.json()["error"].startswith("the envelope has 22001 or more points")


# --- item 9: slowloris: read timeouts, a connection cap below the descriptor limit, quiet accept ----


@pytest.fixture
def live_server():
    """A started uvicorn server of the explorer in a thread, configured as ``flightdyn serve`` does.

    Yields a function ``start(**settings) -> (port, server)``; short timeouts make the test fast.
    """
    import threading

    from flightdyn.web import server as web_server

    running = []

    def start(**settings):
        sock = serve_cli.bind("127.0.0.1", 0)
        config = web_server.server_config(create_app(heavy_workers=0), log_level="warning", **settings)
        server = web_server.make_server(config)
        thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
        thread.start()
        running.append((server, thread, sock))
        for _ in range(200):
            if server.started:
                break
            time.sleep(0.02)
        return sock.getsockname()[1], server

    yield start
    for server, thread, sock in running:
        server.should_exit = True
        thread.join(10)
        sock.close()


def _closed_by_server(s: socket.socket, within: float) -> bool:
    s.settimeout(within)
    try:
        while s.recv(4096):
            pass
        return True
    except (TimeoutError, socket.timeout):
        return False
    except ConnectionResetError:
        return True


def test_slow_heads_and_bodies_are_closed(live_server):
    port, _ = live_server(header_timeout_s=0.5, body_timeout_s=1.0)
    head = socket.create_connection(("127.0.0.1", port))
    head.sendall(b"GET /api/info HTTP/1.1\r\nHost: 127.0.0.1\r\nX-a: ")  # never ends its headers
    body = socket.create_connection(("127.0.0.1", port))
    body.sendall(b"POST /api/trim HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                 b"Content-Length: 1000\r\n\r\n{\"a")  # never ends its body
    silent = socket.create_connection(("127.0.0.1", port))  # sends nothing at all
    try:
        assert _closed_by_server(head, 5.0) and _closed_by_server(body, 5.0) and _closed_by_server(silent, 5.0)
        assert _http(port, "/api/info", f"127.0.0.1:{port}") == 200  # a prompt request is served
    finally:
        for s in (head, body, silent):
            s.close()


def test_connections_capped_oldest_idle_closed(live_server):
    port, server = live_server(max_connections=8, header_timeout_s=60, body_timeout_s=60)
    idle = [socket.create_connection(("127.0.0.1", port)) for _ in range(20)]
    try:
        for s in idle:
            s.sendall(b"GET / HTTP/1.1\r\n")
        time.sleep(0.5)
        assert len(server.server_state.connections) <= 8
        assert _http(port, "/api/info", f"127.0.0.1:{port}", timeout=5) == 200  # an idle one made room
        assert sum(_closed_by_server(s, 0.05) for s in idle) >= 12
    finally:
        for s in idle:
            s.close()


def test_connection_cap_below_descriptor_limit():
    from flightdyn.web.server import connection_cap

    for limit in (64, 256, 1024, 4096, 1 << 20):
        assert 0 < connection_cap(limit) < limit - 32


def test_accept_errors_logged_at_most_once_per_interval(caplog):
    import asyncio
    import errno
    import logging

    from flightdyn.web.server import quiet_accept_errors

    handler = quiet_accept_errors(interval_s=60.0)
    loop = asyncio.new_event_loop()
    try:
        with caplog.at_level(logging.WARNING):
            for _ in range(1000):
                handler(loop, {"message": "socket.accept() out of system resource",
                               "exception": OSError(errno.EMFILE, "Too many open files")})
    finally:
        loop.close()
    lines = [r for r in caplog.records if "open files" in r.getMessage() or "accept" in r.getMessage()]
    assert len(lines) == 1 and lines[0].exc_info is None and "\n" not in lines[0].getMessage()


@pytest.mark.slow
def test_slowloris_with_a_small_descriptor_limit(tmp_path):
    import resource

    def small_limit():
        resource.setrlimit(resource.RLIMIT_NOFILE, (256, 256))

    log = open(tmp_path / "serve.log", "w")
    proc = subprocess.Popen([sys.executable, "-m", "flightdyn", "serve", "--port", "0", "--heavy-workers", "0"],
                            stdout=subprocess.PIPE, stderr=log, text=True, preexec_fn=small_limit)
    held = []
    try:
        port = int(re.search(r":(\d+)/", proc.stdout.readline()).group(1))
        for _ in range(400):  # more idle connections than the server has descriptors
            s = socket.create_connection(("127.0.0.1", port))
            s.sendall(b"GET /api/info HTTP/1.1\r\nHost: 127.0.0.1\r\n")
            held.append(s)
        start = time.monotonic()
        assert _http(port, "/api/info", f"127.0.0.1:{port}", timeout=10) == 200
        assert time.monotonic() - start < 5
    finally:
        for s in held:
            s.close()
        proc.kill()
        proc.wait(10)
    text = (tmp_path / "serve.log").read_text()
    assert "Traceback" not in text and len(text) < 5000, text[:2000]
    assert "Too many open files" not in text  # the accept burst stays within the descriptors the cap leaves


# --- item 8: LibreOffice never outlives an interruption; its temporary folders go with it ----------


def _processes_mentioning(marker: str) -> list[int]:
    """Live processes (not zombies) whose command line holds ``marker``."""
    import os

    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == os.getpid():
            continue
        try:
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                cmdline = f.read().decode("utf-8", "replace")
            with open(f"/proc/{entry}/stat") as f:
                state = f.read().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if marker in cmdline and state != "Z":
            found.append(int(entry))
    return found


def _wait_for(predicate, timeout: float, step: float = 0.2):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        time.sleep(step)
    return predicate()


def _office_pipes() -> set[str]:
    """LibreOffice's single-instance sockets in /tmp (it makes them there whatever TMPDIR says)."""
    import glob

    return set(glob.glob("/tmp/OSL_PIPE_*"))


needs_soffice = pytest.mark.skipif(__import__("shutil").which("soffice") is None,
                                   reason="LibreOffice (soffice) is not installed: apt-get install libreoffice-impress")


@needs_soffice
@pytest.mark.slow
@pytest.mark.parametrize("sig", ["SIGTERM", "SIGINT"])
def test_slides_interrupted_leaves_no_soffice_and_no_temp(tmp_path, sig):
    import os
    import signal

    from flightdyn.slides.pdf import office_pipe

    temp = tmp_path / "tmp"
    temp.mkdir()
    pipes = _office_pipes()
    env = dict(os.environ, TMPDIR=str(temp))
    proc = subprocess.Popen([sys.executable, "-m", "flightdyn", "slides", "--aircraft", "A320", "--out",
                             str(tmp_path / "out")], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True, start_new_session=True, preexec_fn=default_sigint)
    try:
        assert _wait_for(lambda: [p for p in _processes_mentioning(str(temp)) if p != proc.pid], 120), \
            "LibreOffice never started"
        time.sleep(1.0)
        profiles = {p for p in _running_profiles() if str(p).startswith(str(temp))}
        proc.send_signal(getattr(signal, sig))
        proc.wait(30)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode in (130, 143), proc.stderr.read()[-500:]
    _wait_for(lambda: not _processes_mentioning(str(temp)), 10)
    assert _processes_mentioning(str(temp)) == [], "soffice outlived the command"
    assert sorted(p.name for p in temp.iterdir()) == [], "temporary files were left"
    # its own pipe (named by its profile): another test's LibreOffice may be running beside it
    assert not any(office_pipe(profile).exists() for profile in profiles), "LibreOffice's pipe was left in /tmp"
    assert _stray_pipes(pipes) == set()


def _stray_pipes(before: set) -> set:
    """LibreOffice's pipes made since ``before`` whose LibreOffice no longer runs, once settled: another test's
    LibreOffice may be starting or ending beside this one (its killer removes its pipe a moment after the process
    is gone), so a pipe counts as stray only if it stays without a running LibreOffice for 10 s."""
    from flightdyn.slides.pdf import office_pipe

    def stray():
        return _office_pipes() - before - {str(office_pipe(p)) for p in _running_profiles()}

    _wait_for(lambda: not stray(), 10)
    return stray()


def _running_profiles() -> set:
    """The profile folders of the LibreOffice processes running now (their ``-env:UserInstallation``)."""
    import os
    from pathlib import Path
    from urllib.parse import unquote, urlparse

    found = set()
    for entry in os.listdir("/proc"):
        try:
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                args = f.read().decode("utf-8", "replace").split("\0")
        except OSError:
            continue
        found |= {Path(unquote(urlparse(a.split("=", 1)[1]).path)) for a in args if a.startswith("-env:UserInstallation=")}
    return found


INTERRUPTED_IN_EXEC = """
import sys
import flightdyn.cli as cli
cli._run = lambda argv: exec("raise KeyboardInterrupt")  # as when Ctrl-C lands while a dataclass is made
sys.exit(cli.main())
"""


def test_ctrl_c_during_an_exec_still_exits_130_under_python_m(tmp_path):
    """Ctrl-C that lands in an ``exec`` of a string (a dataclass being made) is one line and status 130
    under ``python -m``, as anywhere else: CPython would otherwise end the process by SIGINT (-2)."""
    (tmp_path / "interrupted_in_exec.py").write_text(INTERRUPTED_IN_EXEC, encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "interrupted_in_exec"], cwd=tmp_path, capture_output=True, text=True,
                          timeout=60)
    assert (proc.returncode, proc.stderr) == (130, "flightdyn: interrupted\n")


INTERRUPTED_INSIDE = """
import os
import signal
import sys
import time
import flightdyn.cli as cli

def wrapped():
    try:
        os.kill(os.getpid(), signal.{signal})  # a real signal, through the handlers the command line set
        time.sleep(5)
    except KeyboardInterrupt as exc:
        if {chained}:
            raise {wrapper}({message!r}) from exc
    raise {wrapper}({message!r})  # the extension lost the chain (as CI once saw)

cli.transliterate_stdout = wrapped  # the first thing the command line does
sys.exit(cli.main())
"""


@pytest.mark.parametrize("chained", [True, False], ids=["chained", "chain-lost"])
@pytest.mark.parametrize(("signal", "wrapper", "message", "said", "status"), [
    ("SIGINT", "ImportError", "initialization failed", "interrupted", 130),  # a pybind11 module's init
    ("SIGINT", "RuntimeError", "Error calling __set_name__", "interrupted", 130),  # a class being made
    ("SIGTERM", "ImportError", "initialization failed", "terminated", 143),
])
def test_signal_wrapped_by_the_interpreter_is_still_an_interruption(tmp_path, signal, wrapper, message, said, status,
                                                                    chained):
    """Ctrl-C or SIGTERM that lands inside a compiled module's initialisation comes out as an ImportError,
    caused by it or not (CI printed « failure: ImportError: initialization failed », then the interpreter
    aborted while finalising, status -6): it is the interruption, one line and its status."""
    script = INTERRUPTED_INSIDE.format(signal=signal, wrapper=wrapper, message=message, chained=chained)
    (tmp_path / "interrupted_inside.py").write_text(script, encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "interrupted_inside"], cwd=tmp_path, capture_output=True, text=True,
                          timeout=60, preexec_fn=default_sigint)
    assert (proc.returncode, proc.stderr) == (status, f"flightdyn: {said}\n")


def _temp_leftovers(temp) -> list[str]:
    import os

    found = []
    for folder, dirs, files in os.walk(temp):  # folders vanish while it walks: os.walk ignores them
        found += [os.path.join(folder, n) for n in dirs + files
                  if n.startswith(("flightdyn-slides-", "flightdyn-soffice-", "lu"))]
    return sorted(found)


@needs_soffice
@pytest.mark.slow
@pytest.mark.parametrize("interruption", ["disconnect", "SIGTERM"])
def test_web_slides_pdf_interrupted_leaves_no_soffice_and_no_temp(tmp_path, interruption):
    import os
    import signal

    from flightdyn.slides.pdf import office_pipe

    temp = tmp_path / "tmp"
    temp.mkdir()
    pipes = _office_pipes()
    log = open(tmp_path / "serve.log", "w")
    proc = subprocess.Popen([sys.executable, "-m", "flightdyn", "serve", "--port", "0", "--heavy-workers", "1"],
                            env=dict(os.environ, TMPDIR=str(temp)), stdout=subprocess.PIPE, stderr=log, text=True)
    try:
        port = int(re.search(r":(\d+)/", proc.stdout.readline()).group(1))
        client = socket.create_connection(("127.0.0.1", port))
        client.sendall(f"GET /api/slides?format=pdf HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n".encode())
        assert _wait_for(lambda: [p for p in _processes_mentioning("soffice") if p in _processes_mentioning(str(temp))],
                         180), "LibreOffice never started"
        time.sleep(1.0)
        profiles = {p for p in _running_profiles() if str(p).startswith(str(temp))}
        if interruption == "disconnect":
            client.close()
            _wait_for(lambda: not _processes_mentioning(str(temp) + "/flightdyn-soffice"), 15)
        else:
            proc.send_signal(signal.SIGTERM)
            proc.wait(30)
            client.close()
        _wait_for(lambda: not _processes_mentioning(str(temp) + "/flightdyn-soffice"), 10)
        assert _processes_mentioning(str(temp) + "/flightdyn-soffice") == [], "soffice outlived its request"
        _wait_for(lambda: not _temp_leftovers(temp), 10)
        assert _temp_leftovers(temp) == []
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(10)
    if interruption == "SIGTERM":
        assert sorted(p.name for p in temp.iterdir()) == []
    assert not any(office_pipe(profile).exists() for profile in profiles), "LibreOffice's pipe was left in /tmp"
    assert _stray_pipes(pipes) == set()
    assert "Traceback" not in (tmp_path / "serve.log").read_text()


# --- item 12: no writable numba cache folder: a fallback under the temp folder, one line -----------

NO_CACHE_FOLDER = """
import sys
import numba.core.caching as caching
for name in ("UserProvidedCacheLocator", "InTreeCacheLocator", "UserWideCacheLocator"):  # read-only package, HOME
    setattr(getattr(caching, name), "from_function", classmethod(lambda cls, py_func, py_file: None))
from flightdyn.cli import main
sys.exit(main(sys.argv[1:]))
"""


@pytest.mark.slow
def test_no_numba_cache_folder_falls_back_with_one_line(tmp_path):
    import os

    env = dict(os.environ, TMPDIR=str(tmp_path))
    env.pop("NUMBA_CACHE_DIR", None)
    proc = subprocess.run([sys.executable, "-c", NO_CACHE_FOLDER, "sweep", "--aircraft", "A320", "--altitude", "8000",
                           "--mach", "0.7", "--json"], env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-600:]
    assert proc.stderr.count("\n") == 1 and "compile" in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
    assert json.loads(proc.stdout)["points"][0]["status"] == "ok"
    caches = [p for p in tmp_path.iterdir() if p.name.startswith("flightdyn-numba-")]
    assert len(caches) == 1 and any(caches[0].rglob("*.nbi")), "the fallback cache folder holds the compiled code"


# --- item 13: text from files is shown literally in figures; no glyph warning reaches the user -----

HOSTILE_FULL_NAMES = ["$\\frac{}{}$", "a $x^{ $ b", "$x$ and \\$y", "✈ 飛行機 😀"]


def _figure_texts(fig):
    from matplotlib.axis import Axis
    from matplotlib.text import Text

    ticks = {id(t) for ax in fig.axes for axis in (ax.xaxis, ax.yaxis) for t in axis.get_ticklabels(which="both")}
    ticks |= {id(ax.xaxis.get_offset_text()) for ax in fig.axes} | {id(ax.yaxis.get_offset_text()) for ax in fig.axes}
    del Axis
    return [t for t in fig.findobj(Text) if id(t) not in ticks and t.get_text()]


@pytest.mark.parametrize("full_name", HOSTILE_FULL_NAMES)
def test_full_name_shown_literally_in_figures(full_name, tmp_path):
    import dataclasses

    import flightdyn as fd
    from flightdyn.plotting.style import save
    from flightdyn.studies import session1

    ac = dataclasses.replace(fd.get_aircraft("A320"), full_name=full_name)
    study = session1.session1(ac)[0]
    fig = study.plot(lang="en")
    shown = [t for t in _figure_texts(fig) if "Maximum thrust vs Mach" in t.get_text()]
    assert shown, "the full name is in the figure"
    for text in shown:
        rendered, math = text._preprocess_math(text.get_text())
        assert not math and full_name in rendered, (text.get_text(), rendered, math)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a parse error or a missing-glyph UserWarning fails here
        save(fig, tmp_path / "f", formats=("png", "svg"))


# Every report figure with a hostile full name: tests/test_figures_text.py::test_every_figure_is_readable[fr]
# (the same drawing checks its geometry and language).


# --- item 15: an output encoding that is not UTF-8, a closed standard output ----------------------

ENCODED_COMMANDS = [["turn", "--speed", "180kt", "--bank", "27"], ["turn", "--table", "radius"],
                    ["modes", "--aircraft", "A320", "--altitude", "8000", "--mach", "0.7", "--static-margin", "0.2",
                     "--mass-coeff", "0.5"], ["aircraft"]]


@pytest.mark.parametrize("encoding", ["latin-1", "ascii"])
@pytest.mark.parametrize("argv", ENCODED_COMMANDS, ids=lambda a: " ".join(a[:2]))
def test_non_utf8_output_is_transliterated_whole(argv, encoding):
    import os

    utf8 = subprocess.run([sys.executable, "-m", "flightdyn", *argv], capture_output=True, timeout=120,
                          env=dict(os.environ, PYTHONIOENCODING="utf-8"))
    proc = subprocess.run([sys.executable, "-m", "flightdyn", *argv], capture_output=True, timeout=120,
                          env=dict(os.environ, PYTHONIOENCODING=encoding))
    assert proc.returncode == 0, proc.stderr.decode()[-300:]
    assert proc.stderr == b""
    text = proc.stdout.decode(encoding)  # all of it in the terminal's encoding
    assert text.count("\n") == utf8.stdout.decode().count("\n")  # nothing cut half-way
    if encoding == "ascii" and argv[0] == "turn" and len(argv) > 3:
        assert "phi" in text or "bank" in text


def test_closed_stdout_is_one_line_exit_1():
    proc = subprocess.run(["bash", "-c", f"'{sys.executable}' -m flightdyn aircraft --json >&-"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 1, proc.stderr
    assert proc.stderr.count("\n") == 1 and "standard output" in proc.stderr and "Traceback" not in proc.stderr


# --- item 16: a distribution's or a step's bad parameter is exit 2, named, with its allowed range --

MC = ["montecarlo", "--aircraft", "A320", "--altitude", "8000", "--mach", "0.7", "--runs", "3", "--quiet"]


@pytest.mark.parametrize("extra, names", [
    (["--static-margin", "uniform(-1e308,1e308)"], ("high - low", "static_margin")),
    (["--static-margin", "lognormal(0,1e3)"], ("sigma = 1000", "below")),
    (["--static-margin", "lognormal(0,1e200)"], ("sigma", "below")),
    (["--static-margin", "lognormal(800,1)"], ("mu = 800", "below")),
    (["--dt", "nan"], ("--dt", "not a number")),
    (["--duration", "nan"], ("--duration", "not a number")),
    (["--dt", "1e400"], ("--dt", "too large")),
    (["--mass-coeff", "normal(nan,1)"], ("mass_coeff", "mu", "not a number")),
    (["--wind-shear", "uniform(0,nan)"], ("w_h", "high", "not a number")),
])
def test_montecarlo_bad_parameter_named_exit_2(capsys, extra, names):
    from flightdyn.cli import main

    assert main(MC + extra) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    for name in names:
        assert name in err, (name, err)
    if "--dt" in extra:
        assert "duration 'nan'" not in err and "integration step" in err  # --dt is not called "duration"
    if "lognormal(0,1e3)" in extra:
        assert "mu below" not in err  # sigma is the culprit, not mu


# --- item 17: stand-alone figures are reproducible byte for byte ---------------------------------


STANDALONE_FIGURES = [["turn", "--error-map", "{}.svg"], ["turn", "--error-map", "{}.pdf"],
                      ["turn", "--error-map", "{}.png"], ["turn", "--aircraft", "A320", "--chart", "{}.svg"]]
# Each process runs the four commands through the CLI's main (one interpreter start for four figures).
STANDALONE_RUN = """
import sys
from flightdyn.cli import main
for i, argv in enumerate(%r):
    assert main([a.format(sys.argv[1] + str(i)) for a in argv]) == 0, argv
"""


@pytest.mark.slow
def test_standalone_figures_are_reproducible(tmp_path):
    """The error map in each format and a turn chart, written by two processes a second apart: the same bytes."""
    outputs = []
    for run in range(2):
        target = str(tmp_path / f"run{run}-")
        proc = subprocess.run([sys.executable, "-c", STANDALONE_RUN % (STANDALONE_FIGURES,), target],
                              capture_output=True, text=True, timeout=300)
        assert proc.returncode == 0, proc.stderr[-300:]
        outputs.append([(tmp_path / f"run{run}-{i}{argv[-1][-4:]}").read_bytes() for i, argv in enumerate(STANDALONE_FIGURES)])
        if run == 0:
            time.sleep(1.1)  # a date to the second would differ
    for argv, first, second in zip(STANDALONE_FIGURES, *outputs):
        assert first == second, argv


@pytest.mark.parametrize("suffix", [".svg", ".pdf"])
def test_montecarlo_figure_is_reproducible(tmp_path, small_monte_carlo, suffix):
    from flightdyn.plotting.montecarlo import monte_carlo_figure

    blobs = []
    for run in range(2):
        path = tmp_path / f"mc{run}{suffix}"
        monte_carlo_figure(small_monte_carlo, path=path)
        blobs.append(path.read_bytes())
        if run == 0:
            time.sleep(1.1)
    assert blobs[0] == blobs[1]
