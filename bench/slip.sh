#!/usr/bin/env bash
# Fails loudly when a launch got more than 20 % dearer: instructions per launch (valgrind's
# callgrind, one thread, a sweep of rocket masses) of this checkout's release binary against
# the figures recorded in bench/instructions.txt, or against another binary run side by side.
# Instruction counts do not depend on the machine's load, so a slip shows on a noisy machine
# too (wall-clock ratios belong to bench/compare.sh).
#
#   bench/slip.sh                       # against bench/instructions.txt
#   bench/slip.sh --against OLD_BINARY  # against the previous commit's binary, in the same run
#   bench/slip.sh --record              # write bench/instructions.txt from this build
#
# Needs valgrind. Not part of the tests (a timing is not a test).
set -euo pipefail
cd "$(dirname "$0")/.."
limit=1.20
# model | launches in the sweep (fewer for the dear ones: the count is per launch)
cases=("paper|40" "complete|40" "complete_4|8" "spatial|16" "spatial_4|8")
binary=target/release/launcher
baseline=bench/instructions.txt
mode=check
against=""
while [ $# -gt 0 ]; do
    case "$1" in
    --record) mode=record ;;
    --against) against="$2"; shift ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
    esac
    shift
done
command -v valgrind >/dev/null || { echo "bench/slip.sh needs valgrind" >&2; exit 2; }
cargo build --release -q

# Instructions per launch of binary $1 for model $2 over $3 launches.
per_launch() {
    local out
    out=$(mktemp -d)
    RAYON_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$out/cg" \
        "$1" sweep --model "$2" --vary "rocket_mass=274:600:$3" --out "$out/sweep" --overwrite \
        >/dev/null 2>"$out/err"
    awk -v n="$3" '/Collected/ { printf "%.0f\n", $4 / n }' "$out/err"
    rm -rf "$out"
}

if [ "$mode" = record ]; then
    {
        echo "# instructions per launch (bench/slip.sh --record, $(git rev-parse --short HEAD))"
        for c in "${cases[@]}"; do
            IFS='|' read -r model n <<< "$c"
            echo "$model $(per_launch "$binary" "$model" "$n")"
        done
    } > "$baseline"
    cat "$baseline"
    exit 0
fi

failed=0
printf "%-12s %14s %14s %8s\n" model before now ratio
for c in "${cases[@]}"; do
    IFS='|' read -r model n <<< "$c"
    if [ -n "$against" ]; then
        before=$(per_launch "$against" "$model" "$n")
    else
        before=$(awk -v m="$model" '$1 == m { print $2 }' "$baseline")
    fi
    [ -n "$before" ] || { echo "no recorded figure for $model in $baseline" >&2; exit 2; }
    now=$(per_launch "$binary" "$model" "$n")
    ratio=$(echo "$now / $before" | bc -l)
    flag=""
    if (( $(echo "$ratio > $limit" | bc -l) )); then
        flag="  SLIPPED: more than $(echo "($limit - 1) * 100" | bc -l | cut -d. -f1) % dearer"
        failed=1
    fi
    printf "%-12s %14s %14s %8.3f%s\n" "$model" "$before" "$now" "$ratio" "$flag"
done
exit $failed
