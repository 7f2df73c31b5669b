"""The web explorer: a FastAPI application over the flightdyn API (``flightdyn serve``).

Routes (every answer is one JSON document; SI units with the unit in the field name):

- ``GET /api/aircraft`` — ``flightdyn aircraft --json``;
- ``GET|POST /api/trim`` — ``flightdyn trim --json``;
- ``GET|POST /api/modes`` — ``flightdyn modes --json`` (trim fields, A, B, eigenvalues, modes);
- ``GET|POST /api/handling`` — MIL-F-8785C levels, the verdict, and the level regions of the
  pole map at the point's n/α;
- ``GET|POST /api/simulate`` — the session-3 wind-shear response, non-linear and linear;
- ``GET|POST /api/feedback`` — the PHR state feedback (K, poles, levels) and its closed-loop responses;
- ``GET|POST /api/envelope`` — status, damping and level maps over altitude x Mach, with the real speed boundary;
- ``GET /api/turn`` — ``flightdyn turn --json`` (any two quantities, or ``table=``);
- ``GET /api/info`` — version and the limits below.

Parameters are the command line's flags with underscores (``aircraft``, ``altitude``, ``mach``,
``speed``, ``static_margin``, ``mass_coeff``, ``gamma``, …) and take the same text:
``altitude=FL260``, ``speed=180kt``, ``gamma=2deg``. A GET takes them in the query string, a POST
as a JSON object, where ``aircraft`` may also be one aircraft record of the data-file schema
(validated by :func:`flightdyn.model.registry.parse_aircraft_document`; no file is ever read).

Errors: bad input gives 422 with ``{"error": message}``, the message the command line prints;
a malformed JSON body 400, a body over :data:`MAX_BODY_BYTES` 413, a query string over
:data:`MAX_QUERY_BYTES` 414, a ``Host`` that is not the server's 400 (DNS-rebinding guard), a
cross-site request to ``/api/...`` 403 (:func:`~flightdyn.web.guard.cross_site_problem`).
Heavy requests (simulations, designs, envelopes) run in worker processes, one per worker at a
time, with a deadline (:data:`~flightdyn.web.pool.HEAVY_DEADLINE_S`, then 504) and stopped when
the client disconnects; light ones :data:`LIGHT_CONCURRENCY` at a time in the server's event
loop, so the light routes stay responsive while simulations run. A POST body must be
``application/json`` (415 otherwise), at most :data:`MAX_JSON_DEPTH` levels deep.

OpenAPI: ``/openapi.json``, and ``/docs``, a plain page rendered here from it (the stock Swagger
UI loads its scripts from a CDN, which this server never does).
"""

from __future__ import annotations

import asyncio
import functools
import html
import logging
import math
import os
import threading
from collections.abc import Mapping
from contextlib import asynccontextmanager
from importlib import resources
from pathlib import Path

import anyio
import numpy as np
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.requests import ClientDisconnect, Request
from starlette.responses import FileResponse, HTMLResponse, RedirectResponse, Response
from starlette.staticfiles import StaticFiles

from flightdyn import __version__
from flightdyn.analysis.linear import linearize
from flightdyn.analysis.modes import modes
from flightdyn.conditions import PARSERS
from flightdyn.core.errors import FlightdynError, InputError
from flightdyn.core.jsonable import finite_or_none
from flightdyn.core.status import DEFAULT_CATEGORY
from flightdyn.core.units import parse_altitude, parse_mach
from flightdyn.model.aircraft import check_mass_coeff, check_static_margin
from flightdyn.model.limits import limits_known, max_operating_mach, real_limits
from flightdyn.qualities.handling import (check_category, criteria, handling_from_trim,
                                          n_per_alpha_from_trim)
