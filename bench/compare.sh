#!/usr/bin/env bash
# Compares tdem builds on a noisy machine: runs `tdem bench` for each binary in turn, one fresh
# process per run, ROUNDS times, and prints the best, median and worst particle-steps/s of each.
# Alternating the binaries spreads the neighbours' load over all of them alike, and the best of
# several short runs is the least disturbed one.
#
# usage: bench/compare.sh ROUNDS THREADS "BENCH ARGS" TDEM...
#   e.g. bench/compare.sh 6 2 "--heat --bed /tmp/bed-{N}.csv" build/release/tdem /tmp/tdem-old
set -euo pipefail
if [ $# -lt 4 ]; then
    sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
fi
rounds=$1
threads=$2
read -r -a args <<<"$3"
shift 3
for ((r = 0; r < rounds; r++)); do
    for binary in "$@"; do
        rate=$("$binary" bench --particles 7500 --threads "$threads" --steps 1000 --repeats 1 \
            "${args[@]}" | awk '$1 ~ /^[0-9]+$/ && NF >= 9 { print $3 }')
        echo "$binary $rate"
    done
done | sort -k1,1 -k2,2g | awk '
    { n[$1]++; rate[$1, n[$1]] = $2 }
    END {
        for (b in n) {
            k = n[b]
            printf "%-28s best %.3e  median %.3e  worst %.3e  particle-steps/s (%d runs)\n",
                   b, rate[b, k], rate[b, int((k + 1) / 2)], rate[b, 1], k
        }
    }'
