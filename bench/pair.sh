#!/usr/bin/env bash
# Compares two tdem builds on a machine whose speed drifts: each round runs `tdem bench` with
# build A and build B back to back (alternating which goes first) and keeps the ratio B/A of
# their particle-steps/s; prints the median and quartiles of the ratios and each build's median
# and best rate. A ratio from neighbouring runs survives a drift that swamps absolute rates.
#
# usage: bench/pair.sh ROUNDS THREADS "BENCH ARGS" TDEM_A TDEM_B
#   e.g. bench/pair.sh 10 2 "--heat --particles 7500 --steps 1000" /tmp/tdem-old build/release/tdem
set -euo pipefail
if [ $# -ne 5 ]; then
    sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
fi
rounds=$1
threads=$2
read -r -a args <<<"$3"
a=$4
b=$5
rate() {
    "$1" bench --threads "$threads" --repeats 1 "${args[@]}" |
        awk '$1 ~ /^[0-9]+$/ && NF >= 9 { print $3 }'
}
for ((r = 0; r < rounds; r++)); do
    if ((r % 2 == 0)); then
        ra=$(rate "$a")
        rb=$(rate "$b")
    else
        rb=$(rate "$b")
        ra=$(rate "$a")
    fi
    echo "$ra $rb"
done | /usr/bin/python3 -c '
import statistics, sys
rows = [tuple(map(float, line.split())) for line in sys.stdin if line.strip()]
ratios = sorted(b / a for a, b in rows)
q = statistics.quantiles(ratios, n=4) if len(ratios) > 1 else ratios * 3
a, b = [r[0] for r in rows], [r[1] for r in rows]
print(f"B/A median {statistics.median(ratios):.3f} (quartiles {q[0]:.3f}-{q[2]:.3f}), "
      f"A median {statistics.median(a):.3e} best {max(a):.3e}, "
      f"B median {statistics.median(b):.3e} best {max(b):.3e} particle-steps/s ({len(rows)} rounds)")'