from flightdyn.records import aircraft_record, modes_record, trim_record
from flightdyn.slides import deck_file
from flightdyn.web.classroom import CLASSROOM_ROUTES
from flightdyn.web.exercises import EXERCISE_ROUTES, serve_exercises
from flightdyn.web.conditions import (CATEGORY, CONDITION, DEFAULT_SAMPLES, DURATION_MAX, ENVELOPE, ENVELOPE_ALTITUDES,  # noqa: F401
                         ENVELOPE_MACHS, ENVELOPE_MAX_POINTS, EXAMPLE, FEEDBACK, POLE_MAX_RADPS, SAMPLES_MAX, SIMULATE,
                         SIMULATION_MODELS, TABLE_MAX_AXIS, TURN, WEB_RTOL, matrix_record, series_record, builtin_aircraft,
                         condition, levels_doc, request_aircraft, serve_aircraft, served_aircraft, trim_point,
                         verdict)
from flightdyn.web.guard import LOOPBACK_HOSTS, SECURITY_HEADERS, Guard, is_loopback, parse_host  # noqa: F401 - public names
from flightdyn.web.parsing import (MAX_BODY_BYTES, MAX_INTEGER_DIGITS, MAX_JSON_DEPTH, MAX_PARAMETERS,  # noqa: F401
                      MAX_QUERY_BYTES, MAX_VALUE_CHARS, BadRequest, Params, PayloadTooLarge, UnsupportedMediaType,
                      query_params, read_body)
from flightdyn.web.pool import HEAVY_DEADLINE_S, ClientGone, DeadlineExceeded, HeavyWorkers, WorkerUnavailable
from flightdyn.web.responses import FileAnswer, error_of, error_record, error_response, json_bytes, json_response
from flightdyn.web.routing import Route
from flightdyn.web.simulation import api_feedback, api_simulate, check_closed_loop, wind_shear_runs  # noqa: F401
from flightdyn.web.turns import api_turn

log = logging.getLogger("flightdyn.web")

#: Light requests (trim, modes, handling, turn) computed at the same time in the server process.
#: They are computed in the event loop itself, one after the other (each takes about 2 ms of CPU
#: and is bounded: ranges counted, values at most MAX_VALUE_CHARS long). A thread for them would
#: not run in parallel (the computation holds the GIL) and costs more: every socket call of the
#: event loop then waits for the GIL held by the computing thread; measured with
#: ``benchmarks/web_load.py``, 2.6-2.8 ms of server CPU per /api/modes in a thread against
#: 2.2-2.4 ms in the loop. Heavy requests (simulations, designs, envelopes) go to worker
#: processes, one request per worker at a time (:class:`HeavyWorkers`), so that they never
#: stall the light ones.
LIGHT_CONCURRENCY = 1
STATIC_DIR = Path(__file__).resolve().parent / "static"


# --------------------------------------------------------------------------------------------
# Route handlers: raw parameters -> one JSON-ready document


def api_info(raw: Mapping) -> dict:
    """Version, limits and routes of the API."""
    Params(raw, {}, "/api/info")
    return {
        "version": __version__,
        "warm": WARM.is_set(),
        "limits": {"max_body_bytes": MAX_BODY_BYTES, "max_query_bytes": MAX_QUERY_BYTES,
                   "duration_max_s": DURATION_MAX, "samples_max": SAMPLES_MAX,
                   "envelope_max_points": ENVELOPE_MAX_POINTS, "light_concurrency": LIGHT_CONCURRENCY},
        "simulation": {"rtol": WEB_RTOL, "default_samples": DEFAULT_SAMPLES, "models": list(SIMULATION_MODELS)},
        "routes": sorted(ROUTES),
    }


def api_aircraft(raw: Mapping) -> dict:
    """``flightdyn aircraft --json``."""
    Params(raw, {}, "/api/aircraft")
    return {"aircraft": [aircraft_record(a) for a in served_aircraft()]}


def api_trim(raw: Mapping) -> dict:
    """``flightdyn trim --json``."""
    return trim_record(trim_point(Params(raw, CONDITION, "/api/trim")))


def api_modes(raw: Mapping) -> dict:
    """``flightdyn modes --json``: trim fields, A, B, eigenvalues of A4, short period, phugoid (A4 and A5)."""
    tr = trim_point(Params(raw, CONDITION, "/api/modes"))
    lin = linearize(tr)
    return modes_record(tr, lin, modes(lin), md5=modes(lin, order=5))


