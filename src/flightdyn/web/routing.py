"""What one route of the explorer's API is: its handler, its parameters and its documentation.

Defined apart from :mod:`flightdyn.web.app` so that the modules of routes
(:mod:`flightdyn.web.classroom`, …) describe their routes without importing the application.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Route:
    """One API route: its handler, parameters (name -> description) and documentation.

    Attributes
    ----------
    handler : callable
        Raw parameters (a mapping of texts or JSON values) -> one JSON-ready document (or a file).
    params : mapping of str to str
        Allowed parameters and their descriptions (the OpenAPI text and the "missing" messages).
    summary, example : str
        One line of documentation and an example query string.
    post : bool
        Also answer a POST with a JSON body.
    heavy : bool
        Computed in a worker process, with a deadline.
    check : callable, optional
        Cheap checks of the raw parameters (sizes counted, not built), run in the server before a
        heavy route waits for a worker; raises :class:`~flightdyn.core.errors.InputError`.

    Examples
    --------
    >>> Route(dict, {}, "nothing to compute", post=False).heavy
    False
    """

    handler: Callable[[Mapping], dict]
    params: Mapping[str, str]
    summary: str
    example: str = ""
    post: bool = True
    heavy: bool = False
    check: Callable[[Mapping], None] | None = None
    tags: tuple[str, ...] = field(default=("flightdyn",))
