"""The web server under hostile input and signals (issue 9, items 4-9).

Each test is named after what it protects. The values checked are obtained independently: a
range's size by exact rational arithmetic, closed-loop poles by ``numpy.linalg.eigvals``, the
state of processes from ``/proc``. The signal and disconnect tests run ``flightdyn serve`` as a
real process and send it the real signal (or close a real socket).
"""

from __future__ import annotations

import json
import math
import re
import signal
import socket
import subprocess
import sys
import threading
import time
import tracemalloc
import warnings
from fractions import Fraction

import numpy as np
import pytest

import flightdyn as fd

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient

from flightdyn.web import app as webapp
from flightdyn.web import create_app, parsing

COND = {"aircraft": "A320", "altitude": "8000", "mach": "0.7", "static_margin": "0.2", "mass_coeff": "0.5"}
POST_ROUTES = ["/api/trim", "/api/modes", "/api/handling", "/api/simulate", "/api/feedback", "/api/envelope"]
#: A request that computes for seconds in a fresh worker: a deck (its studies are not part of the warm-up), for
#: the A319 (no other test of this module asks for its deck). The simulation above became too quick for that
#: (0.7 s since simulate's right-hand side is compiled).
SLOW_PARAMS = {"aircraft": "A319", "story": "static-margin", "lang": "fr", "format": "pptx"}
SLOW_QUERY = "/api/slides?" + "&".join(f"{k}={v}" for k, v in SLOW_PARAMS.items())


#: Heavy workers of the test client (tests/conftest.py): 1 worker process, as served.
WEB_HEAVY_WORKERS = 1


def one_line_error(r, status):
    assert r.status_code == status, (r.status_code, r.text[:300])
    message = r.json()["error"]
    assert message and "\n" not in message and "Traceback" not in message
    return message