def level_regions(category: str, n_alpha: float) -> dict:
    """The MIL-F-8785C level regions of the s-plane at n/α, for the pole map.

    Short period, per level: ζ_low <= ζ <= ζ_high and ω_low <= ω_n <= ω_high with
    ω = √(CAP n/α) and the ω_sp minimum; phugoid: ζ >= ζ_min (Levels 1, 2), Re λ <= ln 2 / 55 s
    (Level 3). ``None`` stands for no bound.
    """
    table = criteria(category)
    sp = []
    for k, (damp, freq) in enumerate(zip(table["sp_damping"], table["sp_frequency"]), start=1):
        sp.append({"level": k, "zeta_low": finite_or_none(damp.low), "zeta_high": finite_or_none(damp.high),
                   "cap_low": finite_or_none(freq.cap_low), "cap_high": finite_or_none(freq.cap_high), "wn_min": finite_or_none(freq.wn_min),
                   "wn_low": finite_or_none(max(math.sqrt(freq.cap_low * n_alpha), freq.wn_min)),
                   "wn_high": finite_or_none(math.sqrt(freq.cap_high * n_alpha))})
    ph = []
    for k, lim in enumerate(table["phugoid"], start=1):
        ph.append({"level": k, "zeta_min": finite_or_none(lim.zeta_min), "t_double_min_s": finite_or_none(lim.t_double_min),
                   "re_max": math.log(2.0) / lim.t_double_min if lim.t_double_min > 0 else (0.0 if lim.zeta_min >= 0 else None)})
    return {"short_period": sp, "phugoid": ph}


def api_handling(raw: Mapping) -> dict:
    """Handling qualities at a trim (MIL-F-8785C, Class III), its verdict and the level regions."""
    p = Params(raw, {**CONDITION, **CATEGORY}, "/api/handling")
    category = p.get("category", check_category, default=DEFAULT_CATEGORY)
    tr = trim_point(p)
    n_alpha = float(n_per_alpha_from_trim(tr))
    doc = {"aircraft": tr.aircraft.name, "status": tr.status, "category": category,
           "regions": level_regions(category, n_alpha)}
    if not tr.success:
        return doc | {"assessed": False, "levels": None,
                      "verdict": f"not assessed: trim status is '{tr.status}', there is no equilibrium, hence no modes"}
    hl = handling_from_trim(tr, category=category)
    return doc | {"assessed": True, "levels": levels_doc(hl), "verdict": verdict(hl, category)}


def check_envelope_size(raw: Mapping) -> Params:
    """The parameters of an envelope, refused when its axes stand for more than :data:`ENVELOPE_MAX_POINTS` points.

    Counted from the ranges before any list is made (500 ranges of 1e5 values are refused at
    once), in the server before the request waits for a worker (issue 22, item 11).
    """
    p = Params(raw, ENVELOPE, "/api/envelope")
    n_alt, all_alt = p.count("altitude", parse_altitude, default=ENVELOPE_ALTITUDES, most=ENVELOPE_MAX_POINTS)
    n_mach, all_mach = p.count("mach", parse_mach, default=ENVELOPE_MACHS, most=ENVELOPE_MAX_POINTS)
    if n_alt * n_mach > ENVELOPE_MAX_POINTS:
        more = "" if all_alt and all_mach else " or more"
        raise InputError(f"the envelope has {n_alt * n_mach}{more} points ({n_alt} altitudes x {n_mach} Mach numbers); "
                         f"at most {ENVELOPE_MAX_POINTS} are allowed: use larger steps")
    return p


