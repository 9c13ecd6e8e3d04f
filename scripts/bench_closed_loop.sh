#!/usr/bin/env bash
# Closed-loop wall time of the paper's two scenarios: median of RUNS (default 3) runs of
# `dragfleet simulate --json --no-open-loop`, release build.
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-3}"
cargo build --release --quiet
for s in iss-line-4sat sso-square-4sat; do
  times=()
  for _ in $(seq "$runs"); do
    t=$(./target/release/dragfleet simulate --json --no-open-loop "scenarios/$s.toml" | python3 -c 'import json,sys; print(json.load(sys.stdin)["wall_time_s"])')
    times+=("$t")
  done
  printf '%s\n' "${times[@]}" | sort -g | awk -v s="$s" -v n="$runs" '{a[NR]=$1} END {printf "%s: median %.1f s over %d runs (min %.1f, max %.1f)\n", s, a[int((NR+1)/2)], n, a[1], a[NR]}'
done
