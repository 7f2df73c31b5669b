"""The six airliners of the seed, lookup by any usual spelling, and user data files.

The data live in ``data/airliners.toml`` (tables 1–3 of the seed). A user file has the same
schema (TOML or JSON, one ``[[aircraft]]`` table per aircraft) and is checked field by field.
"""

from __future__ import annotations

import json
import math
import re
import tomllib
from functools import lru_cache
from importlib import resources
from pathlib import Path

from flightdyn.core.errors import AircraftDataError, InputError
from flightdyn.core.files import SAFE_NAME, check_regular_file
from flightdyn.model.aircraft import Aircraft

#: File keys (with their unit) → Aircraft attribute.
FILE_FIELDS: dict[str, str] = {
    "f0_total_n": "max_thrust",
    "aspect_ratio": "aspect_ratio",
    "tail_aspect_ratio": "tail_aspect_ratio",
    "wing_area_m2": "wing_area",
    "tail_area_m2": "tail_area",
    "mean_chord_m": "mean_chord",
    "fuselage_length_m": "fuselage_length",
    "mtow_kg": "mtow",
    "owe_kg": "owe",
}
TEXT_FIELDS = ("name", "full_name", "team", "engine")

#: Plausible range of each numeric field (file key → (low, high), in the key's unit): a transport
#: aircraft from a light twin to the largest airliner; a value outside is a typing error.
FIELD_RANGES: dict[str, tuple[float, float]] = {
    "f0_total_n": (1.0e3, 2.0e6),
    "aspect_ratio": (2.0, 25.0),
    "tail_aspect_ratio": (1.0, 15.0),
    "wing_area_m2": (5.0, 1000.0),
    "tail_area_m2": (0.5, 300.0),
    "mean_chord_m": (0.3, 20.0),
    "fuselage_length_m": (3.0, 100.0),
    "mtow_kg": (500.0, 700000.0),
    "owe_kg": (300.0, 400000.0),
}
#: Largest aircraft data file read, bytes (the six airliners take 3 kB).
MAX_FILE_BYTES = 1_000_000
#: Longest text field (full name, team, engine), characters.
MAX_TEXT_LENGTH = 100


def _key(text: str) -> str:
    return re.sub(r"[^a-z0-9]", "", text.lower())


