"""Fuzz of the command line (issue 9): every sub-command, every option that takes a value,
a corpus of hostile values. Whatever is typed, the CLI answers with exit status 0 (the value was
valid; it may then report progress on stderr) or 2 and exactly one line on stderr — never 1, never a traceback, never a warning line.

Long computations are replaced by stubs where a hostile value could be valid (the report
builder, the validation, the slides, the web server): what is fuzzed is parsing and validation.
"""

from __future__ import annotations

import argparse
import warnings

import pytest

from flightdyn.cli import build_parser, main

HOSTILE = [
    "", " ", "nan", "inf", "-inf", "NaN kt", "1e308", "-1e308", "1e-320", "-0", "0", "1e999", "9" * 5000,
    "0x10", "1_0", "True", "None", "[]", "{}", "1:2:3:4", "0:1:0", "5:1:1", "::", "1,,2", "M", "FL", "FL9999",
    "kt", "1e3kt/s", "3 m", "2deg/min/s", "\x1b[31mred", "\x00", "../../etc/passwd", "%s%n", "'; rm -rf /",
    "\u0669", "💥", "a" * 10000, "--", "-1", "1j", "M-0.5", "-5deg", "100000ft", "9**9**9", "2^3", "(" * 300,
]

#: The required flags of each sub-command, with valid values; a fuzzed flag replaces its own.
BASE = {
    "aircraft": [],
    "trim": ["--aircraft", "A320", "--altitude", "8000", "--mach", "0.7", "--static-margin", "0.2", "--mass-coeff", "0.5"],
    "modes": ["--aircraft", "A320", "--altitude", "8000", "--mach", "0.7", "--static-margin", "0.2", "--mass-coeff", "0.5"],
    "sweep": ["--aircraft", "A320", "--altitude", "8000", "--mach", "0.7", "--static-margin", "0.2",
              "--mass-coeff", "0.5", "--json"],
    "turn": ["--speed", "180kt", "--bank", "27"],
    "montecarlo": ["--aircraft", "A320", "--altitude", "8000", "--mach", "0.7", "--runs", "2", "--duration", "2", "--dt", "0.05",
                   "--quiet", "--json"],
    "report": ["--quiet"],
    "validate": ["--no-jsbsim", "--json"],
    "slides": ["--no-pdf", "--json"],
    "serve": ["--port", "0"],
}
#: Options whose value names an output path: fuzzed with paths inside the test's folder only.
PATH_FLAGS = {"--out", "--figure", "--error-map", "--chart"}


def _value_options(parser: argparse.ArgumentParser):
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    for name, p in sub.choices.items():
        for action in p._actions:
            if action.option_strings and action.nargs != 0 and not isinstance(action, argparse._HelpAction):
                yield name, action.option_strings[-1]


CASES = [(cmd, flag) for cmd, flag in _value_options(build_parser()) if cmd in BASE]


def _argv(cmd: str, flag: str, value: str) -> list[str]:
    base = list(BASE[cmd])
    if flag in base:
        i = base.index(flag)
        del base[i:i + 2]
    return [cmd, *base, f"{flag}={value}"]


def _stub(*args, **kwargs):
    from flightdyn.core.errors import InputError

    raise InputError("stub: the arguments were accepted")


@pytest.fixture
def stubs(monkeypatch, tmp_path):
    import importlib

    import flightdyn.report
    import flightdyn.validation

    slides_package = importlib.import_module("flightdyn.slides")  # ``flightdyn.slides`` is the function

    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(flightdyn.report, "build_report", lambda *a, **k: [])
    monkeypatch.setattr(flightdyn.validation, "validate", _stub)
    monkeypatch.setattr(slides_package, "slides", _stub)
    monkeypatch.setattr(slides_package, "write_decks", _stub)
    try:
        import uvicorn
    except ImportError:  # pragma: no cover - uvicorn is a dependency
        return
    monkeypatch.setattr(uvicorn.Server, "run", lambda self, *a, **k: None)


def test_every_subcommand_is_fuzzed():
    assert set(BASE) <= {cmd for cmd, _ in CASES} | {"aircraft"}
    assert len(CASES) * len(HOSTILE) >= 1000


@pytest.mark.parametrize("cmd,flag", CASES, ids=[f"{c}{f}" for c, f in CASES])
def test_hostile_values_never_crash_the_cli(cmd, flag, stubs, capsys):
    failures = []
    for value in HOSTILE:
        if flag in PATH_FLAGS and ("/" in value or value in ("..", "-1", "--")):
            continue  # paths outside the test folder: covered by test_hardening_files
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            status = main(_argv(cmd, flag, value))
        err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
        runtime = [w for w in caught if issubclass(w.category, RuntimeWarning)]
        ok = status == 0 or (status == 2 and len(err) == 1 and err[0].startswith("flightdyn: error: "))
        if not ok or runtime or any("Traceback" in line for line in err):
            failures.append((value[:30], status, err[:3], [str(w.message) for w in runtime][:2]))
    assert failures == []