def api_envelope(raw: Mapping) -> dict:
    """Status, damping and level maps over altitude x Mach at one static margin and mass coefficient: the
    maps of :func:`flightdyn.envelope.envelope_maps` (the report's, without the turn limits) as JSON."""
    # lazy: the grid module imports xarray and pandas (about 0.4 s); the route runs in a heavy worker,
    # which imports them in its warm-up, and the server process starts without them
    from flightdyn.analysis.grid import grid_axes, status_counts
    from flightdyn.envelope import envelope_maps

    p = check_envelope_size(raw)
    ac = request_aircraft(p)
    altitude = p.items("altitude", parse_altitude, "altitude", default=ENVELOPE_ALTITUDES)
    mach = p.items("mach", parse_mach, "mach", default=ENVELOPE_MACHS)
    static_margin = p.get("static_margin", PARSERS["static_margin"], required=True)
    mass_coeff = p.get("mass_coeff", PARSERS["mass_coeff"], required=True)
    p.checked("static_margin", check_static_margin, static_margin)  # an error names the side panel's box
    p.checked("mass_coeff", check_mass_coeff, mass_coeff)
    gamma = p.get("gamma", PARSERS["gamma"], default=0.0)  # |gamma| checked by analysis.trim.check_gamma
    category = p.get("category", check_category, default=DEFAULT_CATEGORY)
    axes = grid_axes(altitude=altitude, mach=mach, static_margin=[static_margin], mass_coeff=[mass_coeff])
    ds = envelope_maps(ac, altitude=axes["altitude"], mach=axes["mach"], static_margin=static_margin,
                       mass_coeff=mass_coeff, category=category, turn=False, gamma=gamma)
    doc = {"aircraft": ac.name, "dims": ["altitude", "mach"], "altitude_m": series_record(axes["altitude"]),
           "mach": series_record(axes["mach"]), "static_margin": static_margin, "mass_coeff": mass_coeff,
           "gamma_rad": gamma, "category": category, "counts": status_counts(ds), "status": ds["status"].values.tolist()}
    for name, var in (("alpha_rad", "alpha"), ("dphr_rad", "dphr"), ("dth", "dth"), ("va_mps", "va"),
                      ("sp_wn_radps", "sp_wn"), ("sp_zeta", "sp_zeta"), ("ph_zeta", "ph_zeta"),
                      ("ph_period_s", "ph_period"), ("cap", "cap")):
        doc[name] = matrix_record(ds[var].values)
    for name in ("overall", "phugoid", "sp_damping", "sp_frequency"):
        doc[f"level_{name}"] = ds[f"level_{name}"].values.astype(int).tolist()
    return doc | real_boundary(ac, axes["altitude"])


def real_boundary(ac, altitude) -> dict:
    """The real envelope's speed boundary per altitude, ``min(M_MO, Mach of V_MO)`` (issue 10).

    ``real_max_mach`` (list over ``altitude_m``) and ``real_limits`` {``mmo``, ``vmo_kt`` (CAS),
    ``ceiling_m``, ``source``}; both null for an aircraft without known limits (a user's file).
    """
    if not limits_known(ac):
        return {"real_max_mach": None, "real_limits": None}
    lim = real_limits(ac).record()
    return {"real_max_mach": series_record(max_operating_mach(ac, np.asarray(altitude, dtype=float))),
            "real_limits": {"mmo": lim["mmo"], "vmo_kt": lim["vmo_kt"], "ceiling_m": lim["ceiling_m"],
                            "source": {k: lim["source"][k] for k in ("mmo", "vmo_kt", "ceiling_m")}}}


# --------------------------------------------------------------------------------------------
# The application


ROUTES: dict[str, Route] = {
    "/api/info": Route(api_info, {}, "Version, limits and routes of this API", post=False),
    "/api/aircraft": Route(api_aircraft, {}, "The six aircraft of tables 1-3 (flightdyn aircraft --json)", post=False),
    "/api/trim": Route(api_trim, CONDITION, "Trim one flight condition (flightdyn trim --json)", EXAMPLE),
    "/api/modes": Route(api_modes, CONDITION, "Trim, linearize, short period and phugoid (flightdyn modes --json)",
                        EXAMPLE),
    "/api/handling": Route(api_handling, {**CONDITION, **CATEGORY},
                           "Handling-quality levels (MIL-F-8785C Class III), verdict and pole-map regions",
                           EXAMPLE + "&category=B"),
    "/api/simulate": Route(api_simulate, SIMULATE, "Wind-shear response, non-linear vs linear (session 3)",
                           EXAMPLE + "&w_h=2&duration=240", heavy=True),
    "/api/feedback": Route(api_feedback, FEEDBACK, "PHR state feedback: K, poles, levels, closed-loop responses",
                           EXAMPLE + "&ph_zeta_min=0.5", heavy=True),
    "/api/envelope": Route(api_envelope, ENVELOPE, "Status, damping and level maps over altitude x Mach, and the real speed boundary (M_MO, V_MO)",
                           "aircraft=A320&static_margin=0.2&mass_coeff=0.5", heavy=True,
                           check=check_envelope_size),
    "/api/turn": Route(api_turn, TURN, "Coordinated level turn, rules of thumb, seed tables (flightdyn turn --json)",
                       "speed=180kt&bank=27", post=False),
}

