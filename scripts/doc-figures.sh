#!/usr/bin/env bash
# Regenerates every block of figures in README.md and docs/ (an HTML comment naming the
# commands that produce it, `<!-- figures: skinlab-cli ... -->` ... `<!-- /figures -->`:
# scripts/doc_figures.py says what each holds) from the build's skinlab-cli, with the
# date and the machine written into the block. tests/docs/test_doc_figures.py (ctest
# docs.figures) fails when a block that is no timing differs from what its commands print.
#   scripts/doc-figures.sh                  every block
#   scripts/doc-figures.sh --deterministic  the measures only (the same on any machine)
#   scripts/doc-figures.sh --timings        the benchmarks only (run them on a quiet machine)
#   scripts/doc-figures.sh docs/methods.md  the blocks of those files
# BUILD=DIR names the build (default build/); build skinlab-cli first.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exec /usr/bin/python3 "$root/scripts/doc_figures.py" --bin "${BUILD:-$root/build}/bin" "$@"
