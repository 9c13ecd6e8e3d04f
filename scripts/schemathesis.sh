#!/usr/bin/env bash
# API fuzzing: schemathesis (PyPI, pinned) over openapi.yaml against a live `dragfleet serve` on a
# fresh SQLite file, signed with an admin's bearer token so every operation is reached, and
# unsigned (ignored_auth: each operation must refuse a request without it). Every check but
# positive_data_acceptance: a schema-valid body can still be physically impossible (a satellite of
# 1e-300 kg), which the service refuses with a 4xx naming the field, as it must.
#
# Usage: scripts/schemathesis.sh [MAX_EXAMPLES]   (default 25 per operation)
# Env:   DRAGFLEET_BIN (default: target/release/dragfleet, built if missing)
# Prints schemathesis's summary; exits non-zero on any failure (a 5xx, a response off its schema,
# an undocumented status or header, a route that ignores authentication).
set -euo pipefail
cd "$(dirname "$0")/.."
examples=${1:-25}
bin=${DRAGFLEET_BIN:-target/release/dragfleet}
if [ ! -x "$bin" ]; then
  cargo build --release --locked -p dragfleet
fi
venv=${DRAGFLEET_ST_VENV:-target/schemathesis-venv}
if [ ! -x "$venv/bin/st" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet --disable-pip-version-check schemathesis==4.32.5
fi
dir=$(mktemp -d)
trap 'kill "$pid" 2>/dev/null || true; rm -rf "$dir"' EXIT
db="sqlite://$dir/fuzz.db"
token=$("$bin" token create --name fuzzer --role admin --database-url "$db" 2>/dev/null)
# Rate limit off: the fuzzer sends bursts well beyond 200; the limit has its own tests.
DRAGFLEET_SCHEDULER=off DRAGFLEET_RATE_LIMIT_PER_S=0 RUST_LOG=warn \
  "$bin" serve --bind 127.0.0.1:0 --database-url "$db" >"$dir/out" 2>"$dir/err" &
pid=$!
for _ in $(seq 50); do grep -q listening "$dir/out" 2>/dev/null && break; sleep 0.1; done
url=$(grep -o 'http://[0-9.:]*' "$dir/out" | head -1)
echo "schemathesis against $url ($examples examples per operation)"
"$venv/bin/st" run openapi.yaml --url "$url" \
  --header "Authorization: Bearer $token" \
  --checks all --exclude-checks positive_data_acceptance \
  --max-examples "$examples" --workers 1 --seed 1 \
  --suppress-health-check all \
  --request-timeout 30 \
  --warnings off
status=$?
if grep -q "panicked" "$dir/err"; then
  echo "the server panicked:"; grep -A5 panicked "$dir/err"; exit 1
fi
exit $status
