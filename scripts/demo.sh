#!/usr/bin/env bash
# Sets up, builds and runs the main job: the twinmix service with its dashboard on 127.0.0.1,
# local workers and a SQLite file (out/demo.db), running the smoke tier of studies/demo.json.
# Prints the dashboard URL and serves until Ctrl-C; with TWINMIX_DEMO_EXIT=1 it stops once the
# study is complete (for a non-interactive check). TWINMIX_DEMO_PORT picks the port (8080),
# TWINMIX_BUILD_DIR the build folder (build).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build="${TWINMIX_BUILD_DIR:-build}"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)" --target twinmix

port="${TWINMIX_DEMO_PORT:-8080}"
mkdir -p out
log=out/demo-serve.log
"$build/app/twinmix" serve --db out/demo.db --host 127.0.0.1 --port "$port" --web web >"$log" 2>&1 &
serve_pid=$!
stop() { kill -TERM "$serve_pid" 2>/dev/null || true; wait "$serve_pid" 2>/dev/null || true; }
trap 'stop; exit 130' INT TERM

url=""
for _ in $(seq 1 100); do
  url=$(grep -o 'http://127.0.0.1:[0-9]*/' "$log" | head -1 || true)
  [ -n "$url" ] && break
  kill -0 "$serve_pid" 2>/dev/null || { cat "$log"; echo "demo: twinmix serve did not start" >&2; exit 1; }
  sleep 0.1
done
[ -n "$url" ] || { cat "$log"; echo "demo: twinmix serve did not start" >&2; stop; exit 1; }

# Submitting the same study again returns the existing one (and reuses its finished runs).
response=$(curl -sS -X POST "${url}api/studies" -H 'Content-Type: application/json' \
  --data-binary @<(printf '{"study": %s, "tier": "smoke"}' "$(cat studies/demo.json)"))
study_id=$(printf '%s' "$response" | grep -o '"study_id":"[0-9a-f]*"' | head -1 | cut -d'"' -f4)
[ -n "$study_id" ] || { echo "demo: submit failed: $response" >&2; stop; exit 1; }

echo
echo "twinmix dashboard: $url  (study demo, tier smoke: ${url}#/study/$study_id)"
echo "API: curl ${url}api/studies/$study_id   (docs/api.md); log in $log; Ctrl-C stops"
echo

if [ "${TWINMIX_DEMO_EXIT:-0}" = 1 ]; then
  while :; do
    status=$(curl -sS "${url}api/studies/$study_id")
    state=$(printf '%s' "$status" | grep -o '"state":"[a-z]*"' | cut -d'"' -f4)
    progress=$(printf '%s' "$status" | grep -o '"progress":[0-9.e+-]*' | head -1 | cut -d: -f2)
    echo "demo: study $state, progress $progress"
    case "$state" in
      completed) break ;;
      failed|unstable|cancelled) echo "demo: the study ended $state" >&2; stop; exit 1 ;;
    esac
    sleep 2
  done
  curl -sS "${url}api/studies/$study_id/runs" | grep -o '"run_id":"[0-9a-f]*"\|"wall_seconds":[0-9.e+-]*' | paste - - || true
  stop
  echo "demo: study complete; results in out/demo.db"
  exit 0
fi
wait "$serve_pid"
