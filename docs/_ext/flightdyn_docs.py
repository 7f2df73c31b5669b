"""Sphinx extension of the flightdyn site.

- ``:seed-eq:`59``` links to equation (59) on the page *The model* (label ``eq-59``).
- Docstrings are not rewritten by hand: every citation ``eq. (N)``, ``eqs. (N), (M)–(K)``,
  ``(N)/(M)`` they hold becomes ``:seed-eq:`` links when autodoc reads them
  (:func:`link_citations`), and the object is recorded as implementing those equations.
- ``.. seed-implemented:: 59`` on *The model* is replaced, once every page is read, by the list
  of API objects whose docstrings cite (59): the links go both ways.
- The study functions draw on ``matplotlib.figure.Figure`` objects outside pyplot, which the
  gallery's own scraper does not see: :func:`figure_scraper` saves every such figure a block
  creates.
- The API reference is generated from one list, ``flightdyn_api_modules`` in ``conf.py``: one
  page per module (``api/<module>.rst``) and an index with every name of ``flightdyn.__all__``.
"""

from __future__ import annotations

import re
from pathlib import Path

from docutils import nodes
from docutils.parsers.rst import Directive
from sphinx.addnodes import pending_xref
from sphinx.util import logging

logger = logging.getLogger(__name__)

#: A citation: "eq." / "eqs." / "equation(s)" then parenthesised numbers joined by , / – - and.
CITATION = re.compile(r"(?P<kw>\b(?:[Ee]qs?\.|[Ee]quations?))(?P<sep0>\s*)"
                      r"(?P<list>\(\d{1,2}\)(?:\s*(?:,|/|–|-|and|or)\s*\(\d{1,2}\))*)")
NUMBER = re.compile(r"\((\d{1,2})\)")
RANGE = re.compile(r"\((\d{1,2})\)\s*[–-]\s*\((\d{1,2})\)")
#: Equations of the seed that exist (1)–(80).
LAST_EQUATION = 80


def cited_numbers(text: str) -> set[int]:
    """Every equation number cited in ``text``, ranges expanded: "eqs. (18)–(20)" → {18, 19, 20}."""
    found = set()
    for match in CITATION.finditer(text):
        body = match.group("list")
        found.update(int(n) for n in NUMBER.findall(body))
        for lo, hi in RANGE.findall(body):
            found.update(range(int(lo), int(hi) + 1))
    return {n for n in found if 1 <= n <= LAST_EQUATION}


def link_citations(line: str) -> str:
    """``line`` with each cited equation number written as a ``:seed-eq:`` role.

    >>> link_citations("Lift, eq. (59); drag, eqs. (71)–(74).")
    'Lift, eq. :seed-eq:`59`; drag, eqs. :seed-eq:`71`–:seed-eq:`74`.'
    """
    if line.lstrip().startswith((">>>", "...")) or "``" in line:
        return line

    def repl(match):
        body = NUMBER.sub(lambda m: f":seed-eq:`{m.group(1)}`" if 1 <= int(m.group(1)) <= LAST_EQUATION
                          else m.group(0), match.group("list"))
        sep = match.group("sep0") or " "
        return f"{match.group('kw')}{sep}{body}"

    return CITATION.sub(repl, line)


def escape_bars(line: str) -> str:
    r"""``line`` with every ``|`` outside double-backquoted literals escaped, so that the absolute
    values written in docstrings (``|f|``, ``|λ|``) are not read as reST substitutions.

    >>> escape_bars("max |r| over ``a|b``")
    'max \\|r\\| over ``a|b``'
    """
    if line.lstrip().startswith((">>>", "...")):
        return line
    parts = line.split("``")
    return "``".join(part.replace("|", "\\|") if k % 2 == 0 else part for k, part in enumerate(parts))


def seed_eq_role(name, rawtext, text, lineno, inliner, options=None, content=None):
    """``:seed-eq:`59``` → a link "(59)" to the label ``eq-59`` of *The model*."""
    number = text.strip()
    node = pending_xref("", refdomain="std", reftype="ref", reftarget=f"eq-{number}", refexplicit=True,
                        refwarn=True)
    node += nodes.inline(rawtext, f"({number})", classes=["seed-eq"])
    return [node], []


