"""
Level turns
===========

The turn document: the exact relations of a coordinated level turn, the pilots' rules of
thumb, the document's tables, and the steepest turn an aircraft of the model can fly. The
figures are the report's turn section for the A320 (:mod:`flightdyn.studies.turns`).
"""

# %%
# One turn
# --------
# Any two of speed, bank, radius, rate and half-turn time fix the others (SI inside).
import flightdyn as fd

turn = fd.level_turn_aviation(speed_kt=180, bank_deg=27)
turn

# %%
# The same turn in SI, from the speed and the rate of turn (3 °/s, "rate one"):
import numpy as np

fd.level_turn(speed=turn.speed, rate=np.deg2rad(3.0))

# %%
# The document's table of radii, cell for cell with g = 9.81 m/s²
# ----------------------------------------------------------------
table = fd.turn_table("radius", g=9.81)
print(table.unit)
table.values

# %%
# The steepest turn of the A320 at 10 000 m, M 0.7
# -------------------------------------------------
fd.turn_limits(fd.get_aircraft("A320"), altitude=10000, mach=0.7, static_margin=0.2, mass_coeff=0.5)

# %%
# The figures of the report
# -------------------------
from flightdyn.studies import turns

ac = fd.get_aircraft("A320")  # names are resolved once, here; every study takes the Aircraft

# %%
# The document's three tables recomputed, and the cells that change with g = 9.80665:
tables = turns.seed_tables()
print(tables.finding())
tables.plot()

# %%
# The pilots' rules of thumb against the exact relations:
rules = turns.rules_of_thumb()
print(rules.finding())
rules.plot()

# %%
# The steepest level turns of the A320 over its envelope:
limits = turns.turn_limits_study(ac)
print(limits.finding())
limits.plot()
