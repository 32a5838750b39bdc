#!/usr/bin/env bash
# The model loop, for real: double one stated term of a model, regenerate that model, rebuild
# the tool and run `launcher simulate --model MODEL`, timing each stage; then restore the
# sources and the generated files. Prints the table that goes in the README.
#
#   bench/model-loop.sh              # the paper model and complete_4
#   bench/model-loop.sh paper        # one of them
#
# Run it on a built checkout (`cargo build --release` and `cargo build --release -p
# launcher-derive` done): it times the loop a modeller goes round, not a first build. It runs
# symbolica (one process at a time: run nothing else that does meanwhile).
set -euo pipefail
cd "$(dirname "$0")/.."
export SYMBOLICA_HIDE_BANNER=1

# model | model file | the term as stated | the term doubled
cases=(
    "paper|derive/src/models/paper.rs|&half * &j_r * &l.dxi1 * &l.dxi1,|Atom::num(2) * &half * &j_r * &l.dxi1 * &l.dxi1,"
    "complete_4|derive/src/models/complete.rs|&half * &j_c * &l.dxi1 * &l.dxi1,|Atom::num(2) * &half * &j_c * &l.dxi1 * &l.dxi1,"
)
wanted=("$@")

if ! git diff --quiet -- derive/src generated; then
    echo "derive/src or generated/ has uncommitted changes: commit or stash them first" >&2
    exit 1
fi
cargo build --release -q
cargo build --release -q -p launcher-derive

now() { date +%s.%N; }
since() { echo "$(now) - $1" | bc -l; }
exit_time() { ./target/release/launcher simulate --model "$1" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["exit_time_s"])'; }

rows=()
for c in "${cases[@]}"; do
    IFS='|' read -r model file term doubled <<< "$c"
    if [ ${#wanted[@]} -gt 0 ] && [[ ! " ${wanted[*]} " =~ " $model " ]]; then continue; fi
    before=$(exit_time "$model")
    backup=$(mktemp)
    cp "$file" "$backup"
    restore() {
        cp "$backup" "$file"
        git checkout -q -- generated
        cargo build --release -q
    }
    trap restore EXIT
    python3 - "$file" "$term" "$doubled" <<'EOF'
import sys
path, term, doubled = sys.argv[1:]
text = open(path).read()
if text.count(term) != 1:
    sys.exit(f"{path}: the term {term!r} occurs {text.count(term)} times, not once")
open(path, "w").write(text.replace(term, doubled))
EOF
    t0=$(now)
    cargo run --release -q -p launcher-derive -- write "$model" > /dev/null
    derive=$(since "$t0")
    diff_lines=$(git diff --numstat -- generated | awk '{ s += $1 + $2 } END { print s }')
    t1=$(now)
    cargo build --release -q 2> /dev/null
    build=$(since "$t1")
    t2=$(now)
    after=$(exit_time "$model")
    run=$(since "$t2")
    total=$(since "$t0")
    rows+=("$(printf "| %-10s | %8.1f | %8.1f | %8.2f | %8.1f | %6s | %.9f → %.9f |" \
        "$model" "$derive" "$build" "$run" "$total" "$diff_lines" "$before" "$after")")
    restore
    trap - EXIT
    rm -f "$backup"
done

echo
echo "Edit → result on $(nproc) cores (one stated term doubled; bench/model-loop.sh):"
echo
echo "| model      | derive s | build s  | run s    | total s  | diff   | exit time s, before → after |"
echo "|------------|----------|----------|----------|----------|--------|-----------------------------|"
printf "%s\n" "${rows[@]}"
