#!/usr/bin/env bash
# Closed-loop time of the paper's two scenarios: median of RUNS (default 3) runs of
# `dragfleet simulate --json --no-open-loop`, release build, each scenario as shipped (re-plans
# warm-started from the previous one's solver point) and with `warm_start = false`: the wall time
# and the planner's share of it.
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-3}"
cargo build --release --quiet
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { sort -g | awk '{a[NR]=$1} END {printf "%.2f", a[int((NR+1)/2)]}'; }
for s in iss-line-4sat sso-square-4sat; do
  sed 's/^\[simulation\].*/[simulation]\nwarm_start = false/' "scenarios/$s.toml" > "$tmp/$s-cold.toml"
  for variant in warm cold; do
    file="scenarios/$s.toml"
    [ "$variant" = cold ] && file="$tmp/$s-cold.toml"
    walls=()
    planner=()
    for _ in $(seq "$runs"); do
      read -r w p < <(./target/release/dragfleet simulate --json --no-open-loop "$file" |
        python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["wall_time_s"], d["planner_time_s"])')
      walls+=("$w")
      planner+=("$p")
    done
    printf '%s (%s start): median wall %s s, planner %s s over %d runs\n' "$s" "$variant" \
      "$(printf '%s\n' "${walls[@]}" | median)" "$(printf '%s\n' "${planner[@]}" | median)" "$runs"
  done
done