class implemented_list(nodes.General, nodes.Element):
    """Placeholder replaced by the list of implementing objects (see :func:`resolve_lists`)."""


class SeedImplemented(Directive):
    """``.. seed-implemented:: 59 [60 ...]``: the API objects citing these equations, plus the full
    names given as content (objects that implement the equation without citing it)."""

    required_arguments = 1
    optional_arguments = 10
    has_content = True

    def run(self):
        node = implemented_list()
        node["numbers"] = [int(a) for a in self.arguments]
        node["extra"] = [line.strip() for line in self.content if line.strip()]
        return [node]


def record_docstring(app, what, name, obj, options, lines):
    """autodoc-process-docstring: record the cited equations, then turn citations into links."""
    env = app.env
    numbers = cited_numbers("\n".join(lines))
    if numbers:
        registry = env.__dict__.setdefault("flightdyn_citations", {})
        anchor = f"module-{name}" if what == "module" else name
        registry.setdefault(env.docname, []).append((sorted(numbers), name, what, anchor))
    lines[:] = [link_citations(escape_bars(line)) for line in lines]


def purge(app, env, docname):
    env.__dict__.setdefault("flightdyn_citations", {}).pop(docname, None)


def resolve_lists(app, doctree, fromdocname):
    """doctree-resolved: fill each ``seed-implemented`` with links to the citing objects."""
    registry = app.env.__dict__.get("flightdyn_citations", {})
    py = app.env.get_domain("py")
    # autodoc also reads the docstrings of imported names it then skips: keep the documented ones.
    documented = {name: obj.docname for name, obj in py.objects.items()}
    documented |= {f"module-{name}": mod.docname for name, mod in py.modules.items()}
    for node in doctree.findall(implemented_list):
        wanted = set(node["numbers"])
        hits = sorted({(name, what, anchor, doc) for doc, entries in registry.items()
                       for numbers, name, what, anchor in entries
                       if wanted & set(numbers) and documented.get(anchor) == doc},
                      key=lambda h: (h[1] == "module", h[0]))
        for name in node["extra"]:
            if name not in documented:
                logger.warning(f"seed-implemented: {name!r} is not in the API reference", location=node)
            elif name not in {h[0] for h in hits}:
                hits.insert(0, (name, "function", name, documented[name]))
        para = nodes.paragraph(classes=["seed-implemented"])
        if not hits:
            para += nodes.emphasis(text="Background of the course: no function implements this equation on its own.")
            node.replace_self(para)
            continue
        para += nodes.strong(text="Implemented by: ")
        for k, (name, what, anchor, doc) in enumerate(hits):
            if k:
                para += nodes.Text(", ")
            uri = app.builder.get_relative_uri(fromdocname, doc) + "#" + anchor
            ref = nodes.reference("", "", internal=True, refuri=uri)
            ref += nodes.literal(text=name.removeprefix("flightdyn.") + (" (module)" if what == "module" else ""))
            para += ref
        node.replace_self(para)


_NEW_FIGURES: list = []


def track_figures() -> None:
    """Record every matplotlib Figure created from now on (for :func:`figure_scraper`)."""
    from matplotlib.figure import Figure

    if getattr(Figure, "_flightdyn_tracked", False):
        return
    original = Figure.__init__

    def init(self, *args, **kwargs):
        original(self, *args, **kwargs)
        _NEW_FIGURES.append(self)  # a strong reference: a figure not kept by the script is still shown

    Figure.__init__ = init
    Figure._flightdyn_tracked = True


def figure_scraper(block, block_vars, gallery_conf):
    """sphinx-gallery image scraper: the figures made outside pyplot during the block, as images.

    Figures managed by pyplot are left to the gallery's matplotlib scraper, which runs after.
    """
    from sphinx_gallery.scrapers import figure_rst

    paths = []
    while _NEW_FIGURES:
        fig = _NEW_FIGURES.pop(0)
        if getattr(fig.canvas, "manager", None) is not None or not fig.axes:
            continue
        path = next(block_vars["image_path_iterator"])
        fig.savefig(path)
        paths.append(path)
    return figure_rst(paths, gallery_conf["src_dir"])


