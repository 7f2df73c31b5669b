"""Sphinx configuration of the flightdyn documentation site.

Build (from the repository root): ``.venv/bin/sphinx-build -W docs docs/_build/html``.
"""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))

import flightdyn  # noqa: E402
from flightdyn_docs import track_figures  # noqa: E402

track_figures()  # the study functions draw outside pyplot: see flightdyn_docs.figure_scraper

project = "flightdyn"
author = "flightdyn developers"
copyright = "2026, flightdyn developers"
version = release = flightdyn.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "numpydoc",
    "sphinx_gallery.gen_gallery",
    "myst_parser",
    "flightdyn_docs",
]

#: The modules of the API reference, one page each (the README's layout). Add a new module here.
def _library_modules() -> list[str]:
    """Every module of the package (the API reference covers them all), by layer then name."""
    import pkgutil

    import flightdyn

    names = [m.name.removeprefix("flightdyn.") for m in pkgutil.walk_packages(flightdyn.__path__, "flightdyn.")]
    return sorted(n for n in names if n != "__main__")


flightdyn_api_modules = _library_modules()

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build", "tutorials_src/README.rst", "howto_src/README.rst", "**.ipynb", "**.py.md5",
                    "**.codeobj.json", "sg_execution_times.rst"]
templates_path = []
highlight_language = "text"  # unlabelled blocks (BENCHMARKS.md output, formulas in docstrings) are not Python
html_static_path = ["_static"]
html_css_files = ["flightdyn.css"]
html_theme = "pydata_sphinx_theme"
html_title = f"flightdyn {release}"
html_theme_options = {
    "navigation_with_keys": False,
    "header_links_before_dropdown": 7,
    "show_toc_level": 2,
    "footer_start": ["copyright"],
    "footer_end": ["sphinx-version"],
    "secondary_sidebar_items": ["page-toc", "sourcelink"],
}
html_sidebars = {"index": [], "benchmarks": [], "decisions": []}
html_last_updated_fmt = None

# autodoc + numpydoc: every public object of a module, its docstring in numpydoc form.
autodoc_default_options = {"member-order": "bysource"}
autodoc_typehints = "none"
autodoc_preserve_defaults = True
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
numpydoc_validation_checks = set()

suppress_warnings = ["myst.header"]  # BENCHMARKS.md is included below the page's own title
myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3

# sphinx-gallery: the tutorials and how-to guides are Python scripts executed at every build
# (an example that raises fails the build), each downloadable as .py and .ipynb. Unchanged
# examples are not re-run while docs/tutorials and docs/howto are kept (md5 of the source).
sphinx_gallery_conf = {
    "examples_dirs": ["tutorials_src", "howto_src"],
    "gallery_dirs": ["tutorials", "howto"],
    "filename_pattern": r"\.py$",
    "within_subsection_order": "FileNameSortKey",
    "capture_repr": ("_repr_html_", "__repr__"),
    "ignore_repr_types": r"matplotlib\.",  # a Figure ends a cell so that Jupyter shows it; the page shows the image
    "download_all_examples": False,
    "remove_config_comments": True,
    "reset_modules": ("matplotlib",),
    "show_memory": False,
    "show_signature": False,
    "min_reported_time": 1e9,
    "abort_on_example_error": False,
    "only_warn_on_example_error": False,
    "image_scrapers": ("flightdyn_docs.figure_scraper", "matplotlib"),
    "matplotlib_animations": False,
}
