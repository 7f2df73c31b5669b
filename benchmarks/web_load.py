"""Benchmark: bounded load on the web explorer over loopback (issue 6 item 7, issue 9 item 8).

Starts ``flightdyn serve --port 0`` in a subprocess (127.0.0.1 only) and measures, in one run:

- where the time of one ``/api/modes`` goes, in this process (parsing, trim, linearization,
  modes, JSON record, serialisation) against the whole HTTP round trip of one sequential client;
- ``/api/modes`` (trim + linearization + modes) and ``/api/simulate`` (the page's 240 s wind-shear
  request: non-linear, linear A4 and A5): one client alone, then ``--clients`` (20) together;
- ``/api/modes`` under the same 20 clients **while a heavy request is always in flight** (one
  more client looping on ``/api/feedback`` over 600 s, about 2 s of a worker each);
- the mixed load of issue 6: 20 clients on ``/api/modes`` while ``clients // 10`` simulate.

Every request asks for another flight condition (cycling through trimmable points of the seed's
envelope), so nothing is served from a cache. Per phase: p50/p99 latency, throughput, errors
(any answer but 200, or a transport error) and the CPU used by the load client itself, by the
server process and by its workers (the load client shares the cores: its share is printed so the
server's latency can be read against it). The clients are plain asyncio HTTP/1.1 keep-alive
connections (``--httpx`` uses httpx instead, to compare their cost). Goal of the issues: p99 of
``/api/modes`` under 150 ms at 20 clients, zero errors.

Every loop is bounded in time and count; the only address used is 127.0.0.1.

Usage: ``python benchmarks/web_load.py [--smoke] [--repeat N] [--clients 20] [--seconds 20] [--httpx]``
"""

from __future__ import annotations

import argparse
import asyncio
import os
import platform
import re
import resource
import subprocess
import sys
import time
from urllib.parse import urlencode

import numpy as np

import flightdyn as fd

HOST = "127.0.0.1"
MAX_REQUESTS_PER_CLIENT = 100_000
TICKS = os.sysconf("SC_CLK_TCK")


def conditions() -> list[dict]:
    """Trimmable points (status ok) of the A320 and B737-800 on a grid inside the seed's envelope."""
    points = []
    for name in ("A320", "B737-800"):
        for h in (3000, 4500, 6000, 7500, 9000):
            for m in (0.5, 0.6, 0.7, 0.78):
                for km in (0.3, 0.6):
                    tr = fd.trim(name, altitude=h, mach=m, static_margin=0.2, mass_coeff=km)
                    if tr.status == "ok":
                        points.append({"aircraft": name, "altitude": str(h), "mach": str(m), "static_margin": "0.2",
                                       "mass_coeff": str(km)})
    return points


# --- the server and its CPU ---------------------------------------------------------------------