def undocumented_constants(module: str) -> list[str]:
    """Public names assigned at the top of a module (without ``__all__``) that have no ``#:`` doc
    comment: autodoc skips them, so their pages list them with ``autodata``."""
    import ast
    import importlib

    from sphinx.pycode import ModuleAnalyzer

    mod = importlib.import_module(f"flightdyn.{module}")
    if hasattr(mod, "__all__"):
        return []
    analyzer = ModuleAnalyzer.for_module(mod.__name__)
    documented = {name for _, name in analyzer.find_attr_docs()}
    names = []
    for node in ast.parse(Path(mod.__file__).read_text()).body:
        targets = node.targets if isinstance(node, ast.Assign) else [node.target] if isinstance(node, ast.AnnAssign) else []
        names += [t.id for t in targets if isinstance(t, ast.Name) and not t.id.startswith("_")
                  and t.id not in documented and t.id not in names]
    return names


def module_page(module: str) -> str:
    title = f"flightdyn.{module}"
    text = (f"{title}\n{'=' * len(title)}\n\n.. automodule:: flightdyn.{module}\n   :members:\n"
            f"   :undoc-members:\n   :member-order: bysource\n")
    extra = undocumented_constants(module)
    if extra:
        import importlib

        mod = importlib.import_module(f"flightdyn.{module}")
        text += "\n.. rubric:: Other constants\n\n"
        for name in extra:
            value = " ".join(repr(getattr(mod, name)).split())
            value = value if len(value) <= 70 else value[:67] + "..."
            text += f".. py:data:: {name}\n   :value: {value}\n\n"
    return text


def index_page(modules: list[str]) -> str:
    """The API index: the package docstring, every name of ``flightdyn.__all__``, the module pages."""
    import flightdyn as fd

    lines = ["API reference", "=============", "",
             "Generated from the docstrings. Citations of the seed's equations link to :doc:`../model`.", "",
             ".. automodule:: flightdyn", "   :no-members:", "", "Top-level names", "---------------", "",
             "Every name of ``flightdyn.__all__``, where it is documented:", "",
             ".. list-table::", "   :header-rows: 1", "", "   * - name", "     - defined in"]
    for name in fd.__all__:
        where = defining_module(name)
        lines += [f"   * - :py:obj:`{name} <{where}.{name}>`", f"     - :py:mod:`{where}`"]
    lines += ["", "Modules", "-------", "", ".. toctree::", "   :maxdepth: 1", ""]
    lines += [f"   {m}" for m in modules]
    return "\n".join(lines) + "\n"


def defining_module(name: str) -> str:
    """The module of ``flightdyn`` where the public name ``name`` is defined."""
    import importlib

    import flightdyn as fd

    obj = getattr(fd, name)
    module = getattr(obj, "__module__", None)
    if module and module.startswith("flightdyn") and not isinstance(obj, (tuple, dict, str)):
        return module
    for sub in ("core.status", "analysis.trim", "analysis.grid", "turns.relations", "core.constants", "core.errors",
                "analysis.linear", "analysis.modes"):
        mod = importlib.import_module(f"flightdyn.{sub}")
        if name in vars(mod):
            return mod.__name__
    raise LookupError(name)


def write_api_pages(app):
    """builder-inited: write ``api/index.rst`` and one page per module of the list."""
    modules = list(app.config.flightdyn_api_modules)
    out = Path(app.srcdir) / "api"
    out.mkdir(exist_ok=True)
    pages = {"index.rst": index_page(modules)} | {f"{m}.rst": module_page(m) for m in modules}
    for name, text in pages.items():
        path = out / name
        if not path.exists() or path.read_text() != text:  # unchanged pages keep their mtime
            path.write_text(text)
    for stale in out.glob("*.rst"):
        if stale.name not in pages:
            stale.unlink()


def setup(app):
    app.add_config_value("flightdyn_api_modules", [], "env")
    app.add_role("seed-eq", seed_eq_role)
    app.add_node(implemented_list)
    app.add_directive("seed-implemented", SeedImplemented)
    app.connect("builder-inited", write_api_pages)
    app.connect("autodoc-process-docstring", record_docstring, priority=400)
    app.connect("env-purge-doc", purge)
    app.connect("doctree-resolved", resolve_lists)
    return {"version": "1", "parallel_read_safe": False, "parallel_write_safe": True}
