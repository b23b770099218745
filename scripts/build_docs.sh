#!/usr/bin/env bash
# The HTML reference: docs/ (guides, the generated plugin reference) and the
# validation reports, with Sphinx and MyST from Debian (python3-sphinx,
# python3-myst-parser). Any warning fails the build: a link to a missing
# page or heading, a page that does not parse.
#   bash scripts/build_docs.sh [OUT_DIR]      # default build/html
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/html}
command -v sphinx-build >/dev/null || { echo "sphinx-build is not installed (bash scripts/setup.sh installs python3-sphinx)"; exit 1; }
sphinx-build -q -W --keep-going -c docs -b html -d "$out/.doctrees" . "$out"
echo "docs: $out/docs/index.html"
