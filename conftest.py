"""Doctest namespace for the package's examples: ``get_aircraft`` is there, as in a user's session
after ``from flightdyn import get_aircraft`` (names are resolved at the edge, SPEC decision 17)."""

import pytest


@pytest.fixture(autouse=True)
def _doctest_names(doctest_namespace):
    from flightdyn import get_aircraft

    doctest_namespace["get_aircraft"] = get_aircraft