# The classroom routes (issue 16): palette, handling table, turn limits, rule domains; the guided exercises.
ROUTES.update(CLASSROOM_ROUTES)
ROUTES.update(EXERCISE_ROUTES)

#: The oral's slide deck (issue 14): a file, built in a worker like the other heavy routes.
SLIDES = {"aircraft": "A320, B737-800, A319, A321, B737-700 or B737-300 (default A320)",
          "story": "overview, static-margin, linear-vs-nonlinear, fleet or reality (default overview)",
          "lang": "fr or en (default fr)", "format": "pptx or pdf (default pptx)"}


def _printable(name: str):
    """A parser of a text without control characters (a NUL reached the file system as a 500)."""
    def parse(text: str) -> str:
        if any(ord(c) < 32 or ord(c) == 127 for c in text):
            raise InputError(f"{name} {text[:40]!r} holds control characters: expected {SLIDES[name]}")
        return text

    return parse


def api_slides(raw: Mapping) -> FileAnswer:
    """The deck of ``flightdyn slides`` as a file (:func:`flightdyn.slides.deck_file`)."""
    p = Params(raw, SLIDES, "/api/slides")
    name, story, lang, fmt = [p.get(key, _printable(key), default=default) for key, default in
                              (("aircraft", "A320"), ("story", "overview"), ("lang", "fr"), ("format", "pptx"))]
    ac = builtin_aircraft(name)  # a name only: never a path (the server's files come from its command line)
    return FileAnswer(*deck_file(ac, story, lang, fmt, fleet=served_aircraft()))


ROUTES["/api/slides"] = Route(api_slides, SLIDES, "The 15-minute oral as slides (flightdyn slides): PPTX or PDF",
                              "aircraft=A320&story=overview&lang=fr&format=pptx", post=False, heavy=True)


def _limiter(app, heavy: bool):
    """The capacity limiter of this event loop for light or heavy requests (made on first use)."""
    key = (id(asyncio.get_running_loop()), heavy)
    limiters = app.state.limiters
    if key not in limiters:
        size = max(1, app.state.heavy.count) if heavy else LIGHT_CONCURRENCY
        limiters[key] = anyio.CapacityLimiter(size)
    return limiters[key]


def heavy_task(path: str, raw: dict) -> tuple[str, bytes | str]:
    """Compute one heavy route in a worker: ``("ok", JSON bytes)``, ``("error", error record)`` for bad
    input, or ``("bug", error record)`` for an unexpected exception (logged with its traceback)."""
    try:
        answer = ROUTES[path].handler(raw)
        return ("file", answer) if isinstance(answer, FileAnswer) else ("ok", json_bytes(answer))
    except FlightdynError as exc:
        return "error", error_of(exc)
    except Exception as exc:  # noqa: BLE001 - a defect: the worker stays alive, the server answers 500
        log.exception("heavy route %s failed", path)
        return "bug", error_record(f"{type(exc).__name__} while computing {path}", "internal", path=path)


