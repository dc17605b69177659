#!/usr/bin/env bash
# Installs everything twinmix needs to build, test and run on Debian 12. Idempotent: packages already
# present are skipped, so a second run costs only the dpkg query. slurm-wlm and munge are for the
# single-node cluster of the SLURM backend's tests (scripts/slurm_test_cluster.sh).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libsqlite3-dev sqlite3 nlohmann-json3-dev libhdf5-dev libcpp-httplib-dev libssl-dev
  libgtest-dev libgmock-dev libbenchmark-dev libomp-dev clang clang-format libclang-rt-14-dev
  chromium curl
  slurm-wlm munge
)
# Node.js for the dashboard's npm packages and the end-to-end test; Debian's unless one is present.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi

# The dashboard's npm packages (web/package-lock.json) into web/node_modules: installed once, and
# again only when the lock file changes, so later runs need no network.
web_dir="$(cd "$(dirname "$0")/.." && pwd)/web"
stamp="$web_dir/node_modules/.twinmix-lock.sha256"
lock_sum="$(sha256sum "$web_dir/package-lock.json" | cut -d' ' -f1)"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$lock_sum" ]; then
  echo "setup: web/node_modules up to date"
else
  echo "setup: npm ci in web/"
  (cd "$web_dir" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$lock_sum" > "$stamp"
fi