def aircraft_from_record(record: dict, *, source: str) -> Aircraft:
    """Build and check one :class:`Aircraft` from a data-file table.

    Raises
    ------
    AircraftDataError
        Naming the missing, non-numeric or non-positive field, and the file.
    """
    if not isinstance(record, dict):
        raise AircraftDataError(f"{source}: each [[aircraft]] entry must be a table, got {type(record).__name__}",
                                code="aircraft_not_table")
    label = record.get("name", "?")
    if not isinstance(label, str) or not label.strip():
        raise AircraftDataError(f"{source}: an aircraft has no 'name' (a non-empty string is required)",
                                code="aircraft_name_missing")
    label = label.strip()
    if not SAFE_NAME.fullmatch(label):
        raise AircraftDataError(f"{source}: aircraft name {_shown(label)} is not allowed: use 1-64 letters, digits, "
                                "'_', '.', '+' or '-', starting with a letter or a digit (it names the output folders)",
                                code="aircraft_name_refused", value=_shown(label))
    values: dict[str, object] = {"name": label}
    for key in TEXT_FIELDS[1:]:
        value = record.get(key, label if key == "full_name" else "")
        if not isinstance(value, str):
            raise AircraftDataError(f"{source}: aircraft {label!r}: field '{key}' must be text, got {_shown(value)}",
                                    code="aircraft_text_field", field=key, value=_shown(value), most=MAX_TEXT_LENGTH)
        if len(value) > MAX_TEXT_LENGTH or not value.isprintable():
            raise AircraftDataError(f"{source}: aircraft {label!r}: field '{key}' must be printable text of at most "
                                    f"{MAX_TEXT_LENGTH} characters (no control characters), got {_shown(value)}",
                                    code="aircraft_text_field", field=key, value=_shown(value), most=MAX_TEXT_LENGTH)
        values[key] = value
    for key, attr in FILE_FIELDS.items():
        if key not in record:
            raise AircraftDataError(f"{source}: aircraft {label!r}: missing field '{key}'", code="aircraft_field_missing",
                                    field=key)
        value = record[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise AircraftDataError(f"{source}: aircraft {label!r}: field '{key}' must be a number, got {_shown(value)}",
                                    code="aircraft_field_number", field=key, value=_shown(value))
        low, high = FIELD_RANGES[key]
        if not (isinstance(value, float) and not math.isfinite(value)) and low <= value <= high:
            values[attr] = float(value)
        else:
            raise AircraftDataError(f"{source}: aircraft {label!r}: field '{key}' = {_shown(value)} is outside the "
                                    f"plausible range [{low:g}, {high:g}]", code="aircraft_field_range", field=key,
                                    value=_shown(value), low=low, high=high)
    count = record.get("engine_count", 2)
    if isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= 8:
        raise AircraftDataError(f"{source}: aircraft {label!r}: field 'engine_count' must be a whole number from 1 to 8, "
                                f"got {_shown(count)}", code="aircraft_engine_count", value=_shown(count))
    if values["mtow"] <= values["owe"]:
        raise AircraftDataError(
            f"{source}: aircraft {label!r}: mtow_kg = {values['mtow']:g} must exceed owe_kg = {values['owe']:g}",
            code="aircraft_mass_order", mtow=values["mtow"], owe=values["owe"])
    reference = _reference_fields(record, label, source)
    known = set(FILE_FIELDS) | set(TEXT_FIELDS) | set(REFERENCE_FIELDS)
    unknown = sorted(set(record) - known)
    if unknown:
        shown = ", ".join(_shown(k) for k in unknown[:5])
        raise AircraftDataError(f"{source}: aircraft {label!r}: unknown field{'s' if len(unknown) > 1 else ''} {shown}; allowed: {', '.join(sorted(known))}",
                                code="aircraft_unknown_fields", fields=shown)
    return Aircraft(engine_count=count, source=source, **values, **reference)


#: Optional fields beside those of tables 1–3: the engine count and what the model is compared with.
REFERENCE_FIELDS = ("engine_count", "openap_type", "jsbsim_model", "limits")
#: JSBSim aircraft a file may name (the two that JSBSim's distribution models).
JSBSIM_CHOICES = ("A320", "737")


def _reference_fields(record: dict, label: str, source: str) -> dict:
    """``openap_type``, ``jsbsim_model`` and ``limits`` of a file's aircraft, checked (all optional)."""
    from flightdyn.model.limits import LIMIT_FIELDS, cs25_limit_load_factor, limits_from_values

    where = f"{source}: aircraft {label!r}"
    out: dict = {}
    openap_type = record.get("openap_type", "")
    if not isinstance(openap_type, str) or not re.fullmatch(r"[a-z0-9]{0,8}", openap_type):
        raise AircraftDataError(f"{where}: field 'openap_type' must be an OpenAP type code of up to 8 lower-case "
                                f"letters and digits (e.g. 'a320', 'b738'), got {_shown(openap_type)}",
                                code="aircraft_openap_type", value=_shown(openap_type))
    out["openap_type"] = openap_type
    jsbsim = record.get("jsbsim_model", "")
    if jsbsim not in ("", *JSBSIM_CHOICES):
        raise AircraftDataError(f"{where}: field 'jsbsim_model' = {_shown(jsbsim)}: JSBSim models "
                                f"{' and '.join(repr(c) for c in JSBSIM_CHOICES)} only (or leave it out)",
                                code="aircraft_jsbsim_model", value=_shown(jsbsim), choices=", ".join(JSBSIM_CHOICES))
    out["jsbsim_model"] = jsbsim
    table = record.get("limits")
    if table is None:
        return out
    if not isinstance(table, dict):
        raise AircraftDataError(f"{where}: 'limits' must be a table ([aircraft.limits]), got {_shown(table)}",
                                code="aircraft_limits_table", value=_shown(table))
    unknown = sorted(set(table) - set(LIMIT_FIELDS))
    if unknown:
        raise AircraftDataError(f"{where}: unknown limit{'s' if len(unknown) > 1 else ''} {', '.join(_shown(k) for k in unknown[:5])}; "
                                f"allowed: {', '.join(LIMIT_FIELDS)}", code="aircraft_unknown_limits",
                                limits=", ".join(_shown(k) for k in unknown[:5]), allowed=", ".join(LIMIT_FIELDS))
    values, sources = {}, {}
    for key, entry in table.items():
        attr, factor, (low, high), _meaning = LIMIT_FIELDS[key]
        value, text = (entry.get("value"), entry.get("source", "")) if isinstance(entry, dict) else (entry, "")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
                or not low <= value <= high:
            raise AircraftDataError(f"{where}: limit '{key}' = {_shown(value)} must be a number in the plausible "
                                    f"range [{low:g}, {high:g}]", code="aircraft_limit_range", limit=key,
                                    value=_shown(value), low=low, high=high)
        if not isinstance(text, str) or len(text) > 2 * MAX_TEXT_LENGTH or not text.isprintable():
            raise AircraftDataError(f"{where}: the source of limit '{key}' must be printable text of at most "
                                    f"{2 * MAX_TEXT_LENGTH} characters", code="aircraft_limit_source", limit=key,
                                    most=2 * MAX_TEXT_LENGTH)
        values[attr] = float(value) * factor
        sources[key] = text or "not given in the file"
    if not values:
        return out
    if "load_factor_limit" not in values and "mtow" in values:
        values["load_factor_limit"] = float(cs25_limit_load_factor(values["mtow"]))
        sources["load_factor_limit"] = "CS-25.337(b) at the file's mtow_kg limit (not given in the file)"
    out["limits"] = limits_from_values(label, values, sources, openap_type=openap_type)
    return out


def _shown(value, limit: int = 40) -> str:
    """``repr(value)`` shortened, safe to print (control characters escaped)."""
    text = repr(value) if not isinstance(value, int) or abs(value) < 10**30 else f"an integer of {len(str(value))} digits"
    return text if len(text) <= limit else text[: limit - 3] + "..."


def parse_aircraft_document(document: dict, *, source: str) -> tuple[Aircraft, ...]:
    """All aircraft of a parsed TOML/JSON document (``{"aircraft": [ {...}, ... ]}``)."""
    records = document.get("aircraft") if isinstance(document, dict) else None
    if not isinstance(records, list) or not records:
        raise AircraftDataError(f"{source}: expected a list 'aircraft' of tables ([[aircraft]] in TOML)")
    return tuple(aircraft_from_record(r, source=source) for r in records)


def load_aircraft_file(path: str | Path) -> tuple[Aircraft, ...]:
    """Load aircraft from a user file (``.toml`` or ``.json``) with the package's schema.

    Raises
    ------
    AircraftDataError
        If the file is missing, unreadable or any field is invalid.
    """
    shown = _shown(str(path), 120)
    if "\0" in str(path):
        raise AircraftDataError(f"aircraft file {shown}: a file name cannot hold a NUL character")
    path = Path(path)
    check_regular_file(path, AircraftDataError, unreadable=f"cannot read aircraft file {shown}",
                       not_regular=f"aircraft file {shown} is not a regular file (a folder, device or pipe)")
    try:
        with path.open("rb") as handle:
            raw = handle.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise AircraftDataError(f"cannot read aircraft file {shown}: {exc.strerror or exc}") from None
    if len(raw) > MAX_FILE_BYTES:
        raise AircraftDataError(f"aircraft file {shown} is larger than {MAX_FILE_BYTES // 1000} kB: "
                                "an aircraft file holds a few tables of numbers")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise AircraftDataError(f"aircraft file {shown} is not UTF-8 text") from None
    try:
        document = json.loads(text) if path.suffix.lower() == ".json" else tomllib.loads(text)
    except (tomllib.TOMLDecodeError, json.JSONDecodeError, ValueError) as exc:
        raise AircraftDataError(f"aircraft file {shown} is not valid {path.suffix.lstrip('.') or 'TOML'}: "
                                f"{' '.join(str(exc).split())[:200]}") from None
    except RecursionError:
        raise AircraftDataError(f"aircraft file {shown} is nested too deeply: an aircraft file holds "
                                "[[aircraft]] tables of numbers and text") from None
    found = parse_aircraft_document(document, source=str(path))
    for ac in found:
        check_not_builtin(ac, f"aircraft file {shown}")
    names = [ac.name for ac in found]
    if len(set(map(_key, names))) != len(names):
        raise AircraftDataError(f"aircraft file {shown}: two aircraft share a name in {names}: name each once")
    return found


def check_not_builtin(aircraft: Aircraft, where: str) -> Aircraft:
    """Refuse a user's aircraft whose name is a built-in's in any accepted spelling (SPEC decision 17).

    Raises
    ------
    AircraftDataError
        Asking to rename it, so that its data are never taken for the built-in's.
    """
    clash = _index().get(_key(aircraft.name))
    if clash is not None:
        raise AircraftDataError(f"{where}: name {aircraft.name!r} is the built-in {clash.name}'s; rename it "
                                f"(e.g. name = \"{aircraft.name}-mod\") so that its data are not taken for the "
                                f"{clash.full_name}'s", code="aircraft_builtin_name", name=aircraft.name,
                                builtin=clash.name)
    return aircraft


@lru_cache(maxsize=1)
def _builtin() -> tuple[Aircraft, ...]:
    """The six aircraft of tables 1–3, each with its real limits and references (``data/limits.toml``)."""
    from dataclasses import replace

    from flightdyn.model.limits import builtin_reference

    text = resources.files("flightdyn.model").joinpath("data/airliners.toml").read_text(encoding="utf-8")
    found = parse_aircraft_document(tomllib.loads(text), source="seed tables 1-3 (airliners.toml)")
    return tuple(replace(ac, **builtin_reference(ac.name)) for ac in found)


@lru_cache(maxsize=1)
def _index() -> dict[str, Aircraft]:
    index: dict[str, Aircraft] = {}
    for ac in _builtin():
        keys = {_key(ac.name), _key(ac.full_name), _key(ac.full_name.split(" ", 1)[-1]), _key(ac.team)}
        for key in keys:
            index[key] = ac
    return index


def list_aircraft() -> list[Aircraft]:
    """The six aircraft of the seed, in the order of Table 1 (teams Alpha to Foxtrot)."""
    return list(_builtin())


def aircraft_names() -> list[str]:
    """Short names of the built-in aircraft: ``A320``, ``B737-800``, …"""
    return [ac.name for ac in _builtin()]


def get_aircraft(name: str | Aircraft) -> Aircraft:
    """Look an aircraft up by any usual spelling, or load it from a data file.

    Parameters
    ----------
    name : str or Aircraft
        ``"A320"``, ``"a320"``, ``"A-320"``, ``"Airbus A-320"``, a team name (``"Alpha"``), or the
        path of a ``.toml``/``.json`` file holding exactly one aircraft.

    Raises
    ------
    InputError
        Listing the known names when ``name`` matches none.

    Examples
    --------
    >>> get_aircraft("Airbus A-320").name
    'A320'
    >>> get_aircraft("b737800").full_name
    'Boeing 737-800'
    """
    if isinstance(name, Aircraft):
        return name
    if not isinstance(name, str):
        raise InputError(f"aircraft must be a name or an Aircraft, got {name!r}")
    if name.lower().endswith((".toml", ".json")):
        found = load_aircraft_file(name)
        if len(found) != 1:
            raise AircraftDataError(f"{name}: holds {len(found)} aircraft; name one file per aircraft here")
        return found[0]
    return builtin_aircraft(name, hint="or a .toml/.json file")


#: The built-in aircraft whose JSBSim model (its 737, static margin about 0.32) has an airliner's static margin:
#: the modes' mechanisms are checked on it when an aircraft's own JSBSim file flies at a margin no airliner has
#: (JSBSim's A320: 0.83–0.85; :func:`flightdyn.validation.validate`'s ``jsbsim_reference``).
MECHANISM_REFERENCE = "B737-800"


def mechanism_reference() -> Aircraft:
    """The :class:`~flightdyn.Aircraft` of :data:`MECHANISM_REFERENCE`, resolved here, at the edge where names
    become aircraft, so that the validation below receives an object."""
    return get_aircraft(MECHANISM_REFERENCE)


def builtin_aircraft(name: str, *, extra=(), hint: str = "") -> Aircraft:
    """One of the six built-in aircraft (or of ``extra``) by any usual spelling; never reads a file.

    Parameters
    ----------
    name : str
        ``"A320"``, ``"a-320"``, ``"Airbus A-320"``, a team name.
    extra : sequence of Aircraft, optional
        Other aircraft accepted by their name (the files a server was started with).
    hint : str, optional
        Added to the list of known names in the error.

    Raises
    ------
    InputError
        Listing the known names when ``name`` matches none.

    Examples
    --------
    >>> builtin_aircraft("alpha").name
    'A320'
    """
    key = _key(str(name))
    found = _index().get(key) or next((ac for ac in extra if _key(ac.name) == key), None)
    if found is None:
        names = aircraft_names() + [ac.name for ac in extra]
        raise InputError(f"unknown aircraft {_shown(name, 60)}: known aircraft are {', '.join(names)} "
                         f"(any case, with or without the dash, or the full name){', ' + hint if hint else ''}")
    return found