async def _compute(request: Request, path: str, route: Route, raw: dict):
    """The answer of ``route`` for ``raw``: light routes in a server thread, heavy ones in a worker."""
    heavy = request.app.state.heavy
    if route.check is not None:  # cheap checks here, before the request waits for a worker or a thread
        route.check(raw)
    if route.heavy and heavy.count > 0:
        kind, payload = await heavy.run(path, raw, disconnected=request.is_disconnected)
        if kind == "ok":
            return Response(payload, media_type="application/json")
        if kind == "file":
            return payload.response()
        return error_response(422 if kind == "error" else 500, payload)
    if route.heavy:  # heavy_workers=0: server threads, one heavy request at a time per CPU left
        doc = await anyio.to_thread.run_sync(route.handler, raw, limiter=_limiter(request.app, True))
        if isinstance(doc, FileAnswer):
            return doc.response()
    else:  # light: computed here, in the event loop (see LIGHT_CONCURRENCY)
        doc = route.handler(raw)
    if path == "/api/info":
        doc["warm"] = doc["warm"] and heavy.ready
        doc["limits"]["heavy_workers"] = heavy.count
    return json_response(doc)


def _endpoint(path: str, route: Route, post: bool):
    async def endpoint(request: Request):
        try:
            raw = await read_body(request) if post else query_params(request)
            return await _compute(request, path, route, raw)
        except PayloadTooLarge:
            return error_response(413, f"the request body is larger than {MAX_BODY_BYTES} bytes, the most allowed",
                                  "body_too_large", limit_bytes=MAX_BODY_BYTES)
        except UnsupportedMediaType as exc:
            return error_response(415, str(exc), "media_type")
        except BadRequest as exc:
            return error_response(400, str(exc), "bad_request")
        except FlightdynError as exc:  # InputError and the failures of a valid request (DesignError)
            return error_response(422, error_of(exc))
        except DeadlineExceeded:
            deadline = request.app.state.heavy.deadline
            return error_response(504, f"{path} took more than {deadline:g} s of computation, the most allowed here; "
                                       "it was stopped: ask for less (shorter duration, larger steps, fewer points)",
                                  "deadline", path=path, seconds=deadline)
        except WorkerUnavailable as exc:
            return error_response(503, str(exc), "unavailable")
        except ClientGone:
            return error_response(499, "the client closed the request; its computation was stopped", "client_gone")
        except ClientDisconnect:  # gone mid-body: nothing to answer, one line in the log (no traceback)
            client = request.client.host if request.client else "a client"
            log.warning("%s closed the connection before sending the whole body of POST %s", client, path)
            return error_response(499, "the client closed the connection before sending the whole body", "client_gone")

    return endpoint


def _openapi_parameters(params: Mapping[str, str]) -> list[dict]:
    return [{"name": name, "in": "query", "required": False, "description": text, "schema": {"type": "string"}}
            for name, text in params.items()]


def _post_body(params: Mapping[str, str]) -> dict:
    props = {name: {"description": text, "oneOf": [{"type": "string"}, {"type": "number"}]}
             for name, text in params.items()}
    if "aircraft" in props:
        props["aircraft"]["oneOf"].append({"type": "object", "description": "one aircraft record (data-file schema)"})
    return {"requestBody": {"required": True, "content": {"application/json": {
        "schema": {"type": "object", "properties": props, "additionalProperties": False}}}}}


def plotly_js_path() -> Path | None:
    """Where the installed ``plotly`` package keeps ``plotly.min.js`` (None if it does not)."""
    try:
        path = Path(str(resources.files("plotly").joinpath("package_data", "plotly.min.js")))
    except ModuleNotFoundError:
        return None
    return path if path.is_file() else None