def start_server() -> tuple[subprocess.Popen, int]:
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    proc = subprocess.Popen([sys.executable, "-m", "flightdyn", "serve", "--host", HOST, "--port", "0"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    line = proc.stdout.readline()
    match = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
    if not match:
        proc.kill()
        raise SystemExit(f"the server did not start: {line!r} {proc.stderr.read()[:500]!r}")
    port = int(match.group(1))
    deadline = time.monotonic() + 120
    while True:
        status, body = asyncio.run(one_get(port, "/api/info"))
        if status == 200 and b'"warm":true' in body:  # imports and first solves done, workers too
            return proc, port
        if time.monotonic() > deadline or proc.poll() is not None:
            proc.kill()
            raise SystemExit("the server did not warm up within 120 s")
        time.sleep(0.2)


def stop_server(proc: subprocess.Popen) -> None:
    proc.terminate()
    try:
        proc.wait(timeout=15)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=5)


def _cpu_s(pid: int) -> float:
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / TICKS  # utime + stime
    except (FileNotFoundError, IndexError, ValueError):
        return 0.0


def cpu_snapshot(server_pid: int) -> dict:
    """CPU seconds so far of this process (the load client), the server, and its worker processes."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = subprocess.run(["ps", "-o", "pid=", "--ppid", str(server_pid)], capture_output=True, text=True).stdout.split()
    return {"client": own.ru_utime + own.ru_stime, "server": _cpu_s(server_pid),
            "workers": sum(_cpu_s(int(k)) for k in kids), "wall": time.perf_counter()}


def cpu_line(before: dict, after: dict, requests: int = 0) -> str:
    wall = after["wall"] - before["wall"]
    share = {k: (after[k] - before[k]) / wall for k in ("client", "server", "workers")}
    per = (f"; server CPU per light request {(after['server'] - before['server']) / requests * 1000:.2f} ms, "
           f"load client {(after['client'] - before['client']) / requests * 1000:.2f} ms" if requests else "")
    return (f"  CPU (cores busy on average): load client {share['client']:.2f}, server {share['server']:.2f}, "
            f"heavy workers {share['workers']:.2f} of {os.cpu_count()}{per}")


# --- clients ------------------------------------------------------------------------------------


async def one_get(port: int, target: str) -> tuple[int, bytes]:
    try:
        reader, writer = await asyncio.open_connection(HOST, port)
    except OSError:
        return 0, b""
    try:
        return await _exchange(reader, writer, port, target)
    except (OSError, asyncio.IncompleteReadError, ValueError):
        return 0, b""
    finally:
        writer.close()


async def _exchange(reader, writer, port: int, target: str) -> tuple[int, bytes]:
    writer.write(f"GET {target} HTTP/1.1\r\nHost: {HOST}:{port}\r\n\r\n".encode())
    head = await reader.readuntil(b"\r\n\r\n")
    status = int(head.split(b" ", 2)[1])
    length = int(re.search(rb"(?i)content-length:\s*(\d+)", head).group(1))
    return status, await reader.readexactly(length)


async def raw_loop(port: int, targets: list[str], start: int, stop_at: float, latencies: list, errors: list) -> None:
    """One keep-alive connection sending ``targets`` in turn until ``stop_at``."""
    reader, writer = await asyncio.open_connection(HOST, port)
    try:
        for k in range(start, start + MAX_REQUESTS_PER_CLIENT):
            if time.perf_counter() >= stop_at:
                return
            t0 = time.perf_counter()
            try:
                status, body = await _exchange(reader, writer, port, targets[k % len(targets)])
            except (OSError, asyncio.IncompleteReadError) as exc:
                errors.append(f"{type(exc).__name__}: {exc}")
                reader, writer = await asyncio.open_connection(HOST, port)
                continue
            if status != 200:
                errors.append(f"{status}: {body[:120]!r}")
            latencies.append(time.perf_counter() - t0)
    finally:
        writer.close()


async def httpx_loop(port: int, targets: list[str], start: int, stop_at: float, latencies: list, errors: list) -> None:
    import httpx

    async with httpx.AsyncClient(base_url=f"http://{HOST}:{port}", timeout=120) as client:
        for k in range(start, start + MAX_REQUESTS_PER_CLIENT):
            if time.perf_counter() >= stop_at:
                return
            t0 = time.perf_counter()
            try:
                r = await client.get(targets[k % len(targets)])
                if r.status_code != 200:
                    errors.append(f"{r.status_code}: {r.text[:120]}")
            except httpx.HTTPError as exc:
                errors.append(f"{type(exc).__name__}: {exc}")
            latencies.append(time.perf_counter() - t0)


def targets(route: str, extra: dict, params: list[dict]) -> list[str]:
    return [f"{route}?{urlencode(p | extra)}" for p in params]


async def measure(port: int, route: str, extra: dict, params: list[dict], clients: int, seconds: float,
                  use_httpx: bool = False) -> dict:
    urls = targets(route, extra, params)
    latencies: list[float] = []
    errors: list[str] = []
    loop_fn = httpx_loop if use_httpx else raw_loop
    t0 = time.perf_counter()
    await asyncio.gather(*(loop_fn(port, urls, i * 7, t0 + seconds, latencies, errors) for i in range(clients)))
    wall = time.perf_counter() - t0
    lat = np.array(latencies) * 1000.0
    return {"route": route, "clients": clients, "n": lat.size, "errors": len(errors), "first_error": errors[:1],
            "p50": float(np.percentile(lat, 50)) if lat.size else float("nan"),
            "p99": float(np.percentile(lat, 99)) if lat.size else float("nan"),
            "max": float(lat.max()) if lat.size else float("nan"), "rate": lat.size / wall}


def line(res: dict, tag: str = "") -> str:
    who = "1 client, sequential" if res["clients"] == 1 else f"{res['clients']} concurrent clients"
    text = (f"  {res['route']:14s} {who:24s} n={res['n']:6d}  p50 {res['p50']:8.1f} ms  p99 {res['p99']:8.1f} ms  "
            f"max {res['max']:8.1f} ms  {res['rate']:7.1f} req/s  errors {res['errors']}{tag}")
    if res["first_error"]:
        text += f"  (first: {res['first_error'][0]})"
    return text


def run_phase(proc, coroutine):
    before = cpu_snapshot(proc.pid)
    results = asyncio.run(coroutine)
    light = [r for r in (results if isinstance(results, list) else [results]) if r["route"] == "/api/modes"]
    return results, cpu_line(before, cpu_snapshot(proc.pid), sum(r["n"] for r in light))


async def together(*coroutines):
    return await asyncio.gather(*coroutines)


# --- where the time of one request goes --------------------------------------------------------


def _modes_parts(cond):
    from flightdyn.analysis.linear import linearize
    from flightdyn.analysis.modes import modes
    from flightdyn.analysis.trim import trim

    ac, kwargs = cond
    tr = trim(ac, **kwargs)
    lin = linearize(tr)
    return tr, lin, modes(lin), modes(lin, order=5)


def stage_times(params: list[dict], repeat: int = 3) -> dict:
    """Mean CPU time per request of each stage of ``/api/modes``, computed here as the server does, ms.

    CPU time (``time.process_time``), not wall time: on a shared machine it does not count the
    time this process waited for a core, so it compares with the server's CPU per request.
    """
    from flightdyn.analysis.linear import linearize
    from flightdyn.analysis.modes import modes
    from flightdyn.records import modes_record
    from flightdyn.analysis.trim import trim
    from flightdyn.web.app import CONDITION, Params, condition

    try:
        from flightdyn.web.responses import json_bytes
    except ImportError:  # the code before issue 9 (to measure a baseline with the same script)
        from flightdyn.web.app import _json_bytes as json_bytes

    totals = dict.fromkeys(("parse", "trim", "linearize", "modes", "record", "json"), 0.0)
    for raw in params:  # warm-up: imports, the unit registry, first solves
        tr, lin, m4, m5 = _modes_parts(condition(Params(raw, CONDITION, "/api/modes")))
        json_bytes(modes_record(tr, lin, m4, md5=m5))
    for _ in range(repeat):
        for raw in params:
            t = [time.process_time()]
            ac, kwargs = condition(Params(raw, CONDITION, "/api/modes"))
            t.append(time.process_time())
            tr = trim(ac, **kwargs)
            t.append(time.process_time())
            lin = linearize(tr)
            t.append(time.process_time())
            m4, m5 = modes(lin), modes(lin, order=5)
            t.append(time.process_time())
            doc = modes_record(tr, lin, m4, md5=m5)
            t.append(time.process_time())
            json_bytes(doc)
            t.append(time.process_time())
            for key, a, b in zip(totals, t, t[1:]):
                totals[key] += b - a
    n = repeat * len(params)
    return {k: v / n * 1000.0 for k, v in totals.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="2 clients for 1 s, baseline 0.5 s (CI: keeps it from rotting)")
    parser.add_argument("--repeat", type=int, default=1, help="repetitions of the whole measurement (all are printed)")
    parser.add_argument("--clients", type=int, default=None, help="concurrent clients of the load phase (default 20)")
    parser.add_argument("--seconds", type=float, default=None, help="duration of each load phase, s (default 20)")
    parser.add_argument("--httpx", action="store_true", help="load clients made with httpx instead of plain asyncio")
    args = parser.parse_args()
    clients = args.clients or (2 if args.smoke else 20)
    seconds = args.seconds or (1.0 if args.smoke else 20.0)
    baseline_seconds = 0.5 if args.smoke else 5.0
    if not (1 <= clients <= 100 and 0 < seconds <= 120):
        raise SystemExit("--clients must be 1-100 and --seconds in (0, 120]: the load stays bounded")

    params = conditions()
    print(f"flightdyn web load benchmark — {platform.python_implementation()} {platform.python_version()}, "
          f"{platform.machine()}, {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}; {len(params)} flight "
          f"conditions cycled; server: one uvicorn process on {HOST} with its worker processes for the heavy routes; "
          f"clients: {'httpx' if args.httpx else 'plain asyncio HTTP/1.1 keep-alive'}")
    stages = stage_times(params, repeat=1 if args.smoke else 3)
    total = sum(stages.values())
    print(f"one /api/modes computed in this process (CPU): {total:.2f} ms = " + ", ".join(
        f"{k} {v:.2f} ({v / total:.0%})" for k, v in stages.items()))
    proc, port = start_server()
    try:
        sim = ("/api/simulate", {"w_h": "2", "duration": "240"})
        heavy = ("/api/feedback", {"duration": "600", "dt": "0.5"})
        modes_route = ("/api/modes", {})
        for route, extra in (modes_route, sim):  # warm-up: first requests
            asyncio.run(measure(port, route, extra, params, 2, 1.0))
        for rep in range(max(1, args.repeat)):
            print(f"run {rep + 1}: baseline {baseline_seconds:g} s, load {seconds:g} s per phase")
            alone = {}
            for route, extra in (modes_route, sim):
                alone[route], cpu_alone = run_phase(proc, measure(port, route, extra, params, 1, baseline_seconds,
                                                                  args.httpx))
                loaded, cpu = run_phase(proc, measure(port, route, extra, params, clients, seconds, args.httpx))
                print(line(alone[route]))
                print(line(loaded))
                print(cpu)
                print(f"  ratio {route}: p99 with {clients} clients / p50 alone = {loaded['p99'] / alone[route]['p50']:.2f}; "
                      f"p99 {loaded['p99']:.1f} ms, errors {alone[route]['errors'] + loaded['errors']}"
                      + ("  (goal: p99 < 150 ms, 0 errors)" if route == "/api/modes" else ""))
            (light, busy), cpu = run_phase(proc, together(
                measure(port, *modes_route, params, clients, seconds, args.httpx),
                measure(port, *heavy, params, 1, seconds, args.httpx)))
            print(line(light, "  [heavy in flight]"))
            print(line(busy, "  [heavy in flight]"))
            print(cpu)
            print(f"  ratio heavy in flight: /api/modes p99 with {clients} clients while /api/feedback (600 s) computes / "
                  f"p50 alone = {light['p99'] / alone['/api/modes']['p50']:.2f}; p99 {light['p99']:.1f} ms, "
                  f"errors {light['errors'] + busy['errors']}  (goal: p99 < 150 ms)")
            mixed, cpu = run_phase(proc, together(
                measure(port, *modes_route, params, clients, seconds, args.httpx),
                measure(port, *sim, params, max(1, clients // 10), seconds, args.httpx)))
            for res in mixed:
                print(line(res, "  [mixed]"))
            print(cpu)
            print(f"  ratio mixed: /api/modes p99 while {mixed[1]['clients']} clients simulate / p50 alone = "
                  f"{mixed[0]['p99'] / alone['/api/modes']['p50']:.2f}; p99 {mixed[0]['p99']:.1f} ms, "
                  f"errors {mixed[0]['errors'] + mixed[1]['errors']}")
    finally:
        stop_server(proc)


if __name__ == "__main__":
    main()
