# Sphinx configuration of the HTML reference (scripts/build_docs.sh): the
# Markdown guides and reference of docs/ and the reports of validation/
# through MyST, as they read on GitHub. The source directory is the
# repository (sphinx-build -c docs . OUT), so that the docs' links into
# validation/ resolve. Debian packages: python3-sphinx, python3-myst-parser.
project = "gouge"
author = "gouge developers"
extensions = ["myst_parser"]
source_suffix = {".md": "markdown"}
master_doc = "docs/index"
# Only docs/, the validation reports and the README are pages.
exclude_patterns = ["build*", "out", ".git", ".ci", "core", "plugins", "tests", "scripts", "scenes", "python", "cmake",
                    "docs/examples/**/build", "**/__pycache__"]
myst_heading_anchors = 4          # GitHub-style #anchors on headings, as the docs link them
myst_enable_extensions = ["dollarmath"]
html_theme = "alabaster"
html_title = "gouge"
suppress_warnings = []


# The validation reports and tables (and the README) are pages the guides
# link to, not chapters of the table of contents: marked orphan as they are
# read, so Sphinx does not warn that no toctree includes them.
def _orphan(app, docname, source):
    if not docname.startswith("docs/") and not source[0].startswith("---"):
        source[0] = "---\norphan: true\n---\n" + source[0]


def setup(app):
    app.connect("source-read", _orphan)
