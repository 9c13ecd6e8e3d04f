#!/usr/bin/env bash
# Fuzz one target with AFL++ (fuzz/README.md): fuzz/run.sh TARGET [SECONDS]
# Starts from fuzz/corpus/TARGET (or fuzz/seeds/TARGET when there is no corpus yet), writes the
# run to fuzz/out/TARGET (not committed), stops after SECONDS (default 600).
set -euo pipefail
cd "$(dirname "$0")"
target=${1:?usage: fuzz/run.sh TARGET [SECONDS]}
secs=${2:-600}
input=corpus/$target
[ -d "$input" ] && [ -n "$(ls -A "$input" 2>/dev/null)" ] || input=seeds/$target
cargo afl build --release --bin "$target"
mkdir -p out
export AFL_SKIP_CPUFREQ=1 AFL_NO_UI=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1
exec nice -n 19 cargo afl fuzz -i "$input" -o "out/$target" -t 2000 -m none -V "$secs" \
    "target/release/$target"
