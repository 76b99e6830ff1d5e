"""Sphinx configuration of the twowheel documentation site.

Build it (from the repository root, with the package and the ``docs`` extra installed):

    python -m sphinx -j auto -W --keep-going -b html docs build/docs

``-j auto`` reads and writes the pages in one process per core (the notebooks execute in
parallel, one kernel each); every extension used here declares itself parallel-safe.

The existing Markdown pages are read by MyST (myst-nb), the API pages are generated from the
docstrings (autosummary, numpydoc), and the notebooks in ``notebooks/`` are copied in and executed
at build time, so their figures are the package's current output. Nothing is downloaded.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import twowheel

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent

project = "twowheel"
author = "the twowheel developers"
copyright = "2026, the twowheel developers"  # noqa: A001 (Sphinx's name)
release = twowheel.__version__
version = ".".join(release.split(".")[:2])

extensions = [
    "myst_nb",
    "numpydoc",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
]

# The notebooks live in notebooks/ (the tests execute them there); the site renders copies.
_NOTEBOOKS = DOCS / "notebooks"
_NOTEBOOKS.mkdir(exist_ok=True)
for notebook in sorted((ROOT / "notebooks").glob("*.ipynb")):
    shutil.copyfile(notebook, _NOTEBOOKS / notebook.name)

exclude_patterns = ["_build", "**.ipynb_checkpoints", "api/generated/*.examples"]
# .rst first: autosummary writes its generated pages with the first suffix.
source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
templates_path = ["_templates"]
root_doc = "index"

# MyST: $…$ and $$…$$ math, ::: fences; headings get anchors for `page.md#section` links.
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3

# Notebooks: executed at every build (their outputs are stripped in git), each within 10 min.
nb_execution_mode = "force"
nb_execution_timeout = 600
nb_execution_raise_on_error = True
nb_execution_show_tb = True

# The API: one page per public name of twowheel.__all__ (docs/api/index.md), from its docstring.
autosummary_generate = True
autosummary_imported_members = False  # a module's page lists what it defines, not its imports
autodoc_default_options = {"members": True, "inherited-members": False, "show-inheritance": True}
autodoc_typehints = "none"  # the numpydoc sections carry the types, shapes and units
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
numpydoc_validation_checks: set[str] = set()

def _absolute_value_substitutions() -> str:
    """The docstrings write absolute values as |θ0|, which reStructuredText reads as a
    substitution: define each one found as itself, so it renders as written."""
    import importlib
    import inspect
    import pkgutil

    texts = []
    modules = [twowheel] + [importlib.import_module(f"twowheel.{m.name}")
                            for m in pkgutil.walk_packages(twowheel.__path__) if "test" not in m.name]
    for module in modules:
        for _, value in inspect.getmembers(module):
            texts.append(inspect.getdoc(value) or "")
            if inspect.isclass(value):
                texts.extend(inspect.getdoc(member) or "" for _, member in inspect.getmembers(value))
    found = sorted(set(re.findall(r"(?<![\w|])\|([^|\s`][^|`\n]{0,30}?)\|(?![\w|])", "\n".join(texts))))
    return "\n".join(f".. |{name}| replace:: \\|{name}\\|" for name in found)


rst_prolog = _absolute_value_substitutions()

# Sphinx's own theme. Furo, the theme before, renders the whole navigation tree of the 190 pages
# into every page and rewrites it with BeautifulSoup: 54 s of the build against 35 s with this
# one (docs/performance.md, "Building"), which put the README's docs command over its 3 minutes.
html_theme = "alabaster"
html_title = f"twowheel {release}"
html_theme_options = {
    "description": "a two-wheel mobile manipulator: dynamics, observers, control",
    "page_width": "1180px",  # the guides' tables are wide
    "sidebar_width": "250px",
    "fixed_sidebar": True,
}
html_sidebars = {"**": ["about.html", "searchbox.html", "navigation.html", "relations.html"]}  # in every Sphinx >= 7

# Links in the Markdown pages to files outside docs/ (sources, tests, the README) point at the
# repository's page for them, so they work on the site too (the base is pyproject.toml's Source).
REPOSITORY = "https://github.com/twowheel/twowheel/blob/main/"
_OUTSIDE_LINK = re.compile(r"\]\((?!https?://|#)((?:\.\./)+)([^)\s#]+)(#[^)\s]*)?\)")
_REPO_FILE_LINK = re.compile(r"\]\((?!https?://|#|\.\./)([^)\s#]*/[^)\s#]*|[^)\s#]+\.(?:py|cpp|hpp|toml|sh|txt|json|ipynb))(#[^)\s]*)?\)")


def _repository_links(app, docname, source):
    """Rewrite links that leave docs/ into links to the repository (source-read event)."""
    text = source[0]
    page_dir = (DOCS / docname).parent

    def outside(match):
        target = (page_dir / match.group(1) / match.group(2)).resolve()
        try:
            relative = target.relative_to(ROOT)
        except ValueError:
            return match.group(0)
        if relative.parts and relative.parts[0] == "docs":
            return match.group(0)
        return f"]({REPOSITORY}{relative.as_posix()}{match.group(3) or ''})"

    def repo_file(match):
        target = (page_dir / match.group(1)).resolve()
        if target.is_relative_to(DOCS) and target.exists() and target.suffix in {".md", ".ipynb", ".png"}:
            return match.group(0)
        relative = target.relative_to(ROOT) if target.is_relative_to(ROOT) else Path(match.group(1))
        return f"]({REPOSITORY}{relative.as_posix()}{match.group(2) or ''})"

    text = _OUTSIDE_LINK.sub(outside, text)
    source[0] = _REPO_FILE_LINK.sub(repo_file, text)


_PYBIND_SIGNATURE = re.compile(r"^(\d+\. )?\w+\(.*\)( -> .*)?$")


def _pybind_signatures(app, what, name, obj, options, lines):
    """pybind11 writes overloads' signatures into the docstring ("1. f(*args, **kwargs)"): show
    them as code, not as reStructuredText (autodoc-process-docstring event)."""
    for i, line in enumerate(lines):
        if _PYBIND_SIGNATURE.match(line.strip()) and "``" not in line:
            lines[i] = f"``{line.strip()}``"


def setup(app):
    app.connect("source-read", _repository_links)
    app.connect("autodoc-process-docstring", _pybind_signatures)
