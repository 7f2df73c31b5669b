"""The local web explorer behind ``flightdyn serve``: a JSON API mirroring the command line and one page.

:func:`create_app` builds the FastAPI application. Its routes under ``/api/`` take the command
line's flag names as parameters (underscores instead of dashes) and answer with the command
line's JSON documents; the page under ``/`` draws them with Plotly.js served from the installed
``plotly`` package. Nothing is loaded from the internet, no request reads or writes a file.
"""

from flightdyn.web.app import create_app

__all__ = ["create_app"]
