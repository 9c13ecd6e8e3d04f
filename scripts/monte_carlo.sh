#!/usr/bin/env bash
# The README's robustness table and figures: `dragfleet simulate --monte-carlo RUNS
# --compare-estimation` (default 50 runs, seed 1, every other setting the command's default:
# density ±30 % moving with the solar cycle and rotation, area ±15 %, GPS 5 m / 5 mm/s,
# dispersion 0.05 m/s, 5 % of uplinks lost) on both paper scenarios, release build, both cores.
# Writes docs/monte-carlo/<scenario>/{runs.csv,t_f_cdf.svg,errors_cdf.svg} and prints each
# campaign's table.
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-50}"
cargo build --release --quiet -p dragfleet
for s in iss-line-4sat sso-square-4sat; do
  out="docs/monte-carlo/$s"
  mkdir -p "$out"
  ./target/release/dragfleet simulate --monte-carlo "$runs" --compare-estimation --seed 1 \
    --out "$out" "scenarios/$s.toml" | tee "$out/summary.txt"
  echo
done
