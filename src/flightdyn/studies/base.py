"""What every study question returns: its data, the numbers behind its finding, a figure.

A :class:`Study` is frozen. ``data`` holds the curves or tables (xarray or pandas),
``numbers`` the headline values the finding quotes, typed: a frozen :class:`Numbers` of the
question (:mod:`flightdyn.studies.results`; SI, angles in rad unless the name says ``_deg``),
``finding(lang)`` the short written answer, and ``plot(ax=None, lang=...)`` draws the figure
(matplotlib is imported only then, with the Agg backend).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field, fields
from functools import cache
from typing import Any

from flightdyn.i18n import check_lang, locale


@cache
def _names(cls: type) -> tuple[str, ...]:
    return tuple(f.name for f in fields(cls))


@dataclass(frozen=True, eq=False)
class Numbers(Mapping):
    """The values one study found, typed: a frozen dataclass per question (:mod:`flightdyn.studies.results`).

    Read by attribute (``numbers.altitude_ratio``) or by name, as a read-only mapping of its fields
    (``numbers["altitude_ratio"]``): the catalogue's messages are filled and ``summary.json`` is
    written from that view, whose names are the public contract's.
    """

    def __getitem__(self, name: str) -> Any:
        if name not in _names(type(self)):
            raise KeyError(name)
        return getattr(self, name)

    def __iter__(self) -> Iterator[str]:
        return iter(_names(type(self)))

    def __len__(self) -> int:
        return len(_names(type(self)))


@dataclass(frozen=True, eq=False)
class NoEquilibriumNumbers(Numbers):
    """The numbers of the text block that stands for a section needing an equilibrium the aircraft has not."""

    no_equilibrium: bool = True


@dataclass(frozen=True)
class Study:
    """One question of a session: data, numbers, finding, figure.

    Attributes
    ----------
    key : str
        ``"s1q1"``, ``"s2q5"``, …
    title : Mapping
        ``{lang: text}`` for every language of the catalogue (a :class:`~flightdyn.studies.prose.Said`).
    data : xarray.Dataset or pandas.DataFrame
    numbers : Numbers
        Values quoted in the finding, typed (the question's class of :mod:`flightdyn.studies.results`),
        in SI (or with the unit in the name).
    findings : Mapping
        ``{lang: text}``: the finding's catalogue message and the values from ``numbers`` that fill it
        (a :class:`~flightdyn.studies.prose.Said`), written in a language when it is read.
    plotter : callable
        ``plotter(study, fig, lang, ax)`` draws into the matplotlib Figure ``fig`` (or returns a
        Figure of its own, for charts drawn by another module): a function of :mod:`flightdyn.plotting`
        that reads the study's result alone (``plotting/session1.py`` … ``plotting/validity.py``).
    table : pandas.DataFrame or None
        The small table shown beside the figure in the report.
    subject : str
        What the study is of, as its figure's title names it: the aircraft's full name ("" for a study
        of no aircraft, such as the seed's turn tables).
    """

    key: str
    title: dict
    data: Any
    numbers: Numbers
    findings: dict
    plotter: Callable = field(repr=False)
    table: Any = None
    subject: str = ""

    def __post_init__(self):
        if not isinstance(self.numbers, Numbers):
            raise TypeError(f"study {self.key}: numbers must be a typed Numbers (flightdyn.studies.results), "
                            f"got {type(self.numbers).__name__}")

    def finding(self, lang: str = "en") -> str:
        """The written answer in ``lang``: its message filled now, its numbers written by the language's
        locale, its punctuation the language's."""
        return locale(lang).punctuate(self.findings[check_lang(lang)])

    def heading(self, lang: str = "en") -> str:
        """The question's title in ``lang``."""
        return locale(lang).punctuate(self.title[check_lang(lang)])

    def plot(self, ax=None, *, lang: str = "en"):
        """Draw the figure and return it (a new 16:9 figure unless ``ax`` is given)."""
        from flightdyn.plotting.style import new_figure

        fig = ax.figure if ax is not None else new_figure()
        own = self.plotter(self, fig, check_lang(lang), ax)
        from flightdyn.plotting.style import localize, place_legends

        return place_legends(localize(own if own is not None else fig, lang))


def no_equilibrium_study(section: str, aircraft, reason: str) -> Study:
    """A text-only block for a section whose questions need an equilibrium ``aircraft`` does not have.

    ``reason`` is the English message of the :class:`~flightdyn.core.errors.NoEquilibriumError`
    (quoted in the English text only).
    """
    from flightdyn.studies.prose import texts

    return Study(f"{section}-none", texts("report.no_equilibrium_title"), None,
                 NoEquilibriumNumbers(), texts("report.no_equilibrium", name=aircraft.name, reason=reason), None)
