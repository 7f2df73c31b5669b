"""The turn section's new tables: the seed's rate-one table and worked examples against closed forms."""

import math

import pytest

from flightdyn.core.constants import NAUTICAL_MILE
from flightdyn.studies import turns

KT = 1852.0 / 3600.0
G = 9.81  # the seed's g (SPEC decision 1)


def test_rate_one_table_exact_values():
    st = turns.rate_one_table()
    frame = st.data
    assert list(frame["speed_kt"]) == [100, 120, 140, 160, 180, 200, 220, 240]
    for _, row in frame.iterrows():
        v = row["speed_kt"] * KT
        omega = math.radians(3.0)  # 180°/min
        assert row["bank_exact_deg"] == pytest.approx(math.degrees(math.atan(omega * v / G)), rel=1e-9)
        assert row["radius_exact_nm"] == pytest.approx(v / omega / NAUTICAL_MILE, rel=1e-9)
        assert row["bank_rule_deg"] == pytest.approx(0.15 * row["speed_kt"])
    assert frame["bank_seed_deg"].tolist() == [15, 18, 21, 24, 27, 30, 33, 36]


def test_worked_examples_exact_values():
    frame = turns.worked_examples().data
    row = frame[frame.example == "220 kt, 27°: radius (NM)"].iloc[0]
    v = 220 * KT
    assert row["exact"] == pytest.approx(v**2 / (G * math.tan(math.radians(27))) / NAUTICAL_MILE, rel=1e-9)
    assert row["seed"] == 1.4 and row["rule"] == pytest.approx(220 / 100 + 220 / 1000 - 1)
    row = frame[frame.example == "250 kt, 27°: half turn (s)"].iloc[0]
    v = 250 * KT
    assert row["exact"] == pytest.approx(math.pi * v / (G * math.tan(math.radians(27))), rel=1e-9)
