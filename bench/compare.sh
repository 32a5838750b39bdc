#!/usr/bin/env bash
# Side by side, one core each, at equal accuracy: this tool against the compiled peer (sympy's
# equations as C under a C DOP853) and against sympy + scipy; then the scaling table. Needs cc
# and python3 with sympy, scipy and numpy (`pip install sympy scipy numpy`); not part of the
# tests. Usage: bench/compare.sh [LAUNCHES]   (default 2000)
set -euo pipefail
cd "$(dirname "$0")/.."
python3 bench/compare.py "${1:-2000}"
bench/scaling.sh
