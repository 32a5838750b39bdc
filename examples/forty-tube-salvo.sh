#!/bin/sh
# The salvo of the 40-tube example launcher (examples/forty-tube.toml): 40 rockets, one every
# 0.5 s, from a 4 × 10 pack of tubes 0.16 m apart, fired row by row (the top row first, each
# row from the left of the line of fire to its right). Extra arguments go to `launcher salvo`
# (say `--set azimuth_deg=90`, `--json`, `--out DIR --plot`).
set -e
here=$(dirname "$0")
tubes=$(awk 'BEGIN {
    for (row = 0; row < 4; row++)
        for (col = 0; col < 10; col++)
            printf "%s%.2f:%.2f", (row || col) ? "," : "", (col - 4.5) * 0.16, (1.5 - row) * 0.16
}')
exec "${LAUNCHER:-cargo run --release --quiet --}" salvo --model spatial \
    --config "$here/forty-tube.toml" --rockets 40 --interval 0.5 --tubes "$tubes" "$@"
