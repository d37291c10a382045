#!/usr/bin/env bash
# The project's test command (README's second command; .ci/run calls it unchanged).
#  1. installs the Debian packages (tools/install-deps.sh),
#  2. builds everything with g++ (warnings are errors) and runs every GoogleTest through ctest,
#  3. with clang present: builds the libFuzzer targets (ASan+UBSan) and runs each for a bounded time,
#  4. builds the pipeline tests under ThreadSanitizer and runs them.
# Environment: LINS_FUZZ_SECONDS (default 20 per target), LINS_SKIP_SANITIZERS=1 to skip 3 and 4.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=${LINS_JOBS:-2}

bash tools/install-deps.sh

echo "== build (g++, RelWithDebInfo)"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$jobs"

echo "== unit, golden and end-to-end tests"
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900

if [ "${LINS_SKIP_SANITIZERS:-0}" = "1" ]; then
  echo "== sanitizer and fuzz stages skipped (LINS_SKIP_SANITIZERS=1)"
  exit 0
fi

if command -v clang++ >/dev/null 2>&1; then
  echo "== fuzzers (clang, libFuzzer + ASan + UBSan)"
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DLINS_BUILD_FUZZERS=ON -DLINS_BUILD_TESTS=OFF -DLINS_BUILD_BENCHMARKS=OFF -DLINS_WERROR=OFF >/dev/null
  mapfile -t fuzzers < <(cmake --build build-fuzz --target help | sed -n 's/^\(fuzz_[A-Za-z0-9_]*\):.*/\1/p' | sort -u)
  if [ ${#fuzzers[@]} -gt 0 ]; then
    cmake --build build-fuzz -j"$jobs" --target "${fuzzers[@]}"
    for f in "${fuzzers[@]}"; do
      exe=$(find build-fuzz -type f -name "$f" -perm -u+x | head -1)
      corpus="build-fuzz/corpus/$f"; mkdir -p "$corpus"
      seeds=$(find tests -type d -name "${f}_corpus" | head -1)  # committed seeds, read only
      echo "-- $f for ${LINS_FUZZ_SECONDS:-20} s"
      log="build-fuzz/$f.log"
      if ! "$exe" -max_total_time="${LINS_FUZZ_SECONDS:-20}" -print_final_stats=1 \
           -artifact_prefix="build-fuzz/$f-" "$corpus" $seeds >"$log" 2>&1; then
        tail -40 "$log"; echo "fuzzer $f failed (artifact in build-fuzz/)"; exit 1
      fi
      grep -E "stat::number_of_executed_units" "$log" || true
    done
  else
    echo "no fuzz targets defined"
  fi
else
  echo "== clang not found: fuzzers skipped"
fi

echo "== ThreadSanitizer: rings and pools (threaded stress tests)"
cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLINS_SANITIZE=thread \
  -DLINS_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-tsan -j"$jobs" --target pipeline_ring_test
TSAN_OPTIONS="halt_on_error=1" ctest --test-dir build-tsan -R pipeline_ring_test --output-on-failure -j1
echo "== all test stages passed"
