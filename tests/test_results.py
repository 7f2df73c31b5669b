"""Issue 24, item 4: a study returns a typed, frozen result; its figure and its finding read that result alone."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import flightdyn as fd
from flightdyn.studies.base import NoEquilibriumNumbers, Numbers, Study, no_equilibrium_study
from flightdyn.studies.results import NUMBERS_BY_KEY, MaxThrustNumbers, MissingDataNumbers


def test_every_study_returns_its_own_typed_numbers(a320_report_studies):
    """Each question of the report returns the class :data:`NUMBERS_BY_KEY` names for it, with every field set."""
    assert a320_report_studies
    for study in a320_report_studies:
        cls = NUMBERS_BY_KEY[study.key]
        assert type(study.numbers) is cls, study.key
        names = [f.name for f in dataclasses.fields(cls)]
        assert list(study.numbers) == names, study.key  # the mapping view lists the fields, in order
        assert all(study.numbers[name] is getattr(study.numbers, name) for name in names), study.key


def test_the_numbers_are_frozen(a320_report_studies):
    numbers = a320_report_studies[0].numbers
    with pytest.raises(dataclasses.FrozenInstanceError):
        numbers.altitude_ratio = 1.0
    with pytest.raises(TypeError):
        numbers["altitude_ratio"] = 1.0  # the mapping view is read-only


def test_the_classes_are_the_schema():
    """A value the class does not declare, or one it lacks, is refused when the result is made; a study whose
    numbers are a plain dict is refused too."""
    values = dict(max_thrust_n={}, altitude_ratio=0.5, density_ratio_power=0.5, mach_ratio=0.9, f0_n=1e5)
    MaxThrustNumbers(**values)
    with pytest.raises(TypeError, match="unexpected keyword"):
        MaxThrustNumbers(**values, thrust_ratio_cruise=0.2)
    with pytest.raises(TypeError, match="missing"):
        MaxThrustNumbers(**{k: v for k, v in values.items() if k != "f0_n"})
    with pytest.raises(TypeError, match="typed Numbers"):
        Study("s1q1", {}, None, values, {}, None)
    with pytest.raises(KeyError):
        MaxThrustNumbers(**values)["thrust"]


def test_thrust_numbers_by_attribute_equal_the_closed_form(a320_report_studies):
    """S1Q1 read through its typed result: at a given Mach, eq. (24)'s ratio of maximum thrusts between two
    altitudes is the density ratio to the power 0.6, the Mach factor cancelling; the densities here are the
    ISA troposphere's closed form (T = 288.15 − 0.0065 h, ρ ∝ T^4.2559), not the library's."""
    numbers = next(s for s in a320_report_studies if s.key == "s1q1").numbers
    rho = lambda h: (1 - 0.0065 * h / 288.15) ** 4.25588  # noqa: E731
    expected = (rho(10000.0) / rho(3000.0)) ** 0.6
    assert numbers.altitude_ratio == pytest.approx(expected, rel=2e-4)
    assert numbers.max_thrust_n["10000m"]["M0.40"] / numbers.max_thrust_n["3000m"]["M0.40"] == \
        pytest.approx(expected, rel=2e-4)
    assert numbers.f0_n == fd.get_aircraft("A320").max_thrust


def test_text_only_results_are_typed_too():
    block = no_equilibrium_study("session3", fd.get_aircraft("A320"), "no trim")
    assert isinstance(block.numbers, NoEquilibriumNumbers) and block.numbers["no_equilibrium"] is True
    assert MissingDataNumbers(missing=["jsbsim"]).summary == {}  # the validity headline is carried by v2 then


def test_summary_json_reads_the_typed_numbers(a320_report_studies):
    """``summary.json`` is written from the mapping view: its values are the typed fields'."""
    from flightdyn.core.jsonable import to_jsonable_tree
    from flightdyn.report import summarise

    numbers = {s.key: s.numbers for s in a320_report_studies}
    summary = to_jsonable_tree(summarise(fd.get_aircraft("A320"), numbers))
    assert summary["max_lift_to_drag"] == to_jsonable_tree(numbers["s1q6"].max_lift_to_drag)
    assert summary["phugoid"]["period_a4_s"] == pytest.approx(numbers["s3q1"].period_a4_s)
    assert sum(summary["trim_counts"].values()) == 160  # the seed's grid: 4 m_s x 2 k_m x 4 altitudes x 5 Mach
    assert isinstance(to_jsonable_tree(numbers["s3q4"]), dict)
    assert np.isfinite(summary["phugoid"]["period_a4_s"])


def test_every_class_is_a_frozen_numbers():
    for key, cls in NUMBERS_BY_KEY.items():
        assert issubclass(cls, Numbers) and cls.__dataclass_params__.frozen, key
        assert cls.__doc__ and cls.__doc__.strip(), key