def docs_page(openapi: dict) -> str:
    """A plain HTML reference of the API rendered from its OpenAPI document (no script, no CDN)."""
    out = ["<!doctype html><html lang='en'><head><meta charset='utf-8'><title>flightdyn API</title>",
           "<link rel='icon' href='data:,'><link rel='stylesheet' href='/static/style.css'></head><body class='docs'>",
           f"<h1>flightdyn API {html.escape(openapi.get('info', {}).get('version', ''))}</h1>",
           "<p>Every route answers one JSON document. Bad input: 422 with <code>{\"error\": message}</code>, the "
           "message the command line prints. Machine-readable: <a href='/openapi.json'>/openapi.json</a>. "
           "Back to <a href='/'>the explorer</a>.</p>"]
    for path, ops in openapi.get("paths", {}).items():
        for method, op in ops.items():
            out.append(f"<h2><code>{method.upper()} {html.escape(path)}</code></h2>")
            out.append(f"<p>{html.escape(op.get('summary', ''))}</p>")
            example = op.get("x-example")
            if method == "get" and example is not None:
                url = path + ("?" + example if example else "")
                out.append(f"<p>Example: <a href='{html.escape(url)}'><code>{html.escape(url)}</code></a></p>")
            params = op.get("parameters", [])
            if method == "post":
                out.append("<p>The same parameters as a JSON object; <code>aircraft</code> may be an aircraft record.</p>")
            elif params:
                out.append("<table><tr><th>parameter</th><th>meaning</th></tr>")
                out += [f"<tr><td><code>{html.escape(q['name'])}</code></td><td>{html.escape(q.get('description', ''))}"
                        "</td></tr>" for q in params]
                out.append("</table>")
    out.append("</body></html>")
    return "\n".join(out)


#: Set when the light routes have warmed up in this process (``/api/info`` reports ``warm`` when
#: they and the heavy workers have).
WARM = threading.Event()


def warm_up(*, heavy: bool = False, aircraft=()) -> None:
    """Import the numerical stack and run each kind of computation once, off the request path.

    In the server process (``heavy`` False) the light routes; in a worker process the heavy ones.
    ``aircraft``: the server's aircraft files, offered in this (worker) process (:func:`serve_aircraft`).
    """
    if aircraft:
        serve_aircraft(aircraft)
    cond = {"aircraft": "A320", "altitude": "8000", "mach": "0.7", "static_margin": "0.2", "mass_coeff": "0.5"}
    try:
        if heavy:
            api_feedback(cond | {"duration": "2"})
            api_envelope(cond | {"altitude": "8000", "mach": "0.7"})
        else:
            api_modes(cond)
            api_handling(cond)
            api_turn({"speed": "180", "bank": "27"})
    except Exception:  # noqa: BLE001 - a failed warm-up only means a slower first request
        pass
    finally:
        if not heavy:
            WARM.set()


def default_heavy_workers() -> int:
    """Worker processes for the heavy routes: one per CPU but one (kept for the light routes), 1 to 4."""
    return max(1, min(4, (os.cpu_count() or 2) - 1))


