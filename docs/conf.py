"""The documentation site (`make docs`: Sphinx, warnings as errors, into out/docs). The pages are
Markdown (MyST); the API reference comes from the public names' numpydoc docstrings
(autosummary), the CLI reference from the parser (sphinx-argparse), and the tutorials' examples
run as the site builds, their figures in the pages (matplotlib's plot directive)."""

from pathlib import Path

import robochaos

ROOT = Path(__file__).resolve().parents[1]

project = "robochaos"
release = version = robochaos.__version__
author = "the robochaos developers"
extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "numpydoc",
    "sphinxarg.ext",
    "matplotlib.sphinxext.plot_directive",
]
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}  # the API reference is reST (autosummary)
exclude_patterns = ["_build"]
myst_heading_anchors = 3
myst_enable_extensions = ["dollarmath"]
html_theme = "alabaster"
html_title = f"robochaos {release}"
autosummary_generate = True
autodoc_default_options = {"members": True}
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
# the examples run from the repository's root, so that they name examples/ as a user's shell does
plot_working_directory = str(ROOT)
plot_include_source = True
plot_html_show_source_link = False
plot_html_show_formats = False
plot_formats = [("png", 90)]
plot_rcparams = {"figure.max_open_warning": 0}


def _plain_bars(app, what, name, obj, options, lines):
    """The docstrings write |x| for a magnitude, which reST would read as a substitution."""
    lines[:] = [line.replace("|", r"\|") for line in lines]


def setup(app):
    app.connect("autodoc-process-docstring", _plain_bars, priority=100)  # before numpydoc's
