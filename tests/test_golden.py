"""The JSON contract does not move: outputs are identical to files recorded before the restructuring.

The files in ``tests/golden/`` were written by the commands below on commit c6a5801 (before the
package was split into layers, issue 11), and any change of a digit or a key fails here. To record
them again after a deliberate change of the model, run each command with its output redirected to
the file (``sweep_seed.json`` is stored gzipped).
"""

import gzip
import json
from pathlib import Path

import pytest

from flightdyn.cli import main

GOLDEN = Path(__file__).parent / "golden"

COMMANDS = {
    "trim_A320.json": "trim --aircraft A320 --altitude FL260 --mach 0.7 --static-margin 0.2 --mass-coeff 0.5",
    "trim_B737-300_no_eq.json": "trim --aircraft B737-300 --altitude 3000 --mach 0.3 --static-margin 0.2 --mass-coeff 1",
    "modes_A321.json": "modes --aircraft A321 --altitude 8000 --mach 0.75 --static-margin 0.5 --mass-coeff 0.3 --gamma 2",
    "modes_B737-300_no_eq.json": "modes --aircraft B737-300 --altitude 3000 --mach 0.3 --static-margin 0.2 --mass-coeff 1",
    "sweep_seed.json.gz": "sweep",
    "sweep_gamma.json": ("sweep --aircraft A320 A319 --altitude 1000:11000:5000 --mach 0.3 0.6 0.86 "
                         "--static-margin -0.1 0.2 --mass-coeff 0.1 1 --gamma -3"),
    "turn_speed_bank.json": "turn --speed 180kt --bank 27",
    "turn_table_radius.json": "turn --table radius",
    "turn_standard_rates.json": "turn --speed 250kt --standard-rates",
    "turn_aircraft.json": "turn --aircraft A320 --altitude FL200 --mach 0.6 --mass-coeff 0.5 --static-margin 0.2",
}


def recorded(name: str):
    path = GOLDEN / name
    text = gzip.decompress(path.read_bytes()).decode() if name.endswith(".gz") else path.read_text()
    return json.loads(text)


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_json_output_is_identical_to_the_recorded_one(name, capsys):
    assert main(COMMANDS[name].split() + ["--json"]) == 0
    assert json.loads(capsys.readouterr().out) == recorded(name)