def create_app(*, allowed_hosts: tuple[str, ...] | None = LOOPBACK_HOSTS, heavy_workers: int | None = None,
               heavy_deadline: float = HEAVY_DEADLINE_S, aircraft=(), exercises=()):
    """The FastAPI application of the explorer: the JSON API, the page, Plotly.js, the API docs.

    Parameters
    ----------
    allowed_hosts : tuple of str or None, optional
        Host names accepted in the ``Host`` header (the guard against DNS rebinding); default the
        loopback names. None accepts any host (``flightdyn serve --host 0.0.0.0`` does that).
    heavy_workers : int, optional
        Worker processes computing the heavy routes (simulate, feedback, envelope), started with
        the application; default :func:`default_heavy_workers`. 0 computes them in threads of the
        server process, where they hold the GIL against the light routes (and no deadline applies).
    heavy_deadline : float, optional
        Longest computation of one heavy request in a worker, s of its CPU (default
        :data:`~flightdyn.web.pool.HEAVY_DEADLINE_S`): the worker is then ended and the answer is 504.
    aircraft : sequence of Aircraft, optional
        Aircraft offered beside the six, by name, in every route (``flightdyn serve --aircraft-file``:
        files are read by the command line, never by a route).
    exercises : sequence of Exercise, optional
        Guided exercises served instead of the shipped ones (``flightdyn serve --exercises``, read by the
        command line: :func:`flightdyn.web.exercises.load_exercises`).

    Returns
    -------
    fastapi.FastAPI

    Examples
    --------
    >>> from fastapi.testclient import TestClient
    >>> client = TestClient(create_app())
    >>> client.get("/api/trim?aircraft=A320&altitude=FL260&mach=0.7&static_margin=0.2&mass_coeff=0.5").json()["status"]
    'ok'
    >>> r = client.get("/api/trim?aircraft=A320&altitude=20000&mach=0.7&static_margin=0.2&mass_coeff=0.5")
    >>> r.status_code, r.json()["error"][:40]
    (422, 'altitude (m) = 20000 is outside the allo')
    """
    # lazy: fastapi takes about 0.4 s to import, and the heavy workers import this module (for
    # heavy_task) without ever building an application
    from fastapi import FastAPI
    from fastapi.exceptions import RequestValidationError

    count = default_heavy_workers() if heavy_workers is None else int(heavy_workers)
    if count < 0:
        raise InputError(f"heavy_workers = {count} must be >= 0")
    if not heavy_deadline > 0:
        raise InputError(f"heavy_deadline = {heavy_deadline} s must be > 0")
    extra = tuple(aircraft)
    serve_aircraft(extra)
    serve_exercises(exercises)
    heavy = HeavyWorkers(count, deadline=float(heavy_deadline), task=heavy_task,
                         warm_up=functools.partial(warm_up, heavy=True, aircraft=extra))

    @asynccontextmanager
    async def lifespan(app):
        heavy.start()
        try:
            yield
        finally:
            heavy.shutdown()

    parse_altitude("FL100")  # build the unit registry once, before the first request
    if not WARM.is_set():
        threading.Thread(target=warm_up, name="flightdyn-warm-up", daemon=True).start()
    app = FastAPI(title="flightdyn explorer API", version=__version__, docs_url=None, redoc_url=None,
                  openapi_url="/openapi.json", lifespan=lifespan,
                  description="JSON API of the flightdyn explorer: the command line's flags as parameters, "
                              "its JSON documents as answers.")
    app.state.limiters = {}
    app.state.heavy = heavy
    for path, route in ROUTES.items():
        extra = {"parameters": _openapi_parameters(route.params), "x-example": route.example}
        app.add_api_route(path, _endpoint(path, route, post=False), methods=["GET"], summary=route.summary,
                          openapi_extra=extra, tags=list(route.tags), name=f"get {path}")
        if route.post:
            app.add_api_route(path, _endpoint(path, route, post=True), methods=["POST"],
                              summary=route.summary + " (JSON body)", openapi_extra=_post_body(route.params),
                              tags=list(route.tags), name=f"post {path}")

    @app.exception_handler(StarletteHTTPException)
    async def http_error(request, exc):
        message = {404: f"no such page or route: {request.url.path[:200]}",
                   405: f"method {request.method} is not allowed on {request.url.path[:200]}"}.get(
            exc.status_code, str(exc.detail))
        return error_response(exc.status_code, message, {404: "not_found", 405: "method"}.get(exc.status_code, "error"))

    @app.exception_handler(RequestValidationError)
    async def validation_error(request, exc):
        return error_response(422, "; ".join(str(e.get("msg", e)) for e in exc.errors())[:500])

    @app.api_route("/", methods=["GET", "HEAD"], include_in_schema=False)
    async def index():
        return FileResponse(STATIC_DIR / "index.html", media_type="text/html", headers={"Cache-Control": "no-cache"})

    @app.get("/index.html", include_in_schema=False)
    async def index_html():
        return RedirectResponse("/")

    @app.get("/vendor/plotly.min.js", include_in_schema=False)
    async def plotly_js():
        path = plotly_js_path()
        if path is None:
            return error_response(404, "plotly.min.js is not in the installed plotly package: pip install plotly")
        return FileResponse(path, media_type="text/javascript", headers={"Cache-Control": "public, max-age=86400"})

    @app.get("/docs", include_in_schema=False)
    async def docs():
        return HTMLResponse(docs_page(app.openapi()))

    app.mount("/static", StaticFiles(directory=STATIC_DIR), name="static")
    app.add_middleware(Guard, allowed_hosts=allowed_hosts)
    return app
