"""Fuzz of the web API with a fixed corpus of hostile queries and bodies over every route (issue 9).

The corpus is built deterministically below (no randomness, so a failure always reproduces):
every parameter of every route receives hostile texts, and every POST route receives hostile
bodies (deep nesting, huge literals, bad encodings, wrong types, hostile aircraft records). The
server must answer each with a status below 500 (errors as one JSON line) and be alive and
exact afterwards: the same answer as before the fuzz, and all its heavy workers in place.
"""

from __future__ import annotations

import itertools
import json

import pytest

from flightdyn.web import app as webapp

COND = {"aircraft": "A320", "altitude": "8000", "mach": "0.7", "static_margin": "0.2", "mass_coeff": "0.5"}
TURN = {"speed": "180kt", "bank": "27"}
HEAVY_BASE = {"duration": "5"}  # a cheap run when the fuzzed value happens to be valid

HOSTILE_TEXTS = [
    "", " ", "nan", "-nan", "inf", "-inf", "1e309", "-1e309", "1e-320", "-0", "0", "9" * 400, "9" * 4400,
    "9**9**9", "2^64", "10**400 m", "1/0", "0x1p3", "١٢٣", "８０００", "8000 m * kg", "(" * 300 + "1" + ")" * 300,
    "\x00", "%00", "' OR 1=1 --", "<script>alert(1)</script>", "${jndi:ldap://x}", "../../etc/passwd",
    "/etc/passwd", "A320.toml", "1:2:3:4", "0:1e9:1e-9", "1:0:1", "0:10:-1", "0:10:0", "nan:1:0.1", "0:inf:1",
    ",,,", "M", "M-1", "M1e308", "FL-10", "FL999999", "1e5kt", "99999999999999999999999999999kt", "-250kt",
    "0.7,0.7", "true", "None", "null", "[]", "{}", "😀", "\u202e8000", "a" * 1000, "1" + "0" * 60 + "m",
    "3deg/s/s", "180 deg/min * s", "1e308*1e308", "__import__('os').system('id')", "design", "none",
    "-0.9+1.2j,-0.9-1.2j", "1,2,3,4,5", "1e6,1e6,1e6,1e6", "nan,0,0,0", "non-linear,quantum", "B", "Z",
]


def _routes() -> dict[str, list[str]]:
    return {path: list(route.params) for path, route in webapp.ROUTES.items()}


def hostile_queries() -> list[tuple[str, dict]]:
    """Every parameter of every route with 5 hostile texts (cycled), plus unknown and extra names."""
    cases, texts = [], itertools.cycle(HOSTILE_TEXTS)
    for path, names in _routes().items():
        base = dict(TURN) if path == "/api/turn" else {} if not names else dict(COND)
        if webapp.ROUTES[path].heavy:
            base |= HEAVY_BASE
        base = {k: v for k, v in base.items() if k in names}
        for name in names:
            for _ in range(5):
                cases.append((path, base | {name: next(texts)}))
        cases.append((path, base | {"__proto__": "1"}))
        cases.append((path, {f"p{i}": "1" for i in range(60)}))
    return cases


def _record() -> dict:
    from flightdyn.web.app import api_aircraft

    return api_aircraft({})["aircraft"][0]


