"""
Your own aircraft file
======================

Describe an aircraft in a TOML (or JSON) file with the schema of the six airliners
(``src/flightdyn/model/data/airliners.toml``) and use it everywhere a name is accepted:
``fd.get_aircraft("my_x1.toml")`` or ``flightdyn report --aircraft my_x1.toml``. The quickest
start is ``flightdyn aircraft --template > my_x1.toml`` (every field commented, with its unit,
range and seed symbol); ``flightdyn aircraft --check my_x1.toml`` checks it. The name is resolved
once: every study, report and slide function takes the :class:`~flightdyn.Aircraft` itself.
"""

# %%
# Write the file
# --------------
# Units are in the key names (SI). ``f0_total_n`` is the total sea-level static thrust of all
# engines (eq. (24)); the geometry is Table 2's, the masses Table 3's.
import tempfile
from pathlib import Path

import flightdyn as fd

text = """
[[aircraft]]
name = "X1"
full_name = "My X-1"
f0_total_n = 200000.0
aspect_ratio = 9.0
tail_aspect_ratio = 5.0
wing_area_m2 = 120.0
tail_area_m2 = 30.0
mean_chord_m = 4.0
fuselage_length_m = 37.0
mtow_kg = 70000.0
owe_kg = 40000.0
"""
folder = Path(tempfile.mkdtemp())
path = folder / "my_x1.toml"
path.write_text(text)

# %%
# Load it and use it
# ------------------
# The file is checked when it is read (positive sizes, MTOW > OWE, ...): a bad value is one
# clear error naming the field.
ac = fd.get_aircraft(str(path))
ac

# %%
tr = fd.trim(ac, altitude=8000, mach=0.7, static_margin=0.2, mass_coeff=0.5)
tr

# %%
fd.modes(fd.linearize(tr))

# %%
# Every study takes the aircraft object; here the steepest turn of the X1 (session's turn limits).
from flightdyn.studies.turns import turn_limits_study

print(turn_limits_study(ac).finding("en"))

# %%
# What the file does not give (real limits, an OpenAP type, a JSBSim model) is said, never fatal:
from flightdyn.validation import missing_references

missing_references(ac)

# %%
# A mistake in the file is refused with one line:
bad = folder / "bad.toml"
bad.write_text(text.replace("owe_kg = 40000.0", "owe_kg = 90000.0"))
try:
    fd.get_aircraft(str(bad))
except fd.FlightdynError as error:
    print(type(error).__name__, ":", error)
