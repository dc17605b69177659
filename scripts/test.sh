#!/usr/bin/env bash
# Sets up, builds and runs every test: the Release build (-Wall -Wextra as errors) with all tests,
# then the unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc)

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTWINMIX_WERROR=ON
cmake --build build -j"$jobs"
# The tests' extruders share their packed starts across test processes (docs/physics.md, "The
# packed start"): each geometry is packed once per build.
TWINMIX_PACKING_CACHE="$PWD/build/packing-cache" \
  ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900

if [ "${TWINMIX_SKIP_SANITIZERS:-0}" != 1 ]; then
  # No benchmarks (the pass is for the tests) and line tables only (-g1): the reports keep file
  # and line, and the build is lighter than with full debug information.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTWINMIX_SANITIZE=ON \
    -DTWINMIX_BENCH=OFF "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG"
  cmake --build build-asan -j"$jobs"
  # The validation flows, the end-to-end tests and the tests that drive whole SPH runs through
  # real child processes (study and serve commands, the conveying run) run in the Release build
  # above; under the sanitizers they take several times as long and reach no code that the unit
  # tests below do not already exercise.
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  TWINMIX_PACKING_CACHE="$PWD/build-asan/packing-cache" \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 900 -LE "validation|e2e|slow" \
      -E "StudyCommand|ServeCommand|Conveying"
fi