def hostile_bodies() -> list[bytes]:
    """Bodies that are not a sound JSON object of parameters, or hold hostile values."""
    cond = json.dumps(COND | HEAVY_BASE)
    record = _record()
    bodies = [
        b"", b"   ", b"{}", b"[]", b"null", b"true", b"1", b'"A320"', b"{", b"}", b"{'a': 1}", b'{"a": 1,}',
        b'{"a": 1} trailing', b"\xef\xbb\xbf" + cond.encode(), b"\xff\xfe" + cond.encode("utf-16-le"),
        b'{"aircraft": "\xff\xfe"}', b'{"aircraft": "\\ud800"}', b'{"mach": NaN}', b'{"mach": Infinity}',
        b'{"mach": -Infinity}', b'{"altitude": 1e999999}', b'{"altitude": ' + b"9" * 4400 + b"}",
        b'{"altitude": ' + b"9" * 60000 + b"}", b'{"altitude": 0.' + b"0" * 60000 + b"1}",
        b'{"aircraft": ' + b"[" * 30000 + b"]" * 30000 + b"}", b'{"aircraft": ' + b'{"a":' * 10000 + b"1" + b"}" * 10000 + b"}",
        b"[" * 20 + b"]" * 20, b'{"aircraft": "A320", "aircraft": "B737-800"}', b'{"altitude": "' + b"8" * 60000 + b'"}',
        json.dumps(COND | {"altitude": list(range(5000))}).encode(), json.dumps(COND | {"mach": {"value": 0.7}}).encode(),
        json.dumps(COND | {"mach": True}).encode(), json.dumps(COND | {"mach": None}).encode(),
        json.dumps(COND | {"aircraft": record | {"wing_area_m2": -1}}).encode(),
        json.dumps(COND | {"aircraft": record | {"wing_area_m2": 1e-300}}).encode(),
        json.dumps(COND | {"aircraft": record | {"mtow_kg": 1e308}}).encode(),
        json.dumps(COND | {"aircraft": record | {"name": "\x1b[31mred\x1b[0m"}}).encode(),
        json.dumps(COND | {"aircraft": record | {"name": "../../escaped"}}).encode(),
        json.dumps(COND | {"aircraft": record | {"extra": {"deep": [1, 2]}}}).encode(),
        json.dumps(COND | {"aircraft": {"aircraft": [record, record]}}).encode(),
        json.dumps(COND | {"aircraft": {"aircraft": []}}).encode(),
        json.dumps(COND | {"aircraft": {}}).encode(),
        json.dumps(COND | {"aircraft": {k: "x" for k in record}}).encode(),
        json.dumps(COND | {"aircraft": {k: [] for k in record}}).encode(),
        json.dumps(COND | {"static_margin": 1e308, "mass_coeff": -1e308}).encode(),
        json.dumps(COND | {"gamma": "1e6"}).encode(),
    ]
    return bodies


HEADERS = {"content-type": "application/json"}
EXPECTED_STATUS = {200, 400, 404, 405, 413, 414, 415, 422}


def check(r, what) -> None:
    assert r.status_code < 500 and r.status_code in EXPECTED_STATUS, (what, r.status_code, r.text[:300])
    doc = r.json()
    if r.status_code >= 400:
        assert doc["error"] and "\n" not in doc["error"] and "Traceback" not in doc["error"], (what, doc)


#: Heavy workers of the test client (tests/conftest.py): 1 worker process, as served.
WEB_HEAVY_WORKERS = 1


def test_corpus_covers_every_route():
    queries, bodies = hostile_queries(), hostile_bodies()
    assert {path for path, _ in queries} == set(webapp.ROUTES)
    assert len(queries) + len(bodies) * len([r for r in webapp.ROUTES.values() if r.post]) >= 200


@pytest.mark.slow
def test_hostile_queries_and_bodies_never_5xx(client):
    reference = client.get("/api/modes", params=COND).json()
    workers = client.app.state.heavy.pids
    queries = hostile_queries()
    for path, params in queries:
        check(client.get(path, params=params), (path, params))
    posts = [path for path, route in webapp.ROUTES.items() if route.post]
    bodies = hostile_bodies()
    for path in posts:
        for body in bodies:
            check(client.post(path, content=body, headers=HEADERS), (path, body[:120]))
        for media in ("text/plain", "application/x-www-form-urlencoded", "multipart/form-data; boundary=x"):
            check(client.post(path, content=json.dumps(COND).encode(), headers={"content-type": media}), (path, media))
    for path in ("/api/info", "/api/aircraft", "/api/turn"):
        check(client.post(path, json={}), path)
    for host in ("127.0.0.1:1@evil.example", "", "\x00", "a" * 300):
        check(client.get("/api/info", headers={"host": host}), host)
    total = len(queries) + len(posts) * (len(bodies) + 3) + 7
    assert total >= 200
    # alive, exact, and with its workers: the fuzz changed nothing
    assert client.get("/api/modes", params=COND).json() == reference
    assert client.get("/api/simulate", params=COND | HEAVY_BASE).status_code == 200
    assert len(client.app.state.heavy.pids) == len(workers)