def alive(pid: int) -> bool:
    """True while ``pid`` is a live process (not gone, not a zombie)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def children(pid: int) -> list[int]:
    out = subprocess.run(["ps", "-o", "pid=", "--ppid", str(pid)], capture_output=True, text=True).stdout
    return [int(x) for x in out.split()]


# --- item 4: request parsing errors are 4xx with one line --------------------------------------


@pytest.mark.parametrize("route", POST_ROUTES)
def test_deep_json_is_4xx(client, route):
    for opening, closing, depth in (("[", "]", 30000), ('{"a":', "}", 10000)):  # beyond the recursion limit
        body = '{"aircraft": ' + opening * depth + "1" + closing * depth + "}"
        message = one_line_error(client.post(route, content=body, headers={"content-type": "application/json"}), 400)
        assert f"nested more than {parsing.MAX_JSON_DEPTH} levels" in message
    shallow = COND | {"aircraft": [[["A320"]]]}  # within the depth limit: the parameter's own 422
    assert "must be a name or an aircraft record" in one_line_error(client.post(route, json=shallow), 422)


@pytest.mark.parametrize("route", POST_ROUTES)
def test_long_integer_literal_is_4xx(client, route):
    body = json.dumps(COND).replace('"8000"', "9" * 5000)
    message = one_line_error(client.post(route, content=body, headers={"content-type": "application/json"}), 400)
    assert "integer of 5000 digits" in message and f"at most {parsing.MAX_INTEGER_DIGITS}" in message


def test_json_depth_is_counted_without_recursion():
    assert parsing.parse_json_body(b'{"a": ' + b"[" * 15 + b"]" * 15 + b"}") == {"a": [[[[[[[[[[[[[[[]]]]]]]]]]]]]]]}
    with pytest.raises(parsing.BadRequest, match="nested more than 16"):
        parsing.parse_json_body(b'{"a": ' + b"[" * 16 + b"]" * 16 + b"}")


def test_power_in_a_value_is_refused_before_parsing(client):
    # the unit parser would compute 9**(9**9) digit by digit, holding the light route's thread
    message = one_line_error(client.get("/api/trim", params=COND | {"altitude": "9**9**9"}), 422)
    assert message.startswith("altitude '9**9**9': powers (** or ^) are not accepted")


def test_long_value_is_refused_before_parsing(client):
    nested = "(" * 150 + "8000" + ")" * 150  # the unit parser takes ~0.4 s per 300 parentheses
    message = one_line_error(client.get("/api/trim", params=COND | {"altitude": nested}), 422)
    assert f"has {len(nested)} characters; at most {parsing.MAX_VALUE_CHARS} are allowed" in message
    envelope = {"aircraft": "A320", "static_margin": 0.2, "mass_coeff": 0.5, "altitude": "8000," + nested}
    assert "characters" in one_line_error(client.post("/api/envelope", json=envelope), 422)


# --- item 5: the size of a request is known before any list is built ---------------------------


def _never_build(monkeypatch):
    from flightdyn.web import parsing as web_parsing

    def refuse(*args, **kwargs):
        raise AssertionError("a list was built before its size was checked")

    monkeypatch.setattr(web_parsing, "parse_values", refuse)


def test_turn_table_ranges_refused_before_building(client, monkeypatch):
    per_range = math.floor(Fraction(89 - 1) / Fraction("0.00089")) + 1  # values k with 1 + k·0.00089 <= 89
    query = "table=radius&banks=" + ",".join(["1:89:0.00089"] * 312)
    assert len(query) < parsing.MAX_QUERY_BYTES
    _never_build(monkeypatch)
    tracemalloc.start()
    try:
        message = one_line_error(client.get("/api/turn?" + query), 422)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert message == f"banks has {per_range} or more values; at most {webapp.TABLE_MAX_AXIS} are allowed"
    assert peak < 20e6  # the 312 ranges stand for 3e7 values: as floats alone 250 MB
    one = one_line_error(client.get("/api/turn", params={"table": "rate", "speeds": "100:500:2kt"}), 422)
    assert one == f"speeds has 201 values; at most {webapp.TABLE_MAX_AXIS} are allowed"


def test_envelope_ranges_refused_before_building(client, monkeypatch):
    _never_build(monkeypatch)
    body = {"aircraft": "A320", "static_margin": 0.2, "mass_coeff": 0.5, "mach": "0.3:0.85:0.025",
            "altitude": ",".join(["0:11000:0.12"] * 500)}
    message = one_line_error(client.post("/api/envelope", json=body), 422)
    per_range = math.floor(Fraction(11000) / Fraction("0.12")) + 1
    assert message.startswith(f"the envelope has {per_range * 23} or more points ({per_range} altitudes x 23 Mach")


def test_turn_table_speed_ranges_work(client):
    doc = client.get("/api/turn", params={"table": "radius", "speeds": "120:160:20kt", "banks": "30"}).json()
    assert doc["speeds_kt"] == pytest.approx([120, 140, 160], rel=1e-12)
    assert doc["exact"][0][0] == pytest.approx(fd.level_turn_aviation(speed_kt=120, bank_deg=30).radius / 1852, rel=1e-9)


# --- item 6: bounded cost of heavy requests ----------------------------------------------------


@pytest.mark.parametrize("gains", ["0,0,0,-1000", "1e6,0,0,0", "0,1e6,0,0"])
def test_feedback_gains_bounded_by_closed_loop_poles(client, gains):
    k = np.array([float(v) for v in gains.split(",")])
    lin = fd.linearize(fd.trim("A320", altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5))
    fastest = np.abs(np.linalg.eigvals(lin.A4 - lin.B4[:, :1] @ k[None, :])).max()
    assert fastest > webapp.POLE_MAX_RADPS
    message = one_line_error(client.get("/api/simulate", params=COND | {"feedback": gains, "duration": "600"}), 422)
    assert f"closed-loop pole of {fastest:.3g} rad/s" in message and "at most 50 rad/s" in message
    design = one_line_error(client.get("/api/feedback", params=COND | {"sp_wn": "200"}), 422)
    assert "closed-loop pole" in design


def test_heavy_deadline_is_504_and_worker_replaced():
    with TestClient(create_app(heavy_workers=1, heavy_deadline=0.5)) as c:
        heavy = c.app.state.heavy
        assert c.get("/api/simulate", params=COND | {"duration": "2"}).status_code == 200
        before = heavy.pids
        r = c.get("/api/slides", params=SLOW_PARAMS)
        message = one_line_error(r, 504)
        assert "took more than 0.5 s of computation" in message and "it was stopped" in message
        assert not alive(before[0])  # the worker that computed it was ended ...
        assert heavy.pids != before  # ... and replaced
        assert c.get("/api/simulate", params=COND | {"duration": "2"}).status_code == 200


# --- item 8: light routes never wait for heavy ones ---------------------------------------------


def test_light_routes_do_not_queue_behind_heavy(client):
    heavy = client.app.state.heavy
    done = threading.Event()

    def slow():
        client.get("/api/slides", params=SLOW_PARAMS)
        done.set()

    thread = threading.Thread(target=slow, daemon=True)
    thread.start()
    for _ in range(200):  # until the worker has the request
        if heavy._busy:
            break
        time.sleep(0.02)
    assert heavy._busy
    for _ in range(5):
        assert client.get("/api/modes", params=COND).status_code == 200
        assert client.get("/api/turn", params={"speed": "180kt", "bank": "27"}).status_code == 200
    assert not done.is_set()  # the light answers came while the heavy request was still computing
    thread.join(60)


# --- item 9: Host header and media type --------------------------------------------------------


@pytest.mark.parametrize("host", ["127.0.0.1:18810@evil.example", "127.0.0.1@evil.example", "localhost/evil",
                                  "127.0.0.1:8050:1", "127.0.0.1:99999", "user@127.0.0.1", "127.0.0.1 evil.example",
                                  "[::1]x", "evil.example"])
def test_host_with_userinfo_refused(client, host):
    message = one_line_error(client.get("/api/info", headers={"host": host}), 400)
    assert "Host" in message or "not served here" in message


def test_host_forms_accepted(client):
    for host in ("127.0.0.1", "127.0.0.1:8050", "LOCALHOST:1", "[::1]:8050", "[::1]"):
        assert client.get("/api/info", headers={"host": host}).status_code == 200, host
    with TestClient(create_app(allowed_hosts=None, heavy_workers=0)) as open_app:
        assert open_app.get("/api/aircraft", headers={"host": "192.0.2.1:80"}).status_code == 200
        assert open_app.get("/api/aircraft", headers={"host": "192.0.2.1:80@x"}).status_code == 400


@pytest.mark.parametrize("content_type", ["text/plain", "application/x-www-form-urlencoded", "multipart/form-data",
                                          None, "application/jsonx", "text/json"])
def test_post_requires_json_media_type(client, content_type):
    headers = {} if content_type is None else {"content-type": content_type}
    r = client.post("/api/modes", content=json.dumps(COND), headers=headers)
    assert "must be application/json" in one_line_error(r, 415)


def test_post_with_json_charset_accepted(client):
    r = client.post("/api/modes", content=json.dumps(COND), headers={"content-type": "Application/JSON; charset=utf-8"})
    assert r.status_code == 200 and r.json()["status"] == "ok"


# --- items 6 and 7 with a real server process ----------------------------------------------------


def serve(tmp_path):
    """``flightdyn serve --port 0 --heavy-workers 1`` as a process, warmed up: (process, port, worker pid)."""
    log = open(tmp_path / "serve.log", "w")
    proc = subprocess.Popen([sys.executable, "-m", "flightdyn", "serve", "--port", "0", "--heavy-workers", "1"],
                            stdout=subprocess.PIPE, stderr=log, text=True)
    match = re.search(r"http://127\.0\.0\.1:(\d+)/", proc.stdout.readline())
    assert match, (tmp_path / "serve.log").read_text()
    port = int(match.group(1))
    for _ in range(600):
        if json.loads(http_get(port, "/api/info")[1] or "{}").get("warm"):
            break
        time.sleep(0.1)
    workers = [pid for pid in children(proc.pid) if "spawn_main" in open(f"/proc/{pid}/cmdline").read()]
    assert len(workers) == 1
    return proc, port, workers[0]


def http_get(port: int, target: str, timeout: float = 60.0) -> tuple[int, str]:
    with socket.create_connection(("127.0.0.1", port), timeout=timeout) as s:
        s.sendall(f"GET {target} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nConnection: close\r\n\r\n".encode())
        data = b""
        while chunk := s.recv(65536):
            data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    return (int(head.split()[1]) if head else 0), body.decode("utf-8", "replace")




@pytest.mark.slow
def test_disconnect_stops_the_work(tmp_path):
    proc, port, worker = serve(tmp_path)
    try:
        s = socket.create_connection(("127.0.0.1", port))
        s.sendall(f"GET {SLOW_QUERY} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n".encode())
        time.sleep(1.0)
        s.close()  # the page navigated away
        for _ in range(100):
            if not alive(worker):
                break
            time.sleep(0.1)
        assert not alive(worker)  # its computation was stopped with it
        assert http_get(port, "/api/simulate?" + "&".join(f"{k}={v}" for k, v in COND.items()) + "&duration=2")[0] == 200
    finally:
        proc.kill()
        proc.wait(10)


@pytest.mark.slow
def test_sigterm_exits_without_orphans(tmp_path):
    proc, port, worker = serve(tmp_path)
    answer = {}
    thread = threading.Thread(target=lambda: answer.update(r=http_get(port, SLOW_QUERY)), daemon=True)
    thread.start()
    time.sleep(1.5)  # the slow request is computing in the worker
    assert alive(worker)
    proc.send_signal(signal.SIGTERM)
    try:
        proc.wait(timeout=10)  # "within a few seconds"; it took more than 100 s before the fix
    finally:
        if proc.poll() is None:
            proc.kill()
    thread.join(10)
    status, body = answer["r"]
    assert status == 503 and "stopping" in json.loads(body)["error"]
    for _ in range(20):
        if not alive(worker):
            break
        time.sleep(0.1)
    assert not alive(worker)
    assert "Traceback" not in (tmp_path / "serve.log").read_text()


@pytest.mark.slow
def test_worker_exits_when_server_is_killed(tmp_path):
    proc, port, worker = serve(tmp_path)
    proc.kill()  # SIGKILL: no shutdown code runs in the server
    proc.wait(10)
    for _ in range(50):
        if not alive(worker):
            break
        time.sleep(0.1)
    assert not alive(worker)
