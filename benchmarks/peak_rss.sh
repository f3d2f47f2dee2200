#!/usr/bin/env bash
# Peak resident memory of one training run (issue 9: must stay under 1 GB).
#   bash benchmarks/peak_rss.sh > results/benchmarks/peak_rss.txt
set -euo pipefail
out=$(mktemp -d)
echo "command: uavsim train --scheme proposed --steps 40960 --out $out/run (defaults: 64 envs)"
/usr/bin/time -v uavsim train --scheme proposed --steps 40960 --out "$out/run" 2>&1 >/dev/null \
  | grep -E "Maximum resident set size|Elapsed"
rm -rf "$out"
