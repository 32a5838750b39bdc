#!/usr/bin/env bash
# One reference launch, timed side by side: this tool (Rust, generated equations) and a plain
# sympy + scipy implementation of the same model (bench/sympy_scipy.py). Needs python3 with
# sympy, scipy and numpy (`pip install sympy scipy numpy`); not part of the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
rust=$(cargo bench -q --bench performance -- launch 2>/dev/null | tee /dev/stderr | awk '/RESULT rust_launch_seconds/ {print $3}')
python=$(python3 bench/sympy_scipy.py 5 | tee /dev/stderr | awk '/RESULT python_launch_seconds/ {print $3}')
rust_exit=$(cargo run -q --release -- simulate --json | python3 -c 'import json,sys; print(repr(json.load(sys.stdin)["exit_time_s"]))')
echo "rust exit time ${rust_exit} s"
python3 -c "r=float('$rust'); p=float('$python'); print(f'one launch: rust {r*1e6:.1f} µs, sympy+scipy {p*1e3:.1f} ms: ratio {p/r:.0f}x')"
