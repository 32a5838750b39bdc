#!/usr/bin/env bash
# The scaling table of issue 13: `launcher sweep` of 1, 100, 10^4 and 10^6 launches (rocket mass
# 274-600 kg), wall time and peak memory from /usr/bin/time -v; the 10^6 run streams its rows
# to disk as it goes. Usage: bench/scaling.sh [COUNTS...]   (default: 1 100 10000 1000000)
# The tolerances are those that give every exit time to 1e-11 s (docs/performance.md); set
# SOLVER to change them, e.g. SOLVER="--rtol 1e-9 --atol 1e-11" for the defaults.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q
counts=("$@")
read -r -a solver <<< "${SOLVER:---rtol 1e-6 --atol 1e-8}"
echo "launcher sweep ${solver[*]} on $(nproc) cores"
[ ${#counts[@]} -eq 0 ] && counts=(1 100 10000 1000000)
out=$(mktemp -d)
printf "%10s  %10s  %15s  %13s  %8s\n" launches "time [s]" "per launch [us]" "peak RSS [MB]" "CSV [MB]"
for n in "${counts[@]}"; do
    rm -rf "$out/run"
    start=$(date +%s.%N)
    stats=$( { /usr/bin/time -v ./target/release/launcher sweep --vary "rocket_mass=274:600:$n" \
        "${solver[@]}" --out "$out/run" > /dev/null; } 2>&1 )
    wall=$(echo "$(date +%s.%N) - $start" | bc -l)
    rss=$(echo "$stats" | awk -F': ' '/Maximum resident set size/ { print $2 / 1024 }')
    size=$(du -m "$out/run/summary.csv" | cut -f1)
    awk -v n="$n" -v w="$wall" -v r="$rss" -v s="$size" \
        'BEGIN { printf "%10d  %10.3f  %15.1f  %13.1f  %8s\n", n, w, w / n * 1e6, r, s }'
done
rm -rf "$out"
